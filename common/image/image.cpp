#include "common/image/image.hpp"

#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace lab {

namespace OIIO = OIIO_NAMESPACE;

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

// Opens `path` and checks its header; on success `in` is open and r.width / r.height are set.
ReadResult openChecked(const std::string& path, std::unique_ptr<OIIO::ImageInput>& in) {
  ReadResult r;
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    r.error = "not a readable file";
    return r;
  }
  if (std::filesystem::is_symlink(st)) {
    r.error = "a symbolic link (submit the file itself)";
    return r;
  }
  if (std::filesystem::is_directory(st)) {
    r.error = "a folder, not an image file";
    return r;
  }
  if (!std::filesystem::is_regular_file(st)) {
    r.error = "not a regular file (a FIFO, socket or device)";
    return r;
  }
  if (access(path.c_str(), R_OK) != 0) {
    r.error = std::string("cannot read: ") + std::strerror(errno);
    return r;
  }
  in = OIIO::ImageInput::open(path);
  if (!in) {
    (void)OIIO::geterror();  // cleared: its text is libpng's or OIIO's, not ours
    r.error = "not an image OpenImageIO can read";
    return r;
  }
  const std::string fmt = in->format_name();
  if (fmt != "png" && fmt != "jpeg") {
    r.error = "a " + fmt + " file, not a PNG (PNG or JPEG allowed)";
    in.reset();
    return r;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    r.error = "image has no pixels";
    in.reset();
    return r;
  }
  if (spec.nchannels > 4) {
    r.error = std::to_string(spec.nchannels) + " channels (1 to 4 allowed)";
    in.reset();
    return r;
  }
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide ||
      (long long)spec.width * spec.height > kMaxImagePixels) {
    r.error = "absurd dimensions " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
              " (at most " + std::to_string(kMaxImageSide) + " per side)";
    in.reset();
    return r;
  }
  r.width = spec.width;
  r.height = spec.height;
  r.ok = true;
  return r;
}

void textChunks(const OIIO::ImageSpec& spec, Image& out) {
  for (const auto& p : spec.extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) out.metadata[p.name().string()] = p.get_string();
}

}  // namespace

ReadResult probeImage(const std::string& path, Image& out) {
  std::unique_ptr<OIIO::ImageInput> in;
  ReadResult r = openChecked(path, in);
  if (!r.ok) return r;
  out = Image();
  out.width = r.width;
  out.height = r.height;
  textChunks(in->spec(), out);
  in->close();
  return r;
}

ReadResult readImage(const std::string& path, Image& out) {
  std::unique_ptr<OIIO::ImageInput> in;
  ReadResult r = openChecked(path, in);
  if (!r.ok) return r;
  r.ok = false;
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  std::vector<uint8_t> buf(size_t(w) * size_t(h) * size_t(nc));
  // OIIO converts any stored type (16-bit, float) to UINT8 for us.
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::UINT8, buf.data())) {
    r.error = "truncated or corrupt image data";
    in->geterror();
    return r;
  }
  std::vector<std::string> notes;
  std::string fmt = in->format_name();
  if (fmt != "png") notes.push_back("converted from " + fmt);
  if (spec.format != OIIO::TypeDesc::UINT8) notes.push_back("converted from " + std::string(spec.format.c_str()) + " samples");
  if (nc == 1) notes.push_back("grey image expanded to RGB");
  else if (nc == 2) notes.push_back("grey+alpha image expanded to RGBA");
  else if (nc == 3) notes.push_back("no alpha channel");

  out = Image();
  out.width = w;
  out.height = h;
  out.pixels.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0, n = size_t(w) * size_t(h); i < n; ++i) {
    const uint8_t* s = &buf[i * size_t(nc)];
    uint8_t* d = &out.pixels[i * 4];
    if (nc <= 2) {
      d[0] = d[1] = d[2] = s[0];
      d[3] = nc == 2 ? s[1] : 255;
    } else {
      d[0] = s[0]; d[1] = s[1]; d[2] = s[2];
      d[3] = nc >= 4 ? s[3] : 255;
    }
  }
  textChunks(spec, out);
  for (size_t i = 0; i < notes.size(); ++i) r.note += (i ? "; " : "") + notes[i];
  r.ok = true;
  in->close();
  return r;
}

static std::string writeAtomic(const std::string& path, int w, int h, int channels, const uint8_t* data,
                               const std::map<std::string, std::string>& metadata) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  int fd = mkstemp(name.data());
  if (fd < 0) return "cannot write to folder '" + dir.string() + "': " + std::strerror(errno);
  fchmod(fd, 0644);  // mkstemp makes 0600; a screenshot is an ordinary file
  close(fd);
  std::string tmp(name.data());

  auto out = OIIO::ImageOutput::create("png");
  if (!out) { std::remove(tmp.c_str()); return "OpenImageIO has no PNG writer"; }
  OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
  for (const auto& kv : metadata) spec.attribute(kv.first, kv.second);
  spec.attribute("png:compressionLevel", 6);
  bool ok = out->open(tmp, spec) && out->write_image(OIIO::TypeDesc::UINT8, data) && out->close();
  if (!ok) {
    std::string e = out->geterror();
    std::remove(tmp.c_str());
    return "PNG write failed for '" + path + "': " + e;
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return "cannot write '" + path + "': " + ec.message();
  }
  return "";
}

std::string writePng(const std::string& path, const Image& img) {
  return writeAtomic(path, img.width, img.height, 4, img.pixels.data(), img.metadata);
}

std::string writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  return writeAtomic(path, width, height, 3, rgb.data(), {});
}

}  // namespace lab
