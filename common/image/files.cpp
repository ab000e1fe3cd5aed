#include "common/image/files.hpp"
#include "common/i18n/i18n.hpp"

#include <cerrno>
#include <cstring>
#include <random>
#ifdef _WIN32
#include <io.h>
#include <windows.h>
#else
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace lab {

#ifdef _WIN32
static std::wstring wide(const std::string& s) {
  if (s.empty()) return L"";
  const int n = MultiByteToWideChar(CP_UTF8, 0, s.data(), int(s.size()), nullptr, 0);
  std::wstring w(size_t(n), L'\0');
  MultiByteToWideChar(CP_UTF8, 0, s.data(), int(s.size()), w.data(), n);
  return w;
}
FILE* openFile(const std::string& utf8, const char* mode) {
  return _wfopen(wide(utf8).c_str(), wide(mode).c_str());
}
std::string readProblem(const std::string& utf8) {
  if (_waccess(wide(utf8).c_str(), 4) != 0) return std::strerror(errno);
  return "";
}
long nameMax(const std::filesystem::path&) { return 255; }
#else
FILE* openFile(const std::string& utf8, const char* mode) { return std::fopen(utf8.c_str(), mode); }
std::string readProblem(const std::string& utf8) {
  if (access(utf8.c_str(), R_OK) != 0) return std::strerror(errno);
  return "";
}
long nameMax(const std::filesystem::path& dir) {
  const long most = pathconf(dir.c_str(), _PC_NAME_MAX);
  return most > 0 ? most : 255;
}
#endif

FILE* createTemp(const std::filesystem::path& dir, std::string& name) {
#ifdef _WIN32
  // "x": the file must not exist (a name another writer took is tried again).
  static std::mt19937_64 rng{std::random_device{}()};
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%08llx", static_cast<unsigned long long>(rng() & 0xffffffffu));
    const std::string candidate = u8string(dir / (std::string(".lab-tmp-") + suffix));
    if (FILE* f = _wfopen(wide(candidate).c_str(), L"wbx")) {
      name = candidate;
      return f;
    }
    if (errno != EEXIST) return nullptr;
  }
  errno = EEXIST;
  return nullptr;
#else
  const std::string tmpl = (dir / ".lab-tmp-XXXXXX").string();
  std::string buf = tmpl;
  const int fd = mkstemp(buf.data());
  if (fd < 0) return nullptr;
  fchmod(fd, 0644);  // mkstemp makes 0600; a screenshot or a report is an ordinary file
  FILE* f = fdopen(fd, "wb");
  if (!f) {
    const int e = errno;
    close(fd);
    std::remove(buf.c_str());
    errno = e;
    return nullptr;
  }
  name = buf;
  return f;
#endif
}

std::string writeFileAtomic(const std::string& utf8, const std::function<std::string(FILE*)>& write) {
  namespace fs = std::filesystem;
  const fs::path target = u8path(utf8);
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string tmp;
  FILE* f = createTemp(dir, tmp);
  if (!f) return fill(tr("cannot write to folder '{}': {}"), {u8string(dir), std::strerror(errno)});
  std::string e = write(f);
  if (std::fclose(f) != 0 && e.empty()) e = std::strerror(errno);
  std::error_code ec;
  if (e.empty()) {
    fs::rename(u8path(tmp), target, ec);
    if (!ec) return "";
    e = ec.message();
  }
  fs::remove(u8path(tmp), ec);
  return fill(tr("cannot write '{}': {}"), {utf8, e});
}

std::string writeFileAtomic(const std::string& utf8, const std::string& bytes) {
  return writeFileAtomic(utf8, [&](FILE* f) -> std::string {
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) return std::strerror(errno);
    return "";
  });
}

std::string validUtf8(const std::string& s) {
  // Well-formed UTF-8 (RFC 3629: no overlongs, no surrogates, at most U+10FFFF) is kept; every
  // other byte becomes U+FFFD, so a folder name in another encoding cannot make the file invalid.
  std::string out;
  out.reserve(s.size());
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const size_t n = s.size();
  for (size_t i = 0; i < n;) {
    const unsigned c = p[i];
    size_t len = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k) ok = (p[i + k] & 0xC0) == 0x80;
    if (ok && len == 3) ok = !(c == 0xE0 && p[i + 1] < 0xA0) && !(c == 0xED && p[i + 1] >= 0xA0);
    if (ok && len == 4) ok = !(c == 0xF0 && p[i + 1] < 0x90) && !(c == 0xF4 && p[i + 1] >= 0x90);
    if (ok) {
      out.append(s, i, len);
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

}  // namespace lab
