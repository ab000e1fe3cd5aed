// Validates the comparator over every reference image: harmless copies must pass and
// deliberate mistakes must fail. Prints the detection rate per kind of mistake; exits 1 unless
// every mistake is caught and no harmless copy fails.
//
//   comparator_validation REFERENCE_ROOT [RENDER_ROOT]
// RENDER_ROOT/<chapter>/{softpipe,egl}/<scene>.png, when given, are compared as harmless too.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "common/image/compare.hpp"

namespace fs = std::filesystem;
using namespace lab;

namespace {

uint32_t background(const Image& img) {
  // The same rule as the comparator: the commonest border colour.
  std::map<uint32_t, int> n;
  for (int x = 0; x < img.width; ++x)
    for (int y : {0, img.height - 1}) {
      const uint8_t* p = img.at(x, y);
      n[(uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2]]++;
    }
  uint32_t best = 0;
  int bn = -1;
  for (auto& kv : n) if (kv.second > bn) { best = kv.first; bn = kv.second; }
  return best;
}

bool isBg(const uint8_t* p, uint32_t bg) {
  return p[0] == uint8_t(bg >> 16) && p[1] == uint8_t(bg >> 8) && p[2] == uint8_t(bg);
}

// The picture moved by (dx, dy); the strip it uncovers repeats the edge (as if the scene went on).
Image shifted(const Image& a, int dx, int dy) {
  Image b = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int sx = std::clamp(x - dx, 0, a.width - 1), sy = std::clamp(y - dy, 0, a.height - 1);
      std::copy_n(a.at(sx, sy), 4, b.at(x, y));
    }
  return b;
}

// Apply f to every drawn (non-background) pixel.
template <class F> Image onContent(const Image& a, F f) {
  const uint32_t bg = background(a);
  Image b = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!isBg(a.at(x, y), bg)) f(b.at(x, y));
  return b;
}

uint8_t clamp8(int v) { return uint8_t(std::clamp(v, 0, 255)); }

// A 12x12 hole where the drawing is densest.
Image holed(const Image& a) {
  const uint32_t bg = background(a);
  int bestX = 0, bestY = 0, best = -1;
  for (int y = 0; y + 12 <= a.height; y += 4)
    for (int x = 0; x + 12 <= a.width; x += 4) {
      int n = 0;
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i) n += !isBg(a.at(x + i, y + j), bg);
      if (n > best) { best = n; bestX = x; bestY = y; }
    }
  Image b = a;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      uint8_t* p = b.at(bestX + i, bestY + j);
      p[0] = uint8_t(bg >> 16); p[1] = uint8_t(bg >> 8); p[2] = uint8_t(bg);
    }
  return b;
}

Image flippedV(const Image& a) { Image b = a; flipRows(b); return b; }
Image flippedH(const Image& a) {
  Image b = a;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) std::copy_n(a.at(a.width - 1 - x, y), 4, b.at(x, y));
  return b;
}

bool samePixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (size_t i = 0; i < a.pixels.size(); i += 4)
    if (a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2]) return false;
  return true;
}

