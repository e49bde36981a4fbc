/* The hard cases of spec-and-hard-cases.md §4, compared with llvmpipe bit for bit
 * (fixedgl models each of them). The ones where Mesa departs from the spec are
 * also checked against the spec equations in deviations.c.
 *
 *  - GL_QUADS / quad strips / polygons with non-affine colours: the diagonal the
 *    reference splits along depends on the draw path (v0-v2 immediate and
 *    glDrawArrays; v1-v3 when the batch is clipped or drawn with glDrawElements;
 *    a fan over the clipped vertex list for a clipped polygon; polygon modes)
 *  - a light exactly at a vertex (default attenuation), h = 0, spot cutoff 90
 *    with exponent 0 and 1, zero normals with and without GL_NORMALIZE,
 *    singular modelview, colour sums far above 1, negative lights and materials,
 *    exact .5 colour ties (constant colour outside glBegin vs per vertex),
 *    shininess 0 with and without attenuation, NaN and infinite colours,
 *    two-sided lighting on zero-area triangles with culling. */
#include "common.h"
#include "spec_eq.h"

#include <math.h>

static const double two_pi = 6.28318530717958647692;

static void pixel_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    conf_ortho_pixels(w, h);
}

/* non-affine corner colours: red, green, blue, white (c0 + c2 != c1 + c3) */
static const float qc[4][3] = { { 1.0f, 0.0f, 0.0f }, { 0.0f, 1.0f, 0.0f }, { 0.0f, 0.0f, 1.0f }, { 1.0f, 1.0f, 1.0f } };

static void quad_corners(float x0, float y0, float s, float v[4][2])
{
    v[0][0] = x0; v[0][1] = y0;
    v[1][0] = x0 + s; v[1][1] = y0 + 0.1f * s;
    v[2][0] = x0 + 0.95f * s; v[2][1] = y0 + s;
    v[3][0] = x0 - 0.05f * s; v[3][1] = y0 + 0.9f * s;
}

static void emit_quad(float x0, float y0, float s)
{
    float v[4][2];
    quad_corners(x0, y0, s, v);
    for (int k = 0; k < 4; ++k) {
        glColor3fv(qc[k]);
        glVertex2f(v[k][0], v[k][1]);
    }
}

/* ---- quads, unclipped ---------------------------------------------------------------------------- */

static void draw_quad_nonaffine(int frame, int w, int h)
{
    /* 0 GL_QUADS immediate, 1 glDrawArrays, 2 glDrawElements, 3 GL_QUAD_STRIP, 4 GL_POLYGON,
     * 5 GL_QUADS with back faces in GL_LINE mode (front filled), 6 glArrayElement */
    static float va[8][2], ca[8][3];
    static const GLuint idx[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    pixel_view(w, h);
    if (frame == 0) {
        glBegin(GL_QUADS);
        emit_quad(6.3f, 5.7f, 52.0f);
        emit_quad(68.2f, 66.4f, 54.0f);
        glEnd();
    } else if (frame == 5 || frame == 7) {
        /* a CCW (front) and a CW (back) quad; frame 5: front GL_LINE, back filled; frame 7: front
         * filled, back GL_LINE (the unfilled stage of the draw module is active in both) */
        glPolygonMode(frame == 5 ? GL_FRONT : GL_BACK, GL_LINE);
        float v[4][2];
        glBegin(GL_QUADS);
        emit_quad(6.3f, 5.7f, 52.0f);
        quad_corners(68.2f, 66.4f, 54.0f, v);
        for (int k = 3; k >= 0; --k) {
            glColor3fv(qc[k]);
            glVertex2f(v[k][0], v[k][1]);
        }
        quad_corners(66.2f, 4.4f, 54.0f, v);
        for (int k = 3; k >= 0; --k) {
            glColor3fv(qc[k]);
            glVertex2f(v[k][0], v[k][1]);
        }
        emit_quad(4.3f, 66.7f, 52.0f);
        glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    } else if (frame == 1 || frame == 2 || frame == 6) {
        float v[4][2];
        for (int q = 0; q < 2; ++q) {
            quad_corners(q ? 68.2f : 6.3f, q ? 66.4f : 5.7f, q ? 54.0f : 52.0f, v);
            for (int k = 0; k < 4; ++k) {
                va[q * 4 + k][0] = v[k][0]; va[q * 4 + k][1] = v[k][1];
                ca[q * 4 + k][0] = qc[k][0]; ca[q * 4 + k][1] = qc[k][1]; ca[q * 4 + k][2] = qc[k][2];
            }
        }
        glVertexPointer(2, GL_FLOAT, 0, va);
        glColorPointer(3, GL_FLOAT, 0, ca);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        if (frame == 1) glDrawArrays(GL_QUADS, 0, 8);
        else if (frame == 2) glDrawElements(GL_QUADS, 8, GL_UNSIGNED_INT, idx);
        else {
            glBegin(GL_QUADS);
            for (int i = 0; i < 8; ++i) glArrayElement(i);
            glEnd();
        }
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    } else if (frame == 3) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i < 5; ++i) {
            glColor3fv(qc[(2 * i) & 3]); glVertex2f(6.5f + 28.0f * (float)i, 10.5f + 3.0f * (float)(i & 1));
            glColor3fv(qc[(2 * i + 1) & 3]); glVertex2f(8.5f + 28.0f * (float)i, 114.5f - 5.0f * (float)(i % 3));
        }
        glEnd();
    } else {
        glBegin(GL_POLYGON);
        emit_quad(10.3f, 9.7f, 105.0f);
        glEnd();
    }
}

