// Texture objects, parameters, environment and texgen (GL 1.1, one unit), with
// the reference's validation (Mesa texobj.c, texparam.c, texenv.c, texgen.c).
// The second half: images (glTexImage, glTexSubImage, glCopyTex*, glGetTexImage,
// glGetTexLevelParameter); their storage formats are in texture/texture_image.cpp.
//
// Reference behaviours kept here:
//  * a setter whose value equals the current one returns before validating it
//    (glTexParameteri(GL_TEXTURE_MIN_FILTER, current) is never an error), and
//    only a real change marks the texture group for glPopAttrib;
//  * glTexParameterf rounds enum/int values, glTexParameterfv truncates them;
//  * the border colour is kept unclamped (ARB_texture_float) and read back clamped;
//  * glTexGen's eye plane is multiplied by the modelview inverse of the moment.
#include <algorithm>
#include <climits>
#include <cmath>

#include "core/engine.hpp"
#include "pixels/pixel_transfer.hpp"
#include "texture/texture_image.hpp"

namespace fgl {
namespace {

// Mesa's FLOAT_TO_INT and INT_TO_FLOAT (macros.h).
GLint floatToInt(float x) { return static_cast<GLint>(2147483647.0 * static_cast<double>(x)); }
float intToFloat(GLint i) { return static_cast<float>((2.0f * static_cast<float>(i) + 1.0f) * (1.0f / 4294967294.0)); }
// texparam.c LCLAMPF: lroundf within the int range.
GLint clampRound(float a) {
  if (!(a > static_cast<float>(INT_MIN))) return INT_MIN;
  if (a >= static_cast<float>(INT_MAX)) return INT_MAX;
  return static_cast<GLint>(std::lround(a));
}
// glTexParameterf's conversion of an enum or integer passed as a float.
GLint roundParam(float p) {
  if (p > 0) return p > static_cast<float>(INT_MAX) ? INT_MAX : static_cast<GLint>(static_cast<double>(p) + 0.5);
  return p < static_cast<float>(INT_MIN) ? INT_MIN : static_cast<GLint>(static_cast<double>(p) - 0.5);
}
GLint truncParam(float p) {
  if (!(p > -2147483649.0f && p < 2147483648.0f)) return INT_MIN;
  return static_cast<GLint>(p);
}

bool isMipmapFilter(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }

bool validWrap(GLint w) {
  switch (w) {
    case GL_CLAMP: case GL_CLAMP_TO_EDGE: case GL_CLAMP_TO_BORDER: case GL_REPEAT: case GL_MIRRORED_REPEAT:
    case 0x8742 /*GL_MIRROR_CLAMP_EXT*/: case 0x8743 /*GL_MIRROR_CLAMP_TO_EDGE*/: case 0x8912 /*MIRROR_CLAMP_TO_BORDER*/:
      return true;
    default: return false;
  }
}

bool validSwizzle(GLint s) {
  return s == GL_RED || s == GL_GREEN || s == GL_BLUE || s == GL_ALPHA || s == GL_ZERO || s == GL_ONE;
}

constexpr GLenum kTextureSwizzleR = 0x8E42, kTextureSwizzleA = 0x8E45, kTextureSwizzleRGBA = 0x8E46;
constexpr GLenum kMaxAnisotropy = 0x84FE;
constexpr float kMaxAnisotropyLimit = 16.0f;  // llvmpipe's PIPE_CAPF_MAX_TEXTURE_ANISOTROPY
constexpr GLenum kTextureFilterControl = 0x8500, kTextureLodBiasEnv = 0x8501;
constexpr GLenum kPointSprite = 0x8861, kCoordReplace = 0x8862;
constexpr GLenum kImmutableFormat = 0x912F, kImmutableLevels = 0x82DF;

}  // namespace

// ---------------------------------------------------------------- objects

void Engine::textureChanged(tex::TextureObject& obj) {
  ++obj.version;
  markDirty();
}

void Engine::genTextures(GLsizei n, GLuint* names) {
  if (rejectInsideBeginEnd()) return;
  if (n < 0) return recordError(GL_INVALID_VALUE);
  if (!names || n == 0) return;
  const GLuint first = textures_.reserveBlock(n);
  for (GLsizei i = 0; i < n; ++i) names[i] = first + static_cast<GLuint>(i);
}

void Engine::deleteTextures(GLsizei n, const GLuint* names) {
  if (rejectInsideBeginEnd()) return;
  if (n < 0) return recordError(GL_INVALID_VALUE);
  flushVertices();
  if (!names) return;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (name == 0 || !textures_.find(name)) continue;
    // Deleting a bound texture binds the default one in its place.
    if (st_.texture.bound1D == name) st_.texture.bound1D = 0;
    if (st_.texture.bound2D == name) st_.texture.bound2D = 0;
    touchAttribGroups(GL_TEXTURE_BIT);
    textures_.erase(name);
    markDirty();
  }
}

void Engine::bindTexture(GLenum target, GLuint name) {
  FGL_COMPILED(bindTexture(target, name));
  if (rejectInsideBeginEnd()) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return recordError(GL_INVALID_ENUM);
  if (name != 0) {
    tex::TextureObject* obj = textures_.find(name);
    if (obj && obj->target != 0 && obj->target != target) return recordError(GL_INVALID_OPERATION);
    if (!obj) obj = textures_.insert(name);
    obj->target = target;
  }
  GLuint& binding = target == GL_TEXTURE_1D ? st_.texture.bound1D : st_.texture.bound2D;
  if (binding == name) return;  // already bound: the reference returns before flushing
  beforeStateChange();
  touchAttribGroups(GL_TEXTURE_BIT);
  binding = name;
  textureUnitUsed_ = true;
}

GLboolean Engine::isTexture(GLuint name) {
  if (rejectInsideBeginEnd() || name == 0) return GL_FALSE;
  const tex::TextureObject* obj = textures_.find(name);
  return obj && obj->target != 0 ? GL_TRUE : GL_FALSE;
}

void Engine::prioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities) {
  if (compile_.active && n >= 0 && names && priorities) {
    const std::vector<GLuint> nameCopy(names, names + n);
    const std::vector<GLclampf> prioCopy(priorities, priorities + n);
    if (!recordCompiled([n, nameCopy, prioCopy](Engine& e) { e.prioritizeTextures(n, nameCopy.data(), prioCopy.data()); }))
      return;
  }
  if (rejectInsideBeginEnd()) return;
  if (n < 0) return recordError(GL_INVALID_VALUE);
  if (!priorities) return;
  beforeStateChange();
  touchAttribGroups(GL_TEXTURE_BIT);
  if (!names) return;
  for (GLsizei i = 0; i < n; ++i) {
    if (names[i] == 0) continue;
    if (tex::TextureObject* obj = textures_.find(names[i])) {
      obj->params.priority = std::clamp(priorities[i], 0.0f, 1.0f);
      textureChanged(*obj);
    }
  }
}

