#include "common.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void conf_begin(int width, int height)
{
    static const float black[4] = { 0, 0, 0, 1 }, white[4] = { 1, 1, 1, 1 };
    static const float mat_amb[4] = { 0.2f, 0.2f, 0.2f, 1 }, mat_dif[4] = { 0.8f, 0.8f, 0.8f, 1 };
    static const float zero[4] = { 0, 0, 0, 1 }, pos[4] = { 0, 0, 1, 0 }, dir[3] = { 0, 0, -1 };
    static const float lm_amb[4] = { 0.2f, 0.2f, 0.2f, 1 };

    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glDisable(GL_LIGHTING);
    for (int i = 0; i < 8; ++i) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        glDisable(l);
        glLightfv(l, GL_AMBIENT, black);
        glLightfv(l, GL_DIFFUSE, i == 0 ? white : zero);
        glLightfv(l, GL_SPECULAR, i == 0 ? white : zero);
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_SPOT_DIRECTION, dir);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
    }
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lm_amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);

    glShadeModel(GL_SMOOTH);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* rasterisation and per-fragment state (defaults), clip planes, client arrays */
    glPointSize(1.0f);
    glLineWidth(1.0f);
    glDisable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xFFFF);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(0.0f, 0.0f);
    for (int i = 0; i < 8; ++i) glDisable((GLenum)(GL_CLIP_PLANE0 + i));
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, width, height);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFFFFFFFFu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xFFFFFFFFu);
    glClearStencil(0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DITHER);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlag(GL_TRUE);

    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
}

