// labgrade run (run_program.hpp). Two sandboxed steps, each a bubblewrap jail with nothing of the
// machine but /usr read-only (its /usr/local hidden), a private /tmp of 256 MB and /dev/shm of
// 64 MB, no network (a new network namespace, whose loopback is its own: 127.0.0.1 there reaches
// nothing of the machine's), new pid / ipc / uts / user namespaces and no further user
// namespaces, no environment but ours, a seccomp filter (lab_jail.c), and limits: per process
// (CPU seconds, address space, file size, open files, no core files), and for the whole jail a
// memory and a process limit in control groups of its own where the kernel lets us make them
// (cgroup v2, or v1's memory and pids hierarchies; root only), and a user of its own (as root),
// so that the process limit counts this jail alone.
//   Nothing of the host's file system is bound into a jail: the files it needs (the source, the
// header stand-ins, labglut, the compiled program) are handed in as descriptors that bubblewrap
// copies (--file), so a jail never needs to reach the build tree, and labgrade works from a
// folder its jail's user cannot enter; the compiled program comes back through a pipe.
//   1. compile: the source (its `void main` made `int main`, lines unchanged) and stand-ins for
//      <windows.h> and <gl/freeglut.h>; the program comes back on descriptor 3;
//   2. run: the picture comes back through a pipe on descriptor 3 (LABGLUT_OUT=fd:3), labglut's
//      report (nonce-marked lines: renderer, faults, fragments drawn, the picture's length and
//      CRC) on descriptor 4, stdout and stderr through another pipe; a program that prints more
//      than 1 MB is stopped there and then.
#include <nettle/sha2.h>

#include "tools/run_program.hpp"

#include "common/i18n/i18n.hpp"
#include "common/math/hash.hpp"

#include "tools/grade.hpp"
#include "tools/jail.hpp"
#include "tools/report.hpp"
#include "tools/roster.hpp"

#include <fcntl.h>
#include <zlib.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace lab::grade {
using namespace report;

// SHA-256 (nettle's), for the picture's record of which source drew it.
std::string sha256Hex(const std::string& bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
  uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, sizeof digest, digest);
  char out[2 * SHA256_DIGEST_SIZE + 1];
  for (int i = 0; i < SHA256_DIGEST_SIZE; ++i) std::snprintf(out + 2 * i, 3, "%02x", digest[i]);
  return std::string(out, 2 * SHA256_DIGEST_SIZE);
}

namespace {

// labglut's report: the lines marked with this run's nonce, each "NONCE KIND TEXT". Lines
// without the nonce (a program that writes to descriptor 4 itself) are not labglut's.
struct Report {
  std::string renderer, fault, picture;
  std::string glErrors;  // "COUNT 0xFIRST WHERE": the GL errors the program raised before its picture
  long long drawn = -1;
  bool forged = false;  // a line that is not labglut's
};

Report parseReport(const std::string& text, const std::string& nonce) {
  Report r;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, nonce.size() + 1, nonce + " ") != 0) {
      if (!line.empty()) r.forged = true;
      continue;
    }
    const std::string rest = line.substr(nonce.size() + 1);
    const size_t sp = rest.find(' ');
    const std::string kind = rest.substr(0, sp), value = sp == std::string::npos ? "" : rest.substr(sp + 1);
    if (kind == "renderer") r.renderer = value;
    else if (kind == "fault") r.fault = value;
    else if (kind == "drawn") r.drawn = std::atoll(value.c_str());
    else if (kind == "picture") r.picture = value;
    else if (kind == "glerrors") r.glErrors = value;
  }
  return r;
}

// 128 bits from the kernel's generator, as hex.
std::string makeNonce() {
  std::random_device rd;
  char b[40];
  std::snprintf(b, sizeof b, "%08x%08x%08x%08x", rd(), rd(), rd(), rd());
  return b;
}

bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// A C or C++ source as the readers of a student's program see it (the flags, the notes, the
// code compared for copies and exports): comments and blanks left out; each token its kind, its
// text, where it starts and its line. A name runs over letters, digits and '_'; a number starts
// with a digit and runs over those and '.'; a string or character literal ends at its quote or
// the line's end. No regular expression: a submission's text is hostile.
struct CToken {
  enum Kind { Name, Number, String, Char, Punct } kind;
  std::string text;
  size_t at;
  int line;
};
std::vector<CToken> cTokens(const std::string& s) {
  std::vector<CToken> out;
  int line = 1;
  for (size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (isSpace(c)) { ++i; continue; }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') { i = s.find('\n', i); if (i == std::string::npos) break; continue; }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      const size_t end = s.find("*/", i + 2);
      const size_t stop = end == std::string::npos ? s.size() : end + 2;
      line += int(std::count(s.begin() + long(i), s.begin() + long(stop), '\n'));
      i = stop;
      continue;
    }
    size_t end = i + 1;
    CToken::Kind kind = CToken::Punct;
    if (c == '"' || c == '\'') {
      while (end < s.size() && s[end] != c && s[end] != '\n') end += s[end] == '\\' ? 2 : 1;
      end = std::min(end + 1, s.size());
      kind = c == '"' ? CToken::String : CToken::Char;
    } else if (isIdentChar(c)) {
      const bool number = std::isdigit(static_cast<unsigned char>(c)) != 0;
      while (end < s.size() && (isIdentChar(s[end]) || (number && s[end] == '.'))) ++end;
      kind = number ? CToken::Number : CToken::Name;
    }
    out.push_back({kind, s.substr(i, end - i), i, line});
    i = end;
  }
  return out;
}

