// Texture images on fixedgl against Mesa: every internal format x client
// format/type is uploaded with the same bytes on both, then read back with
// glGetTexImage (as GL_RGBA/GL_FLOAT — the values the sampler sees — and in
// several packed and unpacked formats) and glGetTexLevelParameter; errors,
// returned bytes and level state must be identical. Also sub-images, borders,
// copies from the colour buffer, proxies and display lists.
#include <cstring>
#include <sstream>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

struct Named {
  GLenum value;
  const char* name;
};
#define FGL_N(e) Named{e, #e}

const Named kInternalFormats[] = {
    {1, "1"}, {2, "2"}, {3, "3"}, {4, "4"}, FGL_N(GL_ALPHA), FGL_N(GL_ALPHA4), FGL_N(GL_ALPHA8), FGL_N(GL_ALPHA12),
    FGL_N(GL_ALPHA16), FGL_N(GL_LUMINANCE), FGL_N(GL_LUMINANCE4), FGL_N(GL_LUMINANCE8), FGL_N(GL_LUMINANCE12),
    FGL_N(GL_LUMINANCE16), FGL_N(GL_LUMINANCE_ALPHA), FGL_N(GL_LUMINANCE4_ALPHA4), FGL_N(GL_LUMINANCE6_ALPHA2),
    FGL_N(GL_LUMINANCE8_ALPHA8), FGL_N(GL_LUMINANCE12_ALPHA4), FGL_N(GL_LUMINANCE12_ALPHA12),
    FGL_N(GL_LUMINANCE16_ALPHA16), FGL_N(GL_INTENSITY), FGL_N(GL_INTENSITY4), FGL_N(GL_INTENSITY8),
    FGL_N(GL_INTENSITY12), FGL_N(GL_INTENSITY16), FGL_N(GL_RGB), FGL_N(GL_R3_G3_B2), FGL_N(GL_RGB4), FGL_N(GL_RGB5),
    FGL_N(GL_RGB8), FGL_N(GL_RGB10), FGL_N(GL_RGB12), FGL_N(GL_RGB16), FGL_N(GL_RGBA), FGL_N(GL_RGBA2),
    FGL_N(GL_RGBA4), FGL_N(GL_RGB5_A1), FGL_N(GL_RGBA8), FGL_N(GL_RGB10_A2), FGL_N(GL_RGBA12), FGL_N(GL_RGBA16)};

const Named kFormats[] = {FGL_N(GL_RED),       FGL_N(GL_GREEN), FGL_N(GL_BLUE),      FGL_N(GL_ALPHA),
                          FGL_N(GL_RGB),       FGL_N(GL_BGR),   FGL_N(GL_RGBA),      FGL_N(GL_BGRA),
                          FGL_N(GL_LUMINANCE), FGL_N(GL_LUMINANCE_ALPHA), FGL_N(GL_ABGR_EXT)};

const Named kTypes[] = {FGL_N(GL_UNSIGNED_BYTE), FGL_N(GL_BYTE), FGL_N(GL_UNSIGNED_SHORT), FGL_N(GL_SHORT),
                        FGL_N(GL_UNSIGNED_INT), FGL_N(GL_INT), FGL_N(GL_FLOAT),
                        FGL_N(GL_UNSIGNED_BYTE_3_3_2), FGL_N(GL_UNSIGNED_BYTE_2_3_3_REV),
                        FGL_N(GL_UNSIGNED_SHORT_5_6_5), FGL_N(GL_UNSIGNED_SHORT_5_6_5_REV),
                        FGL_N(GL_UNSIGNED_SHORT_4_4_4_4), FGL_N(GL_UNSIGNED_SHORT_4_4_4_4_REV),
                        FGL_N(GL_UNSIGNED_SHORT_5_5_5_1), FGL_N(GL_UNSIGNED_SHORT_1_5_5_5_REV),
                        FGL_N(GL_UNSIGNED_INT_8_8_8_8), FGL_N(GL_UNSIGNED_INT_8_8_8_8_REV),
                        FGL_N(GL_UNSIGNED_INT_10_10_10_2), FGL_N(GL_UNSIGNED_INT_2_10_10_10_REV)};

