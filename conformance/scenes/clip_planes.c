/* More clipping: the near plane with w close to 0, user clip planes (one, several,
 * all 8, complementary pairs, planes given under a transform), flat colour after
 * user-plane clipping, lit geometry cut open by user planes, clipped lines, points
 * near the frustum edges, a viewport smaller than the buffer, and clipped polygons
 * in GL_LINE mode. */
#include "common.h"

#include <math.h>

static const double two_pi = 6.28318530717958647692;

static const float pal[6][3] = { { 0.85f, 0.2f, 0.2f }, { 0.2f, 0.85f, 0.2f }, { 0.2f, 0.2f, 0.85f },
                                 { 0.85f, 0.85f, 0.2f }, { 0.85f, 0.2f, 0.85f }, { 0.2f, 0.85f, 0.85f } };

static void disable_planes(void)
{
    for (int i = 0; i < 8; ++i) glDisable((GLenum)(GL_CLIP_PLANE0 + i));
}

static void plane(int i, double a, double b, double c, double d)
{
    const GLdouble eq[4] = { a, b, c, d };
    glClipPlane((GLenum)(GL_CLIP_PLANE0 + i), eq);
    glEnable((GLenum)(GL_CLIP_PLANE0 + i));
}

/* ---- near plane, w close to 0 ------------------------------------------------------------------ */

static void draw_near_w0(int frame, int w, int h)
{
    /* frame 0: near = 1e-3, a triangle with a vertex at z_eye = -1e-7 (w ~ 1e-7);
     * frame 1: near = 1, a vertex at z_eye = -1e-6 and one behind the eye;
     * frame 2: a strip passing through the eye plane (w changes sign between vertices) */
    static const double nearv[3] = { 1e-3, 1.0, 0.5 };
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(60.0, (double)w / (double)h, nearv[frame], 20.0);
    glEnable(GL_DEPTH_TEST);
    if (frame == 0) {
        glBegin(GL_TRIANGLES);
        glColor3fv(pal[0]); glVertex3f(-1.0f, -0.8f, -3.0f);
        glColor3fv(pal[1]); glVertex3f(1.2f, -0.6f, -3.5f);
        glColor3fv(pal[2]); glVertex3f(0.0f, 0.3f, -1.0e-7f);
        glColor3fv(pal[3]); glVertex3f(-0.4f, 0.5f, -2.0f);
        glColor3fv(pal[4]); glVertex3f(0.6f, 0.6f, -2.2f);
        glColor3fv(pal[5]); glVertex3f(0.1f, -0.2f, -1.0e-3f);
        glEnd();
    } else if (frame == 1) {
        glBegin(GL_TRIANGLES);
        glColor3fv(pal[3]); glVertex3f(-2.0f, -1.5f, -4.0f);
        glColor3fv(pal[4]); glVertex3f(2.0f, -1.2f, -4.5f);
        glColor3fv(pal[5]); glVertex3f(0.2f, 0.1f, -1.0e-6f);
        glColor3fv(pal[0]); glVertex3f(-1.5f, 0.5f, -3.0f);
        glColor3fv(pal[1]); glVertex3f(1.5f, 1.2f, -3.0f);
        glColor3fv(pal[2]); glVertex3f(0.0f, 0.4f, 2.0f);
        glEnd();
    } else {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < 8; ++i) {
            glColor3fv(pal[i % 6]);
            glVertex3f(-1.5f + 0.45f * (float)i, (i & 1) ? -0.7f : 0.8f, 1.0f - 0.8f * (float)i);
        }
        glEnd();
    }
}

/* ---- user planes ----------------------------------------------------------------------------- */

static void user_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(45.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -4.0f);
}

static void colored_sphere_scene(void)
{
    glPushMatrix();
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    conf_sphere_colored(3);
    glPopMatrix();
}

static void draw_user_one(int frame, int w, int h)
{
    static const double eq[4][4] = { { 1, 0, 0, 0 }, { 0, -1, 0, 0.3 }, { 0.6, 0.6, 0.5, -0.2 }, { 0, 0, 1, 0.35 } };
    user_view(w, h);
    plane(0, eq[frame][0], eq[frame][1], eq[frame][2], eq[frame][3]);
    colored_sphere_scene();
    disable_planes();
}

