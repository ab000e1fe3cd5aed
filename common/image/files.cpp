#include "common/image/files.hpp"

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
    const std::string candidate = u8string(dir / (std::string(".lab-png-") + suffix));
    if (FILE* f = _wfopen(wide(candidate).c_str(), L"wbx")) {
      name = candidate;
      return f;
    }
    if (errno != EEXIST) return nullptr;
  }
  errno = EEXIST;
  return nullptr;
#else
  const std::string tmpl = (dir / ".lab-png-XXXXXX").string();
  std::string buf = tmpl;
  const int fd = mkstemp(buf.data());
  if (fd < 0) return nullptr;
  fchmod(fd, 0644);  // mkstemp makes 0600; a screenshot is an ordinary file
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

}  // namespace lab