GLboolean Engine::areTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences) {
  if (rejectInsideBeginEnd()) return GL_FALSE;
  if (n < 0) {
    recordError(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (!names || !residences) return GL_FALSE;
  for (GLsizei i = 0; i < n; ++i)
    if (names[i] == 0 || !textures_.find(names[i])) {
      recordError(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  return GL_TRUE;  // every texture is resident; `residences` is left as it was
}

tex::TextureObject* Engine::texObjectForTarget(GLenum target) {
  if (target == GL_TEXTURE_1D) return &textures_.bound(GL_TEXTURE_1D, st_.texture.bound1D);
  if (target == GL_TEXTURE_2D) return &textures_.bound(GL_TEXTURE_2D, st_.texture.bound2D);
  recordError(GL_INVALID_ENUM);
  return nullptr;
}

// ---------------------------------------------------------------- parameters

void Engine::texParameter(GLenum target, GLenum pname, ParamCall call, const float* f, const GLint* i) {
  if (compile_.active) {
    std::array<float, 4> fc{};
    std::array<GLint, 4> ic{};
    const int count = (call == ParamCall::Fv || call == ParamCall::Iv) ? 4 : 1;
    const bool vector4 = pname == GL_TEXTURE_BORDER_COLOR || pname == kTextureSwizzleRGBA;
    for (int k = 0; k < (vector4 ? count : 1); ++k) {
      if (f) fc[static_cast<size_t>(k)] = f[k];
      if (i) ic[static_cast<size_t>(k)] = i[k];
    }
    const bool hasF = f != nullptr, hasI = i != nullptr;
    if (!recordCompiled([=](Engine& e) { e.texParameter(target, pname, call, hasF ? fc.data() : nullptr, hasI ? ic.data() : nullptr); }))
      return;
  }
  if (rejectInsideBeginEnd()) return;
  tex::TextureObject* obj = texObjectForTarget(target);
  if (!obj || (!f && !i)) return;
  tex::SamplerParams& p = obj->params;
  const bool floatCall = call == ParamCall::F || call == ParamCall::Fv;
  // The value as the integer the reference's set_tex_parameteri sees.
  const GLint iv = floatCall ? (call == ParamCall::F ? roundParam(f[0]) : truncParam(f[0])) : i[0];
  // The value as the float set_tex_parameterf sees.
  const float fv = floatCall ? f[0] : static_cast<float>(i[0]);
  auto changed = [&] {
    beforeStateChange();
    touchAttribGroups(GL_TEXTURE_BIT);
    textureChanged(*obj);
  };
  auto setEnum = [&](GLenum& field, bool valid) {
    if (static_cast<GLint>(field) == iv) return;
    if (!valid) return recordError(GL_INVALID_ENUM);
    changed();
    field = static_cast<GLenum>(iv);
  };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return setEnum(p.minFilter, iv == GL_NEAREST || iv == GL_LINEAR || iv == GL_NEAREST_MIPMAP_NEAREST ||
                                      iv == GL_LINEAR_MIPMAP_NEAREST || iv == GL_NEAREST_MIPMAP_LINEAR ||
                                      iv == GL_LINEAR_MIPMAP_LINEAR);
    case GL_TEXTURE_MAG_FILTER: return setEnum(p.magFilter, iv == GL_NEAREST || iv == GL_LINEAR);
    case GL_TEXTURE_WRAP_S: return setEnum(p.wrapS, validWrap(iv));
    case GL_TEXTURE_WRAP_T: return setEnum(p.wrapT, validWrap(iv));
    case GL_TEXTURE_WRAP_R: return setEnum(p.wrapR, validWrap(iv));
    case GL_TEXTURE_COMPARE_MODE:
      return setEnum(p.compareMode, iv == GL_NONE || iv == GL_COMPARE_R_TO_TEXTURE);
    case GL_TEXTURE_COMPARE_FUNC:
      return setEnum(p.compareFunc, iv >= static_cast<GLint>(GL_NEVER) && iv <= static_cast<GLint>(GL_ALWAYS));
    case GL_DEPTH_TEXTURE_MODE:
      return setEnum(p.depthMode, iv == GL_LUMINANCE || iv == GL_INTENSITY || iv == GL_ALPHA || iv == GL_RED);
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL: {
      int& level = pname == GL_TEXTURE_BASE_LEVEL ? p.baseLevel : p.maxLevel;
      if (level == iv) return;
      if (iv < 0) return recordError(GL_INVALID_VALUE);
      changed();
      level = iv;
      return;
    }
    case GL_GENERATE_MIPMAP:
      if (p.generateMipmap == (iv != 0)) return;
      p.generateMipmap = iv != 0;  // the reference does not flush (nor mark the group) here
      textureChanged(*obj);
      return;
    case kTextureSwizzleR: case kTextureSwizzleR + 1: case kTextureSwizzleR + 2: case kTextureSwizzleA:
      if (!validSwizzle(iv)) return recordError(GL_INVALID_ENUM);
      changed();
      p.swizzle[pname - kTextureSwizzleR] = static_cast<GLenum>(iv);
      return;
    case kTextureSwizzleRGBA:
      if (call == ParamCall::F || call == ParamCall::I) return recordError(GL_INVALID_ENUM);  // not a scalar
      changed();
      for (size_t c = 0; c < 4; ++c) {
        const GLint s = floatCall ? truncParam(f[c]) : i[c];
        if (!validSwizzle(s)) return recordError(GL_INVALID_ENUM);
        p.swizzle[c] = static_cast<GLenum>(s);
      }
      return;
    case GL_TEXTURE_MIN_LOD:
    case GL_TEXTURE_MAX_LOD: {
      float& lod = pname == GL_TEXTURE_MIN_LOD ? p.minLod : p.maxLod;
      if (lod == fv) return;
      changed();
      lod = fv;
      return;
    }
    case GL_TEXTURE_PRIORITY:
      changed();
      p.priority = std::clamp(fv, 0.0f, 1.0f);
      return;
    case kMaxAnisotropy:
      if (p.maxAnisotropy == fv) return;
      if (fv < 1.0f) return recordError(GL_INVALID_VALUE);
      changed();
      p.maxAnisotropy = std::min(fv, kMaxAnisotropyLimit);
      return;
    case GL_TEXTURE_LOD_BIAS:
      if (p.lodBias == fv) return;
      changed();
      p.lodBias = fv;
      return;
    case GL_TEXTURE_BORDER_COLOR:
      if (call == ParamCall::F || call == ParamCall::I) return recordError(GL_INVALID_ENUM);  // not a scalar
      changed();
      for (size_t c = 0; c < 4; ++c) p.borderColor[c] = floatCall ? f[c] : intToFloat(i[c]);
      return;
    default: return recordError(GL_INVALID_ENUM);
  }
}

void Engine::getTexParameter(GLenum target, GLenum pname, float* f, GLint* i) {
  if (rejectInsideBeginEnd()) return;
  tex::TextureObject* obj = texObjectForTarget(target);
  if (!obj || (!f && !i)) return;
  const tex::SamplerParams& p = obj->params;
  auto putEnum = [&](GLenum v) { f ? void(*f = static_cast<float>(v)) : void(*i = static_cast<GLint>(v)); };
  auto putInt = [&](int v) { f ? void(*f = static_cast<float>(v)) : void(*i = v); };
  auto putFloat = [&](float v) { f ? void(*f = v) : void(*i = clampRound(v)); };
  switch (pname) {
    case GL_TEXTURE_MAG_FILTER: return putEnum(p.magFilter);
    case GL_TEXTURE_MIN_FILTER: return putEnum(p.minFilter);
    case GL_TEXTURE_WRAP_S: return putEnum(p.wrapS);
    case GL_TEXTURE_WRAP_T: return putEnum(p.wrapT);
    case GL_TEXTURE_WRAP_R: return putEnum(p.wrapR);
    case GL_TEXTURE_BORDER_COLOR:
      for (size_t c = 0; c < 4; ++c) {
        const float v = std::clamp(p.borderColor[c], 0.0f, 1.0f);  // clamped for a fixed-point framebuffer
        if (f) f[c] = v;
        else i[c] = floatToInt(v);
      }
      return;
    case GL_TEXTURE_RESIDENT: return putInt(1);
    case GL_TEXTURE_PRIORITY:
      if (f) *f = p.priority;
      else *i = floatToInt(p.priority);
      return;
    case GL_TEXTURE_MIN_LOD: return putFloat(p.minLod);
    case GL_TEXTURE_MAX_LOD: return putFloat(p.maxLod);
    case GL_TEXTURE_BASE_LEVEL: return putInt(p.baseLevel);
    case GL_TEXTURE_MAX_LEVEL: return putInt(p.maxLevel);
    case kMaxAnisotropy: return putFloat(p.maxAnisotropy);
    case GL_GENERATE_MIPMAP: return putInt(p.generateMipmap ? 1 : 0);
    case GL_TEXTURE_COMPARE_MODE: return putEnum(p.compareMode);
    case GL_TEXTURE_COMPARE_FUNC: return putEnum(p.compareFunc);
    case GL_DEPTH_TEXTURE_MODE: return putEnum(p.depthMode);
    case GL_TEXTURE_LOD_BIAS: return putFloat(p.lodBias);
    case kTextureSwizzleR: case kTextureSwizzleR + 1: case kTextureSwizzleR + 2: case kTextureSwizzleA:
      return putEnum(p.swizzle[pname - kTextureSwizzleR]);
    case kTextureSwizzleRGBA:
      for (size_t c = 0; c < 4; ++c) {
        if (f) f[c] = static_cast<float>(p.swizzle[c]);
        else i[c] = static_cast<GLint>(p.swizzle[c]);
      }
      return;
    case kImmutableFormat: case kImmutableLevels: return putInt(0);
    default: return recordError(GL_INVALID_ENUM);
  }
}

// ---------------------------------------------------------------- environment

void Engine::texEnv(GLenum target, GLenum pname, const float* params) {
  if (compile_.active && params) {
    const std::array<float, 4> copy{params[0], params[1], params[2], params[3]};
    if (!recordCompiled([target, pname, copy](Engine& e) { e.texEnv(target, pname, copy.data()); })) return;
  }
  if (rejectInsideBeginEnd() || !params) return;
  tex::TextureUnitState& u = st_.texture;
  tex::CombineState& cb = u.combine;
  const GLint ip = truncParam(params[0]);
  const GLenum e = static_cast<GLenum>(ip);
  auto change = [&](GLbitfield group = GL_TEXTURE_BIT) {
    beforeStateChange();
    touchAttribGroups(group);
  };
  if (target == kTextureFilterControl) {
    if (pname != kTextureLodBiasEnv) return recordError(GL_INVALID_ENUM);
    if (u.lodBias == params[0]) return;
    change();
    u.lodBias = params[0];
    return;
  }
  if (target == kPointSprite) {
    if (pname != kCoordReplace) return recordError(GL_INVALID_ENUM);
    if (ip != GL_TRUE && ip != GL_FALSE) return recordError(GL_INVALID_VALUE);
    if (u.coordReplace == (ip == GL_TRUE)) return;
    change(GL_POINT_BIT);
    u.coordReplace = ip == GL_TRUE;
    return;
  }
  if (target != GL_TEXTURE_ENV) return recordError(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      GLenum mode = e;
      if (u.envMode == mode) return;
      if (mode == 0x8062 /*GL_REPLACE_EXT*/) mode = GL_REPLACE;
      if (mode != GL_MODULATE && mode != GL_BLEND && mode != GL_DECAL && mode != GL_REPLACE && mode != GL_ADD &&
          mode != GL_COMBINE && mode != 0x8503 /*GL_COMBINE4_NV*/)
        return recordError(GL_INVALID_ENUM);
      change();
      u.envMode = mode;
      return;
    }
    case GL_TEXTURE_ENV_COLOR: {
      const std::array<float, 4> c{params[0], params[1], params[2], params[3]};
      if (c == u.envColorUnclamped) return;
      change();
      u.envColorUnclamped = c;
      for (size_t k = 0; k < 4; ++k) u.envColor[k] = std::clamp(c[k], 0.0f, 1.0f);
      return;
    }
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      bool legal = e == GL_REPLACE || e == GL_MODULATE || e == GL_ADD || e == GL_ADD_SIGNED ||
                   e == GL_INTERPOLATE || e == GL_SUBTRACT || e == 0x8744 || e == 0x8745 || e == 0x8746;  // ATI combine3
      if (e == GL_DOT3_RGB || e == GL_DOT3_RGBA || e == 0x8740 || e == 0x8741) legal = pname == GL_COMBINE_RGB;
      if (!legal) return recordError(GL_INVALID_ENUM);
      GLenum& mode = pname == GL_COMBINE_RGB ? cb.modeRGB : cb.modeAlpha;
      if (mode == e) return;
      change();
      mode = e;
      return;
    }
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: case 0x8583 /*SOURCE3_RGB_NV*/:
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA: case 0x858B /*SOURCE3_ALPHA_NV*/: {
      const bool alpha = pname >= GL_SRC0_ALPHA;
      const size_t term = pname - (alpha ? GL_SRC0_ALPHA : GL_SRC0_RGB);
      const bool legal = e == GL_TEXTURE || e == GL_CONSTANT || e == GL_PRIMARY_COLOR || e == GL_PREVIOUS ||
                         (e >= GL_TEXTURE0 && e < GL_TEXTURE0 + 8) || e == GL_ZERO || e == GL_ONE;
      if (!legal) return recordError(GL_INVALID_ENUM);
      change();
      (alpha ? cb.sourceAlpha : cb.sourceRGB)[term] = e;
      return;
    }
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: case 0x8593 /*OPERAND3_RGB_NV*/:
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: case 0x859B /*OPERAND3_ALPHA_NV*/: {
      const bool alpha = pname >= GL_OPERAND0_ALPHA;
      const size_t term = pname - (alpha ? GL_OPERAND0_ALPHA : GL_OPERAND0_RGB);
      bool legal = e == GL_SRC_ALPHA || e == GL_ONE_MINUS_SRC_ALPHA;
      if (e == GL_SRC_COLOR || e == GL_ONE_MINUS_SRC_COLOR) legal = !alpha;
      if (!legal) return recordError(GL_INVALID_ENUM);
      change();
      (alpha ? cb.operandAlpha : cb.operandRGB)[term] = e;
      return;
    }
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE: {
      const float s = params[0];
      const int shift = s == 1.0f ? 0 : s == 2.0f ? 1 : s == 4.0f ? 2 : -1;
      if (shift < 0) return recordError(GL_INVALID_VALUE);
      int& field = pname == GL_RGB_SCALE ? cb.scaleShiftRGB : cb.scaleShiftAlpha;
      if (field == shift) return;
      change();
      field = shift;
      return;
    }
    default: return recordError(GL_INVALID_ENUM);
  }
}

void Engine::getTexEnv(GLenum target, GLenum pname, float* f, GLint* i) {
  if (rejectInsideBeginEnd() || (!f && !i)) return;
  const tex::TextureUnitState& u = st_.texture;
  const tex::CombineState& cb = u.combine;
  auto put = [&](GLint v) { f ? void(*f = static_cast<float>(v)) : void(*i = v); };
  if (target == kTextureFilterControl) {
    if (pname != kTextureLodBiasEnv) return recordError(GL_INVALID_ENUM);
    if (f) *f = u.lodBias;
    else *i = static_cast<GLint>(u.lodBias);
    return;
  }
  if (target == kPointSprite) {
    if (pname != kCoordReplace) return recordError(GL_INVALID_ENUM);
    return put(u.coordReplace ? GL_TRUE : GL_FALSE);
  }
  if (target != GL_TEXTURE_ENV) return recordError(GL_INVALID_ENUM);
  switch (pname) {
    case GL_TEXTURE_ENV_COLOR:
      for (size_t c = 0; c < 4; ++c) {
        if (f) f[c] = u.envColor[c];  // clamped for a fixed-point framebuffer
        else i[c] = floatToInt(u.envColor[c]);
      }
      return;
    case GL_TEXTURE_ENV_MODE: return put(static_cast<GLint>(u.envMode));
    case GL_COMBINE_RGB: return put(static_cast<GLint>(cb.modeRGB));
    case GL_COMBINE_ALPHA: return put(static_cast<GLint>(cb.modeAlpha));
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: case 0x8583:
      return put(static_cast<GLint>(cb.sourceRGB[pname - GL_SRC0_RGB]));
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA: case 0x858B:
      return put(static_cast<GLint>(cb.sourceAlpha[pname - GL_SRC0_ALPHA]));
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB: case 0x8593:
      return put(static_cast<GLint>(cb.operandRGB[pname - GL_OPERAND0_RGB]));
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: case 0x859B:
      return put(static_cast<GLint>(cb.operandAlpha[pname - GL_OPERAND0_ALPHA]));
    case GL_RGB_SCALE: return put(1 << cb.scaleShiftRGB);
    case GL_ALPHA_SCALE: return put(1 << cb.scaleShiftAlpha);
    default: return recordError(GL_INVALID_ENUM);
  }
}

// ---------------------------------------------------------------- texgen

void Engine::texGen(GLenum coord, GLenum pname, const float* params) {
  if (compile_.active && params) {
    const std::array<float, 4> copy{params[0], params[1], params[2], params[3]};
    if (!recordCompiled([coord, pname, copy](Engine& e) { e.texGen(coord, pname, copy.data()); })) return;
  }
  if (rejectInsideBeginEnd() || !params) return;
  if (coord < GL_S || coord > GL_Q) return recordError(GL_INVALID_ENUM);
  const size_t c = coord - GL_S;
  tex::TexGen& g = st_.texture.gen[c];
  auto change = [&] {
    beforeStateChange();
    touchAttribGroups(GL_TEXTURE_BIT);
  };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = static_cast<GLenum>(truncParam(params[0]));
      if (g.mode == mode) return;
      bool legal = mode == GL_OBJECT_LINEAR || mode == GL_EYE_LINEAR;
      if (mode == GL_SPHERE_MAP) legal = coord == GL_S || coord == GL_T;
      if (mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP) legal = coord != GL_Q;
      if (!legal) return recordError(GL_INVALID_ENUM);
      change();
      g.mode = mode;
      return;
    }
    case GL_OBJECT_PLANE: {
      const std::array<float, 4> p{params[0], params[1], params[2], params[3]};
      if (p == g.objectPlane) return;
      change();
      g.objectPlane = p;
      return;
    }
    case GL_EYE_PLANE: {
      // The plane times the modelview inverse of this moment (_mesa_transform_vector).
      const float* inv = st_.transform.modelview.top().inverse();
      std::array<float, 4> e{};
      for (size_t k = 0; k < 4; ++k)
        e[k] = params[0] * inv[4 * k] + params[1] * inv[4 * k + 1] + params[2] * inv[4 * k + 2] +
               params[3] * inv[4 * k + 3];
      if (e == g.eyePlane) return;
      change();
      g.eyePlane = e;
      return;
    }
    default: return recordError(GL_INVALID_ENUM);
  }
}

