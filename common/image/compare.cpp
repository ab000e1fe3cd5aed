#include "common/image/compare.hpp"
#include "common/i18n/i18n.hpp"
#include "common/image/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace lab {

const char* CompareResult::verdictName() const {
  switch (verdict) {
    case Verdict::Pass: return "pass";
    case Verdict::Warn: return "warn";
    case Verdict::Fail: return "fail";
  }
  return "?";
}

std::string CompareOptions::load(const std::string& path) {
  std::ifstream f(u8path(path));
  if (!f) return "cannot read tolerance file '" + path + "'";
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    auto eq = line.find('=');
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    if (trim(line).empty()) continue;
    if (eq == std::string::npos) return path + ":" + std::to_string(n) + ": expected key = value";
    std::string k = trim(line.substr(0, eq)), v = trim(line.substr(eq + 1));
    char* end = nullptr;
    double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end) return path + ":" + std::to_string(n) + ": '" + v + "' is not a number";
    if (k == "threshold") threshold = int(d);
    else if (k == "radius") radius = int(d);
    else if (k == "max_bad_fraction") maxBadFraction = d;
    else if (k == "min_content") minContent = int(d);
    else if (k == "window") window = int(d);
    else if (k == "max_window_bad") maxWindowBad = int(d);
    else if (k == "max_cluster") maxCluster = int(d);
    else if (k == "max_mean_shift") maxMeanShift = d;
    else if (k == "warn_mean_shift") warnMeanShift = d;
    else
      return path + ":" + std::to_string(n) + ": unknown key '" + k +
             "' (allowed: threshold, radius, max_bad_fraction, min_content, window, max_window_bad, "
             "max_cluster, max_mean_shift, warn_mean_shift)";
  }
  return "";
}

std::string CompareOptions::fileFor(const std::string& referencePng) {
  std::filesystem::path p = u8path(referencePng);
  p.replace_extension(".tolerance");
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? u8string(p) : "";
}

Json CompareOptions::toJson() const {
  Json j = Json::object();
  j["threshold"] = threshold;
  j["radius"] = radius;
  j["max_bad_fraction"] = maxBadFraction;
  j["min_content"] = minContent;
  j["window"] = window;
  j["max_window_bad"] = maxWindowBad;
  j["max_cluster"] = maxCluster;
  j["max_mean_shift"] = maxMeanShift;
  j["warn_mean_shift"] = warnMeanShift;
  return j;
}

namespace {

inline bool near(const uint8_t* a, const uint8_t* b, int t) {
  return std::abs(int(a[0]) - int(b[0])) <= t && std::abs(int(a[1]) - int(b[1])) <= t &&
         std::abs(int(a[2]) - int(b[2])) <= t;
}

// True when pixel (x, y) of `a` has a match within `t` in `b`'s neighbourhood of radius r.
inline bool matched(const Image& a, const Image& b, int x, int y, int r, int t) {
  const uint8_t* p = a.at(x, y);
  for (int dy = -r; dy <= r; ++dy) {
    int yy = y + dy;
    if (yy < 0 || yy >= b.height) continue;
    for (int dx = -r; dx <= r; ++dx) {
      int xx = x + dx;
      if (xx < 0 || xx >= b.width) continue;
      if (near(p, b.at(xx, yy), t)) return true;
    }
  }
  return false;
}

// The background: the most common colour along the reference's border.
uint32_t backgroundOf(const Image& img) {
  std::map<uint32_t, int> count;
  auto add = [&](int x, int y) {
    const uint8_t* p = img.at(x, y);
    count[(uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2]]++;
  };
  for (int x = 0; x < img.width; ++x) { add(x, 0); add(x, img.height - 1); }
  for (int y = 0; y < img.height; ++y) { add(0, y); add(img.width - 1, y); }
  uint32_t best = 0;
  int bestN = -1;
  for (const auto& kv : count)
    if (kv.second > bestN) { best = kv.first; bestN = kv.second; }
  return best;
}

}  // namespace