// The characters of a string literal's token, an escape's backslash and the next character counted
// as one (the embedded-data flag's measure).
long long literalLength(const std::string& quoted) {
  long long n = 0;
  for (size_t j = 1; j < quoted.size() && quoted[j] != quoted[0]; j += quoted[j] == '\\' ? 2 : 1) ++n;
  return n;
}

// The shapes labgrade's GLUT draws (common/glut/labglut_shapes.c and labglut_teapot.c; ctest/run/test_run.py
// checks the list).
const char* const kGlutShapes =
    "Cube, Sphere, Cone, Cylinder, Torus, Tetrahedron, Octahedron, Dodecahedron, Icosahedron, RhombicDodecahedron, Teapot";

// What a program that links against a function nobody defines is told: the program compiled, and
// `function` is missing, either from labgrade's GLUT or from the program itself.
std::string undefinedMessage(const std::string& function) {
  if (function.compare(0, 4, "glut") == 0)
    return fill(tr("uses {}, which labgrade's GLUT does not provide (its shapes, as glutSolid... and glutWire...: {}; its text, as "
                   "glutBitmapString and glutStrokeString in the GLUT_BITMAP_* and GLUT_STROKE_* fonts; docs/instructors.md, under "
                   "labgrade run, says what else it has)"),
                {function, kGlutShapes});
  if (function.compare(0, 2, "gl") == 0)
    return fill(tr("uses {}, which is not a GL or GLU function of OpenGL 2.1 that this machine provides"), {function});
  return fill(tr("calls {}, which the program never defines (a misspelt name, or a function not written yet)"), {function});
}

// A compiler's first error as one line: "NAME:LINE: error: MESSAGE", the jail's paths taken out.
// Read by hand, in one pass (a 40 KB line is no regular expression's recursion).
std::string compileMessage(const std::string& output, const std::string& name) {
  std::istringstream in(output);
  std::string first;
  static const std::string prefix = "/work/src/", undefinedRef = "undefined reference to ";
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, prefix.size(), prefix) == 0) {
      size_t i = line.find(':', prefix.size());
      size_t j = i == std::string::npos ? i : i + 1;
      while (j != std::string::npos && j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
      if (j != std::string::npos && j > i + 1 && j < line.size() && line[j] == ':') {
        const std::string lineNo = line.substr(i + 1, j - i - 1);
        size_t k = j + 1;
        while (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) ++k;
        if (k > j + 1 && k < line.size() && line[k] == ':') ++k;  // the column
        for (const std::string tag : {" error: ", " fatal error: "})
          if (line.compare(k, tag.size(), tag) == 0) return name + ":" + lineNo + ": error: " + line.substr(k + tag.size());
      }
    }
    if (const size_t u = line.find(undefinedRef); u != std::string::npos) {
      // The name between quotes: `name' or 'name', or the locale's quotation marks (U+2018 and
      // U+2019); an identifier may hold other characters (d\u00e9sen links as "désen").
      static const std::string open = "\xE2\x80\x98", close = "\xE2\x80\x99";
      size_t from = u + undefinedRef.size();
      if (line.compare(from, open.size(), open) == 0) from += open.size();
      else if (from < line.size() && (line[from] == '`' || line[from] == '\'')) ++from;
      size_t to = from;
      while (to < line.size() && line[to] != '\'' && line[to] != '`' && line.compare(to, close.size(), close) != 0) ++to;
      return name + " " + undefinedMessage(line.substr(from, to - from));
    }
    if (first.empty() && !line.empty()) first = line;
  }
  return fill(tr("{}: does not compile: {}"), {name, first.empty() ? std::string(tr("the compiler said nothing")) : first});
}

// The course's `void main (...)` made `int main (...)`, everything else as it was (so the
// compiler's line numbers are the student's). One pass: each "void" looks only at the blanks
// that follow it.
std::string intMain(const std::string& src) {
  std::string out;
  out.reserve(src.size());
  size_t i = 0, copied = 0;
  while ((i = src.find("void", i)) != std::string::npos) {
    const size_t after = i + 4;
    if (i > 0 && isIdentChar(src[i - 1])) { i = after; continue; }
    size_t k = after;
    while (k < src.size() && isSpace(src[k])) ++k;
    if (k == after || src.compare(k, 4, "main") != 0) { i = std::max(after, k); continue; }
    size_t m = k + 4;
    while (m < src.size() && isSpace(src[m])) ++m;
    if (m < src.size() && src[m] == '(') {
      out.append(src, copied, i - copied);
      out += "int";
      copied = after;
    }
    i = m;
  }
  out.append(src, copied, std::string::npos);
  return out;
}

// The program's own last line of output, as one clean line.
std::string lastLine(const std::string& output) {
  size_t end = output.size();
  while (end > 0) {
    const size_t start = output.rfind('\n', end - 1);
    const size_t from = start == std::string::npos ? 0 : start + 1;
    const std::string line = output.substr(from, end - from);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return oneLine(line, 160);
    if (start == std::string::npos) break;
    end = start;
  }
  return "";
}