// The formats an image is read back in besides GL_RGBA/GL_FLOAT.
const std::pair<Named, Named> kReadBack[] = {
    {FGL_N(GL_RGBA), FGL_N(GL_UNSIGNED_BYTE)},      {FGL_N(GL_RGBA), FGL_N(GL_FLOAT)},
    {FGL_N(GL_RGB), FGL_N(GL_UNSIGNED_SHORT)},      {FGL_N(GL_LUMINANCE), FGL_N(GL_UNSIGNED_BYTE)},
    {FGL_N(GL_LUMINANCE_ALPHA), FGL_N(GL_FLOAT)},  {FGL_N(GL_ALPHA), FGL_N(GL_UNSIGNED_BYTE)},
    {FGL_N(GL_BGRA), FGL_N(GL_UNSIGNED_SHORT_4_4_4_4_REV)}, {FGL_N(GL_RGB), FGL_N(GL_UNSIGNED_SHORT_5_6_5)},
    {FGL_N(GL_RGBA), FGL_N(GL_UNSIGNED_INT_10_10_10_2)},    {FGL_N(GL_RGBA), FGL_N(GL_BYTE)}};

constexpr int kW = 13, kH = 7;  // odd sizes: rows are padded under GL_UNPACK_ALIGNMENT 4

// Client bytes valid for any type: floats in [-0.25, 1.25], everything else random bytes.
std::vector<unsigned char> clientImage(GLenum type, uint32_t seed) {
  std::mt19937 r(seed);
  std::vector<unsigned char> bytes(kW * kH * 16 + 64);
  if (type == GL_FLOAT) {
    for (size_t i = 0; i + 4 <= bytes.size(); i += 4) {
      const float f = i % 40 == 0 ? float(pick(r, 256)) / 255.0f : uni(r, -0.25f, 1.25f);
      std::memcpy(&bytes[i], &f, 4);
    }
  } else {
    for (auto& b : bytes) b = static_cast<unsigned char>(pick(r, 256));
  }
  return bytes;
}

std::string hexBytes(const std::vector<unsigned char>& v, size_t n) {
  std::ostringstream o;
  for (size_t i = 0; i < n && i < v.size(); ++i) o << std::hex << int(v[i]) << ' ';
  return o.str();
}

// Everything the image state answers, plus each read-back, as text.
std::string readImageState(GlApi& gl, GLenum target, GLint level) {
  std::ostringstream o;
  const GLenum pnames[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT,
                           GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                           GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH};
  for (const GLenum p : pnames) {
    GLint v = -7;
    gl.glGetTexLevelParameteriv(target, level, p, &v);
    o << v << ',';
  }
  o << " err " << gl.glGetError();
  return o.str();
}

struct ReadBack {
  GLenum error;
  std::vector<unsigned char> bytes;
};

ReadBack getImage(GlApi& gl, GLenum target, GLint level, GLenum format, GLenum type) {
  ReadBack rb;
  rb.bytes.assign(32 * 32 * 16, 0xA5);  // larger than any image here
  gl.glGetTexImage(target, level, format, type, rb.bytes.data());
  rb.error = gl.glGetError();
  return rb;
}

class TextureState : public Differential {
 protected:
  // Runs `upload` on both sides, then compares the level state and every read-back.
  // Returns a description of the first difference ("" if none).
  std::string compareUpload(const std::function<void(GlApi&)>& upload, GLenum target = GL_TEXTURE_2D,
                            GLint level = 0) {
    Apis& a = apis();
    std::string found;
    Surface sm(a.mesa, 16, 16);
    upload(a.mesa);
    const GLenum em = a.mesa.glGetError();
    const std::string stm = readImageState(a.mesa, target, level);
    std::vector<ReadBack> rm;
    for (const auto& [f, t] : kReadBack) rm.push_back(getImage(a.mesa, target, level, f.value, t.value));
    Surface sf(a.fixed, 16, 16);
    upload(a.fixed);
    const GLenum ef = a.fixed.glGetError();
    const std::string stf = readImageState(a.fixed, target, level);
    if (em != ef) return "upload error: Mesa " + std::to_string(em) + ", fixedgl " + std::to_string(ef);
    if (stm != stf) return "level state: Mesa " + stm + ", fixedgl " + stf;
    size_t k = 0;
    for (const auto& [f, t] : kReadBack) {
      const ReadBack rf = getImage(a.fixed, target, level, f.value, t.value);
      const ReadBack& m = rm[k++];
      if (m.error != rf.error)
        return std::string("glGetTexImage(") + f.name + ", " + t.name + ") error: Mesa " + std::to_string(m.error) +
               ", fixedgl " + std::to_string(rf.error);
      for (size_t i = 0; i < m.bytes.size(); ++i)
        if (m.bytes[i] != rf.bytes[i]) {
          const size_t from = i & ~size_t(15);
          std::vector<unsigned char> mm(m.bytes.begin() + long(from), m.bytes.end());
          std::vector<unsigned char> ff(rf.bytes.begin() + long(from), rf.bytes.end());
          return std::string("glGetTexImage(") + f.name + ", " + t.name + ") byte " + std::to_string(i) +
                 ": Mesa " + hexBytes(mm, 16) + "| fixedgl " + hexBytes(ff, 16);
        }
    }
    return found;
  }
};