// The boxes left out (labels), clipped to the picture: a byte per pixel in `skip` (empty when
// none), and per row whether any box crosses it.
static void maskIgnored(CompareResult& r, const CompareOptions& opt, int W, int H, std::vector<unsigned char>& skip,
                        std::vector<char>& rowSkips) {
  const size_t N = size_t(W) * size_t(H);
  rowSkips.assign(size_t(H), 0);
  for (const Box& b0 : opt.ignore) {
    Box b = b0;
    b.x0 = std::max(b.x0, 0); b.y0 = std::max(b.y0, 0);
    b.x1 = std::min(b.x1, W - 1); b.y1 = std::min(b.y1, H - 1);
    if (b.x1 < b.x0 || b.y1 < b.y0) continue;
    if (skip.empty()) skip.assign(N, 0);
    for (int y = b.y0; y <= b.y1; ++y) {
      rowSkips[size_t(y)] = 1;
      for (int x = b.x0; x <= b.x1; ++x) {
        unsigned char& s = skip[size_t(y) * size_t(W) + size_t(x)];
        if (!s) { s = 1; r.ignoredPixels++; }
      }
    }
    b.pixels = (b.x1 - b.x0 + 1) * (b.y1 - b.y0 + 1);
    r.ignored.push_back(b);
  }
}

// Every pixel against its reference: content, sums of differences, the maxima, and the mask
// (1 forgiven, 2 brighter, 3 darker); `rowBad` counts the bad pixels of each row.
static void comparePixels(CompareResult& r, const Image& ref, const Image& test, const CompareOptions& opt,
                          const std::vector<unsigned char>& skip, const std::vector<char>& rowSkips, std::vector<int>& rowBad) {
  const int W = ref.width, H = ref.height, t = opt.threshold, rad = opt.radius;
  const size_t N = size_t(W) * size_t(H);
  const double compared = double(std::max<long long>(1, (long long)N - r.ignoredPixels));
  const uint32_t bg = backgroundOf(ref);
  const uint8_t bgc[3] = {uint8_t(bg >> 16), uint8_t(bg >> 8), uint8_t(bg)};
  // Sums in integers, one row at a time (exact, and faster than adding doubles per pixel);
  // a row's sums fit easily: 8192 pixels x 255^2.
  double sumAbs[3] = {0, 0, 0}, sumSigned[3] = {0, 0, 0}, sumSignedAll[3] = {0, 0, 0}, sumSq = 0;
  rowBad.assign(size_t(H), 0);  // bad pixels per row: the passes below skip clean rows
  for (int y = 0; y < H; ++y) {
    // A row identical in every byte adds only to the content count: every difference is 0, so
    // no sum, maximum or mask changes (the usual case: most rows of most submissions).
    const unsigned char* skipRow = rowSkips[size_t(y)] ? &skip[size_t(y) * size_t(W)] : nullptr;  // boxes here
    if (std::memcmp(ref.at(0, y), test.at(0, y), size_t(W) * 4) == 0) {
      for (int x = 0; x < W; ++x)
        if (!near(ref.at(x, y), bgc, t) && !(skipRow && skipRow[x])) r.content++;
      continue;
    }
    long long rowAbs[3] = {0, 0, 0}, rowSigned[3] = {0, 0, 0}, rowSignedAll[3] = {0, 0, 0}, rowSq = 0;
    const uint8_t* a = ref.at(0, y);
    const uint8_t* b = test.at(0, y);
    for (int x = 0; x < W; ++x, a += 4, b += 4) {
      if (skipRow && skipRow[x]) continue;
      const int d[3] = {int(b[0]) - int(a[0]), int(b[1]) - int(a[1]), int(b[2]) - int(a[2])};
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) {  // the same pixel: content or not, nothing else
        if (!near(a, bgc, t)) r.content++;
        continue;
      }
      const bool isContent = !near(a, bgc, t) || !near(b, bgc, t);
      if (isContent) r.content++;
      for (int c = 0; c < 3; ++c) {
        const int ad = std::abs(d[c]);
        rowAbs[c] += ad;
        rowSq += ad * ad;
        rowSignedAll[c] += d[c];
        if (isContent) rowSigned[c] += d[c];
        if (ad > r.channel[c].maxAbs) {
          r.channel[c].maxAbs = ad;
          r.channel[c].maxX = x;
          r.channel[c].maxY = y;
        }
      }
      if (near(a, b, t)) continue;
      r.differing++;
      const bool ok = matched(ref, test, x, y, rad, t) && matched(test, ref, x, y, rad, t);
      unsigned char& m = r.mask[size_t(y) * size_t(W) + size_t(x)];
      if (ok) {
        m = 1;
        r.forgiven++;
      } else {
        m = (int(b[0]) + b[1] + b[2] >= int(a[0]) + a[1] + a[2]) ? 2 : 3;
        r.bad++;
        rowBad[size_t(y)]++;
      }
    }
    for (int c = 0; c < 3; ++c) {
      sumAbs[c] += double(rowAbs[c]);
      sumSigned[c] += double(rowSigned[c]);
      sumSignedAll[c] += double(rowSignedAll[c]);
    }
    sumSq += double(rowSq);
  }
  for (int c = 0; c < 3; ++c) {
    r.channel[c].meanAbs = sumAbs[c] / compared;
    // Over the content, but never over fewer than minContent pixels: one changed pixel of a
    // tiny drawing is a speck, not a shift. Over the whole image: a uniform shift of a picture
    // that is all background (or all content) shows there.
    r.channel[c].meanSigned = sumSigned[c] / double(std::max<long long>(r.content, opt.minContent));
    r.channel[c].meanSignedAll = sumSignedAll[c] / compared;
  }
  r.rmse = std::sqrt(sumSq / (3.0 * compared));
  r.psnr = r.rmse > 0 ? 20.0 * std::log10(255.0 / r.rmse) : 99.0;
  r.badFraction = double(r.bad) / double(std::max<long long>(r.content, opt.minContent));
}