std::string describeRunFailure(const JailResult& r, const Report& rep, int wallSeconds) {
  const std::string last = lastLine(r.output);
  // Quoted as the program's words (issue 44): a last line "passes: 8/8" must not read as ours.
  const std::string printed = last.empty() ? "" : fill(tr(" (the program's last line, in its own words: \"{}\")"), {last});
  if (r.timedOut)
    return fill(tr("no picture after {} s: stopped (a callback that never returns to the loop?)"), {std::to_string(wallSeconds)});
  if (r.outputOverflow) return tr("printed more than 1 MB to stdout / stderr: stopped");
  if (r.memoryLimit) return tr("used more than 4 GB of memory (all its processes together): stopped");
  if (r.signal == SIGXCPU) return fill(tr("used more than {} s of CPU time: stopped"), {std::to_string(kRunCpuSeconds)});
  if (r.signal == SIGXFSZ) return tr("wrote a file larger than 64 MB: stopped");
  if (r.signal) return fill(tr("crashed: {}"), {signalName(r.signal)}) + printed;
  if (!rep.fault.empty()) return rep.fault + printed;
  return fill(tr("exited with status {} before its picture was taken"), {std::to_string(r.exitCode)}) + printed;
}

// What to do when the sandbox itself cannot start, in a line of ours.
std::string sandboxHint(const std::string& output) {
  if (output.find("namespace") != std::string::npos || output.find("uid map") != std::string::npos)
    return " (bubblewrap needs unprivileged user namespaces: see sysctl user.max_user_namespaces and "
           "kernel.unprivileged_userns_clone)";
  if (output.find("lab-jail:") != std::string::npos) return " (lab-jail could not set the jail's limits or user)";
  return "";
}

bool isCxx(const std::string& ext) { return ext == ".cpp" || ext == ".cc" || ext == ".cxx"; }

// What the source says about where its picture came from (evidence for the instructor, not a
// verdict): an export of this suite, or a picture carried in the source as literal data: one
// number per pixel, or (issue 44) pixels uploaded (glDrawPixels, glBitmap, a texture) from
// literal data holding at least a quarter of the picture's information, which is measured as
// the size of the PNG labglut wrote (deflate; a better compressor than PNG's, or a picture kept
// in the source as a PNG and decoded with libpng, fits in that margin). `pngBytes`: 0 unknown.
std::vector<std::string> sourceFlags(const std::string& src, int width, int height, size_t pngBytes,
                                     const std::string& exportOf) {
  std::vector<std::string> flags;
  auto has = [&](const char* s) { return src.find(s) != std::string::npos; };
  // Its code: most of the scene's own export (issue 44: an export with its comments removed).
  // The course's own 1.1 program shares 73% of the intro scene's export; a copy, 100%.
  const double shared = exportOf.empty() ? 0 : sharedCode(src, exportOf);
  if (shared >= 0.9)
    flags.push_back("exported: its code is the scene's own --export-glut program (" + std::to_string(int(shared * 100)) +
                    "% of it, comments and layout aside)");
  // Its header (this suite's and two earlier forms) or the comment its display function ended in.
  else if (has("Exported by gl-course-labs") || has("/* every redraw starts from the same state */") ||
           (has(" --scene ") && (has("-lglut -lGLU -lGL -lm  (C99 or C++)") || has(" * Build (C99 or C++):"))))
    flags.push_back("exported: the source is a program the suite's --export-glut wrote");
  // Literal data outside comments: numbers (each counted, and its bytes: 1 up to 255, 2 up to
  // 65535, else 4) and the bytes of string literals; the pixel uploads it calls.
  long long values = 0, bytes = 0;
  std::string upload;
  for (const CToken& t : cTokens(src)) {
    if (t.kind == CToken::String) {
      const long long n = literalLength(t.text);
      values += n;
      bytes += n;
    } else if (t.kind == CToken::Number) {
      ++values;
      const unsigned long long v = std::strtoull(t.text.c_str(), nullptr, 0);
      bytes += t.text.find_first_of(".eE") != std::string::npos && t.text.compare(0, 2, "0x") != 0 ? 4 : v < 256 ? 1 : v < 65536 ? 2 : 4;
    } else if (t.kind == CToken::Name && upload.empty()) {
      for (const char* f : {"glDrawPixels", "glBitmap", "glTexImage1D", "glTexImage2D", "glTexImage3D", "glTexSubImage1D",
                            "glTexSubImage2D", "glTexSubImage3D", "gluBuild1DMipmaps", "gluBuild2DMipmaps"})
        if (t.text == f) upload = f;
    }
  }
  if (width > 0 && height > 0 && values >= (long long)width * height)
    flags.push_back("embedded-data: the source holds " + std::to_string(values) + " literal values, at least one per pixel of its " +
                    std::to_string(width) + "x" + std::to_string(height) + " picture");
  else if (!upload.empty() && pngBytes > 0 && bytes * 4 >= (long long)pngBytes)
    flags.push_back("embedded-data: the source uploads pixels (" + upload + ") and holds " + std::to_string(bytes) +
                    " bytes of literal data, at least a quarter of its picture's information (a " +
                    std::to_string(pngBytes) + "-byte PNG)");
  return flags;
}

