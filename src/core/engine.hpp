// The GL state machine behind every entry point: state setters with the spec's
// error rules, immediate-mode batching, and the draw path that runs the
// pipeline stages on a validated snapshot (DerivedState).
#pragma once

#include <GL/gl.h>

#include <array>
#include <string>
#include <type_traits>
#include <vector>

#include "core/derived_state.hpp"
#include "eval/eval_state.hpp"
#include "fixedgl/context.hpp"
#include "framebuffer/framebuffer.hpp"
#include "lists/display_list.hpp"
#include "pixels/bitmap.hpp"
#include "select/feedback.hpp"
#include "state/gl_state.hpp"
#include "texture/sampler.hpp"
#include "texture/texture_store.hpp"
#include "vertex/vertex_processor.hpp"
#include "vertex/vertex_types.hpp"

namespace fgl {

class Engine {
 public:
  explicit Engine(const ContextOptions& options);

  // --- context plumbing ---
  void attachColorBuffer(void* buffer, int width, int height, int rowLength, bool yUp);
  void onMakeCurrent();
  Framebuffer& framebuffer() { return fb_; }
  Mode mode() const { return mode_; }
  std::string pipelineKey();
  GLState& state() { return st_; }  // tests only

  // --- errors ---
  void recordError(GLenum error);
  GLenum getError();
  bool insideBeginEnd() const { return inBeginEnd_; }
  // Records GL_INVALID_OPERATION and returns true when called between Begin/End.
  bool rejectInsideBeginEnd();

  // --- immediate mode ---
  void begin(GLenum mode);
  void end();
  void vertex(float x, float y, float z, float w);
  void color(float r, float g, float b, float a);
  void secondaryColor(float r, float g, float b);
  void normal(float x, float y, float z);
  void texCoord(float s, float t, float r, float q);
  void edgeFlag(bool flag);
  void rect(float x1, float y1, float x2, float y2);

  // --- vertex arrays ---
  void vertexPointer(GLint size, GLenum type, GLsizei stride, const void* ptr);
  void normalPointer(GLenum type, GLsizei stride, const void* ptr);
  void colorPointer(GLint size, GLenum type, GLsizei stride, const void* ptr);
  void texCoordPointer(GLint size, GLenum type, GLsizei stride, const void* ptr);
  void edgeFlagPointer(GLsizei stride, const void* ptr);
  void indexPointer(GLenum type, GLsizei stride, const void* ptr);
  void interleavedArrays(GLenum format, GLsizei stride, const void* ptr);
  void enableClientState(GLenum array, bool enable);
  void arrayElement(GLint i);
  void drawArrays(GLenum mode, GLint first, GLsizei count);
  void drawElements(GLenum mode, GLsizei count, GLenum type, const void* indices);
  void getPointerv(GLenum pname, void** params);

  // --- enables ---
  void setEnabled(GLenum cap, bool enabled);
  GLboolean isEnabled(GLenum cap);

  // --- transform ---
  void matrixMode(GLenum mode);
  void loadIdentity();
  void loadMatrix(const float m[16]);
  void multMatrix(const float m[16]);
  void translate(float x, float y, float z);
  void rotate(float angle, float x, float y, float z);
  void scale(float x, float y, float z);
  void frustum(double l, double r, double b, double t, double n, double f);
  void ortho(double l, double r, double b, double t, double n, double f);
  void pushMatrix();
  void popMatrix();
  void viewport(GLint x, GLint y, GLsizei w, GLsizei h);
  void depthRange(double n, double f);
  void clipPlane(GLenum plane, const double eq[4]);
  void getClipPlane(GLenum plane, double eq[4]);

  // --- lighting ---
  void light(GLenum light, GLenum pname, const float* params, bool vectorCall);
  void lightModel(GLenum pname, const float* params, bool vectorCall);
  void material(GLenum face, GLenum pname, const float* params, bool vectorCall);
  void colorMaterial(GLenum face, GLenum mode);
  void shadeModel(GLenum mode);
  // False (and nothing written) when the query is an error.
  bool getLight(GLenum light, GLenum pname, float* params);
  bool getMaterial(GLenum face, GLenum pname, float* params);

  // --- rasterisation ---
  void cullFace(GLenum mode);
  void frontFace(GLenum mode);
  void polygonMode(GLenum face, GLenum mode);
  void polygonOffset(float factor, float units);
  void lineWidth(float width);
  void lineStipple(GLint factor, GLushort pattern);
  void pointSize(float size);
  void hint(GLenum target, GLenum mode);