// The densest window: per-column counts of bad pixels over the last `win` rows, slid across
// each row (no integral image: a grader compares thousands of pictures, and allocating and
// zeroing 4 bytes a pixel cost more than the counting).
static void worstWindow(CompareResult& r, const CompareOptions& opt, int W, int H, const std::vector<int>& rowBad) {
  const int win = std::max(1, std::min({opt.window, W, H}));
  auto bad = [&](int x, int y) { return r.mask[size_t(y) * size_t(W) + size_t(x)] >= 2; };
  std::vector<int> column(size_t(W), 0);
  int inWindow = 0;  // bad pixels in rows y-win+1 .. y
  for (int y = 0; y < H; ++y) {
    const int leaving = y >= win ? rowBad[size_t(y - win)] : 0;
    inWindow += rowBad[size_t(y)] - leaving;
    if (rowBad[size_t(y)] || leaving)  // a row entering or leaving with bad pixels changes the columns
      for (int x = 0; x < W; ++x) column[size_t(x)] += bad(x, y) - (y >= win ? bad(x, y - win) : 0);
    if (y + 1 < win || inWindow <= r.worstWindowBad) continue;  // no window here can beat the best
    int n = 0;
    for (int x = 0; x < W; ++x) {
      n += column[size_t(x)] - (x >= win ? column[size_t(x - win)] : 0);
      if (x + 1 >= win && n > r.worstWindowBad) {
        r.worstWindowBad = n;
        r.worstWindowX = x + 1 - win;
        r.worstWindowY = y + 1 - win;
      }
    }
  }
}

