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


/* ---- more depth: near == far, reversed ranges, the near/far planes exactly, every function
 * on lit solids, EQUAL multipass, precision with a small near plane ------------------------------ */

static void draw_depth_range_equal(int frame, int w, int h)
{
    /* near == far squashes every fragment to one depth:
     * 0: (0.5,0.5) LESS against a 0.6 clear (all pass, later planes overwrite)
     * 1: (0.5,0.5) twice, the second pass EQUAL
     * 2: (0,0) LEQUAL against a 0 clear
     * 3: (1,1) LESS against a 1 clear (nothing passes)
     * 4: (1,1) LEQUAL against a 1 clear */
    static const double nf[5][2] = { { 0.5, 0.5 }, { 0.5, 0.5 }, { 0, 0 }, { 1, 1 }, { 1, 1 } };
    static const GLenum fn[5] = { GL_LESS, GL_EQUAL, GL_LEQUAL, GL_LESS, GL_LEQUAL };
    static const double clear[5] = { 0.6, 1.0, 0.0, 1.0, 1.0 };
    depth_view(w, h);
    glClearDepth(clear[frame]);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthRange(nf[frame][0], nf[frame][1]);
    if (frame == 1) {
        plane_a(w, h, 0.85f, 0.35f, 0.35f);
        glDepthFunc(GL_EQUAL);
        plane_b(w, h, 0.35f, 0.85f, 0.4f);
    } else {
        glDepthFunc(fn[frame]);
        plane_a(w, h, 0.85f, 0.35f, 0.35f);
        plane_b(w, h, 0.35f, 0.85f, 0.4f);
    }
    glDepthRange(0.0, 1.0);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
}

static void draw_depth_range_reversed(int frame, int w, int h)
{
    /* reversed ranges with the ordinary LESS test: the far side now wins */
    static const double nf[3][2] = { { 1.0, 0.0 }, { 0.8, 0.2 }, { 0.6, 0.55 } };
    depth_view(w, h);
    glDepthRange(nf[frame][0], nf[frame][1]);
    plane_a(w, h, 0.85f, 0.6f, 0.2f);
    plane_b(w, h, 0.2f, 0.4f, 0.85f);
    glDepthRange(0.0, 1.0);
}

static void draw_depth_extremes(int frame, int w, int h)
{
    /* geometry exactly on the near (z_ndc = -1) and far (+1) planes of glOrtho, and at the
     * perspective near and far distances (frame 1), tested LESS / LEQUAL against clears 1 and 0 */
    conf_begin(w, h);
    conf_clear_default();
    glEnable(GL_DEPTH_TEST);
    if (frame == 0) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, (double)w, 0.0, (double)h, 1.0, 3.0); /* z_eye -1 -> near, -3 -> far */
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
    } else {
        conf_perspective(50.0, (double)w / (double)h, 1.0, 3.0);
        glTranslatef(-(float)w * 0.5f / 48.0f, -(float)h * 0.5f / 48.0f, 0.0f);
        glScalef(1.0f / 48.0f, 1.0f / 48.0f, 1.0f);
    }
    for (int pass = 0; pass < 4; ++pass) {
        float x0 = 4.0f + 23.0f * (float)pass;
        glDepthFunc(pass & 1 ? GL_LEQUAL : GL_LESS);
        if (pass >= 2) { /* second half: clear depth 0 inside a scissor box */
            glEnable(GL_SCISSOR_TEST);
            glScissor((GLint)x0, 0, 22, h);
            glClearDepth(0.0);
            glClear(GL_DEPTH_BUFFER_BIT);
            glDisable(GL_SCISSOR_TEST);
            glClearDepth(1.0);
        }
        for (int k = 0; k < 3; ++k) {
            static const float z[3] = { -1.0f, -3.0f, -2.0f }; /* near, far, middle */
            float s = frame ? 1.0f : 1.0f;
            float zz = frame ? z[k] : z[k];
            float y0 = 6.0f + 28.0f * (float)k;
            glColor3f(0.3f + 0.25f * (float)k, 0.85f - 0.2f * (float)k, 0.35f + 0.15f * (float)pass);
            glBegin(GL_QUADS);
            if (frame == 0) {
                glVertex3f(x0, y0, zz); glVertex3f(x0 + 20.0f, y0, zz); glVertex3f(x0 + 20.0f, y0 + 24.0f, zz); glVertex3f(x0, y0 + 24.0f, zz);
            } else { /* perspective: scale x, y with the distance so the quads stay the same size */
                float d = -zz * s;
                float cx = (float)w * 0.5f, cy = (float)h * 0.5f;
                float ax = (x0 - cx) * d + cx, bx = (x0 + 20.0f - cx) * d + cx;
                float ay = (y0 - cy) * d + cy, by = (y0 + 24.0f - cy) * d + cy;
                glVertex3f(ax, ay, zz); glVertex3f(bx, ay, zz); glVertex3f(bx, by, zz); glVertex3f(ax, by, zz);
            }
            glEnd();
        }
    }
    glDepthFunc(GL_LESS);
}

static void draw_depth_funcs_lit(int frame, int w, int h)
{
    static const GLenum func[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 2.0, 8.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.5f, 0.8f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -5.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.4f, 0.25f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.35f, 0.0f, 0.0f);
    conf_sphere(3);
    glPopMatrix();
    glDepthFunc(func[frame]);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.25f, 0.55f, 0.85f, 1.0f);
    glPushMatrix();
    glTranslatef(0.4f, 0.1f, -0.2f);
    conf_sphere(3);
    glPopMatrix();
    glDepthFunc(GL_LESS);
}