void Engine::getTexGen(GLenum coord, GLenum pname, double* d, float* f, GLint* i) {
  if (rejectInsideBeginEnd()) return;
  if (coord < GL_S || coord > GL_Q) return recordError(GL_INVALID_ENUM);
  const tex::TexGen& g = st_.texture.gen[coord - GL_S];
  auto putPlane = [&](const std::array<float, 4>& p) {
    for (size_t k = 0; k < 4; ++k) {
      if (d) d[k] = p[k];
      else if (f) f[k] = p[k];
      else if (i) i[k] = truncParam(p[k]);
    }
  };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      if (d) *d = static_cast<double>(g.mode);
      else if (f) *f = static_cast<float>(g.mode);
      else if (i) *i = static_cast<GLint>(g.mode);
      return;
    case GL_OBJECT_PLANE: return putPlane(g.objectPlane);
    case GL_EYE_PLANE: return putPlane(g.eyePlane);
    default: return recordError(GL_INVALID_ENUM);
  }
}

// ---------------------------------------------------------------- the texture a draw samples

tex::ActiveTexture Engine::activeTexture() {
  const auto enabled = [&](GLenum cap) {
    const int k = TrackedCaps::indexOf(cap);
    return k >= 0 && st_.trackedCaps.enabled[static_cast<size_t>(k)];
  };
  for (const GLenum target : {GL_TEXTURE_2D, GL_TEXTURE_1D}) {
    if (!enabled(target)) continue;
    const tex::TextureObject& obj =
        textures_.bound(target, target == GL_TEXTURE_2D ? st_.texture.bound2D : st_.texture.bound1D);
    const tex::SamplerParams& p = obj.params;
    // Completeness as texobj.c _mesa_test_texobj_completeness decides it.
    if (p.baseLevel >= tex::kMaxLevels || p.maxLevel < p.baseLevel) continue;
    const tex::Image& base = obj.levels[static_cast<size_t>(p.baseLevel)];
    if (!base.defined || base.width <= 0 || base.height <= 0) continue;
    int last = p.baseLevel;
    if (isMipmapFilter(p.minFilter)) {
      const int largest = target == GL_TEXTURE_2D ? std::max(base.width, base.height) : base.width;
      int log2 = 0;
      while ((largest >> (log2 + 1)) > 0) ++log2;
      last = std::min({p.maxLevel, p.baseLevel + log2, tex::kMaxLevels - 1});
      bool complete = true;
      for (int level = p.baseLevel + 1; level <= last && complete; ++level) {
        const tex::Image& img = obj.levels[static_cast<size_t>(level)];
        const int w = std::max(1, base.width >> (level - p.baseLevel));
        const int h = target == GL_TEXTURE_2D ? std::max(1, base.height >> (level - p.baseLevel)) : 1;
        complete = img.defined && img.width == w && img.height == h && img.border == base.border &&
                   img.internalFormat == base.internalFormat;
      }
      if (!complete) continue;
    }
    tex::ActiveTexture a;
    a.object = &obj;
    a.target = target;
    a.complete = true;
    a.firstLevel = p.baseLevel;
    a.lastLevel = last;
    return a;
  }
  return tex::ActiveTexture{};
}