/* ---- quads, clipped or batched with clipped primitives -------------------------------------------- */

static void draw_quad_nonaffine_clipped(int frame, int w, int h)
{
    /* 0: a quad crossing the left edge (by 0.3 px) and one crossing the top
     * 1: an on-screen quad in the same glBegin as a clipped one
     * 2: the same in two glBegin/glEnd blocks (the reference merges them)
     * 3: a clipped GL_POLYGON (a fan over the clipped vertices)
     * 4: a clipped GL_QUAD_STRIP
     * 5: an on-screen quad after a clipped triangle in another block */
    pixel_view(w, h);
    switch (frame) {
    case 0:
        glBegin(GL_QUADS);
        emit_quad(-0.3f, 8.2f, 56.0f);
        emit_quad(66.4f, 76.1f, 56.0f);
        glEnd();
        break;
    case 1:
        glBegin(GL_QUADS);
        emit_quad(8.3f, 6.2f, 54.0f);
        emit_quad(100.4f, 70.6f, 50.0f);
        glEnd();
        break;
    case 2:
        glBegin(GL_QUADS);
        emit_quad(8.3f, 6.2f, 54.0f);
        glEnd();
        glBegin(GL_QUADS);
        emit_quad(100.4f, 70.6f, 50.0f);
        glEnd();
        break;
    case 3:
        glBegin(GL_POLYGON);
        for (int i = 0; i < 6; ++i) {
            double a = two_pi * (double)i / 6.0 + 0.3;
            glColor3fv(qc[i & 3]);
            glVertex2f(20.4f + (float)(60.0 * cos(a)), 60.3f + (float)(58.0 * sin(a)));
        }
        glEnd();
        break;
    case 4:
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i < 5; ++i) {
            glColor3fv(qc[(2 * i) & 3]); glVertex2f(-10.5f + 35.0f * (float)i, 10.5f);
            glColor3fv(qc[(2 * i + 1) & 3]); glVertex2f(-6.5f + 35.0f * (float)i, 140.5f - 9.0f * (float)(i & 1));
        }
        glEnd();
        break;
    default:
        glBegin(GL_TRIANGLES);
        glColor3f(0.6f, 0.6f, 0.6f);
        glVertex2f(100.0f, 100.0f); glVertex2f(140.0f, 110.0f); glVertex2f(110.0f, 140.0f);
        glEnd();
        glBegin(GL_QUADS);
        emit_quad(8.3f, 6.2f, 80.0f);
        glEnd();
        break;
    }
}

