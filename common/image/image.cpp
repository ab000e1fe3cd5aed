#include "common/image/image.hpp"
#include "common/i18n/i18n.hpp"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "common/image/files.hpp"

namespace lab {

Image Image::blank(int w, int h, uint32_t rgba) {
  Image img;
  img.width = w;
  img.height = h;
  img.pixels.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    img.pixels[i + 0] = uint8_t(rgba >> 24);
    img.pixels[i + 1] = uint8_t(rgba >> 16);
    img.pixels[i + 2] = uint8_t(rgba >> 8);
    img.pixels[i + 3] = uint8_t(rgba);
  }
  return img;
}

std::string formatBoxes(const std::vector<Box>& boxes) {
  std::string s;
  for (const Box& b : boxes) {
    if (!s.empty()) s += ';';
    s += std::to_string(b.x0) + ',' + std::to_string(b.y0) + ',' + std::to_string(b.x1) + ',' + std::to_string(b.y1);
  }
  return s;
}

std::string parseBoxes(const std::string& text, std::vector<Box>& out) {
  out.clear();
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = std::min(text.find(';', at), text.size());
    const std::string one = text.substr(at, end - at);
    int v[4];
    char tail = 0;
    if (std::sscanf(one.c_str(), "%d,%d,%d,%d%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4 || v[0] < 0 || v[1] < 0 ||
        v[2] < v[0] || v[3] < v[1] || v[2] >= kMaxImageSide || v[3] >= kMaxImageSide)
      return "box '" + one.substr(0, 40) + "' is not x0,y0,x1,y1 (0 <= x0 <= x1 < " + std::to_string(kMaxImageSide) +
             ", the same for y)";
    Box b;
    b.x0 = v[0]; b.y0 = v[1]; b.x1 = v[2]; b.y1 = v[3];
    b.pixels = (b.x1 - b.x0 + 1) * (b.y1 - b.y0 + 1);
    out.push_back(b);
    if (out.size() > 4096) return "more than 4096 boxes";
    at = end + 1;
  }
  return "";
}