// 8-connected clusters of bad pixels; a visited pixel carries bit 0x80 in the mask until the
// end (no label image). The 32 largest are kept.
static void findClusters(CompareResult& r, int W, int H, const std::vector<int>& rowBad) {
  const size_t N = size_t(W) * size_t(H);
  constexpr unsigned char kSeen = 0x80;
  std::vector<int> stack;
  for (size_t i = 0; i < N; ++i) {
    if (!rowBad[i / size_t(W)]) { i += size_t(W) - 1 - i % size_t(W); continue; }  // a clean row
    if (r.mask[i] < 2 || (r.mask[i] & kSeen)) continue;
    Box b;
    b.x0 = W; b.y0 = H;
    ++r.clusters;
    r.mask[i] |= kSeen;
    stack.push_back(int(i));
    while (!stack.empty()) {
      int p = stack.back();
      stack.pop_back();
      int px = p % W, py = p / W;
      b.pixels++;
      b.x0 = std::min(b.x0, px); b.x1 = std::max(b.x1, px);
      b.y0 = std::min(b.y0, py); b.y1 = std::max(b.y1, py);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int qx = px + dx, qy = py + dy;
          if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
          size_t q = size_t(qy) * size_t(W) + size_t(qx);
          if (r.mask[q] >= 2 && !(r.mask[q] & kSeen)) { r.mask[q] |= kSeen; stack.push_back(int(q)); }
        }
    }
    r.clusterBoxes.push_back(b);
  }
  for (int y = 0; y < H; ++y)
    if (rowBad[size_t(y)])
      for (int x = 0; x < W; ++x) r.mask[size_t(y) * size_t(W) + size_t(x)] &= static_cast<unsigned char>(~kSeen);
  std::sort(r.clusterBoxes.begin(), r.clusterBoxes.end(),
            [](const Box& a, const Box& b) { return a.pixels > b.pixels; });
  if (r.clusterBoxes.size() > 32) r.clusterBoxes.resize(32);
  r.largestCluster = r.clusterBoxes.front();
}

// The verdict, with the figures that decided it: words in the language chosen (labgrade --lang),
// numbers as printf writes them in the C locale.
static std::string num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
static std::string num(long long v) { return std::to_string(v); }

static void decide(CompareResult& r, const CompareOptions& opt) {
  std::vector<std::string> fails, warns;
  if (r.badFraction > opt.maxBadFraction)
    fails.push_back(fill(tr("{} bad pixels = {}% of {} drawn (limit {}%)"),
                         {num(r.bad), num("%.3f", 100 * r.badFraction), num(r.content), num("%.3f", 100 * opt.maxBadFraction)}));
  if (r.worstWindowBad > opt.maxWindowBad)
    fails.push_back(fill(tr("dense window: {} bad pixels in {}x{} at ({},{}) (limit {})"),
                         {num(r.worstWindowBad), num(opt.window), num(opt.window), num(r.worstWindowX), num(r.worstWindowY),
                          num(opt.maxWindowBad)}));
  if (r.largestCluster.pixels > opt.maxCluster) {
    const Box& b = r.largestCluster;
    fails.push_back(fill(tr("cluster of {} bad pixels in ({},{})-({},{}) (limit {})"),
                         {num(b.pixels), num(b.x0), num(b.y0), num(b.x1), num(b.y1), num(opt.maxCluster)}));
  }
  static const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    const bool overAll = std::fabs(r.channel[c].meanSignedAll) > std::fabs(r.channel[c].meanSigned);
    double m = overAll ? r.channel[c].meanSignedAll : r.channel[c].meanSigned;
    const std::string line = fill(overAll ? tr("mean {} shift {} levels over the whole image (limit {})")
                                          : tr("mean {} shift {} levels over the drawn content (limit {})"),
                                  {names[c], num("%+.2f", m), num("%.2f", opt.maxMeanShift)});
    if (std::fabs(m) > opt.maxMeanShift) fails.push_back(line);
    else if (std::fabs(m) > opt.warnMeanShift) warns.push_back(line);
  }
  if (fails.empty() && r.bad > 0)
    warns.push_back(fill(tr("{} bad pixels ({}% of drawn), largest cluster {}"),
                         {num(r.bad), num("%.3f", 100 * r.badFraction), num(r.largestCluster.pixels)}));
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
    return s;
  };
  if (r.ignoredPixels) {
    const std::string note = " " + fill(r.ignored.size() == 1 ? tr("({} label box, {} pixels, not compared)")
                                                              : tr("({} label boxes, {} pixels, not compared)"),
                                        {num((long long)r.ignored.size()), num(r.ignoredPixels)});
    for (auto* v : {&fails, &warns})
      if (!v->empty()) v->back() += note;
  }
  if (!fails.empty()) {
    r.verdict = CompareResult::Verdict::Fail;
    r.reason = join(fails);
  } else if (!warns.empty()) {
    r.verdict = CompareResult::Verdict::Warn;
    r.reason = join(warns);
  } else {
    r.reason = fill(tr("{} bad, {} forgiven, {} drawn pixels; max diff {}/{}/{}"),
                    {num(r.bad), num(r.forgiven), num(r.content), num(r.channel[0].maxAbs), num(r.channel[1].maxAbs),
                     num(r.channel[2].maxAbs)});
    if (r.ignoredPixels)
      r.reason += "; " + fill(r.ignored.size() == 1 ? tr("{} label box ({} pixels) not compared") : tr("{} label boxes ({} pixels) not compared"),
                              {num((long long)r.ignored.size()), num(r.ignoredPixels)});
  }
}