/* ---- lighting hard cases on a lit grid and a sphere -------------------------------------------------- */

static void lit_plane_view(int w, int h)
{
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_lmodel_ambient(0.1f, 0.1f, 0.15f, 1.0f);
}

static void draw_light_at_vertex(int frame, int w, int h)
{
    /* a positional light exactly at a grid vertex (0, 0, 0): default attenuation (frame 0; the
     * attenuation code is skipped, VP is NaN: ambient only at that vertex), a spot light there
     * (frame 1), and a light 1e-6 above it with attenuation (frame 2) */
    lit_plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.0f, 0.0f, frame == 2 ? 1.0e-6f : 0.0f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1.0f);
    if (frame == 1) {
        const float d[3] = { 0.2f, 0.1f, -1.0f };
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 80.0f);
    }
    if (frame == 2) glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 2.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.8f, 0.8f, 0.8f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.6f, 0.7f, 0.8f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glShadeModel(GL_SMOOTH);
    conf_grid(8, 8); /* vertex (0, 0, 0) is on the grid */
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    glPointSize(1.0f);
}

static void draw_h_zero(int frame, int w, int h)
{
    /* h = VP + (0,0,1) = 0: a positional light straight behind the vertices (on the -z axis
     * through each), infinite viewer. Frame 0: shininess 0 (degenerate LIT: white where n.l > 0);
     * frame 1: shininess 10 (rsq(0) -> NaN -> 0); frame 2: local viewer; frame 3: directional
     * light (0,0,-1) (CPU half vector: zero stays zero) */
    conf_begin(w, h);
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.85f, 0.8f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, frame == 0 ? 0.0f : 10.0f);
    if (frame == 2) glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glPointSize(7.0f);
    for (int i = 0; i < 4; ++i) {
        float x = -0.6f + 0.4f * (float)i, y = 0.3f;
        GLenum L = (GLenum)(GL_LIGHT0 + i);
        glEnable(L);
        conf_light_rgb(L, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
        if (frame == 3) conf_light_pos(L, 0.0f, 0.0f, -1.0f, 0.0f);
        else conf_light_pos(L, x, y, -2.0f, 1.0f);
        /* a normal tilted so n.l > 0 for the light behind: n.(0,0,-1) > 0 */
        glBegin(GL_POINTS);
        glNormal3f(0.3f * (float)(i - 1), 0.2f, -0.9f);
        glVertex3f(x, y, 0.0f);
        glEnd();
        glDisable(L);
    }
    /* a sphere lit from straight behind: its silhouette region */
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.0f, -0.45f, -3.0f, frame == 3 ? 0.0f : 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, -0.45f, 0.0f);
    glScalef(0.4f, 0.4f, 0.4f);
    conf_sphere(3);
    glPopMatrix();
    glPointSize(1.0f);
}

static void draw_spot90(int frame, int w, int h)
{
    /* spot cutoff 90 in the plane of the light: exponent 0 (frame 0) and 1 (frame 1), with the
     * spot direction exactly perpendicular to the grid rows through the light, and computed with
     * a double sin/cos (frame 2: not exactly perpendicular) */
    lit_plane_view(w, h);
    conf_lmodel_ambient(0.05f, 0.05f, 0.05f, 1.0f);
    conf_light_pos(GL_LIGHT0, 0.0f, 0.0f, 0.0f, 1.0f); /* in the plane z = 0.25 below: see the grid */
    float d[3] = { 0.0f, 1.0f, 0.0f };
    if (frame == 2) { d[0] = (float)sin(two_pi / 4.0); d[1] = 0.0f; d[2] = (float)(-cos(two_pi / 4.0)); }
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, frame == 1 ? 1.0f : 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.8f, 0.6f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -0.25f);
    conf_grid(10, 10); /* rows at y = 0 are exactly perpendicular to the spot axis */
    glPopMatrix();
}