// ---------------------------------------------------------------- attribute stack (GL_TEXTURE_BIT)

Engine::TextureAttribSave Engine::saveTextureAttribs() {
  TextureAttribSave s;
  s.unitUsed = textureUnitUsed_;
  s.name1D = st_.texture.bound1D;
  s.name2D = st_.texture.bound2D;
  s.bound1D = textures_.bound(GL_TEXTURE_1D, s.name1D).params;
  s.bound2D = textures_.bound(GL_TEXTURE_2D, s.name2D).params;
  s.default1D = textures_.defaultObject(GL_TEXTURE_1D).params;
  s.default2D = textures_.defaultObject(GL_TEXTURE_2D).params;
  return s;
}

// attrib.c pop_texture_group: the bindings come back (a deleted name is
// created again by the bind), the bound objects get the parameters saved with
// them, and the default objects theirs. If no texture had been bound when the
// group was pushed, the reference saved no binding: it binds 0 instead and
// restores no named object's parameters.
void Engine::restoreTextureAttribs(const TextureAttribSave& saved) {
  for (const GLenum target : {GL_TEXTURE_1D, GL_TEXTURE_2D}) {
    GLuint& binding = target == GL_TEXTURE_1D ? st_.texture.bound1D : st_.texture.bound2D;
    if (!saved.unitUsed) {
      if (binding != 0) bindTexture(target, 0);
      continue;
    }
    const GLuint name = target == GL_TEXTURE_1D ? saved.name1D : saved.name2D;
    if (binding != name) {
      if (name != 0) {
        tex::TextureObject* obj = textures_.find(name);
        if (!obj) obj = textures_.insert(name);
        obj->target = target;
      }
      binding = name;
    }
    if (binding == 0) continue;
    tex::TextureObject& obj = textures_.bound(target, binding);
    obj.params = name != 0 ? (target == GL_TEXTURE_1D ? saved.bound1D : saved.bound2D)
                           : (target == GL_TEXTURE_1D ? saved.default1D : saved.default2D);
    textureChanged(obj);
  }
  textures_.defaultObject(GL_TEXTURE_1D).params = saved.default1D;
  textures_.defaultObject(GL_TEXTURE_2D).params = saved.default2D;
  textureChanged(textures_.defaultObject(GL_TEXTURE_1D));
  textureChanged(textures_.defaultObject(GL_TEXTURE_2D));
}