CompareResult compareImages(const Image& ref, const Image& test, const CompareOptions& opt) {
  CompareResult r;
  r.width = ref.width;
  r.height = ref.height;
  if (ref.width != test.width || ref.height != test.height) {
    r.sizeMismatch = true;
    r.verdict = CompareResult::Verdict::Fail;
    r.reason = fill(tr("size mismatch: reference {}x{}, test {}x{}"),
                    {num(ref.width), num(ref.height), num(test.width), num(test.height)});
    return r;
  }
  const int W = ref.width, H = ref.height;
  r.mask.assign(size_t(W) * size_t(H), 0);
  std::vector<unsigned char> skip;
  std::vector<char> rowSkips;
  maskIgnored(r, opt, W, H, skip, rowSkips);
  std::vector<int> rowBad;
  comparePixels(r, ref, test, opt, skip, rowSkips, rowBad);
  if (r.bad) {
    worstWindow(r, opt, W, H, rowBad);
    findClusters(r, W, H, rowBad);
  }
  decide(r, opt);
  return r;
}

std::string summaryLine(const CompareResult& r) {
  std::string v = r.verdictName();
  for (auto& c : v) c = char(std::toupper(static_cast<unsigned char>(c)));
  return v + ": " + r.reason;
}

Image diffImage(const Image& ref, const Image& test, const CompareResult& r) {
  const int W = std::max(ref.width, test.width), H = std::max(ref.height, test.height);
  Image out = Image::blank(W * 3, H, 0x202020ff);
  auto put = [&](int x, int y, uint8_t cr, uint8_t cg, uint8_t cb) {
    uint8_t* p = out.at(x, y);
    p[0] = cr; p[1] = cg; p[2] = cb; p[3] = 255;
  };
  auto fade = [](const uint8_t* p) {
    int g = (p[0] * 30 + p[1] * 59 + p[2] * 11) / 100;
    return uint8_t(160 + g * 95 / 255);  // faded toward white, so the marks stand out
  };
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const uint8_t* p = ref.at(x, y);
      put(x, y, p[0], p[1], p[2]);
    }
  for (int y = 0; y < test.height; ++y)
    for (int x = 0; x < test.width; ++x) {
      const uint8_t* p = test.at(x, y);
      put(W + x, y, p[0], p[1], p[2]);
    }
  // No marks without a mask of this size (sizes that differ, a verdict decided before any pixel).
  if (r.sizeMismatch || r.mask.size() != size_t(W) * size_t(H)) return out;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t f = fade(ref.at(x, y));
      switch (r.mask[size_t(y) * size_t(W) + size_t(x)]) {
        case 0: put(2 * W + x, y, f, f, f); break;
        case 1: put(2 * W + x, y, 255, 210, 0); break;    // forgiven: yellow
        case 2: put(2 * W + x, y, 230, 0, 0); break;      // bad, test brighter: red
        default: put(2 * W + x, y, 0, 60, 255); break;    // bad, test darker: blue
      }
    }
  for (const Box& b : r.ignored)  // not compared: hatched grey
    for (int y = b.y0; y <= b.y1; ++y)
      for (int x = b.x0; x <= b.x1; ++x) {
        const uint8_t g = ((x + y) / 3) % 2 ? 110 : 150;
        put(2 * W + x, y, g, g, g);
      }
  for (const Box& b : r.clusterBoxes) {
    if (b.pixels < 3) continue;
    int x0 = std::max(0, b.x0 - 2), y0 = std::max(0, b.y0 - 2);
    int x1 = std::min(W - 1, b.x1 + 2), y1 = std::min(H - 1, b.y1 + 2);
    for (int x = x0; x <= x1; ++x) { put(2 * W + x, y0, 200, 0, 200); put(2 * W + x, y1, 200, 0, 200); }
    for (int y = y0; y <= y1; ++y) { put(2 * W + x0, y, 200, 0, 200); put(2 * W + x1, y, 200, 0, 200); }
  }
  return out;
}

