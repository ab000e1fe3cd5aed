// Fuzz target: the comparator and its diff image on two small decoded images made from the
// bytes (sizes from the first four bytes, up to 40 x 40 each, so that size mismatches occur
// too; pixels from the rest, cycled). Every metric must stay within its range.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "common/image/compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 5) return 0;
  auto make = [&](int w, int h, size_t offset) {
    lab::Image img = lab::Image::blank(w, h);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = data[4 + (offset + i) % (size - 4)];
    return img;
  };
  const int w1 = 1 + data[0] % 40, h1 = 1 + data[1] % 40;
  // Mostly the same size (the interesting case), sometimes another one.
  const int w2 = data[2] < 200 ? w1 : 1 + data[2] % 40, h2 = data[3] < 200 ? h1 : 1 + data[3] % 40;
  const lab::Image a = make(w1, h1, 0), b = make(w2, h2, size / 2);
  const lab::CompareResult r = lab::compareImages(a, b);
  if (r.sizeMismatch != (w1 != w2 || h1 != h2)) std::abort();
  if (!r.sizeMismatch) {
    if (r.bad < 0 || r.bad > r.differing || r.forgiven + r.bad != r.differing) std::abort();
    if (r.differing > (long long)w1 * h1 || r.content > (long long)w1 * h1) std::abort();
    if (!(r.rmse >= 0 && r.rmse <= 255) || std::isnan(r.badFraction)) std::abort();
    const lab::Image d = lab::diffImage(a, b, r);
    if (d.pixels.size() != size_t(d.width) * size_t(d.height) * 4) std::abort();
  }
  (void)lab::toJson(r).dump(0);
  (void)lab::summaryLine(r);
  return 0;
}