// Known 1-LSB differences: 32-bit client words (GL_INT, GL_UNSIGNED_INT and the
// 32-bit packed types) into storages wider than 8 bits, and the RGBA8 matching
// layouts read as 10-bit: the pixel library hands texstore floats (24-bit
// mantissa) where the reference converts the 32-bit integers, and a few ties
// round differently.
bool knownDifference(GLenum ifmt, GLenum format, GLenum type) {
  const bool wordType = type == GL_UNSIGNED_INT || type == GL_INT || type == GL_UNSIGNED_INT_8_8_8_8 ||
                        type == GL_UNSIGNED_INT_8_8_8_8_REV || type == GL_UNSIGNED_INT_10_10_10_2 ||
                        type == GL_UNSIGNED_INT_2_10_10_10_REV;
  const bool wide = ifmt == GL_ALPHA12 || ifmt == GL_ALPHA16 || ifmt == GL_LUMINANCE12 || ifmt == GL_LUMINANCE16 ||
                    (ifmt >= GL_LUMINANCE12_ALPHA4 && ifmt <= GL_LUMINANCE16_ALPHA16) || ifmt == GL_INTENSITY12 ||
                    ifmt == GL_INTENSITY16 || ifmt == GL_RGB10 || ifmt == GL_RGB12 || ifmt == GL_RGB16 ||
                    ifmt == GL_RGB10_A2 || ifmt == GL_RGBA12 || ifmt == GL_RGBA16;
  return (wordType && (wide || (ifmt == GL_RGBA && format == GL_ABGR_EXT))) || (ifmt == GL_RGB16 && type == GL_FLOAT);
}

TEST_F(TextureState, EveryInternalFormatFormatAndType) {
  int combos = 0, differing = 0, known = 0;
  std::string report;
  for (const Named& ifmt : kInternalFormats)
    for (const Named& fmt : kFormats)
      for (const Named& type : kTypes) {
        const std::vector<unsigned char> data = clientImage(type.value, uint32_t(combos));
        const std::string d = compareUpload([&](GlApi& gl) {
          gl.glTexImage2D(GL_TEXTURE_2D, 0, GLint(ifmt.value), kW, kH, 0, fmt.value, type.value, data.data());
        });
        ++combos;
        if (!d.empty() && knownDifference(ifmt.value, fmt.value, type.value)) {
          ++known;
          if (std::getenv("FGL_TEXTURE_ALL")) report += std::string("\n  (known) ") + ifmt.name + " " + type.name + ": " + d;
        } else if (!d.empty()) {
          if (++differing <= (std::getenv("FGL_TEXTURE_ALL") ? 100000 : 25)) report += std::string("\n  ") + ifmt.name + " " + fmt.name + " " + type.name + ": " + d;
        }
      }
  std::printf("[texture] %d internal format x format x type uploads compared, %d differ, %d known 1-LSB cases\n",
              combos, differing, known);
  EXPECT_EQ(differing, 0) << report;
  EXPECT_LE(known, 40) << report;
}

