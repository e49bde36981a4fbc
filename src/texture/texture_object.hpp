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

inline constexpr int kMaxTextureSize = 8192;  // GL_MAX_TEXTURE_SIZE the reference reports
inline constexpr int kMaxLevels = 14;         // log2(kMaxTextureSize) + 1

// Which colour components an image has (the GL "base internal format"); the
// environment functions depend on it.
enum class BaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, RGB, RGBA };

// One mipmap level. `texels` holds width*height RGBA8 texels, row 0 first
// (GL's bottom row), border texels included when border == 1, with exactly the
// values the reference's sampler reads back for its storage format (a channel
// the base format lacks is filled the way the format fetch fills it: L -> (L,L,L,1),
// A -> (0,0,0,A), I -> (I,I,I,I), LA -> (L,L,L,A), RGB -> (r,g,b,1)). Formats with
// fewer than 8 bits per channel are stored already quantised and expanded back.
struct Image {
  int width = 0, height = 0;  // including the border; 0 = level not specified
  int border = 0;
  GLint internalFormat = 1;   // as given to glTexImage (what GL_TEXTURE_INTERNAL_FORMAT returns)
  BaseFormat base = BaseFormat::RGBA;
  // Component sizes the reference reports (GL_TEXTURE_RED_SIZE ...).
  uint8_t redBits = 0, greenBits = 0, blueBits = 0, alphaBits = 0, luminanceBits = 0, intensityBits = 0;
  std::vector<uint8_t> texels;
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

struct TexGen {
  GLenum mode = GL_EYE_LINEAR;
  std::array<float, 4> objectPlane{0, 0, 0, 0};
  // Stored as given times the inverse modelview at the time of the call.
  std::array<float, 4> eyePlane{0, 0, 0, 0};
  bool operator==(const TexGen&) const = default;
};

// The state of the one texture unit (GL_TEXTURE_BIT). The enables
// (GL_TEXTURE_1D/2D, GL_TEXTURE_GEN_S..Q) live in GLState::trackedCaps with the
// other enables, so glEnable, glIsEnabled and the enable attribute group keep
// one copy.
struct TextureUnitState {
  GLuint bound1D = 0, bound2D = 0;   // 0 = the default texture of that target
  GLenum envMode = GL_MODULATE;
  std::array<float, 4> envColor{0, 0, 0, 0};
  std::array<TexGen, 4> gen{};
  bool operator==(const TextureUnitState&) const = default;
};

// What the fragment stage needs: the texture that is enabled and complete
// (2D over 1D), or none. An enabled but incomplete texture samples as the
// reference's fallback (opaque black), which `complete == false` says.
struct ActiveTexture {
  const TextureObject* object = nullptr;
  GLenum target = 0;
  bool complete = false;
  int firstLevel = 0, lastLevel = 0;  // the levels the sampler may use (base..max clamped to the pyramid)
};

}  // namespace fgl::tex
