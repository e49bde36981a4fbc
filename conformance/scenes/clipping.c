/* Clipping against the view frustum (GL 1.x §2.12): each plane alone, all at
 * once, flat colour after clipping, two-sided lighting after clipping, large
 * coordinates (kept below 1e7, spec-and-hard-cases.md §4.1 item 5). */
#include "common.h"

static void frustum_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(60.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
}

static void tri3(const float v[3][3], const float c[3][3])
{
    for (int k = 0; k < 3; ++k) {
        glColor3fv(c[k]);
        glVertex3fv(v[k]);
    }
}

static const float rgb[3][3] = { { 1.0f, 0.1f, 0.1f }, { 0.1f, 1.0f, 0.1f }, { 0.1f, 0.2f, 1.0f } };

static void draw_frustum_planes(int frame, int w, int h)
{
    /* at z = -5 the frustum half-width is 5 tan 30 = 2.89 */
    static const float t[6][3][3] = {
        { { -7.0f, 0.3f, -5.0f }, { 1.2f, -2.1f, -5.5f }, { 0.8f, 2.2f, -4.5f } },   /* left */
        { { 7.3f, -0.4f, -5.0f }, { -1.1f, 2.0f, -4.6f }, { -0.9f, -2.3f, -5.4f } }, /* right */
        { { 0.2f, -6.8f, -5.0f }, { 2.1f, 1.3f, -5.2f }, { -2.2f, 0.9f, -4.8f } },   /* bottom */
        { { -0.3f, 7.1f, -5.0f }, { -2.0f, -1.2f, -4.7f }, { 2.3f, -0.8f, -5.3f } }, /* top */
        { { -1.5f, -1.2f, -3.0f }, { 1.6f, -1.0f, -3.2f }, { 0.1f, 1.3f, 0.5f } },   /* near: one vertex behind the eye */
        { { -1.8f, -1.4f, -3.0f }, { 1.7f, -1.1f, -3.4f }, { 0.2f, 3.5f, -16.0f } }, /* far */
    };
    frustum_view(w, h);
    glBegin(GL_TRIANGLES);
    tri3(t[frame], rgb);
    glEnd();
}

static void draw_all_planes(int frame, int w, int h)
{
    static const float big[3][3] = { { -30.0f, -20.0f, -6.0f }, { 25.0f, -18.0f, -4.0f }, { 2.0f, 40.0f, -5.0f } };
    static const float nearleft[3][3] = { { -6.0f, -0.5f, -2.0f }, { 0.5f, -0.8f, -2.5f }, { -0.2f, 0.6f, 1.0f } };
    static const float c2[3][3] = { { 0.9f, 0.9f, 0.1f }, { 0.9f, 0.1f, 0.9f }, { 0.1f, 0.9f, 0.9f } };
    (void)frame;
    frustum_view(w, h);
    glBegin(GL_TRIANGLES);
    tri3(big, rgb);
    tri3(nearleft, c2);
    glEnd();
}

static void draw_flat_clipped(int frame, int w, int h)
{
    static const float pal[6][3] = { { 1, 0.2f, 0.2f }, { 0.2f, 1, 0.2f }, { 0.2f, 0.2f, 1 },
                                     { 1, 1, 0.2f }, { 1, 0.2f, 1 }, { 0.2f, 1, 1 } };
    frustum_view(w, h);
    glShadeModel(GL_FLAT);
    if (frame == 0) {
        glBegin(GL_TRIANGLES); /* the last vertex's colour must survive clipping */
        glColor3fv(pal[0]); glVertex3f(-8.0f, -1.0f, -5.0f);
        glColor3fv(pal[1]); glVertex3f(1.0f, -2.5f, -5.0f);
        glColor3fv(pal[2]); glVertex3f(0.5f, 0.4f, -5.0f);
        glColor3fv(pal[3]); glVertex3f(-0.5f, 0.6f, -4.0f);
        glColor3fv(pal[4]); glVertex3f(2.0f, 0.5f, 2.0f);
        glColor3fv(pal[5]); glVertex3f(0.3f, 2.5f, -4.0f);
        glEnd();
    } else if (frame == 1) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < 6; ++i) {
            glColor3fv(pal[i]);
            glVertex3f(-6.0f + 2.4f * (float)i, (i & 1) ? -1.6f : 1.4f, -4.0f - 0.3f * (float)i);
        }
        glEnd();
    } else {
        glBegin(GL_POLYGON); /* flat polygon: the FIRST vertex's colour, after clipping */
        glColor3fv(pal[4]); glVertex3f(-5.0f, -1.5f, -4.0f);
        glColor3fv(pal[1]); glVertex3f(1.5f, -2.8f, -4.5f);
        glColor3fv(pal[2]); glVertex3f(4.5f, 0.5f, -5.0f);
        glColor3fv(pal[3]); glVertex3f(0.5f, 3.9f, -4.0f);
        glColor3fv(pal[0]); glVertex3f(-2.5f, 2.0f, -3.5f);
        glEnd();
    }
}

static void draw_two_side_clipped(int frame, int w, int h)
{
    (void)frame;
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(50.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.2f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
    conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.9f, 0.6f, 0.2f, 1.0f);
    conf_material_rgb(GL_BACK, GL_AMBIENT, 0.4f, 0.1f, 0.1f, 1.0f);
    glTranslatef(0.3f, -0.2f, -1.9f); /* the near plane (z = -1) cuts the sphere open */
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere(4);
}

static void draw_huge_coords(int frame, int w, int h)
{
    (void)frame;
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex2f(-1.0e5f, -1.0e5f);
    glColor3f(0.1f, 0.9f, 0.2f);
    glVertex2f(1.0e5f, -0.8e5f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex2f(32.0f, 1.0e5f);
    glEnd();
    glBegin(GL_TRIANGLES); /* a thin wedge reaching far outside on the right */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(10.5f, 20.25f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(3.0e4f, 26.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(10.5f, 30.75f);
    glEnd();
}

const conf_scene conf_scenes_clipping[] = {
    { .name = "clip_frustum_planes", .width = 128, .height = 128, .frames = 6, .draw = draw_frustum_planes,
      .desc = "one smooth triangle crossing the left / right / bottom / top / near (vertex behind the eye) / far plane" },
    { .name = "clip_all_planes", .width = 128, .height = 128, .draw = draw_all_planes,
      .desc = "a triangle larger than the frustum on all four sides, and one crossing near + left" },
    { .name = "clip_flat", .width = 128, .height = 128, .frames = 3, .draw = draw_flat_clipped,
      .desc = "flat colour after clipping: GL_TRIANGLES (last vertex) / GL_TRIANGLE_STRIP / GL_POLYGON (first vertex)" },
    { .name = "clip_two_side", .width = 128, .height = 128, .draw = draw_two_side_clipped,
      .desc = "near plane cuts a sphere open: two-sided lighting on the inside after clipping" },
    { .name = "clip_huge_coords", .width = 64, .height = 64, .draw = draw_huge_coords,
      .desc = "triangle with 1e5 coordinates covering the window, and a wedge reaching to x = 3e4" },
    CONF_END
};