// The notes' habits a student copies (issue 31): every listing of 2.3 ends its block with `glEnd;`,
// which names the function without calling it (gcc: "statement is a reference, not call"), so
// the block is never closed and what follows it is an error; and 1.1's `void main`. Comments and
// string literals are skipped; one note for each `glEnd;`, with its line.
// `why` gets the glEnd notes, joined (RunResult::why). A hostile source full of them costs a line:
// the first three are named, the rest counted.
std::vector<std::string> notesIn(const std::string& source, const std::string& name, std::string& why) {
  std::vector<std::string> notes;
  int glEnds = 0;
  bool voidMain = false;
  const std::vector<CToken> tokens = cTokens(source);
  for (size_t k = 0; k < tokens.size(); ++k) {
    const CToken& t = tokens[k];
    if (t.kind != CToken::Name) continue;
    if (t.text == "glEnd" && k + 1 < tokens.size() && tokens[k + 1].text == ";" && ++glEnds <= 3) {
      notes.push_back(name + ":" + std::to_string(t.line) +
                      ": `glEnd;` names glEnd without calling it (the notes' 2.3 listings print it so): the block is "
                      "never closed; write `glEnd ( );`");
      why += (why.empty() ? "" : "; ") + notes.back();
    }
    if (t.text == "void" && !voidMain && intMain(source.substr(t.at, std::min<size_t>(40, source.size() - t.at))).compare(0, 3, "int") == 0) {
      voidMain = true;
      notes.push_back(name + ":" + std::to_string(t.line) +
                      ": `void main` (as in the notes' 1.1) is run as `int main`: C and C++ want main to return int");
    }
  }
  if (glEnds > 3) {
    notes.push_back(name + ": " + std::to_string(glEnds - 3) + " more `glEnd;` after those");
    why += "; " + notes.back();
  }
  return notes;
}

}  // namespace

namespace {
// The tokens sharedCode compares (cTokens), each hashed: the program's own names one token,
// numbers by value, string and character literals one token. `exact` (sourceCode): names and
// literals as they are written.
std::vector<uint64_t> codeTokens(const std::string& s, bool exact = false) {
  static const std::set<std::string> keywords = {"void", "int", "float", "double", "return", "if", "else", "for", "while",
                                                 "do", "char", "unsigned", "static", "const", "struct", "switch", "case",
                                                 "break", "long", "short", "sizeof", "include", "define"};
  std::vector<uint64_t> out;
  for (const CToken& t : cTokens(s)) {
    std::string word = t.text;
    if (exact) {
    } else if (t.kind == CToken::String || t.kind == CToken::Char) {
      word = t.text.substr(0, 1);
    } else if (t.kind == CToken::Number) {
      char v[32];
      std::snprintf(v, sizeof v, "%g", std::strtod(t.text.c_str(), nullptr));
      word = v;
    } else if (t.kind == CToken::Name && word.compare(0, 2, "gl") != 0 && word.compare(0, 2, "GL") != 0 && !keywords.count(word)) {
      word = "name";
    }
    out.push_back(fnv1a(word));
  }
  return out;
}

std::set<uint64_t> codeRuns(const std::vector<uint64_t>& t) {
  std::set<uint64_t> runs;
  for (size_t i = 0; i + 6 <= t.size(); ++i) runs.insert(fnv1a(&t[i], 6 * sizeof(uint64_t)));
  return runs;
}
}  // namespace

uint64_t sourceCode(const std::string& source) {
  const std::vector<uint64_t> t = codeTokens(source, true);
  return t.empty() ? 0 : fnv1a(t.data(), t.size() * sizeof(uint64_t)) | 1;
}

std::vector<std::string> sameSourceFlags(const std::vector<SourceOf>& sources) {
  std::vector<std::string> flags(sources.size());
  std::map<std::pair<std::string, uint64_t>, std::vector<size_t>> same;  // (task, code) -> sources
  for (size_t i = 0; i < sources.size(); ++i)
    if (sources[i].code) same[{sources[i].task, sources[i].code}].push_back(i);
  for (const auto& [key, list] : same)
    for (size_t i : list) {
      std::set<std::string> others;
      for (size_t o : list)
        if (sources[o].student != sources[i].student) others.insert(sources[o].student);
      std::string names;
      for (const std::string& n : others) names += (names.empty() ? "" : ", ") + n;
      if (!names.empty()) flags[i] = "same-source: the same program as " + names + " (comments and layout aside)";
    }
  return flags;
}

double sharedCode(const std::string& source, const std::string& exported) {
  const std::set<uint64_t> a = codeRuns(codeTokens(source)), b = codeRuns(codeTokens(exported));
  if (b.empty()) return 0;
  size_t both = 0;
  for (uint64_t r : b) both += a.count(r);
  return double(both) / double(b.size());
}