  // --- fragments and framebuffer ---
  void scissor(GLint x, GLint y, GLsizei w, GLsizei h);
  void depthFunc(GLenum func);
  void depthMask(bool flag);
  void clearDepth(double depth);
  void clearColor(float r, float g, float b, float a);
  void clearStencil(GLint s);
  void colorMask(bool r, bool g, bool b, bool a);
  void alphaFunc(GLenum func, float ref);
  void blendFunc(GLenum src, GLenum dst);
  void logicOp(GLenum opcode);
  // Colour-index calls: the state is kept and queryable, with no effect on an
  // RGBA framebuffer (the spec's behaviour for an RGBA context).
  void index(float c);
  void clearIndex(float c);
  void indexMask(GLuint mask);
  // glFog*: params[0] (or the 4 colour components), already converted to float.
  void fog(GLenum pname, const float* params);
  void stencilFunc(GLenum func, GLint ref, GLuint mask);
  void stencilOp(GLenum fail, GLenum zfail, GLenum zpass);
  void stencilMask(GLuint mask);
  void clear(GLbitfield mask);
  void readPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels);
  void pixelStore(GLenum pname, GLint value);
  void flush();
  void finish();

  // --- queries ---
  void getBooleanv(GLenum pname, GLboolean* out);
  void getIntegerv(GLenum pname, GLint* out);
  void getFloatv(GLenum pname, GLfloat* out);
  void getDoublev(GLenum pname, GLdouble* out);
  const GLubyte* getString(GLenum name);

