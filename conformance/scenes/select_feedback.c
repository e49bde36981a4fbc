/* Selection and feedback, shown by drawing what the buffers returned.
 *
 * select_pick_grid: a 4x4 grid of overlapping lit objects (quads, triangles,
 * lines, points) with a name each, picked through a hand-built pick matrix at
 * five window positions. The scene is then drawn again with every picked object
 * brightened by how many picks hit it, and a marker per pick whose grey level is
 * the nearest hit's minimum depth (the hit record's top 8 bits).
 *
 * feedback_points: a clipped sphere with a colour per vertex and a smooth fan
 * fed back as GL_3D_COLOR; every polygon the buffer returns is drawn as a line
 * loop and every vertex as a 3-pixel point in the colour the buffer gave it.
 * (Unlit: softpipe, the report's second opinion, spends minutes compiling its
 * feedback draw's lit vertex shader; lit colours are in the differential tests.)
 *
 * feedback_tokens: polygon modes, culling, a stippled polygon outline (GL_LINE
 * mode: the reset tokens), points, a bitmap and pass-through tokens in one
 * GL_3D_COLOR buffer; lines are drawn green (reset) or yellow, points blue,
 * filled polygons as grey outlines, bitmaps as red crosses, a pass-through
 * value as a column of its height. Frame 1: GL_4D_COLOR_TEXTURE with the texture
 * coordinates shown as colours.
 *
 * Both runners parse their own implementation's buffers, so any value that
 * differs from Mesa's moves a primitive or changes a colour. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#include <stddef.h>

enum { SF_BUFFER = 16384 };
static GLuint sf_select[SF_BUFFER];
static GLfloat sf_feedback[SF_BUFFER];

/* gluPickMatrix by hand. */
static void sf_pick_matrix(float x, float y, float dx, float dy, int w, int h)
{
    glTranslatef(((float)w - 2.0f * x) / dx, ((float)h - 2.0f * y) / dy, 0.0f);
    glScalef((float)w / dx, (float)h / dy, 1.0f);
}

static void sf_grid_object(int i)
{
    const float cx = -1.5f + (float)(i % 4), cy = -1.5f + (float)(i / 4);
    const float s = 0.45f + 0.1f * (float)(i % 3), z = -0.3f * (float)(i % 5);
    glNormal3f(0.2f * (float)(i % 3 - 1), 0.15f * (float)(i % 2), 1.0f);
    switch (i % 4) {
    case 0:
        glBegin(GL_QUADS);
        glVertex3f(cx - s, cy - s, z); glVertex3f(cx + s, cy - s, z + 0.4f);
        glVertex3f(cx + s, cy + s, z); glVertex3f(cx - s, cy + s, z - 0.4f);
        glEnd();
        break;
    case 1:
        glBegin(GL_TRIANGLES);
        glVertex3f(cx - s, cy - s, z); glVertex3f(cx + s, cy - s, z); glVertex3f(cx, cy + s, z + 0.5f);
        glEnd();
        break;
    case 2:
        glLineWidth(3.0f);
        glBegin(GL_LINE_STRIP);
        glVertex3f(cx - s, cy - s, z); glVertex3f(cx + s, cy, z); glVertex3f(cx - s, cy + s, z);
        glEnd();
        glLineWidth(1.0f);
        break;
    default:
        glPointSize(5.0f);
        glBegin(GL_POINTS);
        glVertex3f(cx - 0.2f, cy, z); glVertex3f(cx + 0.2f, cy, z); glVertex3f(cx, cy + 0.2f, z);
        glEnd();
        glPointSize(1.0f);
        break;
    }
}

