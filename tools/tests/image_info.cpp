// image_info FILE...: prints "WIDTHxHEIGHTxCHANNELS" per image (OpenImageIO), so
// the tool tests can check the size of the PNGs they produce. Exit 1 if one is unreadable.
#include <OpenImageIO/imageio.h>

#include <cstdio>

int main(int argc, char** argv) {
  int rc = 0;
  for (int i = 1; i < argc; ++i) {
    auto in = OIIO::ImageInput::open(argv[i]);
    if (!in) {
      std::printf("%s: unreadable: %s\n", argv[i], OIIO::geterror().c_str());
      rc = 1;
      continue;
    }
    const OIIO::ImageSpec& s = in->spec();
    std::printf("%s: %dx%dx%d\n", argv[i], s.width, s.height, s.nchannels);
    in->close();
  }
  return argc > 1 ? rc : 2;
}