  // --- raster position and bitmaps (engine_raster.cpp) ---
  void rasterPos(float x, float y, float z, float w);
  void windowPos(float x, float y, float z);
  void bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove, const GLubyte* bits);
  void polygonStipple(const GLubyte* mask);
  void getPolygonStipple(GLubyte* mask);

  // --- attribute stacks (engine_attrib.cpp) ---
  void pushAttrib(GLbitfield mask);
  void popAttrib();
  void pushClientAttrib(GLbitfield mask);
  void popClientAttrib();
  int attribStackDepth() const { return static_cast<int>(attribStack_.size()); }
  int clientAttribStackDepth() const { return static_cast<int>(clientAttribStack_.size()); }

  // --- display lists (engine_lists.cpp) ---
  void newList(GLuint list, GLenum mode);
  void endList();
  void callList(GLuint list);
  void callLists(GLsizei n, GLenum type, const void* lists);
  void listBase(GLuint base);
  GLuint genLists(GLsizei range);
  void deleteLists(GLuint list, GLsizei range);
  GLboolean isList(GLuint list);
  GLuint compilingListName() const { return compile_.active ? compile_.name : 0; }
  GLenum compilingListMode() const {
    return compile_.active ? (compile_.execute ? GL_COMPILE_AND_EXECUTE : GL_COMPILE) : 0;
  }
  GLuint listBaseValue() const { return listBase_; }
  // While a list is compiled: stores `command` and tells whether the caller
  // must also execute now (GL_COMPILE_AND_EXECUTE). A command that is not valid
  // inside glBegin/glEnd, compiled inside one, becomes the list's error.
  bool recordCompiled(ListCommand command, bool validInsideBeginEnd = false);
  void executeListNode(const ListVertexNode& node);
  void setAttribute(uint8_t attrib, const float* values);

  // Draws any buffered primitives (the reference's FLUSH_VERTICES). Every state
  // change calls it first, so buffered vertices always see the state they were
  // specified under.
  void flushVertices();

  // --- evaluators (engine_eval.cpp) ---
  void map1(GLenum target, float u1, float u2, GLint stride, GLint order, const float* points);
  void map1(GLenum target, float u1, float u2, GLint stride, GLint order, const double* points);
  void map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride,
            GLint vorder, const float* points);
  void map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride,
            GLint vorder, const double* points);
  void getMap(GLenum target, GLenum query, GLfloat* v);
  void getMap(GLenum target, GLenum query, GLdouble* v);
  void getMap(GLenum target, GLenum query, GLint* v);
  void mapGrid1(GLint un, float u1, float u2);
  void mapGrid2(GLint un, float u1, float u2, GLint vn, float v1, float v2);
  void evalCoord1(float u);
  void evalCoord2(float u, float v);
  void evalPoint1(GLint i);
  void evalPoint2(GLint i, GLint j);
  void evalMesh1(GLenum mode, GLint i1, GLint i2);
  void evalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);
  const eval::EvalState& evalState() const { return eval_; }

  // --- textures (engine_texture.cpp) ---
  // [texture-state block: declarations of the texture commands and queries]
  void genTextures(GLsizei n, GLuint* names);
  void deleteTextures(GLsizei n, const GLuint* names);
  void bindTexture(GLenum target, GLuint name);
  GLboolean isTexture(GLuint name);
  void prioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities);
  GLboolean areTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences);
  // Which glTexParameter / glTexEnv entry point was called (they convert differently).
  enum class ParamCall : uint8_t { F, Fv, I, Iv };
  // `f` and `i` hold the caller's values (up to 4; the other array unused).
  void texParameter(GLenum target, GLenum pname, ParamCall call, const float* f, const GLint* i);
  void getTexParameter(GLenum target, GLenum pname, float* f, GLint* i);  // one of f/i non-null
  void getTexLevelParameter(GLenum target, GLint level, GLenum pname, float* f, GLint* i);
  void texEnv(GLenum target, GLenum pname, const float* params);  // already converted by the entry point
  void getTexEnv(GLenum target, GLenum pname, float* f, GLint* i);
  void texGen(GLenum coord, GLenum pname, const float* params);
  void getTexGen(GLenum coord, GLenum pname, double* d, float* f, GLint* i);
  void texImage(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                GLint border, GLenum format, GLenum type, const void* pixels);
  void texSubImage(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                   GLsizei height, GLenum format, GLenum type, const void* pixels);
  void copyTexImage(int dims, GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                    GLsizei height, GLint border);
  void copyTexSubImage(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                       GLsizei width, GLsizei height);
  void getTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels);
  // The texture a draw samples (2D, else 1D, the first enabled and complete one;
  // none otherwise), with the levels the sampler may use.
  tex::ActiveTexture activeTexture();
  // [end texture-state block]

  // --- pixel rectangles (engine_pixels.cpp) ---
  // [pixels block: glDrawPixels, glCopyPixels, glPixelTransfer, glPixelMap, glPixelZoom, glReadPixels]
  void drawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels);
  void copyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type);
  void pixelTransfer(GLenum pname, float param);
  void pixelZoom(float x, float y);
  // glPixelMapfv; the uiv/usv forms convert as the reference does (plain values for I_TO_I and S_TO_S).
  void pixelMap(GLenum map, GLsizei size, const float* values);
  void pixelMap(GLenum map, GLsizei size, const GLuint* values);
  void pixelMap(GLenum map, GLsizei size, const GLushort* values);
  void getPixelMap(GLenum map, GLfloat* values);
  void getPixelMap(GLenum map, GLuint* values);
  void getPixelMap(GLenum map, GLushort* values);
  // [end pixels block]

  // --- selection and feedback (engine_select.cpp) ---
  // [select block]
  GLint renderMode(GLenum mode);
  void selectBuffer(GLsizei size, GLuint* buffer);
  void feedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer);
  void initNames();
  void loadName(GLuint name);
  void pushName(GLuint name);
  void popName();
  void passThrough(float token);
  const select::SelectFeedbackState& selectFeedback() const { return selectFeedback_; }
  // glBitmap, glDrawPixels and glCopyPixels in GL_SELECT/GL_FEEDBACK (call it
  // instead of drawing, after the command's errors and its raster-position-valid
  // test, before the raster position moves): in feedback mode the token
  // (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN) and the raster
  // position's vertex; nothing in select mode (the reference records no hit).
  // False in GL_RENDER: the caller draws.
  bool feedbackRasterPos(GLenum token);
  // [end select block]

  // --- accumulation buffer, draw and read buffers (engine_accum.cpp) ---
  // [accum block]
  void accum(GLenum op, float value);
  void clearAccum(float r, float g, float b, float a);
  void drawBuffer(GLenum buffer);
  void readBuffer(GLenum buffer);
  const std::array<float, 4>& accumClearValue() const { return accumClear_; }
  // [end accum block]

 private:
  template <class T>
  void map1Impl(GLenum target, float u1, float u2, GLint stride, GLint order, const T* points);
  template <class T>
  void map2Impl(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride,
                GLint vorder, const T* points);
  template <class T>
  void getMapImpl(GLenum target, GLenum query, T* v);
  bool evalEnabled(GLenum cap) const;
  void emitEvaluated(RawVertex& v, bool colorEvaluated, bool hasVertex);
  eval::EvalState eval_;

  struct Prim {
    GLenum mode;
    int start, count;
    bool indexed;  // came from glDrawElements (the reference splits quads differently)
  };

  void markDirty() { derivedValid_ = false; }
  // The reference restores at glPopAttrib only the groups changed since the
  // matching glPushAttrib (and forgets changes made under an inner push that
  // did not save them); setters record the groups they change here.
  void touchAttribGroups(GLbitfield groups) { popAttribState_ |= groups; }
  static GLbitfield attribGroupsOfCap(GLenum cap);
  // Marks `groups` changed if `state` differs at the end of the scope (the
  // reference does not count a setter that leaves its value as it was).
  template <class T>
  struct TouchIfChanged {
    Engine& engine;
    GLbitfield groups;
    const T& state;
    const T before;
    TouchIfChanged(Engine& e, GLbitfield g, const T& s) : engine(e), groups(g), state(s), before(s) {}
    ~TouchIfChanged() {
      if (!(state == before)) engine.touchAttribGroups(groups);
    }
  };
  void beforeStateChange() {
    flushVertices();
    markDirty();
  }
  const DerivedState& validate();
  // The sampler prepared at validation for the texture a draw samples
  // (DerivedState's FragmentState points at it).
  tex::SamplerView samplerView_;
  MatrixStack& currentStack();
  void matrixChanged();
  void emitVertex(const float pos[4]);
  void fetchArrayElement(int index, RawVertex& out) const;
  bool validateDrawMode(GLenum mode);
  void drawBatch();
  void processPendingVertices();
  void flushVerticesKeepFormat();
  void updateColorMaterialFromCurrent();

  // The list being compiled (glNewList .. glEndList).
  struct ListCompiler {
    bool active = false;
    bool execute = false;  // GL_COMPILE_AND_EXECUTE
    GLuint name = 0;
    std::shared_ptr<DisplayList> list;
    ListVertexNode node;        // vertices since the last compiled command
    bool inBeginEnd = false;    // between a compiled glBegin and glEnd
    bool opcodeBeginEnd = false;  // the block was cut: its rest is compiled as commands
    RawVertex current{};        // attribute values compiled vertices take
    // Material values already compiled (the reference skips repeats).
    std::array<bool, 12> materialKnown{};
    std::array<std::array<float, 4>, 12> material{};
  };
  void compileError(GLenum error);
  void compileBegin(GLenum mode);
  void compileEnd();
  void compileVertex(const float pos[4]);
  bool compileAttribute(uint8_t attrib, const float* values);
  bool compileMaterial(GLenum face, GLenum pname, const float* params, bool vectorCall);
  void storeListAttribute(uint8_t attrib, const float* values);
  void closeListNode();
  // The reference turns the stipple into y-down rows when a draw first sees a
  // new pattern, with the drawable height of that moment.
  void updatePolygonStipple();
  void setPolygonStippleRows(const std::array<uint32_t, 32>& rows);
  // Draws the bitmaps collected so far (before anything else touches the pixels).
  void flushBitmapCache();
  void bitmapUnpacked(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
                      const GLubyte* bits, const PixelStoreModes& unpack);
  void compileArrayDraw(GLenum mode, GLsizei count, const std::function<int64_t(GLsizei)>& element,
                        bool typeValid = true);
  void executeList(GLuint name);
  void loopbackListNode(const ListVertexNode& node);

  // [texture-state private block]
  tex::TextureObject* texObjectForTarget(GLenum target);  // bound object of 1D/2D; nullptr (+error) otherwise
  tex::Image* texImageForUpdate(int dims, GLenum target, GLint level, const char* what);
  void texImageUnpacked(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                        GLint border, GLenum format, GLenum type, const void* pixels, const PixelStoreModes& unpack);
  void texSubImageUnpacked(int dims, GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                           GLsizei height, GLenum format, GLenum type, const void* pixels,
                           const PixelStoreModes& unpack);
  void textureChanged(tex::TextureObject& obj);
  // glPushAttrib(GL_TEXTURE_BIT) beyond GLState: the bound objects' parameters
  // and the default objects' (one entry per attribute stack entry).
  struct TextureAttribSave {
    bool unitUsed = false;  // a texture had been bound when pushed (the reference's NumCurrentTexUsed)
    GLuint name1D = 0, name2D = 0;
    tex::SamplerParams bound1D, bound2D, default1D, default2D;
  };
  TextureAttribSave saveTextureAttribs();
  void restoreTextureAttribs(const TextureAttribSave& saved);
  tex::TextureStore textures_;
  bool textureUnitUsed_ = false;
  std::vector<TextureAttribSave> textureAttribStack_;
  // [end texture-state private block]
  // [pixels private block]
  void drawPixelsUnpacked(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels,
                          const PixelStoreModes& unpack);
  void pixelMapConverted(GLenum map, GLsizei size, const float* values);
  bool blitCopyPixels(GLint srcX, GLint srcY, GLsizei width, GLsizei height, GLint dstX, GLint dstY, GLenum type);
  // The drawable region (framebuffer ∩ scissor) in GL window coordinates, half-open.
  void drawBounds(int& x0, int& y0, int& x1, int& y1) const;
  // [end pixels private block]
  // [select private block]
  select::SelectFeedbackState selectFeedback_;
  void drawSelectFeedback(const DerivedState& d);
  // glRasterPos/glWindowPos in GL_SELECT: a valid raster position is a hit at its window z.
  void rasterPosHit();
  // [end select private block]
  // [accum private block]
  // glClear's accumulation part, over the scissored drawable `box`.
  void clearAccumBuffer(const AccumRect& box);
  // glPushAttrib / glPopAttrib of the accumulation clear value (GL_ACCUM_BUFFER_BIT), the draw
  // buffer (GL_COLOR_BUFFER_BIT) and the read buffer (GL_PIXEL_MODE_BIT), on a stack kept in step
  // with attribStack_.
  void pushBufferAttrib();
  void popBufferAttrib(GLbitfield restoredGroups);
  struct BufferAttrib {
    std::array<float, 4> accumClear;
    GLenum drawBuffer, readBuffer;
  };
  std::vector<BufferAttrib> bufferAttribStack_;
  std::array<float, 4> accumClear_{};  // clamped to [-1, 1]
  // [end accum private block]

  ContextOptions options_;
  Mode mode_;
  bool specialisedKernels_ = true;
  GLState st_;
  Framebuffer fb_;
  GLenum error_ = GL_NO_ERROR;
  bool inBeginEnd_ = false;
  GLenum beginMode_ = 0;
  int beginStart_ = 0;
  bool viewportInitialised_ = false;

  std::vector<RawVertex> batch_;
  std::vector<Prim> prims_;
  bool batchIndexed_ = false;
  // The reference's vertex format: attributes given since the last flush. A
  // colour given only before the first glBegin of a batch is not per-vertex.
  bool formatHasPosition_ = false;
  bool formatHasColor_ = false;
  bool storedSinceFlush_ = false;  // a glEnd stored vertices since the last full flush
  bool batchFromArrays_ = false;  // the batch came from glDrawArrays/glDrawElements
  BatchInputs batchInputs() const;

  struct AttribEntry {
    GLbitfield mask = 0;
    GLState state;
    GLuint listBase = 0;
    std::vector<bool> enables;  // the enable group, in its restore order
    eval::Grid evalGrid;        // the evaluator group's grid (the maps are not in any group)
    GLbitfield outerPopAttribState = 0;
  };
  struct ClientAttribEntry {
    GLbitfield mask = 0;
    PixelStoreModes pack, unpack;
    ClientArrays arrays;
  };
  std::vector<AttribEntry> attribStack_;
  GLbitfield popAttribState_ = 0;
  std::vector<ClientAttribEntry> clientAttribStack_;

  BitmapCache bitmapCache_;
  std::array<uint32_t, 32> uploadedStipple_{};
  std::array<uint32_t, 32> stippleRows_{};
  bool stippleUploaded_ = false;
  DisplayListStore lists_;
  ListCompiler compile_;
  GLuint listBase_ = 0;
  int listDepth_ = 0;

  DerivedState derived_;
  bool derivedValid_ = false;
  std::vector<ProcessedVertex> processed_;
  size_t processedCount_ = 0;  // vertices of batch_ already lit (material changes inside Begin/End)
  PipelineScratch scratch_;
  raster::LineStipple lineStipple_;
};

// The calling thread's current engine (nullptr if none).
Engine* currentEngine();
void setCurrentEngine(Engine* engine);

}  // namespace fgl

// First statement of a command that display lists compile: while a list is
// being compiled, the call is stored with copies of its (by-value) arguments
// and, unless the list is GL_COMPILE_AND_EXECUTE, not executed now.
// Records the attribute group `groups` as changed when `member` (the part of the
// state it covers) is different at the end of the enclosing setter.
#define FGL_TOUCH(member, groups) \
  TouchIfChanged<std::decay_t<decltype(member)>> touch_ { *this, groups, member }

#define FGL_COMPILED(...)                                                                  \
  do {                                                                                     \
    if (compile_.active && !recordCompiled([=](::fgl::Engine& e_) { e_.__VA_ARGS__; })) return; \
  } while (0)