// ---------------------------------------------------------------- images

namespace {

bool isProxy(GLenum target) { return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D; }
GLenum nonProxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D ? GL_TEXTURE_1D : target == GL_PROXY_TEXTURE_2D ? GL_TEXTURE_2D : target;
}
bool imageTarget(int dims, GLenum target, bool allowProxy) {
  if (dims == 1) return target == GL_TEXTURE_1D || (allowProxy && target == GL_PROXY_TEXTURE_1D);
  return target == GL_TEXTURE_2D || (allowProxy && target == GL_PROXY_TEXTURE_2D);
}
// Formats that are never valid for a colour texture (texture_formats_agree).
bool nonColorFormat(GLenum format) {
  return format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX || format == GL_DEPTH_STENCIL;
}
// _mesa_legal_texture_dimensions for 1D/2D with non-power-of-two support.
bool legalDimensions(int dims, GLint level, GLsizei w, GLsizei h, GLint border) {
  const int maxSize = tex::kMaxTextureSize >> level;
  if (w < 2 * border || w > 2 * border + maxSize) return false;
  if (dims == 2 && (h < 2 * border || h > 2 * border + maxSize)) return false;
  return true;
}
// Bits of R, G, B, A in a packed client type (0 for the array types).
std::array<int, 4> packedTypeBits(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return {3, 3, 2, 1};
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: return {5, 6, 5, 1};
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: return {4, 4, 4, 4};
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return {5, 5, 5, 1};
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return {10, 10, 10, 2};
    default: return {0, 0, 0, 0};
  }
}
bool transferAffectsColor(const pix::PixelTransferState& t, GLenum format) {
  return format != GL_COLOR_INDEX && t.colorTransferActive();
}

}  // namespace

