// Texture objects and the texturing state of GL 1.1 (one texture unit), shared
// by three stages: the texture commands (core/engine_texture.cpp) fill it, the
// vertex stage reads texgen, and the fragment stage samples the images
// (texture/sampler.hpp) and applies the environment.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace fgl::tex {

inline constexpr int kMaxTextureSize = 16384;  // GL_MAX_TEXTURE_SIZE llvmpipe reports (LP_MAX_TEXTURE_2D_LEVELS 15)
inline constexpr int kMaxLevels = 15;          // log2(kMaxTextureSize) + 1

// Which colour components an image has (the GL "base internal format"); the
// environment functions depend on it.
enum class BaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA };

// One mipmap level. `texels` holds width*height RGBA8 texels, row 0 first
// (GL's bottom row), with the values the reference's storage format holds,
// expanded to 8 bits the way its unpack to 8-bit unorm does (a channel the base
// format lacks is filled the way the format fetch fills it: L -> (L,L,L,1),
// A -> (0,0,0,A), I -> (I,I,I,I), LA -> (L,L,L,A), RGB -> (r,g,b,1)).
// The reference strips the border of every image it stores (teximage.c
// strip_texture_border: the border texels are dropped, the level is stored as
// width-2 x height-2 with border 0), so a stored image always has border 0;
// only proxy levels report a border.
// The storage format is not always 8 bits per channel (R3_G3_B2, RGBA4, RGB5_A1,
// RGB10_A2, the 12/16-bit formats, GL_RGBA + GL_UNSIGNED_SHORT ...): `raw` holds
// every texel's stored integer per channel (R,G,B,A after the base-format fill,
// at `storageBits` bits, a filled constant at its own bits) and `storageBits` the
// bits of each channel, so a sampler that reads the format as floats
// (raw / (2^bits - 1)) sees exactly what the reference's sampler sees.
struct Image {
  int width = 0, height = 0;  // 0 = level not specified
  int border = 0;
  GLint internalFormat = 1;   // as given to glTexImage (what GL_TEXTURE_INTERNAL_FORMAT returns)
  BaseFormat base = BaseFormat::RGBA;
  // Component sizes the reference reports (GL_TEXTURE_RED_SIZE ...).
  uint8_t redBits = 0, greenBits = 0, blueBits = 0, alphaBits = 0, luminanceBits = 0, intensityBits = 0;
  std::vector<uint8_t> texels;
  std::array<uint8_t, 4> storageBits{8, 8, 8, 8};  // bits of the stored R,G,B,A (L, I: all alike)
  std::vector<uint16_t> raw;                       // 4 per texel, see above
  bool packedStorage = false;                      // a packed storage format (decides conversions)
  bool rgba8Array = false;  // stored exactly as R8G8B8A8 (the reference packs it to 10-bit types from bytes)
  bool defined = false;  // glTexImage gave it a format (also a 0 x 0 image; what level queries report)
  bool wide() const { return storageBits[0] > 8 || storageBits[1] > 8 || storageBits[2] > 8 || storageBits[3] > 8; }
  bool specified() const { return width > 0; }
  const uint8_t* texel(int x, int y) const {
    return texels.data() + 4 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
  }
};