void flipRows(Image& img) {
  const size_t row = size_t(img.width) * 4;
  std::vector<uint8_t> tmp(row);
  for (int y = 0; y < img.height / 2; ++y) {
    uint8_t* a = &img.pixels[size_t(y) * row];
    uint8_t* b = &img.pixels[size_t(img.height - 1 - y) * row];
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

namespace {

// --- What a file is, from its first bytes (whatever it is named) ---------------------------
std::string formatOf(const unsigned char* b, size_t n) {
  auto is = [&](const char* magic, size_t len, size_t at = 0) { return n >= at + len && std::memcmp(b + at, magic, len) == 0; };
  if (is("\x89PNG\r\n\x1a\n", 8)) return "png";
  if (is("\xff\xd8\xff", 3)) return "jpeg";
  if (is("II*\0", 4) || is("MM\0*", 4)) return "tiff";
  if (is("GIF8", 4)) return "gif";
  if (is("BM", 2)) return "bmp";
  if (is("RIFF", 4) && is("WEBP", 4, 8)) return "webp";
  if (is("v/1\x01", 4)) return "openexr";
  if (is("8BPS", 4)) return "psd";
  if (n >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7') return "pnm";
  return "";
}

// The checks that come before a byte of the file is decoded: what the path is, and whether we
// may read it.
std::string pathProblem(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(u8path(path), ec);
  if (ec || !std::filesystem::exists(st)) return tr("not a readable file");
  if (std::filesystem::is_symlink(st)) return tr("a symbolic link (submit the file itself)");
  if (std::filesystem::is_directory(st)) return tr("a folder, not an image file");
  if (!std::filesystem::is_regular_file(st)) return tr("not a regular file (a FIFO, socket or device)");
  if (const std::string why = readProblem(path); !why.empty()) return fill(tr("cannot read: {}"), {why});
  return "";
}

// The header's checks, shared by both formats: "" or why the file is refused.
std::string sizeProblem(long long w, long long h, int channels) {
  if (w <= 0 || h <= 0 || channels <= 0) return tr("image has no pixels");
  if (channels > 4) return fill(tr("{} channels (1 to 4 allowed)"), {std::to_string(channels)});
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels)
    return fill(tr("absurd dimensions {}x{} (at most {} per side)"), {std::to_string(w), std::to_string(h), std::to_string(kMaxImageSide)});
  return "";
}

struct File {
  FILE* f = nullptr;
  explicit File(const std::string& path, const char* mode) : f(openFile(path, mode)) {}
  ~File() { if (f) std::fclose(f); }
};

// --- PNG through libpng ----------------------------------------------------------------------
// libpng reports errors by calling a function that must not return: ours keeps the message
// (it becomes part of our one line, never a line of libpng's own on stderr) and jumps back.
struct PngErrors {
  jmp_buf jump;
  char message[200] = "";
  bool overLimits = false;  // a chunk past the limits below was dropped
};
[[noreturn]] void pngError(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  longjmp(e->jump, 1);
}
// Warnings (a bad gamma chunk...) change nothing we show, except the two that say a chunk was
// dropped at our limits: then the file is refused, never graded from part of its metadata.
void pngWarning(png_structp png, png_const_charp msg) {
  const std::string m = msg ? msg : "";
  if (m.find("chunk cache") != std::string::npos || m.find("too large") != std::string::npos ||
      m.find("exceeds") != std::string::npos || m.find("insufficient memory") != std::string::npos)
    static_cast<PngErrors*>(png_get_error_ptr(png))->overLimits = true;
}
// The metadata a PNG may carry (issue 44: libpng's defaults, 1000 chunks of 8 MB each, let a 7.7 MB
// file of compressed text chunks cost 16 GB): 64 ancillary chunks of at most 1 MB (decompressed)
// each. Our pictures carry about 15 short text chunks.
constexpr int kPngMaxChunks = 64;
constexpr png_alloc_size_t kPngMaxChunkBytes = 1 << 20;

void pngText(png_structp png, png_infop info, Image& out) {
  png_textp text = nullptr;
  int n = 0;
  png_get_text(png, info, &text, &n);
  for (int i = 0; i < n; ++i)
    if (text[i].key && text[i].text) out.metadata[text[i].key] = std::string(text[i].text, text[i].text_length ? text[i].text_length : text[i].itxt_length);
}

// The decoding steps between setjmp and the end; only plain data here (a longjmp out of libpng
// skips this frame's destructors): the pixels go into `out`, which the caller owns.
enum class PngStep { Ok, Refused };
PngStep pngDecode(png_structp png, png_infop info, FILE* f, bool pixels, Image& out, ReadResult& r,
                  std::vector<png_bytep>& rows, int& channels, int& depth) {
  png_init_io(png, f);
  png_set_user_limits(png, 0x7fffffff, 0x7fffffff);  // our own limits, with our own message, below
  png_set_chunk_cache_max(png, kPngMaxChunks);
  png_set_chunk_malloc_max(png, kPngMaxChunkBytes);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const int type = png_get_color_type(png, info);
  depth = png_get_bit_depth(png, info);
  channels = type == PNG_COLOR_TYPE_GRAY ? 1 : type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2 : type == PNG_COLOR_TYPE_RGB_ALPHA ? 4 : 3;
  if (type == PNG_COLOR_TYPE_PALETTE && png_get_valid(png, info, PNG_INFO_tRNS)) channels = 4;
  r.error = sizeProblem(w, h, channels);
  if (!r.error.empty()) return PngStep::Refused;
  r.width = int(w);
  r.height = int(h);
  out.width = int(w);
  out.height = int(h);
  pngText(png, info, out);
  if (!pixels) return PngStep::Ok;
  // Every stored form becomes RGBA8: 16-bit samples rounded down to 8, palettes and low-bit
  // greys expanded, grey copied into R, G and B, alpha 255 where the file has none.
  if (depth == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (!(type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != size_t(w) * 4) { r.error = "unexpected PNG layout"; return PngStep::Refused; }
  out.pixels.resize(size_t(w) * size_t(h) * 4);
  rows.resize(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = out.pixels.data() + size_t(y) * size_t(w) * 4;
  png_read_image(png, rows.data());
  png_read_end(png, info);
  pngText(png, info, out);  // text chunks after the pixels too
  return PngStep::Ok;
}

ReadResult readPng(FILE* f, bool pixels, Image& out) {
  ReadResult r;
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    r.error = "out of memory reading a PNG";
    return r;
  }
  std::vector<png_bytep> rows;
  int channels = 0, depth = 0;
  if (setjmp(errors.jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    out = Image();
    r.ok = false;
    r.error = std::string(pixels ? tr("truncated or corrupt image data") : tr("a damaged PNG header")) + " (" + errors.message + ")";
    return r;
  }
  const PngStep step = pngDecode(png, info, f, pixels, out, r, rows, channels, depth);
  png_destroy_read_struct(&png, &info, nullptr);
  if (step != PngStep::Ok) { out = Image(); return r; }
  if (errors.overLimits) {
    out = Image();
    r.error = fill(tr("its metadata is over the limits ({} chunks of at most 1 MB each): not read"), {std::to_string(kPngMaxChunks)});
    return r;
  }
  std::vector<std::string> notes;
  if (depth == 16) notes.push_back("converted from uint16 samples");
  if (channels == 1) notes.push_back("grey image expanded to RGB");
  else if (channels == 2) notes.push_back("grey+alpha image expanded to RGBA");
  else if (channels == 3) notes.push_back("no alpha channel");
  for (size_t i = 0; i < notes.size(); ++i) r.note += (i ? "; " : "") + notes[i];
  r.ok = true;
  return r;
}

// --- JPEG through libjpeg(-turbo) ------------------------------------------------------------
struct JpegErrors {
  jpeg_error_mgr mgr;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};
[[noreturn]] void jpegError(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegErrors*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  longjmp(e->jump, 1);
}
void jpegMessage(j_common_ptr) {}  // libjpeg's warnings and traces: never on our stderr

enum class JpegStep { Ok, Refused };
JpegStep jpegDecode(jpeg_decompress_struct& cinfo, FILE* f, bool pixels, Image& out, ReadResult& r, int& channels,
                    std::vector<unsigned char>& row) {
  jpeg_stdio_src(&cinfo, f);
  jpeg_read_header(&cinfo, TRUE);
  channels = cinfo.num_components;
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK) {
    r.error = tr("a CMYK JPEG (RGB or grey allowed)");
    return JpegStep::Refused;
  }
  r.error = sizeProblem(cinfo.image_width, cinfo.image_height, channels);
  if (!r.error.empty()) return JpegStep::Refused;
  r.width = int(cinfo.image_width);
  r.height = int(cinfo.image_height);
  out.width = r.width;
  out.height = r.height;
  if (!pixels) return JpegStep::Ok;
  cinfo.out_color_space = JCS_RGB;  // grey too: libjpeg copies it into R, G and B
  jpeg_start_decompress(&cinfo);
  if (cinfo.output_components != 3 || int(cinfo.output_width) != r.width || int(cinfo.output_height) != r.height) {
    r.error = "unexpected JPEG layout";
    return JpegStep::Refused;
  }
  out.pixels.resize(size_t(r.width) * size_t(r.height) * 4);
  row.resize(size_t(r.width) * 3);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW p = row.data();
    const int y = int(cinfo.output_scanline);
    jpeg_read_scanlines(&cinfo, &p, 1);
    uint8_t* d = &out.pixels[size_t(y) * size_t(r.width) * 4];
    for (int x = 0; x < r.width; ++x, d += 4) {
      d[0] = row[size_t(x) * 3];
      d[1] = row[size_t(x) * 3 + 1];
      d[2] = row[size_t(x) * 3 + 2];
      d[3] = 255;
    }
  }
  jpeg_finish_decompress(&cinfo);
  return JpegStep::Ok;
}

ReadResult readJpeg(FILE* f, bool pixels, Image& out) {
  ReadResult r;
  jpeg_decompress_struct cinfo;
  JpegErrors errors;
  cinfo.err = jpeg_std_error(&errors.mgr);
  errors.mgr.error_exit = jpegError;
  errors.mgr.output_message = jpegMessage;
  std::vector<unsigned char> row;
  int channels = 0;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&cinfo);
    out = Image();
    r.ok = false;
    r.error = std::string(pixels ? tr("truncated or corrupt image data") : tr("a damaged JPEG header")) + " (" + errors.message + ")";
    return r;
  }
  jpeg_create_decompress(&cinfo);
  const JpegStep step = jpegDecode(cinfo, f, pixels, out, r, channels, row);
  jpeg_destroy_decompress(&cinfo);
  if (step != JpegStep::Ok) { out = Image(); return r; }
  r.note = channels == 1 ? "converted from jpeg; grey image expanded to RGB" : "converted from jpeg; no alpha channel";
  r.ok = true;
  return r;
}

// The format from the first bytes, then the reader for that format.
ReadResult readStream(FILE* f, bool pixels, Image& out) {
  ReadResult r;
  unsigned char head[16] = {};
  const size_t n = std::fread(head, 1, sizeof head, f);
  std::rewind(f);
  const std::string fmt = formatOf(head, n);
  if (fmt == "png") return readPng(f, pixels, out);
  if (fmt == "jpeg") return readJpeg(f, pixels, out);
  r.error = n == 0 ? std::string(tr("an empty file, not a PNG (PNG or JPEG allowed)"))
            : fmt.empty() ? std::string(tr("not an image file (PNG or JPEG allowed)"))
                          : fill(tr("a {} file, not a PNG (PNG or JPEG allowed)"), {fmt});
  return r;
}

// The file's checks, then its contents.
ReadResult readAny(const std::string& path, bool pixels, Image& out) {
  ReadResult r;
  out = Image();
  r.error = pathProblem(path);
  if (!r.error.empty()) return r;
  File file(path, "rb");
  if (!file.f) { r.error = fill(tr("cannot read: {}"), {std::strerror(errno)}); return r; }
  return readStream(file.f, pixels, out);
}

}  // namespace
ReadResult probeImage(const std::string& path, Image& out) { return readAny(path, false, out); }
ReadResult readImage(const std::string& path, Image& out) { return readAny(path, true, out); }
ReadResult readImageBytes(const std::string& bytes, Image& out) {
  out = Image();
  ReadResult r;
  if (bytes.empty()) { r.error = tr("an empty file, not a PNG (PNG or JPEG allowed)"); return r; }
#ifdef _WIN32
  FILE* f = std::tmpfile();  // Windows has no fmemopen
  if (f && (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fseek(f, 0, SEEK_SET) != 0)) {
    std::fclose(f);
    f = nullptr;
  }
#else
  FILE* f = fmemopen(const_cast<char*>(bytes.data()), bytes.size(), "rb");
#endif
  if (!f) { r.error = "out of memory"; return r; }
  r = readStream(f, true, out);
  std::fclose(f);
  return r;
}

namespace {

// Rows go straight from `data` (top row first) to the file; text chunks before the pixels, so
// that probeImage finds them without decoding.
void pngEncodeSteps(png_structp png, png_infop info, FILE* f, int w, int h, int channels, const uint8_t* data,
                    std::vector<png_text>& text, std::vector<png_bytep>& rows, int level) {
  png_init_io(png, f);
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  // Only the sub and up filters: a third faster than trying all five on every row (measured on
  // the scenes: 17 vs 23 ms for 800x600), and the files come out smaller, not larger.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
  if (!text.empty()) png_set_text(png, info, text.data(), int(text.size()));
  png_write_info(png, info);
  rows.resize(size_t(h));
  for (int y = 0; y < h; ++y) rows[size_t(y)] = const_cast<png_bytep>(data + size_t(y) * size_t(w) * size_t(channels));
  png_write_image(png, rows.data());
  png_write_end(png, info);
}

std::string encodePng(FILE* f, int w, int h, int channels, const uint8_t* data,
                      const std::map<std::string, std::string>& metadata, int level) {
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) { png_destroy_write_struct(&png, nullptr); return "out of memory"; }
  std::vector<png_text> text;
  for (const auto& [k, v] : metadata) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = const_cast<char*>(k.c_str());
    t.text = const_cast<char*>(v.c_str());
    t.text_length = v.size();
    text.push_back(t);
  }
  std::vector<png_bytep> rows;
  if (setjmp(errors.jump)) {
    png_destroy_write_struct(&png, &info);
    return errors.message;
  }
  pngEncodeSteps(png, info, f, w, h, channels, data, text, rows, level);
  png_destroy_write_struct(&png, &info);
  return "";
}

}  // namespace

