/* Shading: flat (provoking vertex per primitive type) against smooth interpolation,
 * unlit per-vertex colours in pixel coordinates (glOrtho(0,w,0,h,-1,1)), plus a lit
 * torus of strips. Quads and polygons use colours that are affine in position, so
 * the quad diagonal llvmpipe picks (spec-and-hard-cases.md §4.1 item 1) cannot
 * matter beyond rounding. Vertex coordinates are deliberately off the pixel grid. */
#include "common.h"

#include <math.h>

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
}

static void set_shade(int frame) { glShadeModel(frame == 1 ? GL_FLAT : GL_SMOOTH); }

/* a colour affine in window position, inside [0,1] over the buffer */
static void affine_color(float x, float y, int w, int h)
{
    float u = x / (float)w, v = y / (float)h;
    glColor3f(0.1f + 0.8f * u, 0.15f + 0.7f * v, 0.9f - 0.4f * u - 0.4f * v);
}

static const float palette[8][3] = {
    { 0.95f, 0.20f, 0.15f }, { 0.15f, 0.85f, 0.25f }, { 0.20f, 0.30f, 0.95f }, { 0.95f, 0.90f, 0.10f },
    { 0.85f, 0.15f, 0.85f }, { 0.10f, 0.85f, 0.90f }, { 0.98f, 0.55f, 0.05f }, { 0.55f, 0.55f, 0.55f },
};

static void pal(int i) { glColor3fv(palette[i & 7]); }

static void draw_triangles(int frame, int w, int h)
{
    static const float v[6][3][2] = {
        { { 5.3f, 4.1f }, { 58.7f, 10.2f }, { 20.6f, 55.9f } },
        { { 70.2f, 6.6f }, { 123.1f, 30.4f }, { 66.8f, 60.3f } },
        { { 8.9f, 70.5f }, { 40.25f, 66.75f }, { 30.1f, 122.3f } },
        { { 45.5f, 80.5f }, { 90.5f, 64.5f }, { 60.5f, 124.5f } },   /* on pixel centres */
        { { 120.4f, 70.1f }, { 122.9f, 125.6f }, { 92.2f, 100.8f } },
        { { 60.0f, 40.0f }, { 100.0f, 44.0f }, { 72.0f, 62.0f } },   /* on pixel corners */
    };
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 6; ++t)
        for (int k = 0; k < 3; ++k) {
            pal(t + k * 3);
            glVertex2f(v[t][k][0], v[t][k][1]);
        }
    glEnd();
}

static void draw_strip(int frame, int w, int h)
{
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 12; ++i) {
        float x = 4.3f + 11.1f * (float)i;
        float y = (i & 1) ? 20.2f + 3.1f * (float)(i % 3) : 100.7f - 4.3f * (float)(i % 4);
        pal(i);
        glVertex2f(x, y);
    }
    glEnd();
}

static void draw_fan(int frame, int w, int h)
{
    const double two_pi = 6.28318530717958647692;
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(60.3f, 62.7f);
    for (int i = 0; i <= 12; ++i) {
        double a = two_pi * (double)(i % 12) / 12.0 + 0.1;
        pal(i);
        glVertex2f(60.3f + (float)(55.0 * cos(a)), 62.7f + (float)(52.0 * sin(a)));
    }
    glEnd();
}

static void draw_quads(int frame, int w, int h)
{
    static const float q[3][4][2] = {
        { { 6.2f, 8.4f }, { 58.9f, 5.1f }, { 62.3f, 56.6f }, { 3.7f, 60.2f } },
        { { 70.5f, 10.5f }, { 120.5f, 20.5f }, { 110.5f, 60.5f }, { 75.5f, 50.5f } },
        { { 20.1f, 70.3f }, { 100.8f, 68.9f }, { 118.2f, 121.4f }, { 12.6f, 118.7f } },
    };
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_QUADS);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 4; ++k) {
            if (frame == 1) pal(i * 4 + k); /* flat: the last vertex (v3) gives the colour */
            else affine_color(q[i][k][0], q[i][k][1], w, h);
            glVertex2f(q[i][k][0], q[i][k][1]);
        }
    glEnd();
}