void Engine::texImage(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                      GLint border, GLenum format, GLenum type, const void* pixels) {
  if (dims == 1) height = 1;
  // The reference executes proxy requests at once, even while compiling.
  if (compile_.active && !isProxy(target)) {
    // The client image is captured now, with the unpack modes of this moment.
    std::shared_ptr<std::vector<uint8_t>> copy;
    PixelStoreModes unpack = st_.unpack;
    if (pixels && width > 0 && height > 0 && pix::checkFormatType(format, type, true) == GL_NO_ERROR) {
      const size_t bytes = pix::imageByteSize(width, height, format, type, unpack);
      const auto* src = static_cast<const uint8_t*>(pixels);
      copy = std::make_shared<std::vector<uint8_t>>(src, src + bytes);
    }
    if (!recordCompiled([=](Engine& e) {
          e.texImageUnpacked(dims, target, level, internalFormat, width, height, border, format, type,
                             copy ? copy->data() : nullptr, unpack);
        }))
      return;
  }
  texImageUnpacked(dims, target, level, internalFormat, width, height, border, format, type, pixels, st_.unpack);
}

void Engine::texImageUnpacked(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei width,
                              GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels,
                              const PixelStoreModes& unpack) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  if (!imageTarget(dims, target, true)) return recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= tex::kMaxLevels) return recordError(GL_INVALID_VALUE);
  if (border < 0 || border > 1) return recordError(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (const GLenum err = pix::checkFormatType(format, type, true); err != GL_NO_ERROR) return recordError(err);
  tex::BaseFormat base{};
  if (!tex::baseFormatOf(internalFormat, base)) return recordError(GL_INVALID_VALUE);
  if (nonColorFormat(format)) return recordError(GL_INVALID_OPERATION);
  const bool dimensionsOK = legalDimensions(dims, level, width, height, border);
  const tex::StorageFormat storage = tex::chooseStorage(internalFormat, format, type);
  if (isProxy(target)) {
    tex::Image& img = textures_.proxy(target).levels[static_cast<size_t>(level)];
    img = tex::Image{};
    if (dimensionsOK) {
      tex::describeImage(img, internalFormat, storage);
      img.width = width;
      img.height = height;
      img.border = border;
      img.defined = true;
    }
    return;
  }
  if (!dimensionsOK) return recordError(GL_INVALID_VALUE);
  tex::TextureObject& obj = textures_.bound(target, target == GL_TEXTURE_1D ? st_.texture.bound1D : st_.texture.bound2D);
  // The reference drops the border texels: the image is stored without them.
  PixelStoreModes modes = unpack;
  const int w = width - 2 * border, h = dims == 2 ? height - 2 * border : 1;
  if (border) {
    if (modes.rowLength <= 0) modes.rowLength = width;
    modes.skipPixels += border;
    if (dims == 2) modes.skipRows += border;
  }
  std::vector<float> rgba;
  if (pixels && w > 0 && h > 0) {
    GLenum err = GL_NO_ERROR;
    if (!pix::unpackColor(w, h, format, type, pixels, modes, st_.pixelTransfer, rgba, &err))
      return recordError(err != GL_NO_ERROR ? err : GL_INVALID_OPERATION);
  }
  tex::Image& img = obj.levels[static_cast<size_t>(level)];
  img = tex::Image{};
  tex::describeImage(img, internalFormat, storage);
  img.defined = true;
  // GL_RGBA with a BGRA/ABGR/8_8_8_8 client layout is stored in that layout (a matching format).
  const bool byteLayout =
      type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_INT_8_8_8_8 || type == GL_UNSIGNED_INT_8_8_8_8_REV;
  const bool otherLayout = format == GL_BGRA || format == GL_ABGR_EXT ||
                           (format == GL_RGBA && type == GL_UNSIGNED_INT_8_8_8_8);
  img.rgba8Array = base == tex::BaseFormat::RGBA && !storage.packed && storage.bits[0] == 8 &&
                   !(internalFormat == GL_RGBA && byteLayout && otherLayout);
  tex::allocateTexels(img, w, h);
  if (!rgba.empty())
    tex::storeTexels(img, 0, 0, w, h, rgba.data(),
                     tex::TexelSource{format, type, transferAffectsColor(st_.pixelTransfer, format)});
  textureChanged(obj);
}

tex::Image* Engine::texImageForUpdate(int dims, GLenum target, GLint level, const char* /*what*/) {
  if (!imageTarget(dims, target, false)) {
    recordError(GL_INVALID_ENUM);
    return nullptr;
  }
  if (level < 0 || level >= tex::kMaxLevels) {
    recordError(GL_INVALID_VALUE);
    return nullptr;
  }
  tex::TextureObject* obj = texObjectForTarget(target);
  return obj ? &obj->levels[static_cast<size_t>(level)] : nullptr;
}