static void draw_zero_normals(int frame, int w, int h)
{
    /* 0: zero normals without GL_NORMALIZE; 1: with GL_NORMALIZE; 2: GL_RESCALE_NORMAL under a
     * scale; 3: length-2 normals without normalisation (diffuse doubles, then clamps) */
    lit_plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.3f, 0.4f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.45f, 0.35f, 0.25f, 1.0f);
    conf_material_rgb(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    if (frame == 1) glEnable(GL_NORMALIZE);
    if (frame == 2) { glEnable(GL_RESCALE_NORMAL); glScalef(0.8f, 0.8f, 0.8f); }
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 8; ++i) {
        float x = -0.95f + 0.2375f * (float)i;
        float s = frame == 3 ? 2.0f : 1.0f;
        if (i % 3 == 1) glNormal3f(0.0f, 0.0f, 0.0f);
        else glNormal3f(s * 0.2f * (float)(i - 4) / 4.0f, 0.0f, s * 0.98f);
        glVertex3f(x, 0.9f, 0.0f);
        if (i % 2 == 0) glNormal3f(0.0f, 0.0f, 0.0f);
        glVertex3f(x, -0.9f, 0.0f);
    }
    glEnd();
}

static void draw_singular(int frame, int w, int h)
{
    /* a lit sphere under glScalef(1,1,0) (frame 0), glScalef(0,1,1) (frame 1) and a nearly singular
     * glScalef(1,1,1e-20) (frame 2); GL_NORMALIZE on in frame 3 with (1,1,0) */
    lit_plane_view(w, h);
    conf_light_pos(GL_LIGHT0, 0.4f, 0.5f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.55f, 0.65f, 0.85f, 1.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    if (frame == 3) glEnable(GL_NORMALIZE);
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    if (frame == 0 || frame == 3) glScalef(0.8f, 0.8f, 0.0f);
    else if (frame == 1) glScalef(0.0f, 0.8f, 0.8f);
    else glScalef(0.8f, 0.8f, 1.0e-20f);
    conf_sphere(3);
}

static void draw_color_sums(int frame, int w, int h)
{
    /* 0: emission 0.8 + ambient -0.5 (negative intermediate values are not clamped before the sum)
     * 1: material ambient (1e30, -1e30, 0.5)
     * 2: lights brighter than 1 (diffuse 5) and a negative light
     * 3: separate specular: primary and secondary each near 1, the sum saturates */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(30.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_light_pos(GL_LIGHT0, 0.5f, 0.7f, 1.0f, 0.0f);
    if (frame == 0) {
        conf_material_rgb(GL_FRONT, GL_EMISSION, 0.8f, 0.6f, 0.4f, 1.0f);
        conf_lmodel_ambient(-0.5f, -0.25f, 0.2f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.2f, 0.2f, 0.2f, 1.0f);
    } else if (frame == 1) {
        conf_material_rgb(GL_FRONT, GL_AMBIENT, 1e30f, -1e30f, 0.5f, 1.0f);
    } else if (frame == 2) {
        conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 5.0f, 2.0f, 0.4f, 1.0f);
        glEnable(GL_LIGHT1);
        conf_light_pos(GL_LIGHT1, -1.0f, 0.0f, 0.5f, 0.0f);
        conf_light_rgb(GL_LIGHT1, GL_DIFFUSE, -2.0f, 0.6f, -0.6f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.45f, 0.35f, 0.6f, 1.0f);
    } else {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 1.5f, 1.5f, 1.5f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.85f, 0.4f, 0.15f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_SPECULAR, 2.0f, 2.0f, 2.0f, 1.0f);
        glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    }
    glTranslatef(0.0f, 0.0f, -4.5f);
    conf_sphere(3);
}

