/* Depth: every depth function, depth ranges, depth mask, clear value, and
 * interpenetrating lit solids in perspective. The 24-bit depth values read
 * back are compared as well as the colours. */
#include "common.h"

/* plane A: z from -0.6 (left, near) to +0.6 (right, far) in object space;
 * plane B: z from +0.6 (bottom) to -0.6 (top); glOrtho z_ndc = -z_obj. */
static void plane_a(int w, int h, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(4.3f, (float)h - 5.6f, 0.6f);
    glVertex3f(3.8f, 4.9f, 0.6f);
    glVertex3f((float)w - 4.1f, (float)h - 3.7f, -0.6f);
    glVertex3f((float)w - 5.2f, 6.3f, -0.6f);
    glEnd();
}

static void plane_b(int w, int h, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(10.2f, 12.4f, -0.6f);
    glVertex3f((float)w - 9.7f, 11.1f, -0.6f);
    glVertex3f(12.5f, (float)h - 10.3f, 0.6f);
    glVertex3f((float)w - 11.6f, (float)h - 12.8f, 0.6f);
    glEnd();
}

static void depth_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
    glEnable(GL_DEPTH_TEST);
}

static void draw_depth_funcs(int frame, int w, int h)
{
    static const GLenum func[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    depth_view(w, h);
    plane_a(w, h, 0.9f, 0.5f, 0.1f);
    glDepthFunc(func[frame]);
    plane_b(w, h, 0.2f, 0.4f, 0.9f);
    /* the very same vertices as plane A again: EQUAL / LEQUAL / GEQUAL pass, invariance */
    glColor3f(0.1f, 0.8f, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex3f(4.3f, (float)h - 5.6f, 0.6f);
    glVertex3f(3.8f, 4.9f, 0.6f);
    glVertex3f((float)w - 4.1f, (float)h - 3.7f, -0.6f);
    glEnd();
    glDepthFunc(GL_LESS);
}

static void draw_depth_range(int frame, int w, int h)
{
    depth_view(w, h);
    if (frame == 0) {
        glDepthRange(0.25, 0.75);
    } else if (frame == 1) { /* reversed range with GREATER and a 0 clear */
        glClearDepth(0.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        glDepthRange(1.0, 0.0);
        glDepthFunc(GL_GREATER);
    } else {
        glDepthRange(0.4, 0.6);
        glDepthFunc(GL_LEQUAL);
    }
    plane_a(w, h, 0.9f, 0.3f, 0.3f);
    plane_b(w, h, 0.3f, 0.9f, 0.4f);
    glDepthRange(0.0, 1.0);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
}

static void draw_depth_mask(int frame, int w, int h)
{
    (void)frame;
    depth_view(w, h);
    glDepthMask(GL_FALSE);
    plane_a(w, h, 0.9f, 0.8f, 0.2f); /* tested, not written */
    glDepthMask(GL_TRUE);
    plane_b(w, h, 0.5f, 0.2f, 0.8f);
    glColor3f(0.2f, 0.8f, 0.8f);     /* a flat square at z = 0 */
    glBegin(GL_TRIANGLES);
    glVertex3f(30.5f, 28.2f, 0.0f);
    glVertex3f(66.1f, 30.4f, 0.0f);
    glVertex3f(64.3f, 67.8f, 0.0f);
    glEnd();
}

static void draw_depth_clear(int frame, int w, int h)
{
    depth_view(w, h);
    glClearDepth(frame == 0 ? 0.5 : 0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    plane_a(w, h, 0.7f, 0.7f, 0.9f);
    glClearDepth(1.0);
}

static void draw_interpenetrate(int frame, int w, int h)
{
    (void)frame;
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(40.0, (double)w / (double)h, 2.0, 9.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.5f, 1.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -5.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.9f, 0.3f, 0.2f, 1.0f);
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glScalef(1.6f, 1.6f, 1.6f);
    conf_cube_triangles();
    glPopMatrix();
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.2f, 0.8f, 0.3f, 1.0f);
    glPushMatrix();
    glTranslatef(0.6f, 0.3f, 0.4f);
    glRotatef(-20.0f, 0.0f, 1.0f, 1.0f);
    glScalef(1.2f, 1.2f, 1.2f);
    conf_cube_triangles();
    glPopMatrix();
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.3f, 0.4f, 0.9f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.5f, -0.4f, 0.2f);
    glEnable(GL_NORMALIZE);
    glScalef(0.9f, 0.9f, 0.9f);
    conf_sphere(3);
    glPopMatrix();
}

const conf_scene conf_scenes_depth[] = {
    { .name = "depth_funcs", .width = 96, .height = 96, .frames = 8, .draw = draw_depth_funcs,
      .desc = "glDepthFunc NEVER / LESS / EQUAL / LEQUAL / GREATER / NOTEQUAL / GEQUAL / ALWAYS over two crossing planes" },
    { .name = "depth_range", .width = 96, .height = 96, .frames = 3, .draw = draw_depth_range,
      .desc = "glDepthRange(.25,.75) LESS / (1,0) GREATER with clear 0 / (.4,.6) LEQUAL" },
    { .name = "depth_mask", .width = 96, .height = 96, .draw = draw_depth_mask,
      .desc = "glDepthMask(GL_FALSE) plane is tested but not written, later planes overdraw it" },
    { .name = "depth_clear", .width = 64, .height = 64, .frames = 2, .draw = draw_depth_clear,
      .desc = "glClearDepth 0.5 and 0.25 against a sloped plane" },
    { .name = "depth_interpenetrate", .width = 128, .height = 128, .draw = draw_interpenetrate,
      .desc = "two cubes and a sphere intersecting, perspective, lit" },
    CONF_END
};