void Engine::texSubImage(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                         GLsizei height, GLenum format, GLenum type, const void* pixels) {
  if (dims == 1) {
    height = 1;
    yoffset = 0;
  }
  if (compile_.active) {
    std::shared_ptr<std::vector<uint8_t>> copy;
    PixelStoreModes unpack = st_.unpack;
    if (pixels && width > 0 && height > 0 && pix::checkFormatType(format, type, true) == GL_NO_ERROR) {
      const size_t bytes = pix::imageByteSize(width, height, format, type, unpack);
      const auto* src = static_cast<const uint8_t*>(pixels);
      copy = std::make_shared<std::vector<uint8_t>>(src, src + bytes);
    }
    if (!recordCompiled([=](Engine& e) {
          e.texSubImageUnpacked(dims, target, level, xoffset, yoffset, width, height, format, type,
                                copy ? copy->data() : nullptr, unpack);
        }))
      return;
  }
  texSubImageUnpacked(dims, target, level, xoffset, yoffset, width, height, format, type, pixels, st_.unpack);
}

void Engine::texSubImageUnpacked(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                 GLsizei height, GLenum format, GLenum type, const void* pixels,
                                 const PixelStoreModes& unpack) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  tex::Image* img = texImageForUpdate(dims, target, level, "glTexSubImage");
  if (!img) return;
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (const GLenum err = pix::checkFormatType(format, type, true); err != GL_NO_ERROR) return recordError(err);
  if (nonColorFormat(format)) return recordError(GL_INVALID_OPERATION);
  if (!img->defined) return recordError(GL_INVALID_OPERATION);
  if (xoffset < 0 || yoffset < 0 || int64_t(xoffset) + width > img->width || int64_t(yoffset) + height > img->height)
    return recordError(GL_INVALID_VALUE);
  if (width == 0 || height == 0 || !pixels) return;
  std::vector<float> rgba;
  GLenum err = GL_NO_ERROR;
  if (!pix::unpackColor(width, height, format, type, pixels, unpack, st_.pixelTransfer, rgba, &err))
    return recordError(err != GL_NO_ERROR ? err : GL_INVALID_OPERATION);
  tex::storeTexels(*img, xoffset, yoffset, width, height, rgba.data(),
                   tex::TexelSource{format, type, transferAffectsColor(st_.pixelTransfer, format)});
  textureChanged(*texObjectForTarget(target));
}

namespace {

// The colour buffer region as float RGBA (u/255), pixels outside the buffer
// left at 0; the reference's blit reads the same unorm8 values.
std::vector<float> readColorRegion(Framebuffer& fb, int x, int y, int w, int h) {
  std::vector<float> rgba(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0.0f);
  if (!fb.valid()) return rgba;
  for (int j = 0; j < h; ++j) {
    const int fy = y + j;
    if (fy < 0 || fy >= fb.height) continue;
    for (int i = 0; i < w; ++i) {
      const int fx = x + i;
      if (fx < 0 || fx >= fb.width) continue;
      const uint8_t* p = fb.colorAt(fx, fy);
      float* o = &rgba[(static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i)) * 4];
      for (int c = 0; c < 4; ++c) o[c] = static_cast<float>(p[c]) / 255.0f;
    }
  }
  return rgba;
}

}  // namespace

void Engine::copyTexImage(int dims, GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                          GLsizei width, GLsizei height, GLint border) {
  FGL_COMPILED(copyTexImage(dims, target, level, internalFormat, x, y, width, height, border));
  if (rejectInsideBeginEnd()) return;
  if (dims == 1) height = 1;
  flushVertices();
  flushBitmapCache();
  if (!imageTarget(dims, target, false)) return recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= tex::kMaxLevels) return recordError(GL_INVALID_VALUE);
  if (border < 0 || border > 1) return recordError(GL_INVALID_VALUE);
  tex::BaseFormat base{};
  if (!tex::baseFormatOf(static_cast<GLint>(internalFormat), base)) return recordError(GL_INVALID_VALUE);
  if (width < 0 || height < 0 || !legalDimensions(dims, level, width, height, border))
    return recordError(GL_INVALID_VALUE);
  tex::TextureObject& obj = *texObjectForTarget(target);
  const int w = width - 2 * border, h = dims == 2 ? height - 2 * border : 1;
  tex::Image& img = obj.levels[static_cast<size_t>(level)];
  img = tex::Image{};
  // The reference's blit writes float colours into the storage format.
  tex::describeImage(img, static_cast<GLint>(internalFormat),
                     tex::chooseStorage(static_cast<GLint>(internalFormat), GL_RGBA, GL_FLOAT));
  img.defined = true;
  tex::allocateTexels(img, w, h);
  if (w > 0 && h > 0) {
    const std::vector<float> rgba = readColorRegion(fb_, x + border, y + (dims == 2 ? border : 0), w, h);
    tex::storeTexels(img, 0, 0, w, h, rgba.data(), tex::TexelSource{GL_RGBA, GL_UNSIGNED_BYTE, false, true});
  }
  textureChanged(obj);
}

void Engine::copyTexSubImage(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                             GLsizei width, GLsizei height) {
  FGL_COMPILED(copyTexSubImage(dims, target, level, xoffset, yoffset, x, y, width, height));
  if (rejectInsideBeginEnd()) return;
  if (dims == 1) {
    height = 1;
    yoffset = 0;
  }
  flushVertices();
  flushBitmapCache();
  tex::Image* img = texImageForUpdate(dims, target, level, "glCopyTexSubImage");
  if (!img) return;
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (!img->defined) return recordError(GL_INVALID_OPERATION);
  if (xoffset < 0 || yoffset < 0 || int64_t(xoffset) + width > img->width || int64_t(yoffset) + height > img->height)
    return recordError(GL_INVALID_VALUE);
  if (width == 0 || height == 0) return;
  const std::vector<float> rgba = readColorRegion(fb_, x, y, width, height);
  tex::storeTexels(*img, xoffset, yoffset, width, height, rgba.data(),
                   tex::TexelSource{GL_RGBA, GL_UNSIGNED_BYTE, false, true});
  textureChanged(*texObjectForTarget(target));
}

