// The texture sampler as llvmpipe (Mesa 22.3.6, gallivm) runs it for the
// fixed-function fragment program: a SamplerView is prepared once per draw
// from the active texture (every decision llvmpipe's code generator takes from
// the static sampler/texture state is taken here), and the per-fragment code in
// texture/sampler_kernels.inc reads it.
//
// Paths (gallivm/lp_bld_sample_soa.c lp_build_sample_soa_code, ~line 3739):
// llvmpipe filters with 8-bit fixed-point weights (lp_bld_sample_aos.c) when the
// format fits 8-bit unorm and every wrap mode of the used dimensions is REPEAT or
// CLAMP_TO_EDGE (lp_is_simple_wrap_mode); otherwise (GL_CLAMP, CLAMP_TO_BORDER,
// MIRRORED_REPEAT, formats wider than 8 bits) it filters in float
// (lp_bld_sample_soa.c). GL_CLAMP stays PIPE_TEX_WRAP_CLAMP (llvmpipe has
// PIPE_CAP_GL_CLAMP, u_screen.c:50, so st/mesa does not lower it).
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>

#include "texture_object.hpp"  // (same folder: the differential test includes this header by path)

namespace fgl::tex {

enum class Wrap : uint8_t { Repeat, ClampToEdge, Clamp, ClampToBorder, MirroredRepeat };
enum class MipFilter : uint8_t { None, Nearest, Linear };

struct LevelView {
  int width = 1, height = 1;
  float widthF = 1, heightF = 1;
  float widthFixedF = 256, heightFixedF = 256;  // (float)(size << 8): the AoS linear path's scale
  const uint8_t* texels = nullptr;              // RGBA8, row 0 = t 0
  const uint16_t* raw = nullptr;                // stored integers (float path), null = use texels
};

struct SamplerView {
  // false: no usable texture; every fragment samples opaque black (the
  // reference's fallback texture, texobj.c _mesa_get_fallback_texture).
  bool valid = false;
  int dims = 2;  // 1 for GL_TEXTURE_1D (only s is used, as the ff program passes one coordinate)
  bool aos = true;  // llvmpipe's 8-bit fixed-point path, else the float path
  bool minLinear = false, magLinear = false;
  MipFilter mip = MipFilter::None;
  // A LOD is computed when min != mag or a mip filter is set (lp_build_sample_common).
  bool needLod = false;
  // lp_build_lod_selector's shortcut when nothing is applied after the log2
  // (no bias, no min/max LOD clamp): the integer LOD straight from rho's exponent.
  bool lodShortcut = true;
  bool minMaxLodEqual = false, applyMinLod = false, applyMaxLod = false, lodBiasNonZero = false;
  float minLod = 0, maxLod = 1000, lodBias = 0;
  Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
  bool potWidth = true, potHeight = true;  // of the level-0 size (lp_sampler_static_texture_state)
  bool borderS = false, borderT = false;   // lp_sampler_wrap_mode_uses_border_color per axis
  int firstLevel = 0, lastLevel = 0;
  std::array<float, 4> border{0, 0, 0, 0};     // clamped to [0,1], completed per base format
  std::array<uint8_t, 4> storageBits{8, 8, 8, 8};
  std::array<float, 4> rawScale{};             // (float)(1.0 / (2^bits - 1)) per channel
  std::array<LevelView, kMaxLevels> levels{};
};

// `unitLodBias` is the texture unit's GL_TEXTURE_LOD_BIAS (glTexEnv); the
// sampler adds it to the object's (st_convert_sampler), both quantised to 1/256.
SamplerView makeSamplerView(const ActiveTexture& active, float unitLodBias = 0.0f);

}  // namespace fgl::tex