Json toJson(const CompareResult& r) {
  Json j = Json::object();
  j["verdict"] = r.verdictName();
  j["reason"] = r.reason;
  j["size_mismatch"] = r.sizeMismatch;
  j["width"] = r.width;
  j["height"] = r.height;
  j["differing_pixels"] = (long long)r.differing;
  j["forgiven_pixels"] = (long long)r.forgiven;
  j["bad_pixels"] = (long long)r.bad;
  j["content_pixels"] = (long long)r.content;
  j["bad_fraction_of_content"] = r.badFraction;
  Json w = Json::object();
  w["bad"] = r.worstWindowBad;
  w["x"] = r.worstWindowX;
  w["y"] = r.worstWindowY;
  j["worst_window"] = w;
  j["clusters"] = r.clusters;
  Json c = Json::object();
  c["pixels"] = r.largestCluster.pixels;
  c["box"] = Json::array({r.largestCluster.x0, r.largestCluster.y0, r.largestCluster.x1, r.largestCluster.y1});
  j["largest_cluster"] = c;
  Json ch = Json::object();
  static const char* names[3] = {"r", "g", "b"};
  for (int i = 0; i < 3; ++i) {
    Json s = Json::object();
    s["max_abs"] = r.channel[i].maxAbs;
    s["max_at"] = Json::array({r.channel[i].maxX, r.channel[i].maxY});
    s["mean_abs"] = r.channel[i].meanAbs;
    s["mean_signed_over_content"] = r.channel[i].meanSigned;
    s["mean_signed_over_image"] = r.channel[i].meanSignedAll;
    ch[names[i]] = s;
  }
  j["channels"] = ch;
  j["rmse"] = r.rmse;
  j["psnr"] = r.psnr;
  if (!r.ignored.empty()) {
    Json boxes = Json::array();
    for (const Box& b : r.ignored) boxes.push_back(Json::array({b.x0, b.y0, b.x1, b.y1}));
    j["not_compared"] = Json{{"boxes", boxes}, {"pixels", (long long)r.ignoredPixels}};
  }
  return j;
}

}  // namespace lab
