// The OSMesa API over fixedgl: an OSMesa context is an fgl::Context rendering
// into the caller's buffer. Built into libOSMesa.so.8 together with the gl*
// entry points, so `cc prog.c -lOSMesa` programs run unchanged.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "core/engine.hpp"
#include "fixedgl/context.hpp"

struct osmesa_context {
  std::unique_ptr<fgl::Context> context;
  GLenum format = OSMESA_RGBA;
  int depthBits = 24, stencilBits = 8, accumBits = 0;
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  int width = 0, height = 0;
  int rowLength = 0;
  bool yUp = true;
};

namespace {

thread_local OSMesaContext tlsCurrent = nullptr;

OSMesaContext create(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits) {
  if (format != OSMESA_RGBA) {
    std::fprintf(stderr, "fixedgl: OSMesa format 0x%x is not supported (only OSMESA_RGBA)\n", format);
    return nullptr;
  }
  if (accumBits < 0) return nullptr;  // as the reference (a negative accumulation size is refused)
  auto* c = new osmesa_context;
  c->format = format;
  // The reference stores 16-bit depth as Z16 and anything deeper as Z24; fixedgl keeps 24 bits.
  c->depthBits = depthBits > 0 ? 24 : 0;
  c->stencilBits = stencilBits > 0 ? 8 : 0;
  c->accumBits = accumBits > 0 ? 16 : 0;  // the reference gives RGBA16 for any positive request
  fgl::ContextOptions o;
  o.depthBits = c->depthBits;
  o.stencilBits = c->stencilBits;
  o.accumBits = c->accumBits;
  c->context = std::make_unique<fgl::Context>(o);
  return c;
}

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext) {
  return create(format, 24, 8, 0);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                                      OSMesaContext) {
  return create(format, depthBits, stencilBits, accumBits);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  int depth = 24, stencil = 8, accum = 0;
  int profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
  for (const int* a = attribList; a && a[0] != 0; a += 2) {
    switch (a[0]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(a[1]); break;
      case OSMESA_DEPTH_BITS: depth = a[1]; break;
      case OSMESA_STENCIL_BITS: stencil = a[1]; break;
      case OSMESA_ACCUM_BITS: accum = a[1]; break;
      case OSMESA_PROFILE: profile = a[1]; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = a[1]; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = a[1]; break;
      default:
        std::fprintf(stderr, "fixedgl: unknown OSMesa attribute 0x%x\n", a[0]);
        return nullptr;
    }
  }
  if (profile == OSMESA_CORE_PROFILE || major > 1 || (major == 1 && minor > 3)) {
    std::fprintf(stderr, "fixedgl: only compatibility GL 1.x contexts are available (asked for %d.%d)\n", major, minor);
    return nullptr;
  }
  return create(format, depth, stencil, accum);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  if (tlsCurrent == ctx) {
    fgl::Context::releaseCurrent();
    tlsCurrent = nullptr;
  }
  delete ctx;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  // OSMesaMakeCurrent(NULL, NULL, ...) releases the calling thread's context, as in Mesa (how a
  // program hands a context over to another thread).
  if (!ctx && !buffer) {
    if (tlsCurrent) fgl::Context::releaseCurrent();
    tlsCurrent = nullptr;
    return GL_TRUE;
  }
  if (!ctx || !buffer || width < 1 || height < 1 || width > 16384 || height > 16384) return GL_FALSE;
  if (type != GL_UNSIGNED_BYTE) {
    std::fprintf(stderr, "fixedgl: OSMesaMakeCurrent: only GL_UNSIGNED_BYTE buffers are supported\n");
    return GL_FALSE;
  }
  ctx->buffer = buffer;
  ctx->type = type;
  ctx->width = width;
  ctx->height = height;
  ctx->context->attachColorBuffer(buffer, width, height, ctx->rowLength, ctx->yUp);
  ctx->context->makeCurrent();
  tlsCurrent = ctx;
  return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return tlsCurrent; }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  OSMesaContext c = tlsCurrent;
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return;
      c->rowLength = value;
      break;
    case OSMESA_Y_UP:
      c->yUp = value != 0;
      break;
    default:
      std::fprintf(stderr, "fixedgl: OSMesaPixelStore: unknown pname 0x%x\n", pname);
      return;
  }
  if (c->buffer) c->context->attachColorBuffer(c->buffer, c->width, c->height, c->rowLength, c->yUp);
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  OSMesaContext c = tlsCurrent;
  if (!value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c ? c->width : 0; return;
    case OSMESA_HEIGHT: *value = c ? c->height : 0; return;
    case OSMESA_FORMAT: *value = c ? static_cast<GLint>(c->format) : 0; return;
    case OSMESA_TYPE: *value = c ? static_cast<GLint>(c->type) : 0; return;
    case OSMESA_ROW_LENGTH: *value = c ? c->rowLength : 0; return;
    case OSMESA_Y_UP: *value = c ? c->yUp : 1; return;
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = 16384; return;
    default: std::fprintf(stderr, "fixedgl: OSMesaGetIntegerv: unknown pname 0x%x\n", pname); return;
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytesPerValue,
                                                void** buffer) {
  if (!c || c->depthBits == 0 || !c->buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  c->context->engine().flushVertices();
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (bytesPerValue) *bytesPerValue = 4;  // depth in the low 24 bits, stencil in the high 8, GL row order
  if (buffer) *buffer = const_cast<uint32_t*>(c->context->depthStencilBuffer());
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                                                void** buffer) {
  if (!c || !c->buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  c->context->engine().flushVertices();
  if (width) *width = c->width;
  if (height) *height = c->height;
  if (format) *format = static_cast<GLint>(c->format);
  if (buffer) *buffer = c->buffer;
  return GL_TRUE;
}

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* name) {
  if (!name || (std::strncmp(name, "gl", 2) != 0 && std::strncmp(name, "OSMesa", 6) != 0)) return nullptr;
  // Answer from this library's own exports, never from another GL in the process.
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&OSMesaGetProcAddress), &info) || !info.dli_fname) return nullptr;
  void* self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  if (!self) return nullptr;
  void* sym = dlsym(self, name);
  dlclose(self);
  return reinterpret_cast<OSMESAproc>(sym);
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) {
  // Fragment colour clamping: always in effect for the RGBA8 buffers fixedgl renders to.
}

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char* filter, unsigned) {
  std::fprintf(stderr, "fixedgl: OSMesaPostprocess(\"%s\") is not supported; ignored\n", filter ? filter : "");
}

}  // extern "C"