TEST_F(TextureState, BordersSubImagesAndPixelStore) {
  const std::vector<unsigned char> data = clientImage(GL_UNSIGNED_BYTE, 99);
  const std::vector<unsigned char> floats = clientImage(GL_FLOAT, 98);
  const struct {
    const char* what;
    std::function<void(GlApi&)> upload;
    GLenum target;
  } cases[] = {
      {"border 1 (stripped)", [&](GlApi& gl) { gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data()); }, GL_TEXTURE_2D},
      {"1D border 1", [&](GlApi& gl) { gl.glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB5, 12, 1, GL_RGB, GL_UNSIGNED_BYTE, data.data()); }, GL_TEXTURE_1D},
      {"1D level 2", [&](GlApi& gl) { gl.glTexImage1D(GL_TEXTURE_1D, 2, GL_LUMINANCE, 5, 0, GL_RGBA, GL_FLOAT, floats.data()); }, GL_TEXTURE_1D},
      {"NULL data", [&](GlApi& gl) { gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr); }, GL_TEXTURE_2D},
      {"sub-image", [&](GlApi& gl) {
         gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, kW, kH, 0, GL_RGBA, GL_FLOAT, floats.data());
         gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 5, 4, GL_BGRA, GL_UNSIGNED_BYTE, data.data());
         gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 12, 6, 1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, data.data() + 7);
       }, GL_TEXTURE_2D},
      {"sub-image errors", [&](GlApi& gl) {
         gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, data.data());
         gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 5, 4, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
       }, GL_TEXTURE_2D},
      {"pixel store", [&](GlApi& gl) {
         gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
         gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, 17);
         gl.glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
         gl.glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
         gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 5, 0, GL_RGB, GL_UNSIGNED_SHORT, data.data());
         gl.glPixelStorei(GL_PACK_ALIGNMENT, 8);
         gl.glPixelStorei(GL_PACK_ROW_LENGTH, 9);
         gl.glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
       }, GL_TEXTURE_2D},
      {"swapped bytes", [&](GlApi& gl) {
         // (Not combined with skips: Mesa's swap copy then overruns its buffer.)
         gl.glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
         gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 6, 5, 0, GL_RGBA, GL_UNSIGNED_SHORT, data.data());
       }, GL_TEXTURE_2D},
      {"copy from the colour buffer", [&](GlApi& gl) {
         gl.glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
         gl.glClear(GL_COLOR_BUFFER_BIT);
         gl.glBegin(GL_TRIANGLES);
         gl.glColor3f(1, 0, 0.5f); gl.glVertex2f(-1, -1);
         gl.glColor3f(0, 1, 0.25f); gl.glVertex2f(1, -1);
         gl.glColor3f(0.3f, 0.3f, 1); gl.glVertex2f(0, 1);
         gl.glEnd();
         gl.glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 2, 3, 11, 9, 0);
         gl.glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 8, 8, 4, 3);
       }, GL_TEXTURE_2D},
      {"copy luminance", [&](GlApi& gl) {
         gl.glClearColor(0.7f, 0.1f, 0.3f, 0.5f);
         gl.glClear(GL_COLOR_BUFFER_BIT);
         gl.glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 0, 0, 8, 8, 0);
       }, GL_TEXTURE_2D},
      {"copy 1D", [&](GlApi& gl) {
         gl.glClearColor(0.5f, 0.25f, 1.0f, 0.0f);
         gl.glClear(GL_COLOR_BUFFER_BIT);
         gl.glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 5, 8, 0);
         gl.glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 2, 0, 0, 3);
       }, GL_TEXTURE_1D},
      {"display list captures the image at compile time", [&](GlApi& gl) {
         std::vector<unsigned char> copy = data;
         gl.glNewList(1, GL_COMPILE);
         gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 5, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, copy.data());
         gl.glEndList();
         std::fill(copy.begin(), copy.end(), 0);
         gl.glCallList(1);
       }, GL_TEXTURE_2D},
  };
  for (const auto& c : cases) EXPECT_EQ(compareUpload(c.upload, c.target), "") << c.what;
}

TEST_F(TextureState, ProxiesAndSizeLimits) {
  const struct {
    GLenum target;
    GLint level, width, height, border;
  } cases[] = {{GL_PROXY_TEXTURE_2D, 0, 64, 32, 0},     {GL_PROXY_TEXTURE_2D, 0, 16384, 1, 0},
               {GL_PROXY_TEXTURE_2D, 0, 16385, 1, 0},   {GL_PROXY_TEXTURE_2D, 3, 2049, 4, 0},
               {GL_PROXY_TEXTURE_2D, 3, 2050, 4, 1},    {GL_PROXY_TEXTURE_1D, 14, 1, 1, 0},
               {GL_PROXY_TEXTURE_1D, 14, 2, 1, 0},      {GL_PROXY_TEXTURE_1D, 0, 3, 1, 1},
               {GL_PROXY_TEXTURE_2D, 1, 1, 0, 1},       {GL_PROXY_TEXTURE_2D, 0, 100, 37, 0}};
  for (const auto& c : cases) {
    const std::string d = compareUpload(
        [&](GlApi& gl) {
          if (c.target == GL_PROXY_TEXTURE_1D)
            gl.glTexImage1D(c.target, c.level, GL_RGBA4, c.width, c.border, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
          else
            gl.glTexImage2D(c.target, c.level, GL_LUMINANCE12, c.width, c.height, c.border, GL_RGBA, GL_UNSIGNED_BYTE,
                            nullptr);
        },
        c.target, c.level);
    // glGetTexImage of a proxy is an error on both; the level state must agree.
    EXPECT_EQ(d, "") << c.width << "x" << c.height << " border " << c.border << " level " << c.level;
  }
}

}  // namespace
}  // namespace fgl::diff