static void draw_ties(int frame, int w, int h)
{
    /* exact .5 ties: 0.3 and 0.9 give 76.5 and 229.5 after the float product with 255.
     * 0: glColor3f(0.3, 0.9, 0.5) set outside glBegin, a flat ortho triangle
     * 1: the same colour given per vertex
     * 2: outside glBegin, perspective triangle with depth test
     * 3: with polygon offset fill
     * 4: GL_POINT polygon mode (3 px points) and GL_LINE mode
     * 5: lines and points with the colour outside glBegin
     * 6: glClearColor(0.3, 0.9, 0.1, 0.5) only
     * 7: lit: emission 0.3 / 0.9 / 0.1, everything else black
     * 8: a quad, then a triangle with the tie colour in a second glBegin block (the reference merges
     *    the blocks, so the colour becomes a per-vertex attribute), perspective with depth
     * 9: the same under glOrtho */
    conf_begin(w, h);
    if (frame == 6) {
        glClearColor(0.3f, 0.9f, 0.1f, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return;
    }
    conf_clear_default();
    if (frame >= 10) {
        /* 10..13: a rotated perspective plane, then a coplanar triangle with the tie colour and
         * polygon offset (-1,-1) (10), without the plane (11), offset (0,0) enabled (12), offset
         * disabled and GL_LEQUAL (13) */
        conf_perspective(40.0, (double)w / (double)h, 1.0, 12.0);
        glEnable(GL_DEPTH_TEST);
        glTranslatef(0.0f, 0.0f, -4.0f);
        glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
        if (frame != 11) {
            glColor3f(0.35f, 0.4f, 0.85f);
            glBegin(GL_QUADS);
            glVertex3f(-1.6f, -1.6f, 0.0f); glVertex3f(1.6f, -1.6f, 0.0f); glVertex3f(1.6f, 1.6f, 0.0f); glVertex3f(-1.6f, 1.6f, 0.0f);
            glEnd();
        }
        glColor3f(0.9f, 0.6f, 0.2f);
        if (frame != 13) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(frame == 12 ? 0.0f : -1.0f, frame == 12 ? 0.0f : -1.0f);
        } else {
            glDepthFunc(GL_LEQUAL);
        }
        glBegin(GL_TRIANGLES);
        glVertex3f(-1.2f, -1.0f, 0.0f); glVertex3f(1.3f, -0.7f, 0.0f); glVertex3f(0.1f, 1.35f, 0.0f);
        glEnd();
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, 0.0f);
        glDepthFunc(GL_LESS);
        return;
    }
    if (frame == 8 || frame == 9) {
        if (frame == 8) {
            conf_perspective(50.0, (double)w / (double)h, 1.0, 10.0);
            glEnable(GL_DEPTH_TEST);
            glTranslatef(0.0f, 0.0f, -4.0f);
            glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
        } else {
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
            glMatrixMode(GL_MODELVIEW);
        }
        glColor3f(0.35f, 0.4f, 0.85f);
        glBegin(GL_QUADS);
        glVertex3f(-1.6f, -1.6f, 0.0f); glVertex3f(1.6f, -1.6f, 0.0f); glVertex3f(1.6f, 1.6f, 0.0f); glVertex3f(-1.6f, 1.6f, 0.0f);
        glEnd();
        glColor3f(0.9f, 0.3f, 0.5f);
        glBegin(GL_TRIANGLES);
        glVertex3f(-1.2f, -1.0f, 0.01f); glVertex3f(1.3f, -0.7f, 0.01f); glVertex3f(0.1f, 1.35f, 0.01f);
        glEnd();
        return;
    }
    if (frame == 2 || frame == 3) {
        conf_perspective(50.0, (double)w / (double)h, 1.0, 10.0);
        glEnable(GL_DEPTH_TEST);
        if (frame == 3) { glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(-1.0f, -2.0f); }
        glColor3f(0.3f, 0.9f, 0.5f);
        glBegin(GL_TRIANGLES);
        glVertex3f(-1.5f, -1.2f, -3.0f); glVertex3f(1.6f, -1.0f, -4.5f); glVertex3f(0.1f, 1.5f, -2.5f);
        glEnd();
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, 0.0f);
        return;
    }
    conf_ortho_pixels(w, h);
    if (frame == 7) {
        glEnable(GL_LIGHTING);
        conf_lmodel_ambient(0.0f, 0.0f, 0.0f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
        conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 0.5f);
        conf_material_rgb(GL_FRONT, GL_EMISSION, 0.3f, 0.9f, 0.1f, 1.0f);
    }
    if (frame == 4) glPolygonMode(GL_FRONT, GL_POINT), glPolygonMode(GL_BACK, GL_LINE), glPointSize(3.0f);
    if (frame != 1) glColor3f(0.3f, 0.9f, 0.5f);
    if (frame == 5) {
        glPointSize(4.0f);
        glBegin(GL_LINES);
        glVertex2f(4.5f, 10.5f); glVertex2f(60.5f, 40.5f);
        glEnd();
        glBegin(GL_POINTS);
        glVertex2f(30.5f, 50.5f); glVertex2f(40.5f, 20.5f);
        glEnd();
        glPointSize(1.0f);
        return;
    }
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 2; ++t) {
        float o = 30.0f * (float)t;
        if (frame == 1) glColor3f(0.3f, 0.9f, 0.5f);
        glVertex2f(3.5f + o, 4.2f);
        if (frame == 1) glColor3f(0.3f, 0.9f, 0.5f);
        glVertex2f(t ? 3.5f + o : 58.7f, t ? 60.2f : 10.1f);
        if (frame == 1) glColor3f(0.3f, 0.9f, 0.5f);
        glVertex2f(t ? 58.7f : 20.3f + o, t ? 40.0f : 59.6f);
    }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0f);
}