struct SamplerParams {
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
  std::array<float, 4> borderColor{0, 0, 0, 0};
  float minLod = -1000.0f, maxLod = 1000.0f;
  int baseLevel = 0, maxLevel = 1000;
  float priority = 1.0f;
  // Accepted and queryable as the reference accepts them (GL 1.4 / extensions
  // it exposes in a compatibility context); not used by fixed-function sampling
  // except lodBias (the sampler adds it) and generateMipmap (not modelled yet).
  float lodBias = 0.0f;
  float maxAnisotropy = 1.0f;
  GLenum compareMode = GL_NONE, compareFunc = GL_LEQUAL, depthMode = GL_LUMINANCE;
  std::array<GLenum, 4> swizzle{GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
  bool generateMipmap = false;
  bool operator==(const SamplerParams&) const = default;
};

struct TextureObject {
  GLuint name = 0;
  GLenum target = 0;  // GL_TEXTURE_1D or GL_TEXTURE_2D once first bound; 0 before
  SamplerParams params;
  std::array<Image, kMaxLevels> levels{};
  // Bumped on every change of images or parameters (derived state and the
  // sampler's caches compare it).
  uint64_t version = 0;
};

enum Coord : int { kS = 0, kT = 1, kR = 2, kQ = 3 };

// Modes: GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP (S, T only), and the
// reference also accepts GL_REFLECTION_MAP / GL_NORMAL_MAP (not for Q).
struct TexGen {
  GLenum mode = GL_EYE_LINEAR;
  std::array<float, 4> objectPlane{0, 0, 0, 0};  // S: (1,0,0,0), T: (0,1,0,0) (see TextureUnitState)
  // Stored as given times the inverse modelview at the time of the call:
  // e'[i] = ((p0*inv[4i] + p1*inv[4i+1]) + p2*inv[4i+2]) + p3*inv[4i+3], float.
  std::array<float, 4> eyePlane{0, 0, 0, 0};
  bool operator==(const TexGen&) const = default;
};

// The state of the one texture unit (GL_TEXTURE_BIT). The enables
// (GL_TEXTURE_1D/2D, GL_TEXTURE_GEN_S..Q) live in GLState::trackedCaps with the
// other enables, so glEnable, glIsEnabled and the enable attribute group keep
// one copy.
// GL_COMBINE state (GL 1.3 / ARB_texture_env_combine with the NV combine4 and
// ATI combine3 additions the reference exposes): kept and queryable.
struct CombineState {
  GLenum modeRGB = GL_MODULATE, modeAlpha = GL_MODULATE;
  std::array<GLenum, 4> sourceRGB{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT};
  std::array<GLenum, 4> sourceAlpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT};
  std::array<GLenum, 4> operandRGB{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA};
  std::array<GLenum, 4> operandAlpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  int scaleShiftRGB = 0, scaleShiftAlpha = 0;
  bool operator==(const CombineState&) const = default;
};

struct TextureUnitState {
  GLuint bound1D = 0, bound2D = 0;   // 0 = the default texture of that target
  GLenum envMode = GL_MODULATE;
  std::array<float, 4> envColor{0, 0, 0, 0};           // clamped to [0,1] (what the env uses)
  std::array<float, 4> envColorUnclamped{0, 0, 0, 0};  // as given
  std::array<TexGen, 4> gen = defaultTexGen();
  CombineState combine;
  float lodBias = 0.0f;       // glTexEnv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS)
  bool coordReplace = false;  // glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE) (point attribute group)
  bool operator==(const TextureUnitState&) const = default;

  static std::array<TexGen, 4> defaultTexGen() {
    std::array<TexGen, 4> g{};
    g[kS].objectPlane = g[kS].eyePlane = {1, 0, 0, 0};
    g[kT].objectPlane = g[kT].eyePlane = {0, 1, 0, 0};
    return g;
  }
};

// What the fragment stage needs: the texture that is enabled and complete, or
// none. As in the reference's fixed-function path (texstate.c
// update_ff_texture_state), the enabled targets are tried from 2D down to 1D
// and the first complete one is used; when no enabled target is complete the
// unit is disabled (no texturing at all, not a black texture): then
// `object == nullptr`. When `object` is set, `complete` is true.
struct ActiveTexture {
  const TextureObject* object = nullptr;
  GLenum target = 0;
  bool complete = false;
  int firstLevel = 0, lastLevel = 0;  // the levels the sampler may use (base..max clamped to the pyramid)
};

// The texture environment as the fragment stage applies it.
struct TexEnvParams {
  GLenum mode = GL_MODULATE;
  BaseFormat base = BaseFormat::RGBA;
  std::array<float, 4> color{0, 0, 0, 0};
};

struct SamplerView;  // texture/sampler.hpp

}  // namespace fgl::tex