static void draw_user_several(int frame, int w, int h)
{
    /* frame 0: planes 0..2; frame 1: planes 3, 5, 7 only (non-contiguous); frame 2: all 8 */
    user_view(w, h);
    if (frame == 0) {
        plane(0, 1, 0.2, 0, 0.5); plane(1, -1, 0.1, 0, 0.6); plane(2, 0, 1, 0.3, 0.4);
    } else if (frame == 1) {
        plane(3, 0.3, -1, 0, 0.5); plane(5, -0.7, -0.7, 0, 0.55); plane(7, 0, 0, -1, 0.5);
    } else {
        for (int i = 0; i < 8; ++i) {
            double a = two_pi * (double)i / 8.0 + 0.2;
            plane(i, -cos(a), -sin(a), 0.0, 0.75);
        }
    }
    colored_sphere_scene();
    disable_planes();
}

static void draw_user_octagon(int frame, int w, int h)
{
    /* piglit user-clip-all-planes: 8 planes cut a big quad into an octagon, under a scaled
     * modelview; the octagon drawn directly must coincide with it (additive: no gaps/overlaps) */
    (void)frame;
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScalef(0.9f, 0.8f, 1.0f);
    for (int i = 0; i < 8; ++i) {
        double a = two_pi * (double)i / 8.0;
        plane(i, -cos(a), -sin(a), 0.0, 0.7);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.0f, 0.5f, 0.5f);
    glBegin(GL_QUADS);
    glVertex2f(-0.5f, -1.0f); glVertex2f(1.0f, -0.9f); glVertex2f(0.5f, 1.0f); glVertex2f(-1.0f, 0.8f);
    glEnd();
    disable_planes();
    /* the octagon itself, in the complementary half of the window */
    glTranslatef(0.0f, 0.0f, 0.0f);
    glColor3f(0.5f, 0.0f, 0.0f);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 8; ++i) {
        double a0 = two_pi * (double)i / 8.0, a1 = two_pi * (double)(i + 1) / 8.0;
        /* corner between planes i and i+1: the point at distance 0.7 along both normals */
        double mx = cos(a0) + cos(a1), my = sin(a0) + sin(a1), k = 0.7 / cos(two_pi / 16.0) / sqrt(mx * mx + my * my);
        glVertex2f((float)(mx * k), (float)(my * k));
    }
    glEnd();
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
}

static void draw_user_complement(int frame, int w, int h)
{
    /* a mesh drawn twice, with plane p and with -p: every pixel exactly once (additive) */
    static const double eq[3][4] = { { 1, 0.35, 0, -0.05 }, { 0.2, 1, 0.4, 0.1 }, { -0.7, 0.7, 0, 0.01 } };
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    conf_perspective(45.0, (double)w / (double)h, 1.0, 10.0);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (int pass = 0; pass < 2; ++pass) {
        double s = pass ? -1.0 : 1.0;
        plane(0, s * eq[frame][0], s * eq[frame][1], s * eq[frame][2], s * eq[frame][3]);
        glColor3f(pass ? 0.0f : 0.4f, 0.25f, pass ? 0.4f : 0.0f);
        conf_grid(9, 7);
    }
    disable_planes();
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
}

static void draw_user_transform(int frame, int w, int h)
{
    /* glClipPlane takes the modelview at the time of the call: the plane stays in eye space while
     * the object rotates under it (frame 0), or it is given in the object's own space (frame 1) */
    user_view(w, h);
    if (frame == 0) {
        glPushMatrix();
        glRotatef(35.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.2f, 0.0f, 0.0f);
        plane(0, 1, 0, 0, 0);
        glPopMatrix();
    }
    glPushMatrix();
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glScalef(1.2f, 0.9f, 1.0f);
    if (frame == 1) { plane(0, 0, 1, 0.5, 0.1); plane(1, -1, 0, 0, 0.6); }
    conf_sphere_colored(3);
    glPopMatrix();
    disable_planes();
}

static void draw_user_flat(int frame, int w, int h)
{
    /* flat colour after user-plane clipping: triangles (last vertex), strip, fan, quads, polygon (first) */
    static const GLenum type[5] = { GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_POLYGON };
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
    glShadeModel(GL_FLAT);
    plane(0, 1.0, 0.3, 0.0, -40.0);   /* x + 0.3 y >= 40 */
    plane(1, -0.2, -1.0, 0.0, 110.0); /* y <= 110 - 0.2 x */
    glBegin(type[frame]);
    if (frame == 2 || frame == 4) {
        if (frame == 2) { glColor3fv(pal[5]); glVertex2f(30.5f, 60.3f); }
        for (int i = 0; i < 8; ++i) {
            double a = two_pi * (double)i / 8.0 + 0.25;
            glColor3fv(pal[i % 6]);
            glVertex2f(70.3f + (float)(50.0 * cos(a)), 60.7f + (float)(52.0 * sin(a)));
        }
    } else if (frame == 3) {
        for (int q = 0; q < 3; ++q) {
            float x0 = 10.3f + 38.0f * (float)q;
            glColor3fv(pal[q]); glVertex2f(x0, 10.2f);
            glColor3fv(pal[q + 1]); glVertex2f(x0 + 34.0f, 14.1f);
            glColor3fv(pal[q + 2]); glVertex2f(x0 + 30.0f, 118.6f);
            glColor3fv(pal[q + 3]); glVertex2f(x0 + 2.0f, 112.9f);
        }
    } else {
        for (int i = 0; i < 9; ++i) {
            glColor3fv(pal[i % 6]);
            float x = 6.3f + 14.2f * (float)i, y = (i & 1) ? 12.4f + 3.0f * (float)(i % 3) : 118.2f - 4.1f * (float)(i % 4);
            if (type[frame] == GL_TRIANGLES) { x = 6.3f + 40.0f * (float)(i / 3) + 30.0f * (float)((i % 3) == 1); y = (i % 3) == 2 ? 120.0f : 8.0f + 2.0f * (float)i; }
            glVertex2f(x, y);
        }
    }
    glEnd();
    disable_planes();
}

