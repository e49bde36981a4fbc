// GLUT fonts. The font handles are the addresses of exported data symbols, as
// in freeglut on Linux (GLUT_BITMAP_9_BY_15 is &glutBitmap9By15, ...); the
// small integers Windows GLUT uses as handles are accepted too.
//
// Bitmap glyphs are drawn with glBitmap at the current raster position, as
// GLUT does. glBitmap is looked up through OSMesaGetProcAddress so that the
// same code runs on both back ends; when the GL has no glBitmap (fixedgl does
// not implement it yet) bitmap text is not drawn and a warning is printed once.
#include <GL/gl.h>

#include <cstdint>
#include <cstring>

#include "glut_internal.hpp"

namespace {

struct BitmapGlyph {
  uint8_t width, height;
  int8_t xorig, yorig;  // glBitmap origin (the glyph's lower-left is at raster - orig)
  uint8_t advance;
  uint16_t offset;  // into the font's bits: rows bottom first, (width + 7) / 8 bytes each
};

struct BitmapFontData {
  const char* name;
  int height;  // line height: ascent + descent
  const BitmapGlyph* glyphs;
  const uint8_t* bits;
};

struct StrokeLineData {
  uint16_t first, count;
};

struct StrokeGlyphData {
  int8_t left, right;  // Hershey margins
  uint16_t firstLine, lineCount;
};

#include "font_data.inc"

// Hershey Roman Simplex scaled to GLUT's stroke-font units: capitals are
// 21 Hershey units = 100 units tall; the font spans 32 Hershey units.
constexpr float kStrokeScale = 100.0f / 21.0f;
constexpr int kHersheyBaseline = 9;
constexpr int kMonoWidth = 22;  // 104.76 units

struct StrokeFont {
  const char* name;
  bool mono;
};
const StrokeFont kRoman = {"Roman", false};
const StrokeFont kMonoRoman = {"MonoRoman", true};

}  // namespace

extern "C" {
// The exported font handles (8-byte data objects, like freeglut's).
void* glutStrokeRoman = const_cast<StrokeFont*>(&kRoman);
void* glutStrokeMonoRoman = const_cast<StrokeFont*>(&kMonoRoman);
void* glutBitmap9By15 = const_cast<BitmapFontData*>(&k9By15);
void* glutBitmap8By13 = const_cast<BitmapFontData*>(&k8By13);
void* glutBitmapTimesRoman10 = const_cast<BitmapFontData*>(&kTimesRoman10);
void* glutBitmapTimesRoman24 = const_cast<BitmapFontData*>(&kTimesRoman24);
void* glutBitmapHelvetica10 = const_cast<BitmapFontData*>(&kHelvetica10);
void* glutBitmapHelvetica12 = const_cast<BitmapFontData*>(&kHelvetica12);
void* glutBitmapHelvetica18 = const_cast<BitmapFontData*>(&kHelvetica18);
}

namespace {

const BitmapFontData* bitmapFont(void* font, const char* function) {
  const uintptr_t h = reinterpret_cast<uintptr_t>(font);
  if (font == &glutBitmap9By15 || h == 2) return &k9By15;
  if (font == &glutBitmap8By13 || h == 3) return &k8By13;
  if (font == &glutBitmapTimesRoman10 || h == 4) return &kTimesRoman10;
  if (font == &glutBitmapTimesRoman24 || h == 5) return &kTimesRoman24;
  if (font == &glutBitmapHelvetica10 || h == 6) return &kHelvetica10;
  if (font == &glutBitmapHelvetica12 || h == 7) return &kHelvetica12;
  if (font == &glutBitmapHelvetica18 || h == 8) return &kHelvetica18;
  fglut::warning("%s: bitmap font 0x%08lx not found. Make sure you're not passing a stroke font.", function,
                 static_cast<unsigned long>(h));
  return nullptr;
}

const StrokeFont* strokeFont(void* font, const char* function) {
  const uintptr_t h = reinterpret_cast<uintptr_t>(font);
  if (font == &glutStrokeRoman || h == 0) return &kRoman;
  if (font == &glutStrokeMonoRoman || h == 1) return &kMonoRoman;
  fglut::warning("%s: stroke font 0x%08lx not found. Make sure you're not passing a bitmap font.", function,
                 static_cast<unsigned long>(h));
  return nullptr;
}

using BitmapFn = void (*)(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, const GLubyte*);

BitmapFn glBitmapFn() {
  // Resolved once per context family: both back ends answer OSMesaGetProcAddress.
  static BitmapFn fn = reinterpret_cast<BitmapFn>(OSMesaGetProcAddress("glBitmap"));
  static bool warned = false;
  if (!fn && !warned) {
    warned = true;
    fglut::warning("this GL has no glBitmap (fixedgl does not implement it yet): bitmap text is not drawn");
  }
  return fn;
}

// glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT) by hand (not every GL has it).
class UnpackState {
 public:
  UnpackState() {
    for (int i = 0; i < kCount; ++i) glGetIntegerv(kNames[i], &saved_[i]);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~UnpackState() {
    for (int i = 0; i < kCount; ++i) glPixelStorei(kNames[i], saved_[i]);
  }
  UnpackState(const UnpackState&) = delete;
  UnpackState& operator=(const UnpackState&) = delete;

 private:
  static constexpr int kCount = 6;
  static constexpr GLenum kNames[kCount] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
                                            GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT};
  GLint saved_[kCount] = {};
};

void drawBitmapGlyph(BitmapFn fn, const BitmapFontData* f, int c) {
  const BitmapGlyph& g = f->glyphs[c];
  fn(g.width, g.height, float(g.xorig), float(g.yorig), float(g.advance), 0.0f, f->bits + g.offset);
}

const StrokeGlyphData* strokeGlyph(int c) {
  if (c < 32 || c > 127) return nullptr;
  return &kHersheyGlyphs[c - 32];
}

float strokeAdvance(const StrokeFont* f, const StrokeGlyphData* g) {
  return float(f->mono ? kMonoWidth : g->right - g->left) * kStrokeScale;
}

void drawStrokeGlyph(const StrokeFont* f, const StrokeGlyphData* g) {
  // Mono: each glyph centred in a cell kMonoWidth wide.
  const float shift = f->mono ? 0.5f * float(kMonoWidth - (g->right - g->left)) : 0.0f;
  const bool dots = fglut::state().strokeJoinDots != 0;
  for (int l = 0; l < g->lineCount; ++l) {
    const StrokeLineData& line = kHersheyLines[g->firstLine + l];
    for (int pass = 0; pass < (dots ? 2 : 1); ++pass) {
      glBegin(pass == 0 ? GL_LINE_STRIP : GL_POINTS);
      for (int k = 0; k < line.count; ++k) {
        const int8_t* p = kHersheyPoints[line.first + k];
        glVertex2f((float(p[0] - g->left) + shift) * kStrokeScale, float(kHersheyBaseline - p[1]) * kStrokeScale);
      }
      glEnd();
    }
  }
  glTranslatef(strokeAdvance(f, g), 0.0f, 0.0f);
}

}  // namespace