static void sf_grid_projection(void)
{
    glFrustum(-1.2, 1.2, -1.2, 1.2, 2.5, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(12.0f, 1.0f, 0.4f, 0.0f);
}

static void draw_pick_grid(int frame, int width, int height)
{
    (void)width;
    (void)height;
    static const float picks[5][2] = { { 40, 44 }, { 64, 64 }, { 90, 30 }, { 20, 100 }, { 101, 98 } };
    const int w = 128, h = 128;
    int picked[16] = { 0 };
    unsigned nearest[5];
    (void)frame;
    conf_begin(w, h);
    for (int p = 0; p < 5; ++p) {
        glSelectBuffer(SF_BUFFER, sf_select);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(0);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        sf_pick_matrix(picks[p][0], picks[p][1], 9.0f, 9.0f, w, h);
        sf_grid_projection();
        for (int i = 0; i < 16; ++i) {
            glLoadName((GLuint)(i + 1));
            sf_grid_object(i);
        }
        GLint hits = glRenderMode(GL_RENDER);
        nearest[p] = 0xffffffffu;
        for (GLint k = 0, at = 0; k < hits; ++k) {
            const GLuint depth = sf_select[at], zmin = sf_select[at + 1];
            if (depth > 0 && sf_select[at + 3] >= 1 && sf_select[at + 3] <= 16) picked[sf_select[at + 3] - 1]++;
            if (zmin < nearest[p]) nearest[p] = zmin;
            at += 3 + (GLint)depth;
        }
    }
    conf_clear_default();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    sf_grid_projection();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 16; ++i) {
        const float lit = 0.25f + 0.25f * (float)picked[i];
        glColor3f(lit, 0.3f + 0.04f * (float)i, 0.9f - lit * 0.5f);
        sf_grid_object(i);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    conf_ortho_pixels(w, h);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int p = 0; p < 5; ++p) {
        const float grey = nearest[p] == 0xffffffffu ? 1.0f : (float)(nearest[p] >> 24) / 255.0f;
        glColor3f(grey, nearest[p] == 0xffffffffu ? 0.0f : grey, grey);
        glVertex2f(picks[p][0], picks[p][1]);
    }
    glEnd();
    glPointSize(1.0f);
}

/* Draws a GL_3D_COLOR (or GL_4D_COLOR_TEXTURE) buffer's primitives in window coordinates. */
static void sf_draw_feedback(GLint count, GLenum type, int show_tokens)
{
    const int per = type == GL_4D_COLOR_TEXTURE ? 12 : 7;
    const int color_at = type == GL_4D_COLOR_TEXTURE ? 4 : 3;
    GLint i = 0;
    float column = 2.0f;
#define SF_COLOR(v) (type == GL_4D_COLOR_TEXTURE && show_tokens ? \
        glColor3f(0.5f + 0.25f * (v)[8], 0.5f + 0.25f * (v)[9], 0.5f + 0.25f * (v)[10]) : \
        glColor4fv((v) + color_at))
    while (i < count) {
        const GLint token = (GLint)sf_feedback[i++];
        const GLfloat *v = sf_feedback + i;
        if (token == GL_POLYGON_TOKEN) {
            const GLint n = (GLint)sf_feedback[i++];
            v = sf_feedback + i;
            glBegin(GL_LINE_LOOP);
            for (GLint k = 0; k < n; ++k) {
                if (show_tokens)
                    glColor3f(0.6f, 0.6f, 0.6f);
                else
                    SF_COLOR(v + k * per);
                glVertex2f(v[k * per], v[k * per + 1]);
            }
            glEnd();
            if (!show_tokens) {
                glBegin(GL_POINTS);
                for (GLint k = 0; k < n; ++k) {
                    SF_COLOR(v + k * per);
                    glVertex2f(v[k * per], v[k * per + 1]);
                }
                glEnd();
            }
            i += n * per;
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            glBegin(GL_LINES);
            if (token == GL_LINE_RESET_TOKEN) glColor3f(0.1f, 0.9f, 0.2f); else glColor3f(0.9f, 0.9f, 0.1f);
            if (!show_tokens) SF_COLOR(v);
            glVertex2f(v[0], v[1]);
            if (!show_tokens) SF_COLOR(v + per);
            glVertex2f(v[per], v[per + 1]);
            glEnd();
            i += 2 * per;
        } else if (token == GL_POINT_TOKEN) {
            glBegin(GL_POINTS);
            if (show_tokens) glColor3f(0.2f, 0.4f, 1.0f); else SF_COLOR(v);
            glVertex2f(v[0], v[1]);
            glEnd();
            i += per;
        } else if (token == GL_BITMAP_TOKEN || token == GL_DRAW_PIXEL_TOKEN || token == GL_COPY_PIXEL_TOKEN) {
            glColor3f(1.0f, 0.1f, 0.1f);
            glBegin(GL_LINES);
            glVertex2f(v[0] - 3, v[1]); glVertex2f(v[0] + 4, v[1]);
            glVertex2f(v[0], v[1] - 3); glVertex2f(v[0], v[1] + 4);
            glEnd();
            i += per;
        } else if (token == GL_PASS_THROUGH_TOKEN) {
            glColor3f(0.9f, 0.5f, 0.9f);
            glRectf(column, 1.0f, column + 2.0f, 1.0f + 4.0f * sf_feedback[i]);
            column += 4.0f;
            i += 1;
        } else {
            break; /* not a token: stop (never expected) */
        }
    }
#undef SF_COLOR
}

