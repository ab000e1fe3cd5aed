// Fuzz target: the image reader (common/image/image.cpp) on arbitrary bytes, everything after
// the path checks: the format sniffing, the header checks (PNG or JPEG, 1-4 channels, the size
// limits) and libpng's / libjpeg's decoding with our error handlers. Whatever it is given, it
// returns a result; a picture it accepts has exactly width x height RGBA pixels.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/image/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lab::Image img;
  const lab::ReadResult r = lab::readImageBytes(std::string(reinterpret_cast<const char*>(data), size), img);
  if (r.ok) {
    if (img.width <= 0 || img.height <= 0 || img.width > lab::kMaxImageSide || img.height > lab::kMaxImageSide) std::abort();
    if (img.pixels.size() != size_t(img.width) * size_t(img.height) * 4) std::abort();
  } else if (r.error.empty() || !img.pixels.empty()) {
    std::abort();  // a refusal always says why, and keeps no pixels
  }
  return 0;
}
