/* Helpers shared by the scenes: geometry and state shortcuts written only in
 * terms of legacy GL 1.x calls (no GLU, no GLUT, no fixedgl API). */
#ifndef CONF_SCENES_COMMON_H
#define CONF_SCENES_COMMON_H

#include <GL/gl.h>
#include "conf_scene.h"

/* Start of every frame: restore the GL defaults of every state group the suite
 * uses (lighting, lights 0..7, material, colour material, light model, shading,
 * depth, culling, normalisation, matrices, current colour/normal, point size, line
 * width and stipple, polygon offset, clip planes, blending, alpha test, scissor,
 * stencil, colour mask, dither, client arrays, edge flag), set the
 * viewport to the whole buffer. Scenes then set only what they need, and a frame
 * never depends on the previous one (the runner checks this by repeating). */
void conf_begin(int width, int height);

/* Clear colour + depth (depth to 1.0). Use 8-bit values: k/255 avoids the
 * exact .5 rounding ties that spec-and-hard-cases.md §4.1 item 9 warns about. */
void conf_clear8(int r, int g, int b, int a);
/* The suite's usual background: RGB (51,51,77), alpha 0 (as in the research). */
void conf_clear_default(void);

/* Projection helpers (glFrustum / glOrtho, no GLU). Leave GL_MODELVIEW current,
 * loaded with identity. */
void conf_perspective(double fovy_deg, double aspect, double znear, double zfar);
void conf_ortho_pixels(int width, int height); /* glOrtho(0,w,0,h,-1,1) */

/* Materials and lights */
void conf_material(GLenum face, const float amb[4], const float dif[4],
                   const float spec[4], float shininess);
void conf_material_rgb(GLenum face, GLenum pname, float r, float g, float b, float a);
void conf_light_rgb(GLenum light, GLenum pname, float r, float g, float b, float a);
void conf_light_pos(GLenum light, float x, float y, float z, float w);
void conf_lmodel_ambient(float r, float g, float b, float a);

/* Octahedron subdivided `level` times (level 0: 8 triangles; level 4: 2048;
 * level 5: 8192). Unit radius, GL_TRIANGLES, normal = position.
 * When open_cap is nonzero, triangles whose centroid has z > cap_z are left
 * out, so the inside of the sphere shows. */
void conf_sphere(int level);
/* Same sphere, with a glColor3f per vertex that is affine in the position:
 * colour = (0.5 + 0.45 x, 0.5 + 0.45 y, 0.5 + 0.45 z). */
void conf_sphere_colored(int level);
void conf_sphere_open(int level, float cap_z);

/* A [-1,1]^2 plane at z = 0 facing +z, nx * ny cells, drawn as rows of
 * GL_TRIANGLE_STRIP with normal (0,0,1). */
void conf_grid(int nx, int ny);

/* Unit cube centred at the origin, edge 1, drawn as 12 triangles
 * (GL_TRIANGLES, one normal per face). */
void conf_cube_triangles(void);

/* Torus in the xy-plane, GL_TRIANGLE_STRIP per ring. */
void conf_torus(float major_r, float minor_r, int rings, int sides);

#endif
