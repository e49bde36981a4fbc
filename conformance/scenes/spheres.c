/* The shading lecture's figures: a subdivided sphere flat and smooth, and the
 * hidden-surface cube field (540 cubes, flat shading, depth test). */
#include "common.h"

static void sphere_scene(int w, int h, int level, GLenum shade)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(30.0, (double)w / (double)h, 1.0, 10.0);
    glShadeModel(shade);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 2.0f, 2.0f, 1.0f, 1.0f); /* eye space point light */
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.7f, 0.3f, 0.2f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere(level);
}

static void draw_sphere_flat(int frame, int w, int h) { (void)frame; sphere_scene(w, h, 4, GL_FLAT); }
static void draw_sphere_smooth(int frame, int w, int h) { (void)frame; sphere_scene(w, h, 4, GL_SMOOTH); }
static void draw_sphere_l5(int frame, int w, int h) { sphere_scene(w, h, 5, frame == 0 ? GL_FLAT : GL_SMOOTH); }

static void draw_cubes540(int frame, int w, int h)
{
    (void)frame;
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.4125, 0.4125, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_lmodel_ambient(0.25f, 0.25f, 0.25f, 1.0f);
    conf_light_pos(GL_LIGHT0, -0.4f, 0.7f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -16.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    int n = 0;
    for (int z = 0; z < 5; ++z)
        for (int y = 0; y < 9; ++y)
            for (int x = 0; x < 12; ++x, ++n) {
                float r = 0.3f + 0.6f * (float)x / 11.0f, g = 0.3f + 0.6f * (float)y / 8.0f, b = 0.9f - 0.15f * (float)z;
                conf_material_rgb(GL_FRONT, GL_AMBIENT, r * 0.5f, g * 0.5f, b * 0.5f, 1.0f);
                conf_material_rgb(GL_FRONT, GL_DIFFUSE, r, g, b, 1.0f);
                glPushMatrix();
                glTranslatef(1.1f * ((float)x - 5.5f), 1.1f * ((float)y - 4.0f), 1.1f * ((float)z - 2.0f));
                glRotatef((float)((n * 37) % 360), 0.3f, 1.0f, 0.2f);
                glScalef(0.6f, 0.6f, 0.6f);
                conf_cube_triangles();
                glPopMatrix();
            }
}

const conf_scene conf_scenes_spheres[] = {
    { .name = "sphere_flat", .width = 256, .height = 256, .draw = draw_sphere_flat,
      .desc = "level-4 octahedron sphere (2048 triangles), GL_FLAT, eye-space point light, shininess 50" },
    { .name = "sphere_smooth", .width = 256, .height = 256, .draw = draw_sphere_smooth,
      .desc = "the same sphere, GL_SMOOTH" },
    { .name = "sphere_level5", .width = 192, .height = 192, .frames = 2, .draw = draw_sphere_l5,
      .desc = "level-5 sphere (8192 triangles), flat (frame 0) and smooth (frame 1)" },
    { .name = "cubes540", .width = 256, .height = 192, .draw = draw_cubes540,
      .desc = "12x9x5 = 540 rotated cubes, hidden surfaces removed, flat shading, per-cube material" },
    CONF_END
};
