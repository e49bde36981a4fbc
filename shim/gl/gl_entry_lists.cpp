// gl* entry points of display lists and attribute stacks.
#include <GL/gl.h>

#include "gl_current.hpp"

extern "C" {

GLAPI void GLAPIENTRY glNewList(GLuint list, GLenum mode) { FGL_CTX(glNewList); ctx->newList(list, mode); }
GLAPI void GLAPIENTRY glEndList(void) { FGL_CTX(glEndList); ctx->endList(); }
GLAPI void GLAPIENTRY glCallList(GLuint list) { FGL_CTX(glCallList); ctx->callList(list); }
GLAPI void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  FGL_CTX(glCallLists);
  ctx->callLists(n, type, lists);
}
GLAPI void GLAPIENTRY glListBase(GLuint base) { FGL_CTX(glListBase); ctx->listBase(base); }
GLAPI GLuint GLAPIENTRY glGenLists(GLsizei range) { FGL_CTX_RET(glGenLists, 0); return ctx->genLists(range); }
GLAPI void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) { FGL_CTX(glDeleteLists); ctx->deleteLists(list, range); }
GLAPI GLboolean GLAPIENTRY glIsList(GLuint list) { FGL_CTX_RET(glIsList, GL_FALSE); return ctx->isList(list); }

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) { FGL_CTX(glPushAttrib); ctx->pushAttrib(mask); }
GLAPI void GLAPIENTRY glPopAttrib(void) { FGL_CTX(glPopAttrib); ctx->popAttrib(); }
GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask) { FGL_CTX(glPushClientAttrib); ctx->pushClientAttrib(mask); }
GLAPI void GLAPIENTRY glPopClientAttrib(void) { FGL_CTX(glPopClientAttrib); ctx->popClientAttrib(); }

}  // extern "C"
