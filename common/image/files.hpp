// Files by UTF-8 name, on Linux and Windows alike. Every path in the suite is a UTF-8 string (a
// student's folder may be C:\Users\Ioana Ştefănescu\Desktop); on Windows std::filesystem and
// fopen would read a narrow string in the ANSI code page, so paths go through these.
#pragma once
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

namespace lab {

inline std::filesystem::path u8path(const std::string& utf8) { return std::filesystem::u8path(utf8); }
inline std::string u8string(const std::filesystem::path& p) { return p.u8string(); }

// fopen (Linux) or _wfopen (Windows) of a UTF-8 name.
FILE* openFile(const std::string& utf8, const char* mode);
// Whether the file may be read: "" or why not (strerror's words).
std::string readProblem(const std::string& utf8);
// A new, empty file in `dir` with a short random name, opened for binary writing; null (errno
// set) when none can be made. `name` is its path.
FILE* createTemp(const std::filesystem::path& dir, std::string& name);
// The one way the suite writes a file: whole or not at all. `write` fills a new temporary file
// in the target's folder (returning "" or why it could not), which is then renamed over `utf8`;
// on any failure the temporary is removed and the target left as it was. Returns "" or a
// message that names the file.
std::string writeFileAtomic(const std::string& utf8, const std::function<std::string(FILE*)>& write);
std::string writeFileAtomic(const std::string& utf8, const std::string& bytes);

// The longest file name the folder takes (255 where the system does not say).
long nameMax(const std::filesystem::path& dir);

// `s` with every byte that is not part of well-formed UTF-8 replaced by U+FFFD (a name in
// another encoding cannot make a report's text invalid).
std::string validUtf8(const std::string& s);

}  // namespace lab