static void draw_user_lit(int frame, int w, int h)
{
    /* a lit sphere cut open by two user planes, two-sided, smooth (frame 0) and flat (frame 1) */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    if (frame) glShadeModel(GL_FLAT);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.6f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.35f, 0.6f, 0.85f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    conf_material_rgb(GL_BACK, GL_DIFFUSE, 0.85f, 0.45f, 0.2f, 1.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    plane(0, 0, 0, -1, 0.45);  /* cut the near cap */
    plane(1, 0.8, -0.6, 0, 0.6);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    conf_sphere(4);
    disable_planes();
}

/* ---- lines, points, viewport, polygon mode ---------------------------------------------------- */

static void draw_clip_lines(int frame, int w, int h)
{
    /* lines crossing every frustum plane, smooth (frame 0) and flat (frame 1); user planes (frame 2) */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(50.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    if (frame == 1) glShadeModel(GL_FLAT);
    if (frame == 2) { plane(0, 1, 0.2, 0, 0.3); plane(1, -0.3, 1, 0, 0.4); }
    glLineWidth(frame == 2 ? 2.0f : 1.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 24; ++i) {
        double a = two_pi * (double)i / 24.0;
        glColor3fv(pal[i % 6]);
        glVertex3f((float)(0.3 * cos(a)), (float)(0.3 * sin(a)), -4.0f);
        glColor3fv(pal[(i + 2) % 6]);
        glVertex3f((float)(6.0 * cos(a)), (float)(5.0 * sin(a)), (i % 4 == 0) ? 1.0f : ((i % 4 == 1) ? -14.0f : -4.5f));
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 10; ++i) {
        glColor3fv(pal[i % 6]);
        glVertex3f(-3.0f + 0.7f * (float)i, (i & 1) ? 1.6f : -1.7f, -2.0f - 1.1f * (float)i);
    }
    glEnd();
    disable_planes();
    glLineWidth(1.0f);
}

static void draw_clip_points(int frame, int w, int h)
{
    /* points across the window edges and the near/far planes: a point is kept or discarded whole
     * by its centre (sizes 1 and 6) */
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPointSize(frame ? 6.0f : 1.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 16; ++i) {
        float o = -2.0f + 0.27f * (float)i;
        glColor3fv(pal[i % 6]);
        glVertex3f(o, 4.0f + 3.7f * (float)i, 0.0f);                 /* left edge */
        glVertex3f((float)w - o, 5.5f + 3.7f * (float)i, 0.0f);      /* right edge */
        glVertex3f(6.0f + 3.5f * (float)i, o, 0.0f);                 /* bottom */
        glVertex3f(7.5f + 3.5f * (float)i, (float)h - o, 0.0f);      /* top */
        glVertex3f(20.5f + 2.0f * (float)i, 30.5f, -0.9f - 0.014f * (float)i); /* across the near plane (z_eye 1) */
        glVertex3f(20.5f + 2.0f * (float)i, 40.5f, 0.9f + 0.014f * (float)i);  /* across the far plane */
    }
    glEnd();
    glPointSize(1.0f);
}

static void draw_clip_viewport(int frame, int w, int h)
{
    /* viewport smaller than the buffer and offset (frame 0), partly outside the buffer (frame 1):
     * primitives are clipped to the viewport, not to the buffer */
    conf_begin(w, h);
    conf_clear8(0, 0, 0, 0);
    if (frame == 0) glViewport(20, 12, 60, 44);
    else glViewport(-30, 40, 100, 70);
    conf_perspective(50.0, 1.3, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glBegin(GL_TRIANGLES);
    glColor3fv(pal[0]); glVertex3f(-4.0f, -3.0f, 0.0f);
    glColor3fv(pal[1]); glVertex3f(4.0f, -2.5f, -0.5f);
    glColor3fv(pal[2]); glVertex3f(0.3f, 4.0f, 0.5f);
    glEnd();
    glLineWidth(3.0f);
    glPointSize(5.0f);
    glBegin(GL_LINES);
    glColor3fv(pal[3]); glVertex3f(-3.0f, 1.0f, 0.2f); glVertex3f(3.0f, 0.7f, 0.2f);
    glEnd();
    glBegin(GL_POINTS);
    glColor3fv(pal[4]); glVertex3f(-1.1f, -0.6f, 0.3f); glVertex3f(1.13f, 0.83f, 0.3f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(1.0f);
}

static void draw_clip_polygon_mode(int frame, int w, int h)
{
    /* clipped polygons in GL_LINE (frame 0) and GL_POINT (frame 1): edges and vertices made by the
     * clipper are drawn as well */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(50.0, (double)w / (double)h, 1.0, 10.0);
    glPolygonMode(GL_FRONT_AND_BACK, frame ? GL_POINT : GL_LINE);
    glPointSize(3.0f);
    plane(0, -1, -0.2, 0, 1.0);
    glBegin(GL_TRIANGLES);
    glColor3fv(pal[0]); glVertex3f(-5.0f, -1.0f, -4.0f);
    glColor3fv(pal[1]); glVertex3f(1.0f, -2.5f, -4.0f);
    glColor3fv(pal[2]); glVertex3f(0.5f, 0.4f, 0.5f);
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; ++i) {
        double a = two_pi * (double)i / 6.0;
        glColor3fv(pal[i]);
        glVertex3f(1.0f + (float)(2.5 * cos(a)), 0.8f + (float)(1.8 * sin(a)), -4.0f);
    }
    glEnd();
    disable_planes();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

const conf_scene conf_scenes_clip_planes[] = {
    { .name = "clip_near_w0", .width = 128, .height = 128, .frames = 3, .draw = draw_near_w0,
      .desc = "near plane: near 1e-3 with vertices at z_eye -1e-7 and -1e-3 / near 1 with z_eye -1e-6 and a vertex "
              "behind the eye / a strip through the eye plane" },
    { .name = "clip_user_one", .width = 96, .height = 96, .frames = 4, .draw = draw_user_one,
      .desc = "one user clip plane at four orientations on a smooth-coloured sphere" },
    { .name = "clip_user_several", .width = 96, .height = 96, .frames = 3, .draw = draw_user_several,
      .desc = "user planes 0-2 / 3,5,7 only / all 8 (GL_MAX_CLIP_PLANES) on a sphere" },
    { .name = "clip_user_octagon", .width = 96, .height = 96, .draw = draw_user_octagon,
      .desc = "8 user planes cut a quad into an octagon under a scaled modelview, plus the octagon drawn directly; additive" },
    { .name = "clip_user_complement", .width = 96, .height = 96, .frames = 3, .draw = draw_user_complement,
      .desc = "a grid drawn with plane p and again with -p: every pixel exactly once (additive)" },
    { .name = "clip_user_transform", .width = 96, .height = 96, .frames = 2, .draw = draw_user_transform,
      .desc = "clip plane fixed in eye space under a rotating object / given in object space under a non-uniform scale" },
    { .name = "clip_user_flat", .width = 128, .height = 128, .frames = 5, .draw = draw_user_flat,
      .desc = "flat colour after two user planes: TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, POLYGON" },
    { .name = "clip_user_lit", .width = 128, .height = 128, .frames = 2, .draw = draw_user_lit,
      .desc = "lit sphere cut open by two user planes, two-sided (back faces inside), smooth / flat" },
    { .name = "clip_lines", .width = 128, .height = 128, .frames = 3, .draw = draw_clip_lines,
      .desc = "lines and a strip crossing every frustum plane, smooth / flat / 2 px wide with two user planes" },
    { .name = "clip_points", .width = 64, .height = 64, .frames = 2, .draw = draw_clip_points,
      .desc = "points across the window edges and the near/far planes, size 1 / 6" },
    { .name = "clip_viewport", .width = 96, .height = 96, .frames = 2, .draw = draw_clip_viewport,
      .desc = "viewport (20,12,60,44) inside the buffer / (-30,40,100,70) partly outside: triangle, wide line, points" },
    { .name = "clip_polygon_mode", .width = 96, .height = 96, .frames = 2, .draw = draw_clip_polygon_mode,
      .desc = "polygons clipped by the frustum and a user plane drawn in GL_LINE / GL_POINT mode" },
    CONF_END
};
