// The screenshot comparator: tolerant of rasterizers, sensitive to mistakes.
//
// A pixel is *bad* when no pixel in the other image's (2r+1)x(2r+1) neighbourhood is within
// `threshold` levels on every channel, checked both ways (reference -> test and test ->
// reference, as dEQP's neighbourhood compare does). A pixel that differs at its own position but
// matches a neighbour is *forgiven*: that is an edge or coverage difference between rasterizers.
// The verdict looks at the bad pixels relative to the *drawn content* (pixels that are not the
// background in either image), not to the whole image, so a thin line moved by 4 px in a mostly
// empty picture still fails; and it fails on any dense window or connected cluster of bad pixels,
// and on a per-channel mean signed shift (a global change such as a wrong fog density).
// Alpha is not compared: screenshots are opaque and alpha does not change what is seen.
#pragma once
#include <string>
#include <vector>

#include "common/image/image.hpp"
#include "common/image/json.hpp"

namespace lab {

struct CompareOptions {
  int threshold = 3;              // per-channel levels within which two pixels match
  int radius = 1;                 // neighbourhood radius (1: 3x3)
  double maxBadFraction = 0.002;  // of the drawn content
  int minContent = 400;           // floor of the content count used as denominator
  int window = 16;                // side of the dense-window test
  int maxWindowBad = 24;          // bad pixels allowed in any window
  int maxCluster = 12;            // pixels allowed in one 8-connected cluster of bad pixels
  double maxMeanShift = 1.5;      // per-channel mean signed difference over the content
  double warnMeanShift = 0.75;
  // Rectangles not compared at all (neither bad nor drawn): the labels of a reference when the
  // test is a student program's picture, which has none (the reference's "lab:labels").
  std::vector<Box> ignore;
  // Reads "key = value" lines (# comments) from a file beside the reference; "" or the error.
  std::string load(const std::string& path);
  // The per-scene override file beside a reference (<scene>.tolerance), or "" when there is none.
  static std::string fileFor(const std::string& referencePng);
  Json toJson() const;
};

struct ChannelStats {
  int maxAbs = 0, maxX = 0, maxY = 0;  // largest |test - ref| and where (first found)
  double meanAbs = 0;                  // over the whole image
  double meanSigned = 0;               // test - ref over the drawn content (at least minContent pixels)
  double meanSignedAll = 0;            // test - ref over the whole image
};

struct CompareResult {
  enum class Verdict { Pass, Warn, Fail };
  Verdict verdict = Verdict::Pass;
  std::string reason;  // the figures that decided the verdict
  bool sizeMismatch = false;
  int width = 0, height = 0;
  long long differing = 0;  // pixels not identical (beyond threshold) at their own position
  long long forgiven = 0;   // differing, but matched in the neighbourhood
  long long bad = 0;
  long long content = 0;    // drawn (non-background) pixels in either image
  double badFraction = 0;   // bad / max(content, minContent)
  int worstWindowBad = 0, worstWindowX = 0, worstWindowY = 0;
  int clusters = 0;
  Box largestCluster;
  std::vector<Box> clusterBoxes;  // the largest ones, for the diff image
  std::vector<Box> ignored;       // opt.ignore, clipped to the image (hatched in the diff image)
  long long ignoredPixels = 0;
  ChannelStats channel[3];
  double rmse = 0, psnr = 0;      // over RGB, whole image
  // Per pixel: 0 same, 1 forgiven, 2 bad and the test brighter, 3 bad and the test darker.
  std::vector<unsigned char> mask;
  const char* verdictName() const;
};

CompareResult compareImages(const Image& ref, const Image& test, const CompareOptions& opt = {});
// reference (faded) | test | difference map, side by side, with cluster boxes.
Image diffImage(const Image& ref, const Image& test, const CompareResult& r);
Json toJson(const CompareResult& r);
// The one-line summary labgrade prints.
std::string summaryLine(const CompareResult& r);

}  // namespace lab