std::string SceneExports::of(const std::string& chapter, const std::string& scene, const std::string& size,
                             const std::vector<std::pair<std::string, std::string>>& params) {
  std::error_code ec;
  const fs::path exe = fs::path(binDir_) / chapter;
  if (chapter.empty() || scene.empty() || !fs::exists(exe, ec)) return "";
  std::vector<std::string> args{"--scene", scene};
  if (!size.empty()) args.insert(args.end(), {"--size", size});
  for (const auto& [k, v] : params) args.insert(args.end(), {"--set", k + "=" + v});
  std::string key = chapter;
  for (const std::string& a : args) key += '\0' + a;
  {
    std::lock_guard<std::mutex> l(m_);
    if (const auto it = made_.find(key); it != made_.end()) return it->second;
  }
  char tmpl[] = "/tmp/labgrade-export-XXXXXX";  // a folder of its own: --export-glut wants a .c name
  if (!mkdtemp(tmpl)) return "";
  const fs::path file = fs::path(tmpl) / "scene.c";
  args.insert(args.end(), {"--export-glut", file.string()});
  const std::string text = runProgram(exe.string(), args).first == 0 ? readBytes(file) : "";
  fs::remove_all(tmpl, ec);
  std::lock_guard<std::mutex> l(m_);
  return made_.emplace(key, text).first->second;
}

CompareResult compareProgramPicture(const Image& ref, const Image& picture, CompareOptions opt, bool* referenceBad) {
  if (referenceBad) *referenceBad = false;
  const auto labels = ref.metadata.find("lab:labels");
  if (labels != ref.metadata.end()) {
    const std::string err = parseBoxes(labels->second, opt.ignore);
    if (!err.empty()) {
      if (referenceBad) *referenceBad = true;
      CompareResult bad;
      bad.verdict = CompareResult::Verdict::Fail;
      bad.reason = fill(tr("the reference's lab:labels cannot be read: {}"), {err});
      return bad;
    }
  }
  return compareImages(ref, picture, opt);
}

std::string programReason(const CompareResult& r) {
  return (r.verdict == CompareResult::Verdict::Warn ? "warn: " : "") + r.reason + " [the program's picture]";
}

const char* const kKeyNames[] = {"<up>", "<down>", "<left>", "<right>", "<pgup>", "<pgdn>", "<home>", "<end>",
                                 "<f1>", "<f2>", "<f3>", "<f4>", "<f5>", "<f6>", "<f7>", "<f8>", "<f9>", "<f10>",
                                 "<f11>", "<f12>", "<esc>", "<space>", "<enter>", "<tab>", "<lt>", nullptr};

std::string checkKeys(const std::string& keys) {
  if (keys.size() > 1000) return fill(tr("keys: {} characters (allowed: at most 1000)"), {std::to_string(keys.size())});
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] != '<') continue;
    size_t j = i + 1;
    while (j < keys.size() && std::isalnum(static_cast<unsigned char>(keys[j]))) ++j;
    if (j == i + 1 || j >= keys.size() || keys[j] != '>') continue;  // a lone '<' is the key '<'
    const std::string word = lowerAscii(keys.substr(i, j - i + 1));
    bool known = false;
    for (const char* const* k = kKeyNames; *k; ++k) known = known || word == *k;
    if (!known) {
      std::string names;
      for (const char* const* k = kKeyNames; *k; ++k) names += std::string(names.empty() ? "" : " ") + *k;
      return fill(tr("unknown key name '{}' (allowed, in any case: {}, or a character)"), {oneLine(keys.substr(i, j - i + 1), 40), names});
    }
    i = j;
  }
  return "";
}

bool isProgramSource(const std::string& ext) { return ext == ".c" || isCxx(ext); }

// The options checked (one line naming the value: std::invalid_argument) and the tools found: the
// compiler for the program's language and labgrade's GLUT.
struct RunTools {
  std::string compiler;
  fs::path glutLib;
};
// Why a compile gave no program, one line: the limit, the compiler's first error (a header of the
// program's own named as not coming with it), or the sandbox that did not start (thrown).
static std::string compileFailure(const JailResult& c, const std::string& name, int limit) {
  if (c.timedOut) return name + ": compiling took more than " + std::to_string(limit) + " s (--compile-limit)";
  if ((c.output.find("bwrap:") != std::string::npos || c.output.find("lab-jail:") != std::string::npos) &&
      c.output.find("/work/src/") == std::string::npos)
    throw std::runtime_error("the sandbox did not start: " + oneLine(c.output.substr(0, c.output.find('\n'))) + sandboxHint(c.output));
  std::string message = oneLine(compileMessage(c.output, name));
  // A header of the student's own (#include "jitter.h"): only the one source comes to the sandbox.
  if (message.find(": error: ") != std::string::npos && message.find("No such file or directory") != std::string::npos)
    message += tr(" (labgrade run takes one source file: a header or data file of the program's own does not come with it)");
  return message;
}