extern "C" {

void glutBitmapCharacter(void* font, int character) {
  const BitmapFontData* f = bitmapFont(font, "glutBitmapCharacter");
  if (!f || character < 1 || character > 255) return;
  BitmapFn fn = glBitmapFn();
  if (!fn) return;
  UnpackState unpack;
  drawBitmapGlyph(fn, f, character);
}

void glutBitmapString(void* font, const unsigned char* string) {
  const BitmapFontData* f = bitmapFont(font, "glutBitmapString");
  if (!f || !string || !*string) return;
  BitmapFn fn = glBitmapFn();
  if (!fn) return;
  UnpackState unpack;
  float x = 0.0f;
  for (const unsigned char* s = string; *s; ++s) {
    if (*s == '\n') {
      fn(0, 0, 0.0f, 0.0f, -x, -float(f->height), nullptr);
      x = 0.0f;
    } else {
      drawBitmapGlyph(fn, f, *s);
      x += float(f->glyphs[*s].advance);
    }
  }
}

int glutBitmapWidth(void* font, int character) {
  const BitmapFontData* f = bitmapFont(font, "glutBitmapWidth");
  if (!f || character < 0 || character > 255) return 0;
  return f->glyphs[character].advance;
}

int glutBitmapLength(void* font, const unsigned char* string) {
  const BitmapFontData* f = bitmapFont(font, "glutBitmapLength");
  if (!f || !string) return 0;
  int length = 0, line = 0;
  for (const unsigned char* s = string; *s; ++s) {
    if (*s == '\n') {
      if (line > length) length = line;
      line = 0;
    } else {
      line += f->glyphs[*s].advance;
    }
  }
  return line > length ? line : length;
}

int glutBitmapHeight(void* font) {
  const BitmapFontData* f = bitmapFont(font, "glutBitmapHeight");
  return f ? f->height : 0;
}

void glutStrokeCharacter(void* font, int character) {
  const StrokeFont* f = strokeFont(font, "glutStrokeCharacter");
  const StrokeGlyphData* g = strokeGlyph(character);
  if (!f || !g) return;
  drawStrokeGlyph(f, g);
}

void glutStrokeString(void* font, const unsigned char* string) {
  const StrokeFont* f = strokeFont(font, "glutStrokeString");
  if (!f || !string) return;
  float length = 0.0f;
  const float height = 32.0f * kStrokeScale;
  for (const unsigned char* s = string; *s; ++s) {
    if (*s == '\n') {
      glTranslatef(-length, -height, 0.0f);
      length = 0.0f;
    } else if (const StrokeGlyphData* g = strokeGlyph(*s)) {
      drawStrokeGlyph(f, g);
      length += strokeAdvance(f, g);
    }
  }
}

GLfloat glutStrokeWidthf(void* font, int character) {
  const StrokeFont* f = strokeFont(font, "glutStrokeWidth");
  const StrokeGlyphData* g = strokeGlyph(character);
  return f && g ? strokeAdvance(f, g) : 0.0f;
}

int glutStrokeWidth(void* font, int character) { return static_cast<int>(glutStrokeWidthf(font, character) + 0.5f); }

GLfloat glutStrokeLengthf(void* font, const unsigned char* string) {
  const StrokeFont* f = strokeFont(font, "glutStrokeLength");
  if (!f || !string) return 0.0f;
  float length = 0.0f, line = 0.0f;
  for (const unsigned char* s = string; *s; ++s) {
    if (*s == '\n') {
      if (line > length) length = line;
      line = 0.0f;
    } else if (const StrokeGlyphData* g = strokeGlyph(*s)) {
      line += strokeAdvance(f, g);
    }
  }
  return line > length ? line : length;
}

int glutStrokeLength(void* font, const unsigned char* string) {
  return static_cast<int>(glutStrokeLengthf(font, string) + 0.5f);
}

GLfloat glutStrokeHeight(void* font) {
  const StrokeFont* f = strokeFont(font, "glutStrokeHeight");
  return f ? 32.0f * kStrokeScale : 0.0f;
}

}  // extern "C"