static void draw_depth_equal_multipass(int frame, int w, int h)
{
    /* two-pass lighting: pass 1 writes depth and the diffuse colour, pass 2 re-draws the same
     * geometry with GL_EQUAL, depth writes off and additive blending of a specular-only light */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    if (frame) glShadeModel(GL_FLAT);
    conf_light_pos(GL_LIGHT0, -0.5f, 0.8f, 1.0f, 0.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.6f, 0.45f, 0.3f, 1.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    conf_torus(1.0f, 0.4f, 20, 12);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    conf_torus(1.0f, 0.4f, 20, 12);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

static void draw_depth_precision(int frame, int w, int h)
{
    /* near 0.01 / far 1000 (frame 0) and near 1 / far 1e5 (frame 1): stacked planes 0.1% apart at
     * distance 5, and two planes crossing at a shallow angle far away */
    static const double nf[2][2] = { { 0.01, 1000.0 }, { 1.0, 1.0e5 } };
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(40.0, (double)w / (double)h, nf[frame][0], nf[frame][1]);
    glEnable(GL_DEPTH_TEST);
    for (int k = 0; k < 5; ++k) {
        float z = -5.0f - 0.005f * (float)k;
        float s = 1.6f - 0.3f * (float)k;
        glColor3f(0.25f + 0.15f * (float)k, 0.8f - 0.1f * (float)k, 0.3f + 0.1f * (float)k);
        glBegin(GL_TRIANGLES);
        glVertex3f(-s - 0.4f, -s, z); glVertex3f(s - 0.4f, -s + 0.2f, z); glVertex3f(-0.4f, s, z);
        glEnd();
    }
    glBegin(GL_QUADS);
    glColor3f(0.85f, 0.3f, 0.3f);
    glVertex3f(5.0f, -3.0f, -40.0f); glVertex3f(30.0f, -3.0f, -40.0f); glVertex3f(30.0f, 20.0f, -60.0f); glVertex3f(5.0f, 20.0f, -60.0f);
    glColor3f(0.3f, 0.3f, 0.85f);
    glVertex3f(5.0f, -3.0f, -41.0f); glVertex3f(30.0f, -3.0f, -41.0f); glVertex3f(30.0f, 20.0f, -59.0f); glVertex3f(5.0f, 20.0f, -59.0f);
    glEnd();
}

static void draw_depth_clear_range(int frame, int w, int h)
{
    /* glClear ignores glDepthRange (piglit depthrange-clear): clear 0.3 under range (0.5, 1), and
     * clear 0.7 under range (0, 0.25); the plane is then tested against the cleared value */
    depth_view(w, h);
    glDepthRange(frame ? 0.0 : 0.5, frame ? 0.25 : 1.0);
    glClearDepth(frame ? 0.7 : 0.3);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthRange(0.0, 1.0);
    plane_a(w, h, 0.6f, 0.8f, 0.35f);
    glClearDepth(1.0);
}

static void draw_depth_mask_color(int frame, int w, int h)
{
    /* depth test on with writes off for everything (frame 0); depth writes with colour writes off:
     * an invisible occluder (frame 1) */
    depth_view(w, h);
    if (frame == 0) {
        glDepthMask(GL_FALSE);
        plane_a(w, h, 0.85f, 0.6f, 0.2f);
        plane_b(w, h, 0.2f, 0.6f, 0.85f);
    } else {
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glColor3f(1.0f, 1.0f, 1.0f);
        glBegin(GL_TRIANGLES);
        glVertex3f(20.5f, 20.5f, 0.9f); glVertex3f(80.5f, 30.5f, 0.9f); glVertex3f(40.5f, 80.5f, 0.9f);
        glEnd();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        plane_a(w, h, 0.85f, 0.6f, 0.2f);
    }
    glDepthMask(GL_TRUE);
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
        { .name = "depth_range_equal", .width = 96, .height = 96, .frames = 5, .draw = draw_depth_range_equal,
      .desc = "near == far: (.5,.5) LESS vs clear .6 / (.5,.5) then EQUAL / (0,0) LEQUAL vs clear 0 / (1,1) LESS / (1,1) LEQUAL" },
    { .name = "depth_range_reversed", .width = 96, .height = 96, .frames = 3, .draw = draw_depth_range_reversed,
      .desc = "reversed glDepthRange (1,0) / (.8,.2) / (.6,.55) with GL_LESS" },
    { .name = "depth_extremes", .width = 96, .height = 96, .frames = 2, .draw = draw_depth_extremes,
      .desc = "quads exactly on the near / far / middle planes of glOrtho (frame 0) and glFrustum (1), LESS / LEQUAL, "
              "against clears 1 and 0" },
    { .name = "depth_funcs_lit", .width = 64, .height = 64, .frames = 8, .draw = draw_depth_funcs_lit,
      .desc = "two interpenetrating lit spheres, the second drawn with each of the 8 depth functions" },
    { .name = "depth_equal_multipass", .width = 128, .height = 128, .frames = 2, .draw = draw_depth_equal_multipass,
      .desc = "two-pass lighting: diffuse pass, then specular with GL_EQUAL, depth mask off, additive; smooth / flat" },
    { .name = "depth_precision", .width = 96, .height = 96, .frames = 2, .draw = draw_depth_precision,
      .desc = "planes 0.005 apart at distance 5 and a shallow crossing at 40-60: near 0.01 far 1000 / near 1 far 1e5" },
    { .name = "depth_clear_range", .width = 64, .height = 64, .frames = 2, .draw = draw_depth_clear_range,
      .desc = "glClear ignores glDepthRange: clear .3 under range (.5,1) / clear .7 under (0,.25)" },
    { .name = "depth_mask_color", .width = 96, .height = 96, .frames = 2, .draw = draw_depth_mask_color,
      .desc = "depth test with writes off / an invisible occluder drawn with glColorMask all false" },
    CONF_END
};