void Engine::getTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= tex::kMaxLevels) return recordError(GL_INVALID_VALUE);
  GLenum err = pix::checkFormatType(format, type, false);
  if (err == GL_NO_ERROR && (nonColorFormat(format) || format == GL_COLOR_INDEX)) err = GL_INVALID_OPERATION;
  if (err != GL_NO_ERROR) return recordError(err);
  const tex::Image& img = texObjectForTarget(target)->levels[static_cast<size_t>(level)];
  if (!img.defined || img.width <= 0 || img.height <= 0 || !pixels) return;
  // An 8-bit (or narrower) destination from a storage of at most 8 bits goes
  // through the reference's 8-bit path: the bytes are the 8-bit expansion.
  const bool narrowType = type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_BYTE_3_3_2 ||
                          type == GL_UNSIGNED_BYTE_2_3_3_REV || type == GL_UNSIGNED_SHORT_5_6_5 ||
                          type == GL_UNSIGNED_SHORT_5_6_5_REV || type == GL_UNSIGNED_SHORT_4_4_4_4 ||
                          type == GL_UNSIGNED_SHORT_4_4_4_4_REV || type == GL_UNSIGNED_SHORT_5_5_5_1 ||
                          type == GL_UNSIGNED_SHORT_1_5_5_5_REV || type == GL_UNSIGNED_INT_8_8_8_8 ||
                          type == GL_UNSIGNED_INT_8_8_8_8_REV;
  std::vector<float> rgba;
  // (Luminance destinations are rebased through float RGBA.)
  const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  tex::readTexels(img, narrowType && !luminance, rgba);
  // An RGBA8 image packs to the 10-bit types straight from its bytes
  // (_mesa_pack_ubyte_rgba_row: _mesa_unorm_to_unorm), not through float.
  if ((type == GL_UNSIGNED_INT_10_10_10_2 || type == GL_UNSIGNED_INT_2_10_10_10_REV) && img.rgba8Array &&
      !st_.pixelTransfer.colorTransferActive())
    for (size_t k = 0; k < rgba.size(); ++k) {
      const uint32_t u = img.texels[k];
      const uint32_t v = (k % 4 == 3) ? (u * 3 + 127) / 255 : u * 4 + (u >> 6);
      rgba[k] = static_cast<float>(v) / (k % 4 == 3 ? 3.0f : 1023.0f);
    }
  // The 10-bit types are packed from float (the destination is wider than 8
  // bits) by util_format_pack_rgba: util_iround, half away from zero.
  // The values are rounded that way here so the pack's own rounding keeps them.
  const std::array<int, 4> packedBits = packedTypeBits(type);
  const bool floatPack = packedBits[0] > 8 && !st_.pixelTransfer.colorTransferActive();
  if (floatPack && format != GL_LUMINANCE && format != GL_LUMINANCE_ALPHA)
    for (size_t k = 0; k < rgba.size(); ++k) {
      const float maxv = static_cast<float>((1u << packedBits[k % 4]) - 1u);
      const float c = std::clamp(rgba[k], 0.0f, 1.0f);
      rgba[k] = static_cast<float>(static_cast<int>(c * maxv + 0.5f)) / maxv;
    }
  // Read as luminance, the reference takes red alone (the get-image rebase), not R+G+B.
  if (luminance)
    for (size_t k = 0; k < rgba.size(); k += 4) rgba[k + 1] = rgba[k + 2] = 0.0f;
  pix::packColor(img.width, img.height, rgba.data(), format, type, st_.pack, st_.pixelTransfer, pixels, &err);
}

void Engine::getTexLevelParameter(GLenum target, GLint level, GLenum pname, float* f, GLint* i) {
  if (rejectInsideBeginEnd() || (!f && !i)) return;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && !isProxy(target)) return recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= tex::kMaxLevels) return recordError(GL_INVALID_VALUE);
  const tex::TextureObject& obj = isProxy(target) ? textures_.proxy(target) : *texObjectForTarget(nonProxy(target));
  const tex::Image& img = obj.levels[static_cast<size_t>(level)];
  const bool d = img.defined;
  auto has = [&](int channel) {  // 0..3 RGBA, 4 luminance, 5 intensity
    if (!d) return false;
    switch (img.base) {
      case tex::BaseFormat::Alpha: return channel == 3;
      case tex::BaseFormat::Luminance: return channel == 4;
      case tex::BaseFormat::LuminanceAlpha: return channel == 4 || channel == 3;
      case tex::BaseFormat::Intensity: return channel == 5;
      case tex::BaseFormat::RGB: return channel < 3;
      case tex::BaseFormat::RGBA: return channel < 4;
    }
    return false;
  };
  GLint v = 0;
  switch (pname) {
    case GL_TEXTURE_WIDTH: v = img.width; break;
    case GL_TEXTURE_HEIGHT: v = img.height; break;
    case GL_TEXTURE_DEPTH: v = d ? 1 : 0; break;
    case GL_TEXTURE_INTERNAL_FORMAT: v = d ? img.internalFormat : GL_RGBA; break;
    case GL_TEXTURE_BORDER: v = img.border; break;
    case GL_TEXTURE_RED_SIZE: v = has(0) ? img.redBits : 0; break;
    case GL_TEXTURE_GREEN_SIZE: v = has(1) ? img.greenBits : 0; break;
    case GL_TEXTURE_BLUE_SIZE: v = has(2) ? img.blueBits : 0; break;
    case GL_TEXTURE_ALPHA_SIZE: v = has(3) ? img.alphaBits : 0; break;
    case GL_TEXTURE_LUMINANCE_SIZE: v = has(4) ? img.luminanceBits : 0; break;
    case GL_TEXTURE_INTENSITY_SIZE: v = has(5) ? img.intensityBits : 0; break;
    case GL_TEXTURE_DEPTH_SIZE: case GL_TEXTURE_STENCIL_SIZE: case GL_TEXTURE_SHARED_SIZE: case GL_TEXTURE_COMPRESSED:
    case GL_TEXTURE_SAMPLES:
      v = 0;
      break;
    case GL_TEXTURE_FIXED_SAMPLE_LOCATIONS: v = GL_TRUE; break;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE: return recordError(GL_INVALID_OPERATION);
    case GL_TEXTURE_RED_TYPE: case GL_TEXTURE_GREEN_TYPE: case GL_TEXTURE_BLUE_TYPE: case GL_TEXTURE_ALPHA_TYPE:
      v = has(static_cast<int>(pname - GL_TEXTURE_RED_TYPE)) ? GL_UNSIGNED_NORMALIZED : GL_NONE;
      break;
    case GL_TEXTURE_LUMINANCE_TYPE: v = has(4) ? GL_UNSIGNED_NORMALIZED : GL_NONE; break;
    case GL_TEXTURE_INTENSITY_TYPE: v = has(5) ? GL_UNSIGNED_NORMALIZED : GL_NONE; break;
    case GL_TEXTURE_DEPTH_TYPE: v = GL_NONE; break;
    default: return recordError(GL_INVALID_ENUM);
  }
  if (f) *f = static_cast<float>(v);
  else *i = v;
}

}  // namespace fgl
