// The image reader (common/image/image.cpp) on every form a PNG can take, written here with
// libpng itself: each must come back as the same RGBA8 pixels, with the note that says how it
// was converted; and what is not a PNG, or a damaged one, is refused in one message of ours.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/image/image.hpp"

using lab::Image;
using lab::ReadResult;

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("lab-image-test-" + std::to_string(getpid()) + "-" + name)).string();
}

// Writes a 4x2 PNG of the given colour type and depth from `rows` (already in that form).
void writeForm(const std::string& path, int type, int depth, const std::vector<std::vector<png_byte>>& rows,
               bool interlaced = false, const std::vector<png_color>& palette = {}, const std::vector<png_byte>& trns = {}) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) { FAIL() << "libpng could not write the test file"; }
  png_init_io(png, f);
  png_set_IHDR(png, info, 4, png_uint_32(rows.size()), depth, type, interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), int(palette.size()));
  if (!trns.empty()) png_set_tRNS(png, info, trns.data(), int(trns.size()), nullptr);
  png_text t{};
  t.compression = PNG_TEXT_COMPRESSION_zTXt;  // compressed text: the reader must inflate it
  t.key = const_cast<char*>("lab:scene");
  t.text = const_cast<char*>("intro");
  png_set_text(png, info, &t, 1);
  png_write_info(png, info);
  std::vector<png_bytep> p;
  for (const auto& r : rows) p.push_back(const_cast<png_bytep>(r.data()));
  png_write_image(png, p.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

uint32_t rgba(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

ReadResult readBack(const std::string& path, Image& img) {
  ReadResult r = lab::readImage(path, img);
  std::remove(path.c_str());
  return r;
}

}  // namespace

TEST(ImageFiles, RgbaRoundTripKeepsPixelsAndText) {
  Image img = Image::blank(3, 2, 0x102030ff);
  img.at(2, 1)[3] = 7;  // alpha kept as written
  img.metadata["lab:parameters"] = "width=2 factor=3";
  const std::string path = tempPath("rgba.png");
  ASSERT_EQ(lab::writePng(path, img), "");
  Image back;
  const ReadResult r = readBack(path, back);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.note, "");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.pixels, img.pixels);
  EXPECT_EQ(back.metadata["lab:parameters"], "width=2 factor=3");
}

TEST(ImageFiles, RgbGetsOpaqueAlpha) {
  const std::string path = tempPath("rgb.png");
  writeForm(path, PNG_COLOR_TYPE_RGB, 8, {{255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3}, {9, 9, 9, 8, 8, 8, 7, 7, 7, 6, 6, 6}});
  Image img;
  const ReadResult r = readBack(path, img);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.note, "no alpha channel");
  EXPECT_EQ(rgba(img, 0, 0), 0xff0000ffu);
  EXPECT_EQ(rgba(img, 3, 0), 0x010203ffu);
  EXPECT_EQ(rgba(img, 2, 1), 0x070707ffu);
  EXPECT_EQ(img.metadata["lab:scene"], "intro");  // from a zTXt chunk
}

TEST(ImageFiles, InterlacedReadsAsPlain) {
  const std::string path = tempPath("adam7.png");
  writeForm(path, PNG_COLOR_TYPE_RGB, 8, {{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, {13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24}}, true);
  Image img;
  ASSERT_TRUE(readBack(path, img).ok);
  EXPECT_EQ(rgba(img, 1, 0), 0x040506ffu);
  EXPECT_EQ(rgba(img, 3, 1), 0x161718ffu);
}

TEST(ImageFiles, SixteenBitSamplesBecomeTheirHighByte) {
  const std::string path = tempPath("rgba16.png");
  std::vector<png_byte> row;
  for (int x = 0; x < 4; ++x) row.insert(row.end(), {0x12, 0x34, 0xab, 0xcd, 0x00, 0xff, 0xff, 0x00});
  writeForm(path, PNG_COLOR_TYPE_RGB_ALPHA, 16, {row, row});
  Image img;
  const ReadResult r = readBack(path, img);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.note, "converted from uint16 samples");
  EXPECT_EQ(rgba(img, 2, 1), 0x12ab00ffu);
}

TEST(ImageFiles, GreyFormsAreCopiedIntoRgb) {
  const std::string g8 = tempPath("grey8.png"), g1 = tempPath("grey1.png"), ga = tempPath("greyalpha.png");
  writeForm(g8, PNG_COLOR_TYPE_GRAY, 8, {{0, 100, 200, 255}, {1, 2, 3, 4}});
  writeForm(g1, PNG_COLOR_TYPE_GRAY, 1, {{0xa0}, {0x50}});  // 1 0 1 0 / 0 1 0 1
  writeForm(ga, PNG_COLOR_TYPE_GRAY_ALPHA, 8, {{50, 60, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 70, 80}});
  Image a, b, c;
  const ReadResult ra = readBack(g8, a), rb = readBack(g1, b), rc = readBack(ga, c);
  ASSERT_TRUE(ra.ok && rb.ok && rc.ok);
  EXPECT_EQ(ra.note, "grey image expanded to RGB");
  EXPECT_EQ(rgba(a, 1, 0), 0x646464ffu);
  EXPECT_EQ(rgba(b, 0, 0), 0xffffffffu);
  EXPECT_EQ(rgba(b, 1, 0), 0x000000ffu);
  EXPECT_EQ(rgba(b, 1, 1), 0xffffffffu);
  EXPECT_EQ(rc.note, "grey+alpha image expanded to RGBA");
  EXPECT_EQ(rgba(c, 0, 0), 0x3232323cu);
  EXPECT_EQ(rgba(c, 3, 1), 0x46464650u);
}

TEST(ImageFiles, PaletteWithTransparencyBecomesRgba) {
  const std::string path = tempPath("palette.png");
  writeForm(path, PNG_COLOR_TYPE_PALETTE, 8, {{0, 1, 2, 1}, {2, 2, 0, 0}}, false, {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}},
            {128});  // entry 0 half transparent, the others opaque
  Image img;
  const ReadResult r = readBack(path, img);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.note, "");
  EXPECT_EQ(rgba(img, 0, 0), 0xff000080u);
  EXPECT_EQ(rgba(img, 1, 0), 0x00ff00ffu);
  EXPECT_EQ(rgba(img, 0, 1), 0x0000ffffu);
}

TEST(ImageFiles, RefusedInOneMessageOfOurs) {
  Image img;
  // Not a PNG whatever its name, named from its first bytes.
  const std::string tiff = tempPath("tiff.png"), text = tempPath("text.png"), cut = tempPath("cut.png");
  std::ofstream(tiff, std::ios::binary) << std::string("II*\0\x08\0\0\0", 8) << std::string(64, '\0');
  std::ofstream(text, std::ios::binary) << "hello\n";
  Image full = Image::blank(64, 64, 0x336699ff);
  for (size_t i = 0; i < full.pixels.size(); ++i) full.pixels[i] = uint8_t(i * 7919 % 251);  // noise: no long runs
  ASSERT_EQ(lab::writePng(cut, full), "");
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  EXPECT_EQ(readBack(tiff, img).error, "a tiff file, not a PNG (PNG or JPEG allowed)");
  EXPECT_EQ(readBack(text, img).error, "not an image file (PNG or JPEG allowed)");
  testing::internal::CaptureStderr();
  const ReadResult r = readBack(cut, img);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("truncated or corrupt image data (", 0), 0u) << r.error;
  EXPECT_EQ(err, "") << "libpng printed its own line";
  EXPECT_TRUE(img.pixels.empty());
}