static void draw_quad_strip(int frame, int w, int h)
{
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 7; ++i) {
        float x = 6.4f + 19.3f * (float)i;
        float y0 = 15.2f + 6.1f * (float)(i % 3), y1 = 108.9f - 7.7f * (float)(i % 2);
        for (int k = 0; k < 2; ++k) {
            float y = k ? y1 : y0;
            if (frame == 1) pal(i * 2 + k);
            else affine_color(x, y, w, h);
            glVertex2f(x, y);
        }
    }
    glEnd();
}

static void draw_polygon(int frame, int w, int h)
{
    const double two_pi = 6.28318530717958647692;
    pixel_view(w, h);
    set_shade(frame);
    glBegin(GL_POLYGON); /* convex 7-gon; flat: the FIRST vertex gives the colour */
    for (int i = 0; i < 7; ++i) {
        double a = two_pi * (double)i / 7.0 + 0.3;
        float x = 63.1f + (float)(57.0 * cos(a)), y = 64.4f + (float)(55.0 * sin(a));
        if (frame == 1) pal(i + 2);
        else affine_color(x, y, w, h);
        glVertex2f(x, y);
    }
    glEnd();
}

static void draw_color_clamp(int frame, int w, int h)
{
    (void)frame;
    pixel_view(w, h);
    glBegin(GL_TRIANGLES); /* out-of-range vertex colours are clamped before interpolation */
    glColor3f(3.0f, -1.0f, 0.5f);
    glVertex2f(2.5f, 3.5f);
    glColor3f(-2.0f, 2.0f, 0.25f);
    glVertex2f(93.5f, 10.5f);
    glColor3f(0.5f, 0.75f, 4.0f);
    glVertex2f(40.5f, 92.5f);
    glEnd();
}

static void draw_lit_torus(int frame, int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(35.0, (double)w / (double)h, 1.0, 10.0);
    set_shade(frame);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 1.0f, 2.0f, 2.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.8f, 0.6f, 0.2f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
    conf_torus(1.0f, 0.38f, 24, 14);
}

const conf_scene conf_scenes_shading[] = {
    { .name = "shade_triangles", .width = 128, .height = 128, .frames = 2, .draw = draw_triangles,
      .desc = "GL_TRIANGLES smooth (frame 0) and flat, last vertex provokes (frame 1)" },
    { .name = "shade_strip", .width = 128, .height = 128, .frames = 2, .draw = draw_strip,
      .desc = "GL_TRIANGLE_STRIP smooth / flat (triangle i takes vertex i+2)" },
    { .name = "shade_fan", .width = 128, .height = 128, .frames = 2, .draw = draw_fan,
      .desc = "GL_TRIANGLE_FAN of 12 around a non-integer centre, smooth / flat" },
    { .name = "shade_quads", .width = 128, .height = 128, .frames = 2, .draw = draw_quads,
      .desc = "GL_QUADS: smooth with affine colours / flat (v3 provokes)" },
    { .name = "shade_quad_strip", .width = 128, .height = 128, .frames = 2, .draw = draw_quad_strip,
      .desc = "GL_QUAD_STRIP: smooth with affine colours / flat (v2i+3 provokes)" },
    { .name = "shade_polygon", .width = 128, .height = 128, .frames = 2, .draw = draw_polygon,
      .desc = "GL_POLYGON convex 7-gon: smooth with affine colours / flat (first vertex provokes)" },
    { .name = "shade_color_clamp", .width = 96, .height = 96, .draw = draw_color_clamp,
      .desc = "unlit vertex colours outside [0,1], clamped per vertex before interpolation" },
    { .name = "shade_lit_torus", .width = 160, .height = 128, .frames = 2, .draw = draw_lit_torus,
      .desc = "lit torus of GL_TRIANGLE_STRIPs, smooth / flat" },
    CONF_END
};