static void draw_shininess0(int frame, int w, int h)
{
    /* shininess 0: the degenerate LIT (frame 0: directional light, no attenuation: specular 1
     * wherever n.l > 0), with two-sided back shininess 5 (frame 1: the full LIT), and with an
     * attenuated positional light (frame 2: the nl^nl quirk, see dev_shininess0_att) */
    conf_begin(w, h);
    conf_clear_default();
    conf_perspective(30.0, (double)w / (double)h, 1.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    conf_lmodel_ambient(0.05f, 0.05f, 0.05f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    conf_light_rgb(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.5f, 0.4f, 1.0f);
    conf_material_rgb(GL_FRONT_AND_BACK, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    if (frame == 1) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        glMaterialf(GL_BACK, GL_SHININESS, 5.0f);
    }
    if (frame == 2) {
        conf_light_pos(GL_LIGHT0, 1.0f, 1.0f, -3.0f, 1.0f);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.2f);
    } else {
        conf_light_pos(GL_LIGHT0, 0.6f, 0.8f, 0.5f, 0.0f);
    }
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    conf_sphere_open(4, 0.6f);
}

static void draw_nan_colors(int frame, int w, int h)
{
    /* NaN and infinite colours with lighting off, set outside glBegin (frame 0) and per vertex
     * (frame 1); NaN produced by lighting: an attenuated light at a vertex (frame 2) */
    const float nan = (float)NAN, inf = (float)INFINITY;
    pixel_view(w, h);
    if (frame == 2) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        conf_light_pos(GL_LIGHT0, 32.5f, 32.5f, 0.0f, 1.0f);
        conf_light_rgb(GL_LIGHT0, GL_AMBIENT, 0.4f, 0.4f, 0.4f, 1.0f);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.0f);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glBegin(GL_TRIANGLES);
        glVertex2f(32.5f, 32.5f); glVertex2f(60.5f, 34.5f); glVertex2f(40.5f, 60.5f);
        glVertex2f(32.5f, 32.5f); glVertex2f(10.5f, 50.5f); glVertex2f(4.5f, 6.5f);
        glEnd();
        return;
    }
    static const float c[6][4] = { { NAN, 0.4f, 0.6f, 1.0f }, { INFINITY, -INFINITY, 0.5f, 1.0f }, { 0.2f, NAN, NAN, NAN },
                                   { -INFINITY, 0.6f, INFINITY, 1.0f }, { 0.8f, 0.2f, NAN, 0.5f }, { NAN, NAN, NAN, 1.0f } };
    (void)nan; (void)inf;
    for (int i = 0; i < 6; ++i) {
        float x = 2.0f + 10.0f * (float)i;
        if (frame == 0) glColor4fv(c[i]);
        glBegin(GL_TRIANGLES);
        if (frame == 1) glColor4fv(c[i]);
        glVertex2f(x, 2.0f);
        if (frame == 1) glColor4f(0.4f, 0.6f, 0.2f, 1.0f);
        glVertex2f(x + 9.0f, 2.0f);
        glVertex2f(x + 4.0f, 60.0f);
        glEnd();
    }
}