static RunTools checkRunOptions(const RunOptions& o) {
  const fs::path program(o.program);
  const std::string ext = program.extension().string();
  if (!isProgramSource(ext))
    throw std::invalid_argument(fill(tr("program '{}' must be C or C++ source (.c, .cpp, .cc, .cxx)"), {oneLine(o.program)}));
  std::error_code ec;
  if (!fs::is_regular_file(program, ec)) throw std::invalid_argument(fill(tr("program '{}' is not a readable file"), {oneLine(o.program)}));
  if (fs::file_size(program, ec) > kMaxSourceBytes) throw std::invalid_argument("program '" + oneLine(o.program) + "' is larger than 4 MB");
  if ((o.width != 0 || o.height != 0) && (o.width < 1 || o.height < 1 || o.width > kRunMaxSide || o.height > kRunMaxSide))
    throw std::invalid_argument("size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 1x1..4096x4096");
  if (o.frames < 0 || o.frames > kRunMaxFrames)
    throw std::invalid_argument("frames " + std::to_string(o.frames) + " is outside 0..3600");
  if (o.wallSeconds < 1 || o.wallSeconds > kRunWallSeconds)
    throw std::invalid_argument("time limit " + std::to_string(o.wallSeconds) + " s is outside 1..20");
  if (o.compileSeconds < 1 || o.compileSeconds > kCompileMaxSeconds)
    throw std::invalid_argument("compile limit " + std::to_string(o.compileSeconds) + " s is outside 1..120");
  if (const std::string bad = checkKeys(o.keys); !bad.empty()) throw std::invalid_argument(bad);
  if (o.menu.size() > 20) throw std::invalid_argument(fill(tr("--menu given {} times (allowed: at most 20)"), {std::to_string(o.menu.size())}));
  for (const std::string& m : o.menu)
    if (m.empty() || m.size() > 200 || std::any_of(m.begin(), m.end(), [](char c) { return static_cast<unsigned char>(c) < 32; }))
      throw std::invalid_argument(fill(tr("invalid --menu '{}' (allowed: 1..200 characters, entries by label or place, '/' into a submenu)"),
                                       {oneLine(m, 60)}));
  if (findTool("bwrap").empty())
    throw std::invalid_argument(tr("bubblewrap (bwrap) is not installed: student programs run only in its sandbox (apt install bubblewrap)"));
  if (!fs::exists(fs::path(o.binDir) / "lab-jail", ec))
    throw std::runtime_error("lab-jail is missing beside labgrade in " + o.binDir + " (build first)");
  RunTools t;
  t.glutLib = fs::path(o.binDir) / ".." / "lib" / "liblabglut.a";
  if (!fs::exists(t.glutLib, ec)) throw std::runtime_error("labgrade's GLUT is missing: " + t.glutLib.string() + " (build first)");
  t.compiler = findTool(isCxx(ext) ? "g++" : "gcc");
  if (t.compiler.empty()) throw std::runtime_error(std::string("no ") + (isCxx(ext) ? "g++" : "gcc") + " to compile with");
  return t;

}

// GL errors ("COUNT 0xFIRST WHERE", labglut's report): GL refused those calls, so the picture may
// lack what they asked for. Said on success (a note, lab:gl_errors) and at the end of a failing
// row's reason (why).
static void glErrorNote(const std::string& report, const std::string& name, RunResult& res, std::map<std::string, std::string>& md) {
  long long count = 0;
  unsigned first = 0;
  char where[160] = "";
  if (std::sscanf(report.c_str(), "%lld %x %159[^\n]", &count, &first, where) >= 2 && count > 0) {
    static const std::map<unsigned, const char*> names = {
        {0x0500, "GL_INVALID_ENUM"}, {0x0501, "GL_INVALID_VALUE"}, {0x0502, "GL_INVALID_OPERATION"},
        {0x0503, "GL_STACK_OVERFLOW"}, {0x0504, "GL_STACK_UNDERFLOW"}, {0x0505, "GL_OUT_OF_MEMORY"},
        {0x0506, "GL_INVALID_FRAMEBUFFER_OPERATION"}};
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", first);
    const std::string error = names.count(first) ? names.at(first) : hex;
    // labglut's words for where the program was (its `phase`), in the reader's language.
    static const char* const phases[] = {LAB_TEXT("main"), LAB_TEXT("the display callback"), LAB_TEXT("the reshape callback"),
                                         LAB_TEXT("the keyboard callback"), LAB_TEXT("the special-key callback"),
                                         LAB_TEXT("a timer callback"), LAB_TEXT("the idle callback"), LAB_TEXT("the menu callback"),
                                         LAB_TEXT("the loop")};
    std::string at = where;
    for (const char* ph : phases)
      if (at == ph) at = tr(ph);
    const std::string said = fill(tr("{} raised {} (the first: {} in {}): GL refused those calls, so the picture may lack what they asked for"),
                                  {name, plural("{} GL error", "{} GL errors", count), error, at});
    res.notes.push_back(said);
    res.why += (res.why.empty() ? "" : "; ") + said;
    md["lab:gl_errors"] = std::to_string(count) + " (" + error + ")";
  }
}