// The folder a file goes into ("." for a bare name).
static std::filesystem::path folderOf(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

static std::string writeAtomic(const std::string& path, int w, int h, int channels, const uint8_t* data,
                               const std::map<std::string, std::string>& metadata, PngSpeed speed = PngSpeed::Small) {
  return writeFileAtomic(path, [&](FILE* f) {
    // zlib level 6, or 1 for pictures made to be looked at once (a diff: 3 times faster to write).
    const std::string e = encodePng(f, w, h, channels, data, metadata, speed == PngSpeed::Fast ? 1 : 6);
    return e.empty() ? e : "PNG write failed: " + e;
  });
}

std::string checkWritable(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target = u8path(path);
  const fs::path dir = folderOf(target);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fill(tr("folder '{}' does not exist"), {u8string(dir)});
  const long most = nameMax(dir);
  const size_t len = u8string(target.filename()).size();
  if (len > size_t(most))
    return fill(tr("its name has {} characters (at most {})"), {std::to_string(len), std::to_string(most)});
  std::string tmp;
  FILE* f = createTemp(dir, tmp);
  if (!f) return fill(tr("cannot create a file in '{}': {}"), {u8string(dir), std::strerror(errno)});
  std::fclose(f);
  fs::remove(u8path(tmp), ec);
  return "";
}

std::string writePng(const std::string& path, const Image& img, PngSpeed speed) {
  return writeAtomic(path, img.width, img.height, 4, img.pixels.data(), img.metadata, speed);
}

std::string writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  return writeAtomic(path, width, height, 3, rgb.data(), {});
}

}  // namespace lab
