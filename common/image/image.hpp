// RGBA8 images, top row first, read and written with libpng (and JPEG read with libjpeg):
// their messages become ours, one line, never a line of their own on stderr.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lab {

// A rectangle of pixels, corners inclusive (empty when x1 < x0); `pixels` counts what it holds
// where that is fewer (a cluster of bad pixels).
struct Box {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  int pixels = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGBA8, row 0 is the top row
  std::map<std::string, std::string> metadata;  // PNG text chunks

  bool empty() const { return width == 0 || height == 0; }
  uint8_t* at(int x, int y) { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  static Image blank(int w, int h, uint32_t rgba = 0x000000ff);
};

// Largest image we read: guards against decompression bombs (a tiny PNG claiming 100k x 100k).
constexpr long long kMaxImagePixels = 64ll * 1024 * 1024;
constexpr int kMaxImageSide = 16384;

struct ReadResult {
  bool ok = false;
  std::string error;  // why it could not be read
  std::string note;   // how it was converted (16-bit, grey, no alpha, JPEG ...), if it was
  int width = 0, height = 0;  // from the header
};

// Reads a PNG (or a JPEG, with a note) into RGBA8 (alpha 255 where the file has none). Everything
// that decides whether to read it is taken from the header first, before any pixel memory is
// allocated: the format (PNG or JPEG, whatever the file is named), 1 to 4 channels, at most
// kMaxImageSide per side and kMaxImagePixels in all.
ReadResult readImage(const std::string& path, Image& out);
// The same, from bytes in memory (the fuzz target's way in: everything after the path checks).
ReadResult readImageBytes(const std::string& bytes, Image& out);
// Only the header's checks, its size and its text chunks (no pixels decoded): `out` gets the
// size and metadata, no pixels.
ReadResult probeImage(const std::string& path, Image& out);

// Writes a PNG atomically (temporary file in the same folder, then rename): a reader never
// sees half a file. Returns "" or the reason it failed; on failure nothing is left behind.
// Small (zlib level 6): screenshots and references; Fast (level 1): diff images, looked at once.
enum class PngSpeed { Small, Fast };
std::string writePng(const std::string& path, const Image& img, PngSpeed speed = PngSpeed::Small);
// The same, for 8-bit RGB data without alpha (tests write the forms students' files come in).
std::string writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// Whether a file could be written at `path` (what writePng does: a temporary file in the same
// folder, renamed): "" or why not, e.g. "Permission denied" or "its name has 10004 characters
// (at most 255)". Checked before any rendering, so that a bad path is the only message.
std::string checkWritable(const std::string& path);

// Boxes as a screenshot's "lab:labels" text holds them: "x0,y0,x1,y1;x0,y0,x1,y1" (top row 0,
// corners inclusive). parseBoxes returns "" or what is wrong with the text.
std::string formatBoxes(const std::vector<Box>& boxes);
std::string parseBoxes(const std::string& text, std::vector<Box>& out);

// Flips rows (GL reads bottom row first).
void flipRows(Image& img);

}  // namespace lab
