// SamplerView: the static decisions llvmpipe's sampler code generator takes,
// made once per draw. Citations are Mesa 22.3.6 paths.
#include "sampler.hpp"

#include <algorithm>
#include <cmath>

namespace fgl::tex {
namespace {

Wrap toWrap(GLenum wrap) {
  switch (wrap) {
    case GL_CLAMP: return Wrap::Clamp;
    case GL_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
    case 0x812D: return Wrap::ClampToBorder;   // GL_CLAMP_TO_BORDER
    case 0x8370: return Wrap::MirroredRepeat;  // GL_MIRRORED_REPEAT
    default: return Wrap::Repeat;
  }
}

bool simpleWrap(Wrap w) { return w == Wrap::Repeat || w == Wrap::ClampToEdge; }

// lp_sampler_wrap_mode_uses_border_color (lp_bld_sample.c): GL_CLAMP reaches
// the border only when one of the filters is LINEAR.
bool usesBorder(Wrap w, bool minLinear, bool magLinear) {
  if (w == Wrap::ClampToBorder) return true;
  if (w == Wrap::Clamp) return minLinear || magLinear;
  return false;
}

bool isPowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

// util_quantize_lod_bias (util/u_math.h): clamp to [-16, 16], round to 1/256.
float quantizeLodBias(float bias) {
  bias = std::clamp(bias, -16.0f, 16.0f);
  return std::round(bias * 256.0f) / 256.0f;
}

// The border colour as llvmpipe's float path selects it: st_translate_color
// (st_format.c) completes it per base format, the format's swizzle keeps its
// constant channels (RGB is stored as R8G8B8X8, L8 / A8 have constant channels),
// and lp_build_clamp_border_color clamps to [0,1] for unorm formats (it is not
// quantised to the texel format). Every combination gives this table.
std::array<float, 4> effectiveBorder(std::array<float, 4> c, BaseFormat base) {
  for (float& v : c) v = (v > 0.0f) ? ((v < 1.0f) ? v : 1.0f) : 0.0f;
  switch (base) {
    case BaseFormat::Alpha: return {0, 0, 0, c[3]};
    case BaseFormat::Luminance: return {c[0], c[0], c[0], 1};
    case BaseFormat::LuminanceAlpha: return {c[0], c[0], c[0], c[3]};
    case BaseFormat::Intensity: return {c[0], c[0], c[0], c[0]};
    case BaseFormat::RGB: return {c[0], c[1], c[2], 1};
    case BaseFormat::RGBA: break;
  }
  return c;
}

}  // namespace

SamplerView makeSamplerView(const ActiveTexture& active, float unitLodBias) {
  SamplerView v;
  const TextureObject* obj = active.object;
  if (obj == nullptr || !active.complete) return v;
  const int first = std::clamp(active.firstLevel, 0, kMaxLevels - 1);
  const int last = std::clamp(active.lastLevel, first, kMaxLevels - 1);
  const Image& base = obj->levels[static_cast<size_t>(first)];
  if (!base.specified()) return v;
  for (int l = first; l <= last; ++l)
    if (!obj->levels[static_cast<size_t>(l)].specified() ||
        obj->levels[static_cast<size_t>(l)].texels.size() <
            4 * static_cast<size_t>(obj->levels[static_cast<size_t>(l)].width) *
                static_cast<size_t>(obj->levels[static_cast<size_t>(l)].height))
      return v;
  v.valid = true;

  const SamplerParams& p = obj->params;
  v.dims = (active.target == GL_TEXTURE_1D) ? 1 : 2;
  v.firstLevel = first;
  v.lastLevel = last;
  v.minLinear = p.minFilter == GL_LINEAR || p.minFilter == GL_LINEAR_MIPMAP_NEAREST ||
                p.minFilter == GL_LINEAR_MIPMAP_LINEAR;
  v.magLinear = p.magFilter == GL_LINEAR;
  MipFilter mip = MipFilter::None;
  if (p.minFilter == GL_NEAREST_MIPMAP_NEAREST || p.minFilter == GL_LINEAR_MIPMAP_NEAREST) mip = MipFilter::Nearest;
  if (p.minFilter == GL_NEAREST_MIPMAP_LINEAR || p.minFilter == GL_LINEAR_MIPMAP_LINEAR) mip = MipFilter::Linear;

  // Sampler state as st/mesa hands it over (samplerobj.c: min_lod = MAX2(param, 0),
  // max_lod as given, biases quantised) and lp_sampler_static_sampler_state's flags.
  v.minLod = std::max(p.minLod, 0.0f);
  v.maxLod = p.maxLod;
  v.lodBias = quantizeLodBias(p.lodBias) + quantizeLodBias(unitLodBias);
  v.lodBiasNonZero = v.lodBias != 0.0f;
  if (mip != MipFilter::None || v.minLinear != v.magLinear) {
    if (v.minLod == v.maxLod) {
      v.minMaxLodEqual = true;
    } else {
      v.applyMinLod = v.minLod > 0.0f;
      v.applyMaxLod = v.maxLod < 15.0f;  // PIPE_MAX_TEXTURE_LEVELS - 1
    }
  }
  // lp_build_sample_soa_code: a view of one level with max_lod > 0 samples
  // without a mip filter (level_zero_only = !view.last_level).
  if (last == 0 && v.maxLod > 0.0f) mip = MipFilter::None;
  v.mip = mip;
  v.needLod = v.minLinear != v.magLinear || mip != MipFilter::None;
  v.lodShortcut = !v.lodBiasNonZero && !v.applyMinLod && !v.applyMaxLod && !v.minMaxLodEqual;

  v.wrapS = toWrap(p.wrapS);
  v.wrapT = toWrap(p.wrapT);
  v.borderS = usesBorder(v.wrapS, v.minLinear, v.magLinear);
  v.borderT = v.dims > 1 && usesBorder(v.wrapT, v.minLinear, v.magLinear);
  // The resource's level-0 size decides the power-of-two code paths.
  v.potWidth = isPowerOfTwo(base.width << first);
  v.potHeight = isPowerOfTwo(base.height << first);

  v.storageBits = base.storageBits;
  bool fits8 = true;
  for (size_t c = 0; c < 4; ++c) {
    const int bits = std::clamp(static_cast<int>(base.storageBits[c]), 1, 16);
    fits8 = fits8 && bits <= 8;
    v.rawScale[c] = static_cast<float>(1.0 / static_cast<double>((1u << bits) - 1u));
  }
  v.aos = fits8 && simpleWrap(v.wrapS) && (v.dims < 2 || simpleWrap(v.wrapT));
  v.border = effectiveBorder(p.borderColor, base.base);

  for (int l = first; l <= last; ++l) {
    const Image& img = obj->levels[static_cast<size_t>(l)];
    LevelView& lv = v.levels[static_cast<size_t>(l)];
    lv.width = img.width;
    lv.height = (v.dims == 1) ? 1 : img.height;
    lv.widthF = static_cast<float>(lv.width);
    lv.heightF = static_cast<float>(lv.height);
    lv.widthFixedF = static_cast<float>(lv.width << 8);
    lv.heightFixedF = static_cast<float>(lv.height << 8);
    lv.texels = img.texels.data();
    lv.raw = (img.raw.size() >= 4 * static_cast<size_t>(img.width) * static_cast<size_t>(img.height)) ? img.raw.data()
                                                                                                      : nullptr;
  }
  return v;
}

}  // namespace fgl::tex