static void draw_zero_area_cull(int frame, int w, int h)
{
    /* two-sided lit zero-area triangles in GL_LINE mode with culling off / GL_FRONT / GL_BACK and
     * glFrontFace CW (frame 3): the reference culls them as back faces but colours them front */
    pixel_view(w, h);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    conf_light_pos(GL_LIGHT0, 0.0f, 0.0f, 1.0f, 0.0f);
    conf_material_rgb(GL_FRONT, GL_DIFFUSE, 0.15f, 0.8f, 0.2f, 1.0f);
    conf_material_rgb(GL_BACK, GL_AMBIENT, 0.85f, 0.3f, 0.2f, 1.0f);
    conf_lmodel_ambient(0.6f, 0.6f, 0.6f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    if (frame == 1 || frame == 2) { glEnable(GL_CULL_FACE); glCullFace(frame == 1 ? GL_FRONT : GL_BACK); }
    if (frame == 3) glFrontFace(GL_CW);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 4; ++i) {
        float y = 8.5f + 14.0f * (float)i;
        glVertex2f(4.5f, y); glVertex2f(30.5f + 5.0f * (float)i, y + 0.0f); glVertex2f(60.5f, y); /* collinear */
    }
    glVertex2f(4.5f, 2.5f); glVertex2f(60.5f, 6.5f); glVertex2f(32.5f, 4.5f); /* collinear, diagonal */
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

/* ---- probes: every frame also runs in fixedgl's spec and exact modes ------------------------------ */
/* These cases are path dependent or undefined in the spec (the quad diagonal, h = 0, a light at a
 * vertex, singular matrices, NaN input, .5 ties, zero-area two-sided polygons), or are covered
 * with exact spec values by the point probes of hard2.c and deviations.c. One probe per frame at
 * the centre records what every side gives there; the gates are those of an undefined result:
 * no crash, the reference's GL errors, deterministic images (see conf_probe_any). */
#define HARD_RECORD(fn, nf, what)                                                                \
    static int fn(int w, int h, conf_probe *out, int max)                                      \
    {                                                                                          \
        int n = 0;                                                                             \
        for (int f = 0; f < (nf); ++f) conf_probe_any(out, &n, max, f, w / 2, h / 2, what);     \
        return n;                                                                              \
    }
HARD_RECORD(rec_quad, 8, "quad diagonal (path dependent, either allowed)")
HARD_RECORD(rec_quad_clipped, 6, "clipped quad / polygon diagonal (either allowed)")
HARD_RECORD(rec_light_at_vertex, 3, "light at a vertex: VP undefined")
HARD_RECORD(rec_h_zero, 4, "h = 0: specular undefined")
HARD_RECORD(rec_spot90, 3, "spot cutoff 90 grid (boundary: dev_spot_boundary)")
HARD_RECORD(rec_zero_normals, 4, "zero / length-2 normals grid (points: hard_normal_magnitudes)")
HARD_RECORD(rec_singular, 4, "singular modelview sphere (undefined)")
HARD_RECORD(rec_color_sums, 4, "colour sums sphere (points: hard_color_sums_points)")
HARD_RECORD(rec_ties, 14, "exact .5 colour ties (direction open)")
HARD_RECORD(rec_shininess0, 3, "shininess 0 sphere (points: dev_shininess0_att)")
HARD_RECORD(rec_nan_colors, 3, "NaN / Inf colours (undefined)")
HARD_RECORD(rec_zero_area, 4, "two-sided zero-area triangles (dev_two_side_zero_area)")

const conf_scene conf_scenes_hard[] = {
    { .name = "hard_quad_nonaffine", .width = 128, .height = 128, .frames = 8, .draw = draw_quad_nonaffine, .spec_probes = rec_quad,
      .desc = "non-affine quad colours, unclipped: GL_QUADS immediate / glDrawArrays / glDrawElements / GL_QUAD_STRIP / "
              "GL_POLYGON / front GL_LINE + back filled / glArrayElement / front filled + back GL_LINE" },
    { .name = "hard_quad_nonaffine_clipped", .width = 128, .height = 128, .frames = 6, .draw = draw_quad_nonaffine_clipped, .spec_probes = rec_quad_clipped,
      .desc = "non-affine quad colours: clipped quads / on-screen quad batched with a clipped one (same block, two "
              "blocks) / clipped GL_POLYGON / clipped GL_QUAD_STRIP / after a clipped triangle" },
    { .name = "hard_light_at_vertex", .width = 96, .height = 96, .frames = 3, .draw = draw_light_at_vertex, .spec_probes = rec_light_at_vertex,
      .desc = "positional light exactly at a grid vertex: default attenuation / spot / 1e-6 above with attenuation" },
    { .name = "hard_h_zero", .width = 96, .height = 96, .frames = 4, .draw = draw_h_zero, .spec_probes = rec_h_zero,
      .desc = "half vector h = 0 (light straight behind, infinite viewer): shininess 0 / 10 / local viewer / directional (0,0,-1)" },
    { .name = "hard_spot90", .width = 96, .height = 96, .frames = 3, .draw = draw_spot90, .spec_probes = rec_spot90,
      .desc = "spot cutoff 90 with the spot axis perpendicular to grid rows: exponent 0 / 1 / direction from double sin/cos" },
    { .name = "hard_zero_normals", .width = 96, .height = 96, .frames = 4, .draw = draw_zero_normals, .spec_probes = rec_zero_normals,
      .desc = "zero normals without / with GL_NORMALIZE / with GL_RESCALE_NORMAL; length-2 normals unnormalised" },
    { .name = "hard_singular_modelview", .width = 96, .height = 96, .frames = 4, .draw = draw_singular, .spec_probes = rec_singular,
      .desc = "lit sphere under glScalef(1,1,0) / (0,1,1) / (1,1,1e-20) / (1,1,0) with GL_NORMALIZE" },
    { .name = "hard_color_sums", .width = 96, .height = 96, .frames = 4, .draw = draw_color_sums, .spec_probes = rec_color_sums,
      .desc = "emission .8 + ambient -.5 / material ambient 1e30,-1e30 / lights of 5 and -2 / separate specular sum > 1" },
    { .name = "hard_ties", .width = 64, .height = 64, .frames = 14, .draw = draw_ties, .spec_probes = rec_ties,
      .desc = "exact .5 ties (0.3, 0.9): constant colour outside glBegin / per vertex / perspective + depth / polygon "
              "offset / POINT+LINE modes / lines and points / clear colour / lit emission / colour changed between "
              "two glBegin blocks, perspective and ortho" },
    { .name = "hard_shininess0", .width = 96, .height = 96, .frames = 3, .draw = draw_shininess0, .spec_probes = rec_shininess0,
      .desc = "shininess 0: degenerate LIT (directional) / two-sided with back shininess 5 / attenuated positional light" },
    { .name = "hard_nan_colors", .width = 64, .height = 64, .frames = 3, .draw = draw_nan_colors, .spec_probes = rec_nan_colors,
      .desc = "NaN / +-Inf glColor outside glBegin / per vertex, lighting off; NaN from lighting (attenuated light at a vertex)" },
    { .name = "hard_zero_area_cull", .width = 64, .height = 64, .frames = 4, .draw = draw_zero_area_cull, .spec_probes = rec_zero_area,
      .desc = "two-sided zero-area triangles in GL_LINE mode: no culling / cull front / cull back / glFrontFace(GL_CW)" },
    CONF_END
};