static void draw_feedback_points(int frame, int width, int height)
{
    (void)width;
    (void)height;
    const int w = 128, h = 128;
    (void)frame;
    conf_begin(w, h);
    conf_perspective(50.0, 1.0, 1.5, 9.0);
    glTranslatef(0.2f, -0.1f, -3.2f);
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    glFeedbackBuffer(SF_BUFFER, GL_3D_COLOR, sf_feedback);
    glRenderMode(GL_FEEDBACK);
    glScalef(1.6f, 1.6f, 1.6f);  /* reaches past the near plane and the window's sides: clipped */
    conf_sphere_colored(1);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex3f(0.0f, -0.9f, 0.3f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(-0.8f, -0.4f, 0.0f);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(-0.2f, -0.2f, 0.5f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.5f, -0.3f, 0.2f);
    glEnd();
    const GLint count = glRenderMode(GL_RENDER);
    conf_clear8(20, 22, 30, 0);
    conf_ortho_pixels(w, h);
    glPointSize(3.0f);
    if (count > 0) sf_draw_feedback(count, GL_3D_COLOR, 0);
    glPointSize(1.0f);
}

static void draw_feedback_tokens(int frame, int width, int height)
{
    (void)width;
    (void)height;
    static const GLubyte bits[8] = { 0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff };
    const int w = 128, h = 112;
    const GLenum type = frame ? GL_4D_COLOR_TEXTURE : GL_3D_COLOR;
    conf_begin(w, h);
    conf_perspective(60.0, (double)w / h, 1.0, 10.0);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glFeedbackBuffer(SF_BUFFER, type, sf_feedback);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(3.0f);
    glTexCoord4f(1.0f, -1.0f, 0.5f, 1.0f);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glBegin(GL_QUADS);  /* front: outlines, with a reset token at each quad */
    for (int i = 0; i < 3; ++i) {
        const float x = -1.6f + 0.9f * (float)i;
        glTexCoord4f(0.3f * (float)i, 1.0f, -0.5f, 1.0f);
        glVertex3f(x, 0.3f, 0.0f); glVertex3f(x + 0.7f, 0.3f, 0.0f);
        glVertex3f(x + 0.7f, 1.1f, -0.5f); glVertex3f(x, 1.1f, (float)i - 1.0f);
    }
    glEnd();
    glBegin(GL_TRIANGLES);  /* back-facing: points */
    glVertex3f(1.0f, 0.2f, 0.0f); glVertex3f(1.4f, 1.2f, 0.0f); glVertex3f(1.8f, 0.2f, 0.0f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLE_STRIP);  /* half of it culled */
    for (int i = 0; i < 8; ++i)
        glVertex3f(-1.8f + 0.45f * (float)i, -0.2f - 0.4f * (float)(i % 2), -0.3f * (float)(i % 3));
    glEnd();
    glDisable(GL_CULL_FACE);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0f0f);
    glBegin(GL_LINE_STRIP);  /* stippled: the reference still feeds back plain line tokens */
    glVertex3f(-1.8f, -1.1f, 0.0f); glVertex3f(-0.5f, -0.8f, 0.0f); glVertex3f(0.6f, -1.2f, 0.0f);
    glVertex3f(1.8f, -0.9f, 4.0f);  /* behind the near plane: clipped */
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; ++i) glVertex3f(-1.5f + 0.6f * (float)i, -1.5f, 0.0f);
    glEnd();
    glRasterPos3f(0.0f, 1.3f, 0.0f);
    glBitmap(8, 8, 0.0f, 0.0f, 20.0f, 0.0f, bits);
    glBitmap(8, 8, 0.0f, 0.0f, 20.0f, 0.0f, bits);
    glPassThrough(7.0f);
    const GLint count = glRenderMode(GL_RENDER);
    conf_clear8(16, 16, 24, 0);
    glPointSize(3.0f);
    conf_ortho_pixels(w, h);
    if (count > 0) sf_draw_feedback(count, type, 1);
    glPointSize(1.0f);
}

const conf_scene conf_scenes_select_feedback[] = {
    { .name = "select_pick_grid", .width = 128, .height = 128, .draw = draw_pick_grid,
      .desc = "16 named lit objects picked at 5 points through a pick matrix; picked objects brightened by their "
              "hit count, pick markers grey by the nearest hit's z" },
    { .name = "feedback_points", .width = 128, .height = 128, .draw = draw_feedback_points,
      .desc = "a clipped sphere with vertex colours and a smooth fan fed back as GL_3D_COLOR, redrawn from the buffer as outlines "
              "and coloured points" },
    { .name = "feedback_tokens", .width = 128, .height = 112, .frames = 2, .draw = draw_feedback_tokens,
      .desc = "line-mode quads (green reset tokens), back faces as points, culled strip, stippled and clipped "
              "line strip, points, bitmaps and pass-through tokens, redrawn from the buffer; frame 1 "
              "GL_4D_COLOR_TEXTURE with texture coordinates as colours" },
    CONF_END
};
