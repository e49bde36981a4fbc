/* build/lib/mesa/libGL.so.1 and libOpenGL.so.0: empty libraries whose only
 * dependency is the system libOSMesa.so.8. A program built against fixedgl's
 * libGL.so.1 and run with LD_LIBRARY_PATH=build/lib/mesa loads this instead,
 * so every gl* symbol (the program's, libGLU's and libglut's) binds to the real
 * Mesa OSMesa, which renders into the context the Mesa-backed libglut made
 * current. glXGetProcAddress(ARB) answer through OSMesaGetProcAddress. */
#include <GL/osmesa.h>

typedef void (*fixedgl_glx_proc)(void);

__attribute__((visibility("default"))) fixedgl_glx_proc glXGetProcAddress(const unsigned char* name);
__attribute__((visibility("default"))) fixedgl_glx_proc glXGetProcAddressARB(const unsigned char* name);

fixedgl_glx_proc glXGetProcAddress(const unsigned char* name) {
  return (fixedgl_glx_proc)OSMesaGetProcAddress((const char*)name);
}

fixedgl_glx_proc glXGetProcAddressARB(const unsigned char* name) { return glXGetProcAddress(name); }