void conf_clear8(int r, int g, int b, int a)
{
    glClearColor((float)r / 255.0f, (float)g / 255.0f, (float)b / 255.0f, (float)a / 255.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void conf_clear_default(void) { conf_clear8(51, 51, 77, 0); }

void conf_perspective(double fovy_deg, double aspect, double znear, double zfar)
{
    const double pi = 3.14159265358979323846;
    double top = znear * tan(fovy_deg * pi / 360.0);
    double right = top * aspect;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right, right, -top, top, znear, zfar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void conf_ortho_pixels(int width, int height)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void conf_material(GLenum face, const float amb[4], const float dif[4],
                   const float spec[4], float shininess)
{
    glMaterialfv(face, GL_AMBIENT, amb);
    glMaterialfv(face, GL_DIFFUSE, dif);
    glMaterialfv(face, GL_SPECULAR, spec);
    glMaterialf(face, GL_SHININESS, shininess);
}

void conf_material_rgb(GLenum face, GLenum pname, float r, float g, float b, float a)
{
    const float v[4] = { r, g, b, a };
    glMaterialfv(face, pname, v);
}

void conf_light_rgb(GLenum light, GLenum pname, float r, float g, float b, float a)
{
    const float v[4] = { r, g, b, a };
    glLightfv(light, pname, v);
}

void conf_light_pos(GLenum light, float x, float y, float z, float w)
{
    const float v[4] = { x, y, z, w };
    glLightfv(light, GL_POSITION, v);
}

void conf_lmodel_ambient(float r, float g, float b, float a)
{
    const float v[4] = { r, g, b, a };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

/* ---- sphere: cached triangle list per level --------------------------- */

typedef struct { float x, y, z; } v3;

static v3 v3_norm(v3 a)
{
    double l = sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z);
    v3 r = { (float)(a.x / l), (float)(a.y / l), (float)(a.z / l) };
    return r;
}

static v3 v3_mid(v3 a, v3 b)
{
    v3 m = { (a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f, (a.z + b.z) * 0.5f };
    return v3_norm(m);
}

#define CONF_MAX_SPHERE_LEVEL 6
static v3 *sphere_cache[CONF_MAX_SPHERE_LEVEL + 1];
static int sphere_count[CONF_MAX_SPHERE_LEVEL + 1];

static void subdivide(v3 a, v3 b, v3 c, int level, v3 **out)
{
    if (level == 0) {
        (*out)[0] = a; (*out)[1] = b; (*out)[2] = c;
        *out += 3;
        return;
    }
    v3 ab = v3_mid(a, b), bc = v3_mid(b, c), ca = v3_mid(c, a);
    subdivide(a, ab, ca, level - 1, out);
    subdivide(ab, b, bc, level - 1, out);
    subdivide(ca, bc, c, level - 1, out);
    subdivide(ab, bc, ca, level - 1, out);
}

static const v3 *sphere_tris(int level, int *nverts)
{
    if (level < 0) level = 0;
    if (level > CONF_MAX_SPHERE_LEVEL) level = CONF_MAX_SPHERE_LEVEL;
    if (!sphere_cache[level]) {
        static const v3 p[6] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 },
                                 { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
        /* 8 faces, counter-clockwise seen from outside */
        static const int f[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
                                     { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
        int n = 8 * 3;
        for (int i = 0; i < level; ++i) n *= 4;
        v3 *buf = (v3 *)malloc(sizeof(v3) * (size_t)n);
        if (!buf) abort();
        v3 *w = buf;
        for (int i = 0; i < 8; ++i) subdivide(p[f[i][0]], p[f[i][1]], p[f[i][2]], level, &w);
        sphere_cache[level] = buf;
        sphere_count[level] = n;
    }
    *nverts = sphere_count[level];
    return sphere_cache[level];
}

void conf_sphere_open(int level, float cap_z)
{
    int n = 0;
    const v3 *t = sphere_tris(level, &n);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; i += 3) {
        float cz = (t[i].z + t[i + 1].z + t[i + 2].z) / 3.0f;
        if (cz > cap_z) continue;
        for (int k = 0; k < 3; ++k) {
            glNormal3f(t[i + k].x, t[i + k].y, t[i + k].z);
            glVertex3f(t[i + k].x, t[i + k].y, t[i + k].z);
        }
    }
    glEnd();
}

void conf_sphere(int level) { conf_sphere_open(level, 2.0f); }

void conf_sphere_colored(int level)
{
    int n = 0;
    const v3 *t = sphere_tris(level, &n);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < n; ++i) {
        glColor3f(0.5f + 0.45f * t[i].x, 0.5f + 0.45f * t[i].y, 0.5f + 0.45f * t[i].z);
        glNormal3f(t[i].x, t[i].y, t[i].z);
        glVertex3f(t[i].x, t[i].y, t[i].z);
    }
    glEnd();
}

void conf_grid(int nx, int ny)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int j = 0; j < ny; ++j) {
        float y0 = -1.0f + 2.0f * (float)j / (float)ny;
        float y1 = -1.0f + 2.0f * (float)(j + 1) / (float)ny;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= nx; ++i) {
            float x = -1.0f + 2.0f * (float)i / (float)nx;
            glVertex3f(x, y1, 0.0f);
            glVertex3f(x, y0, 0.0f);
        }
        glEnd();
    }
}

void conf_cube_triangles(void)
{
    /* faces: normal, then 4 corners counter-clockwise seen from outside */
    static const float face[6][5][3] = {
        { { 1, 0, 0 }, { .5f, -.5f, -.5f }, { .5f, .5f, -.5f }, { .5f, .5f, .5f }, { .5f, -.5f, .5f } },
        { { -1, 0, 0 }, { -.5f, -.5f, .5f }, { -.5f, .5f, .5f }, { -.5f, .5f, -.5f }, { -.5f, -.5f, -.5f } },
        { { 0, 1, 0 }, { -.5f, .5f, -.5f }, { -.5f, .5f, .5f }, { .5f, .5f, .5f }, { .5f, .5f, -.5f } },
        { { 0, -1, 0 }, { -.5f, -.5f, .5f }, { -.5f, -.5f, -.5f }, { .5f, -.5f, -.5f }, { .5f, -.5f, .5f } },
        { { 0, 0, 1 }, { -.5f, -.5f, .5f }, { .5f, -.5f, .5f }, { .5f, .5f, .5f }, { -.5f, .5f, .5f } },
        { { 0, 0, -1 }, { .5f, -.5f, -.5f }, { -.5f, -.5f, -.5f }, { -.5f, .5f, -.5f }, { .5f, .5f, -.5f } },
    };
    static const int tri[6] = { 1, 2, 3, 1, 3, 4 };
    glBegin(GL_TRIANGLES);
    for (int f = 0; f < 6; ++f) {
        glNormal3fv(face[f][0]);
        for (int k = 0; k < 6; ++k) glVertex3fv(face[f][tri[k]]);
    }
    glEnd();
}

void conf_torus(float major_r, float minor_r, int rings, int sides)
{
    const double two_pi = 6.28318530717958647692;
    for (int i = 0; i < rings; ++i) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= sides; ++j) {
            for (int k = 1; k >= 0; --k) {
                double s = (double)((i + k) % rings) / rings * two_pi;
                double t = (double)(j % sides) / sides * two_pi;
                float cx = (float)cos(s), sy = (float)sin(s);
                float ct = (float)cos(t), st = (float)sin(t);
                glNormal3f(cx * ct, sy * ct, st);
                glVertex3f((major_r + minor_r * ct) * cx, (major_r + minor_r * ct) * sy, minor_r * st);
            }
        }
        glEnd();
    }
}
