// glDrawPixels / glCopyPixels rasterisation as the reference does it: the image
// becomes a texture drawn on a screen-aligned quad (a triangle fan through the
// reference's viewport, clipper and triangle setup), each covered pixel takes the
// nearest texel (trunc(s * width), clamped), and the fragments go through the
// fragment operations as constant-colour runs of the per-pixel stage.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "fragment/fragment_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "raster/raster_prim.hpp"
#include "state/gl_state.hpp"

namespace fgl::pix {

struct ImageQuad {
  int x = 0, y = 0;          // GL window position of the lower-left corner (the rounded raster position)
  int width = 0, height = 0;  // texture size in texels
  float zoomX = 1, zoomY = 1;
  float z = 0;               // raster position depth in [0, 1]
  bool invertTex = false;    // texture row 0 is the top row (glCopyPixels' source copy)
};

// Calls visit(px, py, i, j, prim) for each covered pixel, (px, py) in the Y-down pixel
// space of the per-pixel stage and inside the drawable region, (i, j) the texel it
// samples (texture row j), prim the set-up triangle that covers it.
using QuadPixelVisitor = std::function<void(int px, int py, int i, int j, const raster::RasterPrim& prim)>;
void rasteriseImageQuad(const ImageQuad& quad, const Framebuffer& fb, const FragmentState& fs,
                        const QuadPixelVisitor& visit);

// Colour image: texels as RGBA floats (texture row order), already through the
// reference's shader-side pixel transfer. texCoord feeds texturing (the current
// texture coordinate, as the reference's drawpixels shader reads it).
void drawColorImage(const ImageQuad& quad, const std::vector<float>& texels, const FragmentState& fs,
                    const Vec4& texCoord, Framebuffer& fb, bool specialised);
// Depth image: each fragment's depth is its texel (clamped), its colour `color`.
void drawDepthImage(const ImageQuad& quad, const std::vector<float>& depth, const FragmentState& fs, const Vec4& color,
                    Framebuffer& fb, bool specialised);
// Stencil image: replaces the stencil under the write mask, no other test or write.
void drawStencilImage(const ImageQuad& quad, const std::vector<uint32_t>& stencil, const FragmentState& fs,
                      uint32_t writeMask, Framebuffer& fb);

// The image as the reference's temporary texture holds it and its sampler returns
// it: colours (RGBA floats) quantised to the texture format the type selects
// (RGBA8, RGBA16, RGBA16_SNORM, ...; colour indices mapped through I_TO_* to RGBA8),
// depth values (floats, depth scale/bias applied, as written to gl_FragDepth), and
// stencil values (GL_MAP_STENCIL applied, shift/offset not: the reference drops them).
// False with *error for an invalid format/type.
bool colorTexelsFromImage(int width, int height, GLenum format, GLenum type, const void* data,
                          const PixelStoreModes& unpack, const PixelTransferState& transfer, std::vector<float>& texels,
                          GLenum* error);
bool depthTexelsFromImage(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                          const PixelTransferState& transfer, std::vector<float>& depth);
bool stencilTexelsFromImage(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                            const PixelTransferState& transfer, std::vector<uint32_t>& stencil);

// The reference's shader-side colour transfer for glDrawPixels/glCopyPixels on a
// width x height texel image: scale and bias (unfused), then GL_MAP_COLOR: red and
// green through its 256x256 RGBA8 map texture, blue and alpha as the reference's
// shader gets them (red and green of the image's own texel at (b, a)).
void shaderColorTransfer(const PixelTransferState& t, std::vector<float>& texels, int width, int height);

}  // namespace fgl::pix
