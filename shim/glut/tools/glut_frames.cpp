// fixedgl_glut_frames: checks and compares the frame folders the headless GLUT writes.
//
//   fixedgl_glut_frames check DIR N [--blank-before K]
//       DIR holds frame_0000.png .. frame_{N-1}.png, each readable and not blank
//       (more than one distinct colour), except frames before K, which may be
//       blank (a program that draws only on input). Exit 0 when all are; 1 otherwise.
//   fixedgl_glut_frames compare DIR_A DIR_B [--tolerance T] [--report-only]
//       Compares every frame_*.png of DIR_A with the same file in DIR_B pixel by
//       pixel; prints one line per frame (pixels differing, max channel delta)
//       and a summary "K of N frames identical". Exit 0 when every frame is
//       within the tolerance (default 0: identical), 1 otherwise; with
//       --report-only, 0 unless a frame is missing or unreadable (2).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> pixels;
};

bool load(const fs::path& path, Image* img, std::string* err) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    *err = OIIO::geterror();
    if (err->empty()) *err = "cannot open";
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  img->width = spec.width;
  img->height = spec.height;
  img->channels = spec.nchannels;
  img->pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, img->pixels.data());
  if (!ok) *err = in->geterror();
  in->close();
  return ok;
}

int usage() {
  std::fprintf(stderr,
               "usage: fixedgl_glut_frames check DIR N [--blank-before K]\n"
               "       fixedgl_glut_frames compare DIR_A DIR_B [--tolerance T] [--report-only]\n");
  return 2;
}

std::string frameName(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", i);
  return name;
}

int check(const fs::path& dir, int n, int blankBefore) {
  int bad = 0;
  for (int i = 0; i < n; ++i) {
    const fs::path p = dir / frameName(i);
    Image img;
    std::string err;
    if (!fs::exists(p)) {
      std::printf("%s: missing\n", p.c_str());
      ++bad;
      continue;
    }
    if (!load(p, &img, &err)) {
      std::printf("%s: unreadable: %s\n", p.c_str(), err.c_str());
      ++bad;
      continue;
    }
    const size_t px = size_t(img.width) * size_t(img.height), ch = size_t(img.channels);
    bool varied = false;
    for (size_t k = 1; k < px && !varied; ++k)
      for (size_t c = 0; c < ch; ++c)
        if (img.pixels[k * ch + c] != img.pixels[c]) varied = true;
    if (!varied && i >= blankBefore) {
      std::printf("%s: blank (%dx%d, one colour)\n", p.c_str(), img.width, img.height);
      ++bad;
    }
  }
  if (fs::exists(dir / frameName(n))) {
    std::printf("%s: more frames than the %d expected\n", dir.c_str(), n);
    ++bad;
  }
  std::printf("%d of %d frames present and not blank\n", n - bad, n);
  return bad ? 1 : 0;
}

int compare(const fs::path& a, const fs::path& b, int tolerance, bool reportOnly) {
  std::vector<std::string> names;
  if (!fs::is_directory(a) || !fs::is_directory(b)) {
    std::printf("compare: %s is not a folder\n", fs::is_directory(a) ? b.c_str() : a.c_str());
    return 2;
  }
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  int identical = 0, within = 0, broken = 0;
  for (const std::string& n : names) {
    Image ia, ib;
    std::string err;
    if (!load(a / n, &ia, &err)) {
      std::printf("%s: unreadable in %s: %s\n", n.c_str(), a.c_str(), err.c_str());
      ++broken;
      continue;
    }
    if (!fs::exists(b / n) || !load(b / n, &ib, &err)) {
      std::printf("%s: missing or unreadable in %s\n", n.c_str(), b.c_str());
      ++broken;
      continue;
    }
    if (ia.width != ib.width || ia.height != ib.height || ia.channels != ib.channels) {
      std::printf("%s: sizes differ (%dx%dx%d vs %dx%dx%d)\n", n.c_str(), ia.width, ia.height, ia.channels, ib.width,
                  ib.height, ib.channels);
      continue;
    }
    const size_t px = size_t(ia.width) * size_t(ia.height), ch = size_t(ia.channels);
    size_t differing = 0;
    int maxDelta = 0;
    for (size_t k = 0; k < px; ++k) {
      int d = 0;
      for (size_t c = 0; c < ch; ++c) d = std::max(d, std::abs(int(ia.pixels[k * ch + c]) - int(ib.pixels[k * ch + c])));
      if (d) ++differing;
      maxDelta = std::max(maxDelta, d);
    }
    if (!differing) {
      ++identical;
      ++within;
      std::printf("%s: identical\n", n.c_str());
    } else {
      if (maxDelta <= tolerance) ++within;
      std::printf("%s: %zu of %zu pixels differ, max channel delta %d\n", n.c_str(), differing, px, maxDelta);
    }
  }
  std::printf("%d of %zu frames identical\n", identical, names.size());
  if (names.empty() || broken) return 2;
  if (reportOnly) return 0;
  return within == int(names.size()) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string cmd = argv[1];
  if (cmd == "check" && (argc == 4 || (argc == 6 && std::string(argv[4]) == "--blank-before"))) {
    const int n = std::atoi(argv[3]);
    if (n < 1) return usage();
    return check(argv[2], n, argc == 6 ? std::atoi(argv[5]) : 0);
  }
  if (cmd == "compare" && argc >= 4) {
    int tolerance = 0;
    bool reportOnly = false;
    for (int i = 4; i < argc; ++i) {
      const std::string o = argv[i];
      if (o == "--tolerance" && i + 1 < argc)
        tolerance = std::atoi(argv[++i]);
      else if (o == "--report-only")
        reportOnly = true;
      else
        return usage();
    }
    return compare(argv[2], argv[3], tolerance, reportOnly);
  }
  return usage();
}