RunResult runStudentProgram(const RunOptions& o) {
  const RunTools tools = checkRunOptions(o);
  const fs::path program(o.program);
  const std::string ext = program.extension().string();
  const std::string& compiler = tools.compiler;
  const fs::path& glutLib = tools.glutLib;
  RunResult res;
  const std::string source = readBytes(program);
  res.code = sourceCode(source);
  const std::string name = oneLine(program.filename().string(), 120);
  res.notes = notesIn(source, name, res.why);  // said whatever happens next: they may be why
  const std::string safe = std::string("program") + ext;  // the jail's name for it: no odd characters
  // Handed in as descriptors (nothing of the host is bound, so the jail's user needs no access
  // to the build tree). The course's Windows habits, accepted as they are: <windows.h> (nothing a
  // GL program needs from it), <gl/freeglut.h> and <gl/glut.h> (a case-insensitive file system),
  // `void main`.
  Jail build;
  build.dirs = {"/work", "/work/src", "/work/include", "/work/include/gl", "/work/lib"};
  build.files = {{intMain(source), "/work/src/" + safe},
                 {"/* labgrade: <windows.h> stands in empty */\n", "/work/include/windows.h"},
                 {"#include <GL/freeglut.h>\n", "/work/include/gl/freeglut.h"},
                 {"#include <GL/glut.h>\n", "/work/include/gl/glut.h"},
                 {readBytes(glutLib), "/work/lib/liblabglut.a"}};
  build.chdir = "/tmp";
  build.wallSeconds = o.compileSeconds;
  build.cpuSeconds = o.compileSeconds;
  // sh asks the compiler its version (on descriptor 4, for lab:compiler), runs it, then hands the
  // program back on descriptor 3.
  build.report = true;
  std::vector<std::string> cc = {"/usr/bin/sh", "-c", "\"$1\" -dumpfullversion >&4 && \"$@\" && exec cat /tmp/program >&3", "sh",
                                 compiler};
  if (isCxx(ext)) cc.push_back("-std=gnu++17");
  else cc.push_back("-std=gnu99");
  // gold links in half the time of ld.bfd (binutils has both)
  for (const char* a : {"-O0", "-pipe", "-fuse-ld=gold", "-fdiagnostics-plain-output", "-fmax-errors=5", "-I/work/include"})
    cc.push_back(a);
  // -lGL, as freeglut programs link: GLVND's libGL has every name the machine's GL has, the ARB and
  // EXT aliases older programs call (glActiveTextureARB, glFogCoordfEXT) among them; libOpenGL has
  // the core names only. Both dispatch to the current context, labglut's EGL one.
  cc.insert(cc.end(), {"/work/src/" + safe, "-o", "/tmp/program", "/work/lib/liblabglut.a", "-lEGL", "-lGL",
                       "-lGLU", "-lpng", "-lz", "-lm"});
  JailResult c = runJailed(build, cc, o.binDir);
  if (!c.started) throw std::runtime_error(c.startError);
  const std::string& binary = c.picture;
  if (c.timedOut || c.signal || c.exitCode != 0 || binary.empty()) {
    res.status = 2;
    res.output = c.output;
    res.message = compileFailure(c, name, o.compileSeconds);
    return res;
  }
  // "gcc 12.2.0": what the compiler we ran says of itself (issue 44: read from the program's
  // binary, the first "GCC: (" string was the program's own to forge).
  std::string compilerVersion = isCxx(ext) ? "g++" : "gcc";
  if (const std::string v = c.report.substr(0, c.report.find('\n'));
      !v.empty() && v.size() < 20 && v.find_first_not_of("0123456789.") == std::string::npos)
    compilerVersion += " " + v;

  Jail run;
  run.wallSeconds = o.wallSeconds;
  run.dirs = {"/work"};
  run.files = {{binary, "/work/program", "0755"}};
  run.report = true;
  const std::string nonce = makeNonce();
  run.secret = nonce;  // by descriptor: the jail's command line and environment are readable in it
  run.env = {{"LABGLUT_OUT", "fd:3"}, {"LABGLUT_REPORT", "fd:4"}, {"LABGLUT_NONCE", "fd:5"},
             {"LABGLUT_FRAMES", std::to_string(o.frames)}};
  if (o.width) run.env.emplace_back("LABGLUT_SIZE", std::to_string(o.width) + "x" + std::to_string(o.height));
  if (!o.keys.empty()) run.env.emplace_back("LABGLUT_KEYS", o.keys);
  if (!o.menu.empty()) run.env.emplace_back("LABGLUT_MENU", joined(o.menu, "\n"));
  for (const char* v : {"GALLIUM_DRIVER", "LP_NUM_THREADS"})  // the rasterizer the suite chose
    if (const char* s = std::getenv(v)) run.env.emplace_back(v, s);
  JailResult p = runJailed(run, {"/work/program"}, o.binDir);
  if (!p.started) throw std::runtime_error(p.startError);
  res.output = p.output;
  const Report rep = parseReport(p.report, nonce);
  if (p.picture.empty() || p.timedOut || p.signal || p.exitCode != 0 || p.outputOverflow || p.memoryLimit) {
    res.status = 3;
    res.message = oneLine(name + ": " + describeRunFailure(p, rep, run.wallSeconds));
    return res;
  }
  // The picture must be the one labglut wrote (its length and CRC in the report) and have
  // drawing behind it: a PNG the program wrote itself, or a picture of a glClear alone, is not
  // the student's drawing.
  {
    unsigned w = 0, h = 0;
    unsigned long long bytes = 0;
    unsigned long crc = 0;
    const bool proven = std::sscanf(rep.picture.c_str(), "%u %u %llu %lx", &w, &h, &bytes, &crc) == 4 &&
                        bytes == p.picture.size() &&
                        crc == crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(p.picture.data()), uInt(p.picture.size()));
    if (!proven || rep.drawn <= 0) {
      res.status = 3;
      // Not a forgery when nothing was drawn: a program may wait for a key or a menu choice.
      res.message = !proven ? fill(tr("{}: the program drew nothing: its picture did not come from GL ({})"),
                                   {name, tr("the picture handed back is not the one labgrade's GLUT wrote")})
                            : fill(tr("{}: the program drew nothing but the clear colour before its picture was taken (no fragment from "
                                      "the window's creation to the picture); a program that waits for a key or a menu choice draws "
                                      "with --keys or --menu"),
                                   {name});
      return res;
    }
  }
  const ReadResult rr = readImageBytes(p.picture, res.picture);
  if (!rr.ok) {
    res.status = 3;
    res.message = oneLine(fill(tr("{}: its picture could not be read: {}"), {name, rr.error}));
    return res;
  }
  if ((o.width && (res.picture.width != o.width || res.picture.height != o.height)) ||
      res.picture.width > kRunMaxSide || res.picture.height > kRunMaxSide) {
    res.status = 3;
    const std::string size = std::to_string(res.picture.width) + "x" + std::to_string(res.picture.height);
    res.message = o.width ? fill(tr("{}: its picture is {}, not the {} asked for"),
                                 {name, size, std::to_string(o.width) + "x" + std::to_string(o.height)})
                          : fill(tr("{}: its picture is {}, larger than 4096x4096"), {name, size});
    return res;
  }
  // The grader's facts, never the program's: no metadata of its own survives.
  auto& md = res.picture.metadata;
  md.clear();
  const std::string renderer = rep.renderer.empty() ? "unknown" : oneLine(rep.renderer, 120);
  res.flags = sourceFlags(source, res.picture.width, res.picture.height, p.picture.size(), o.exportOf);
  md["lab:program"] = name;
  md["lab:source_sha256"] = sha256Hex(source);
  md["lab:compiler"] = compilerVersion;
  md["lab:renderer"] = renderer;
  md["lab:backend"] = "labglut";
  md["lab:size"] = std::to_string(res.picture.width) + "x" + std::to_string(res.picture.height);
  md["lab:frames"] = std::to_string(o.frames);
  md["lab:drawn"] = std::to_string(rep.drawn);
  if (!o.keys.empty()) md["lab:keys"] = o.keys;
  if (!o.menu.empty()) md["lab:menu"] = joined(o.menu, "; ");
  if (!res.flags.empty()) {
    std::string f;
    for (const auto& x : res.flags) f += (f.empty() ? "" : "; ") + x;
    md["lab:flags"] = f;
  }
  glErrorNote(rep.glErrors, name, res, md);
  res.status = 0;
  res.message = name + ": " + md["lab:size"] + ", " + plural("{} frame", "{} frames", o.frames) + ", " + renderer;
  return res;
}