Image roundTrip(const Image& a, const fs::path& tmp, bool dropAlpha) {
  // Re-encode through a file: as RGB (alpha dropped) or as a fresh RGBA PNG.
  Image b = a;
  b.metadata.clear();
  std::string e = writePng(tmp.string(), b, PngSpeed::Fast);  // the level changes no pixel
  if (!e.empty()) { std::fprintf(stderr, "%s\n", e.c_str()); std::exit(2); }
  if (dropAlpha) {
    // Rewrite as 3 channels via the reader/writer pair: strip alpha in memory, then write RGB.
    Image c;
    readImage(tmp.string(), c);
    std::vector<uint8_t> rgb;
    for (size_t i = 0; i < c.pixels.size(); i += 4) rgb.insert(rgb.end(), {c.pixels[i], c.pixels[i + 1], c.pixels[i + 2]});
    writeRgbPng(tmp.string(), c.width, c.height, rgb);
  }
  Image out;
  ReadResult r = readImage(tmp.string(), out);
  if (!r.ok) { std::fprintf(stderr, "round trip failed: %s\n", r.error.c_str()); std::exit(2); }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: comparator_validation REFERENCE_ROOT [RENDER_ROOT]\n");
    return 2;
  }
  const fs::path refs(argv[1]);
  const fs::path renders = argc > 2 ? fs::path(argv[2]) : fs::path();
  const fs::path tmp = fs::temp_directory_path() / ("lab_validation_" + std::to_string(::getpid()) + ".png");
  std::map<std::string, std::pair<int, int>> caught;    // kind -> (caught, total)
  std::map<std::string, std::pair<int, int>> harmless;  // kind -> (passed, total)
  std::vector<std::string> problems;
  std::mt19937 rng(12345);

  std::vector<fs::path> files;
  for (auto& ch : fs::directory_iterator(refs))
    if (ch.is_directory())
      for (auto& f : fs::directory_iterator(ch.path()))
        if (f.path().extension() == ".png") files.push_back(f.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) { std::fprintf(stderr, "no reference images under %s\n", refs.c_str()); return 2; }

  for (const auto& file : files) {
    Image ref;
    if (!readImage(file.string(), ref).ok) { std::fprintf(stderr, "cannot read %s\n", file.c_str()); return 2; }
    CompareOptions opt;
    if (const std::string tol = CompareOptions::fileFor(file.string()); !tol.empty()) opt.load(tol);
    const std::string name = file.parent_path().filename().string() + "/" + file.stem().string();

    auto expectPass = [&](const std::string& kind, const Image& test) {
      auto r = compareImages(ref, test, opt);
      auto& h = harmless[kind];
      h.second++;
      if (r.verdict != CompareResult::Verdict::Fail) h.first++;
      else problems.push_back("harmless " + kind + " of " + name + " FAILED: " + r.reason);
    };
    auto expectFail = [&](const std::string& kind, const Image& test) {
      if (samePixels(ref, test)) return;  // this mistake changes nothing in this picture
      auto r = compareImages(ref, test, opt);
      auto& c = caught[kind];
      c.second++;
      if (r.verdict == CompareResult::Verdict::Fail) c.first++;
      else problems.push_back("mistake " + kind + " of " + name + " MISSED: " + r.verdictName() + " " + r.reason);
    };

    expectPass("identical", ref);
    Image noisy = ref;
    for (size_t i = 0; i < noisy.pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c) noisy.pixels[i + size_t(c)] = clamp8(int(noisy.pixels[i + size_t(c)]) + int(rng() % 3) - 1);
    expectPass("+-1 noise", noisy);
    expectPass("alpha dropped", roundTrip(ref, tmp, true));
    expectPass("re-encoded", roundTrip(ref, tmp, false));
    expectPass("shifted 1 px", shifted(ref, 1, 0));
    if (!renders.empty()) {
      for (const char* backend : {"softpipe", "egl"}) {
        fs::path p = renders / file.parent_path().filename() / backend / file.filename();
        Image r;
        if (readImage(p.string(), r).ok) expectPass(std::string(backend) + " render", r);
        else problems.push_back(std::string("missing ") + backend + " render " + p.string());
      }
    }

    for (int d : {2, 3, 4}) {
      expectFail("moved " + std::to_string(d) + " px", shifted(ref, d, 0));
      expectFail("moved " + std::to_string(d) + " px", shifted(ref, 0, -d));
    }
    expectFail("recoloured (R<->B)", onContent(ref, [](uint8_t* p) { std::swap(p[0], p[2]); }));
    expectFail("darkened 10%", onContent(ref, [](uint8_t* p) { for (int c = 0; c < 3; ++c) p[c] = uint8_t(p[c] * 9 / 10); }));
    for (int lv : {8, 16, 32}) {
      expectFail("one channel -" + std::to_string(lv), onContent(ref, [lv](uint8_t* p) { p[1] = clamp8(p[1] - lv); }));
      expectFail("one channel +" + std::to_string(lv), onContent(ref, [lv](uint8_t* p) { p[0] = clamp8(p[0] + lv); }));
    }
    expectFail("hole 12x12", holed(ref));
    expectFail("flipped vertically", flippedV(ref));
    expectFail("flipped horizontally", flippedH(ref));
    expectFail("blank", Image::blank(ref.width, ref.height, (background(ref) << 8) | 0xff));
    Image small = Image::blank(ref.width, ref.height - 1);
    for (int y = 0; y < small.height; ++y) std::copy_n(ref.at(0, y), size_t(ref.width) * 4, small.at(0, y));
    expectFail("other size", small);
  }
  fs::remove(tmp);

  std::printf("Comparator validation over %zu reference images\n\n", files.size());
  std::printf("%-24s %8s %8s\n", "deliberate mistake", "caught", "rate");
  int missed = 0, harmFails = 0;
  for (auto& [k, v] : caught) {
    std::printf("%-24s %4d/%-4d %6.1f%%\n", k.c_str(), v.first, v.second, 100.0 * v.first / std::max(1, v.second));
    missed += v.second - v.first;
  }
  std::printf("\n%-24s %8s %8s\n", "harmless copy", "passed", "rate");
  for (auto& [k, v] : harmless) {
    std::printf("%-24s %4d/%-4d %6.1f%%\n", k.c_str(), v.first, v.second, 100.0 * v.first / std::max(1, v.second));
    harmFails += v.second - v.first;
  }
  for (auto& p : problems) std::printf("%s\n", p.c_str());
  std::printf("\n%d mistakes missed, %d harmless copies failed\n", missed, harmFails);
  return (missed || harmFails || !problems.empty()) ? 1 : 0;
}