bool runForRow(const RunOptions& o, Image& picture, std::string& reason, std::vector<std::string>* flags,
               std::string* why, uint64_t* code) {
  // A submitted program is the file itself: a link could reach anywhere on the host, the
  // instructor's own solution outside the class folder included (issue 44), as screenshots' links
  // are refused.
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(o.program, ec))) {
    reason = tr("the program is a symbolic link (not graded: submit the file itself)");
    return false;
  }
  try {
    RunResult run = runStudentProgram(o);
    if (code) *code = run.code;
    if (run.status != 0) {
      reason = fill(run.status == 2 ? tr("does not compile: {}") : tr("no picture: {}"), {run.message});
      if (!run.why.empty()) reason += "; " + run.why;
      return false;
    }
    picture = std::move(run.picture);
    if (flags) flags->insert(flags->end(), run.flags.begin(), run.flags.end());
    if (why) *why = run.why;
    return true;
  } catch (const std::exception& e) {
    reason = oneLine(fill(tr("cannot run the program: {}"), {e.what()}));
    return false;
  }
}

int cmdRun(const RunOptions& o, const std::string& screenshot, bool quiet) {
  if (fs::path(screenshot).extension() != ".png")
    throw std::invalid_argument(fill(tr("--screenshot '{}' must end in .png"), {screenshot}));
  if (const std::string why = checkWritable(screenshot); !why.empty())
    throw std::invalid_argument(fill(tr("cannot write --screenshot '{}': {}"), {screenshot, why}));
  RunResult r = runStudentProgram(o);
  if (r.status != 0) {
    // Still one line: what went wrong, then the habit that may be why (a `glEnd;`).
    std::cerr << "labgrade: " << r.message << (r.why.empty() ? "" : "; " + r.why) << "\n";
    return r.status;
  }
  if (const std::string e = writePng(screenshot, r.picture); !e.empty()) throw std::runtime_error(e);
  if (!quiet) {
    std::cerr << "labgrade: " << r.message << " -> " << screenshot << "\n";
    for (const auto& f : r.flags) std::cerr << "labgrade: flagged " << f << "\n";
    for (const auto& n : r.notes) std::cerr << "labgrade: note: " << n << "\n";
  }
  return 0;
}

}  // namespace lab::grade
