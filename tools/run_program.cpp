// labgrade run (run_program.hpp). Two sandboxed steps, each a bubblewrap jail with nothing of the
// machine but /usr read-only, a private /tmp of 256 MB, no network (a new network namespace, whose
// loopback is its own: 127.0.0.1 there reaches nothing of the machine's), new pid / ipc / uts
// namespaces, no environment but ours, and limits set by lab-jail (CPU seconds, address space,
// file size, processes, open files, no core files), which as root first drops to nobody, so that
// the process limit counts.
//   1. compile: the source (its `void main` made `int main`, lines unchanged) and stand-ins for
//      <windows.h> and <gl/freeglut.h> in a work folder that is the jail's only writable place;
//   2. run: the work folder read-only, nothing writable but /tmp; the picture comes back through
//      a pipe on descriptor 3 (LABGLUT_OUT=fd:3), stdout and stderr through another pipe,
//      closed after 1 MB (the program's next write kills it with SIGPIPE).
#include "tools/run_program.hpp"

#include "tools/grade.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace lab::grade {

// ---- SHA-256 (FIPS 180-4), for the picture's record of which source drew it -------------------
std::string sha256Hex(const std::string& bytes) {
  static const uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
      0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
      0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
      0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
      0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
      0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string m = bytes;
  const uint64_t bits = uint64_t(bytes.size()) * 8;
  m.push_back(char(0x80));
  while (m.size() % 64 != 56) m.push_back(0);
  for (int i = 7; i >= 0; --i) m.push_back(char((bits >> (8 * i)) & 0xff));
  auto rotr = [](uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (size_t off = 0; off < m.size(); off += 64) {
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(uint8_t(m[off + 4 * i])) << 24 | uint32_t(uint8_t(m[off + 4 * i + 1])) << 16 |
             uint32_t(uint8_t(m[off + 4 * i + 2])) << 8 | uint32_t(uint8_t(m[off + 4 * i + 3]));
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      const uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      const uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  char out[65];
  for (int i = 0; i < 8; ++i) std::snprintf(out + 8 * i, 9, "%08x", h[i]);
  return std::string(out, 64);
}

namespace {

std::string signalName(int s) {
  switch (s) {
    case SIGSEGV: return "SIGSEGV (segmentation fault)";
    case SIGBUS: return "SIGBUS (bus error)";
    case SIGFPE: return "SIGFPE (arithmetic error)";
    case SIGABRT: return "SIGABRT (aborted)";
    case SIGILL: return "SIGILL (illegal instruction)";
    case SIGKILL: return "SIGKILL";
    case SIGXCPU: return "SIGXCPU";
    case SIGXFSZ: return "SIGXFSZ";
    case SIGPIPE: return "SIGPIPE";
    default: return "signal " + std::to_string(s);
  }
}

// Where a program lives: the real file, so that no /etc/alternatives link is needed in the jail.
std::string findTool(const std::string& name) {
  for (const char* dir : {"/usr/bin", "/bin", "/usr/local/bin"}) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / name;
    if (fs::exists(p, ec)) return fs::canonical(p, ec).string();
  }
  return "";
}

struct Jail {
  std::vector<std::string> mounts;  // bwrap arguments: --ro-bind SRC DST, --bind SRC DST, ...
  std::vector<std::pair<std::string, std::string>> env;
  std::string chdir = "/tmp";
  int wallSeconds = kRunWallSeconds;
  int cpuSeconds = kRunCpuSeconds;
  bool picture = false;  // descriptor 3: a pipe the picture comes back through
};

struct JailResult {
  bool started = false;
  std::string startError;
  int exitCode = -1, signal = 0;
  bool timedOut = false, outputOverflow = false;
  std::string output, picture;
};

// Processes the limit must leave room for: nobody's when we drop to it, else the user's own.
int processesOf(uid_t uid) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    struct stat st;
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") == std::string::npos && stat(e.path().c_str(), &st) == 0 && st.st_uid == uid) ++n;
  }
  return n;
}

JailResult runJailed(const Jail& j, const std::vector<std::string>& command, const std::string& binDir) {
  JailResult r;
  // lab-jail (tools/lab_jail.c) sets the limits and drops root to nobody, then execs bwrap.
  const std::string jail = (fs::path(binDir) / "lab-jail").string(), bwrap = findTool("bwrap");
  const int procs = processesOf(geteuid() == 0 ? 65534 : geteuid()) + kRunProcesses;
  std::vector<std::string> argv = {
      jail, std::to_string(j.cpuSeconds), std::to_string(kRunMemoryBytes), std::to_string(kRunFileBytes),
      std::to_string(procs), "--",
      bwrap, "--unshare-all", "--die-with-parent", "--new-session", "--clearenv",
      "--ro-bind", "/usr", "/usr", "--symlink", "usr/lib", "/lib", "--symlink", "usr/lib64", "/lib64",
      "--symlink", "usr/bin", "/bin", "--ro-bind", "/etc/ld.so.cache", "/etc/ld.so.cache",
      "--proc", "/proc", "--dev", "/dev", "--size", std::to_string(256 << 20), "--tmpfs", "/tmp"};
  for (const auto& m : j.mounts) argv.push_back(m);
  for (const auto& [k, v] : j.env) argv.insert(argv.end(), {"--setenv", k, v});
  argv.insert(argv.end(), {"--setenv", "PATH", "/usr/bin", "--setenv", "LC_ALL", "C", "--setenv", "HOME", "/tmp",
                           "--chdir", j.chdir, "--"});
  argv.insert(argv.end(), command.begin(), command.end());

  int out[2], pic[2] = {-1, -1};
  if (pipe2(out, O_CLOEXEC) != 0 || (j.picture && pipe2(pic, O_CLOEXEC) != 0)) {
    r.startError = "cannot create a pipe";
    return r;
  }
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, out[1], 2);
  if (j.picture) posix_spawn_file_actions_adddup2(&fa, pic[1], 3);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);  // a grader thread may block signals: the jail must not inherit that
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0].c_str(), &fa, &attr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  close(out[1]);
  if (j.picture) close(pic[1]);
  if (spawned != 0) {
    close(out[0]);
    if (j.picture) close(pic[0]);
    r.startError = "cannot start " + argv[0] + ": " + std::strerror(spawned);
    return r;
  }
  r.started = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(j.wallSeconds);
  int outFd = out[0], picFd = j.picture ? pic[0] : -1;
  bool exited = false;
  int status = 0;
  char buf[65536];
  while (true) {
    if (!exited && waitpid(pid, &status, WNOHANG) == pid) exited = true;
    if (exited && outFd < 0 && picFd < 0) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      if (!exited) {
        r.timedOut = true;
        kill(pid, SIGKILL);  // bwrap's jail dies with it (--die-with-parent, its pid namespace)
        waitpid(pid, &status, 0);
        exited = true;
      }
      break;
    }
    pollfd p[2];
    int n = 0;
    if (outFd >= 0) p[n++] = {outFd, POLLIN, 0};
    if (picFd >= 0) p[n++] = {picFd, POLLIN, 0};
    if (n == 0) {  // both pipes closed: wait for the exit
      usleep(5000);
      continue;
    }
    if (poll(p, nfds_t(n), int(std::min<long long>(left, 50))) <= 0) continue;
    for (int i = 0; i < n; ++i) {
      if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = read(p[i].fd, buf, sizeof buf);
      const bool isOut = p[i].fd == outFd;
      if (got <= 0) {
        close(p[i].fd);
        (isOut ? outFd : picFd) = -1;
        continue;
      }
      std::string& into = isOut ? r.output : r.picture;
      into.append(buf, size_t(got));
      const size_t cap = isOut ? size_t(kRunOutputBytes) : size_t(kRunFileBytes);
      if (into.size() > cap) {
        if (isOut) r.outputOverflow = true;
        into.resize(cap);
        close(p[i].fd);  // the writer's next write: SIGPIPE
        (isOut ? outFd : picFd) = -1;
      }
    }
  }
  if (outFd >= 0) close(outFd);
  if (picFd >= 0) close(picFd);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  // bwrap's pid 1 exits 128 + N when the program was killed by signal N.
  if (r.exitCode > 128 && r.exitCode < 128 + 65) {
    r.signal = r.exitCode - 128;
    r.exitCode = -1;
  }
  return r;
}

// A private work folder, removed however the run ends.
struct WorkDir {
  fs::path path;
  WorkDir() {
    std::string t = (fs::temp_directory_path() / "labgrade-run-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a work folder in " + fs::temp_directory_path().string());
    path = t;
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The last line labglut wrote that starts with `prefix` ("labglut: " and then it), without them.
std::string labglutLine(const std::string& output, const std::string& prefix = "") {
  std::istringstream in(output);
  std::string line, last;
  const std::string head = "labglut: " + prefix;
  while (std::getline(in, line))
    if (line.rfind(head, 0) == 0 && (!prefix.empty() || line.rfind("labglut: renderer ", 0) != 0))
      last = line.substr(head.size());
  return last;
}

// A compiler's first error as one line: "NAME:LINE: error: MESSAGE", the jail's paths taken out.
std::string compileMessage(const std::string& output, const std::string& name) {
  std::istringstream in(output);
  std::string line;
  static const std::regex err(R"(^/work/src/[^:]*:(\d+):(\d+:)? (fatal error|error): (.*)$)");
  static const std::regex undefinedRef(R"(undefined reference to `([^']*)')");
  std::smatch m;
  std::string first;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, err)) return name + ":" + m[1].str() + ": error: " + m[4].str();
    if (std::regex_search(line, m, undefinedRef))
      return name + ": undefined reference to " + m[1].str() +
             " (not a GL, GLU or freeglut function that labgrade's GLUT provides)";
    if (first.empty() && !line.empty()) first = line;
  }
  return name + ": does not compile: " + (first.empty() ? "the compiler said nothing" : first);
}

// The program's own last line of output (not labglut's), shortened, control characters shown.
std::string lastLine(const std::string& output) {
  std::istringstream in(output);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("labglut: ", 0) != 0 && line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > 160) last = last.substr(0, 160) + "...";
  std::string shown;
  for (unsigned char ch : last) {
    if (ch < 32 || ch == 127) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", ch);
      shown += b;
    } else {
      shown += char(ch);
    }
  }
  return shown;
}

std::string describeRunFailure(const JailResult& r, int wallSeconds) {
  const std::string last = lastLine(r.output), said = labglutLine(r.output);
  const std::string printed = last.empty() ? "" : " (its last line: " + last + ")";
  if (r.timedOut)
    return "no picture after " + std::to_string(wallSeconds) + " s: stopped (a callback that never returns to the loop?)";
  if (r.outputOverflow) return "printed more than 1 MB to stdout / stderr: stopped";
  if (r.signal == SIGXCPU) return "used more than " + std::to_string(kRunCpuSeconds) + " s of CPU time: stopped";
  if (r.signal == SIGXFSZ) return "wrote a file larger than 64 MB: stopped";
  if (r.signal) return "crashed: " + signalName(r.signal) + printed;
  if (!said.empty()) return said + printed;
  return "exited with status " + std::to_string(r.exitCode) + " before its picture was taken" + printed;
}

bool isCxx(const std::string& ext) { return ext == ".cpp" || ext == ".cc" || ext == ".cxx"; }

}  // namespace

CompareResult compareProgramPicture(const Image& ref, const Image& picture, CompareOptions opt) {
  const auto labels = ref.metadata.find("lab:labels");
  if (labels != ref.metadata.end()) {
    const std::string err = parseBoxes(labels->second, opt.ignore);
    if (!err.empty()) {
      CompareResult bad;
      bad.verdict = CompareResult::Verdict::Fail;
      bad.reason = "the reference's lab:labels cannot be read: " + err;
      return bad;
    }
  }
  return compareImages(ref, picture, opt);
}

std::string programReason(const CompareResult& r) {
  return (r.verdict == CompareResult::Verdict::Warn ? "warn: " : "") + r.reason + " [the program's picture]";
}

bool isProgramSource(const std::string& ext) { return ext == ".c" || isCxx(ext); }

RunResult runStudentProgram(const RunOptions& o) {
  const fs::path program(o.program);
  const std::string ext = program.extension().string();
  if (!isProgramSource(ext))
    throw std::invalid_argument("program '" + o.program + "' must be C or C++ source (.c, .cpp, .cc, .cxx)");
  std::error_code ec;
  if (!fs::is_regular_file(program, ec)) throw std::invalid_argument("program '" + o.program + "' is not a readable file");
  if (fs::file_size(program, ec) > (4u << 20)) throw std::invalid_argument("program '" + o.program + "' is larger than 4 MB");
  if ((o.width != 0 || o.height != 0) && (o.width < 1 || o.height < 1 || o.width > kRunMaxSide || o.height > kRunMaxSide))
    throw std::invalid_argument("size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 1x1..4096x4096");
  if (o.frames < 0 || o.frames > kRunMaxFrames)
    throw std::invalid_argument("frames " + std::to_string(o.frames) + " is outside 0..3600");
  if (o.wallSeconds < 1 || o.wallSeconds > kRunWallSeconds)
    throw std::invalid_argument("time limit " + std::to_string(o.wallSeconds) + " s is outside 1..20");
  if (findTool("bwrap").empty())
    throw std::invalid_argument("bubblewrap (bwrap) is not installed: student programs run only in its sandbox (apt install bubblewrap)");
  if (!fs::exists(fs::path(o.binDir) / "lab-jail", ec))
    throw std::runtime_error("lab-jail is missing beside labgrade in " + o.binDir + " (build first)");
  const fs::path glutLib = fs::path(o.binDir) / ".." / "lib" / "liblabglut.a";
  if (!fs::exists(glutLib, ec)) throw std::runtime_error("labgrade's GLUT is missing: " + glutLib.string() + " (build first)");
  const std::string compiler = findTool(isCxx(ext) ? "g++" : "gcc");
  if (compiler.empty()) throw std::runtime_error(std::string("no ") + (isCxx(ext) ? "g++" : "gcc") + " to compile with");

  RunResult res;
  const std::string source = readBytes(program);
  const std::string name = program.filename().string();
  const std::string safe = std::string("program") + ext;  // the jail's name for it: no odd characters
  WorkDir work;
  fs::create_directories(work.path / "src");
  fs::create_directories(work.path / "include" / "gl");
  // The course's Windows habits, accepted as they are: <windows.h> (nothing a GL program needs
  // from it), <gl/freeglut.h> and <gl/glut.h> (a case-insensitive file system), `void main`.
  writeText(work.path / "include" / "windows.h", "/* labgrade: <windows.h> stands in empty */\n");
  writeText(work.path / "include" / "gl" / "freeglut.h", "#include <GL/freeglut.h>\n");
  writeText(work.path / "include" / "gl" / "glut.h", "#include <GL/glut.h>\n");
  static const std::regex voidMain(R"(\bvoid(\s+main\s*\())");
  writeText(work.path / "src" / safe, std::regex_replace(source, voidMain, "int$1"));
  if (geteuid() == 0) {  // the jail runs as nobody: its work folder must be nobody's
    for (const auto& e : fs::recursive_directory_iterator(work.path)) chown(e.path().c_str(), 65534, 65534);
    chown(work.path.c_str(), 65534, 65534);
  }
  // The library is read through its own mount: the build folder stays out of the jail.
  const std::string lib = fs::canonical(glutLib).string();

  Jail build;
  build.mounts = {"--bind", work.path.string(), "/work", "--ro-bind", lib, "/labglut/liblabglut.a"};
  build.chdir = "/work";
  build.wallSeconds = kCompileWallSeconds;
  build.cpuSeconds = kCompileWallSeconds;
  std::vector<std::string> cc = {compiler};
  if (isCxx(ext)) cc.push_back("-std=gnu++17");
  else cc.push_back("-std=gnu99");
  // gold links in half the time of ld.bfd (binutils has both)
  for (const char* a : {"-O0", "-pipe", "-fuse-ld=gold", "-fdiagnostics-plain-output", "-fmax-errors=5", "-I/work/include"})
    cc.push_back(a);
  cc.insert(cc.end(), {"/work/src/" + safe, "-o", "/work/program", "/labglut/liblabglut.a", "-lEGL", "-lOpenGL",
                       "-lGLU", "-lpng", "-lm"});
  JailResult c = runJailed(build, cc, o.binDir);
  if (!c.started) throw std::runtime_error(c.startError);
  // "gcc 12.2.0": the version the compiler wrote into the program's .comment section
  // ("GCC: (Debian 12.2.0-14) 12.2.0"), read back, not asked of another process.
  std::string compilerVersion = isCxx(ext) ? "g++" : "gcc";
  {
    const std::string binary = readBytes(work.path / "program");
    const size_t at = binary.find("GCC: (");
    if (at != std::string::npos) {
      const std::string comment = binary.substr(at, std::min<size_t>(120, binary.find('\0', at) - at));
      compilerVersion += " " + comment.substr(comment.rfind(' ') + 1);
    }
  }
  if (c.timedOut || c.signal || c.exitCode != 0 || !fs::exists(work.path / "program", ec)) {
    res.status = 2;
    res.output = c.output;
    if (c.timedOut) res.message = name + ": compiling took more than " + std::to_string(kCompileWallSeconds) + " s";
    else if (c.output.find("bwrap:") != std::string::npos && c.output.find("/work/src/") == std::string::npos)
      throw std::runtime_error("the sandbox did not start: " + c.output.substr(0, c.output.find('\n')));
    else res.message = compileMessage(c.output, name);
    return res;
  }

  Jail run;
  run.wallSeconds = o.wallSeconds;
  run.mounts = {"--ro-bind", work.path.string(), "/work"};
  run.picture = true;
  run.env = {{"LABGLUT_OUT", "fd:3"}, {"LABGLUT_FRAMES", std::to_string(o.frames)}};
  if (o.width) run.env.emplace_back("LABGLUT_SIZE", std::to_string(o.width) + "x" + std::to_string(o.height));
  if (!o.keys.empty()) run.env.emplace_back("LABGLUT_KEYS", o.keys);
  for (const char* v : {"GALLIUM_DRIVER", "LP_NUM_THREADS"})  // the rasterizer the suite chose
    if (const char* s = std::getenv(v)) run.env.emplace_back(v, s);
  JailResult p = runJailed(run, {"/work/program"}, o.binDir);
  if (!p.started) throw std::runtime_error(p.startError);
  res.output = p.output;
  if (p.picture.empty() || p.timedOut || p.signal || p.exitCode != 0) {
    res.status = 3;
    res.message = name + ": " + describeRunFailure(p, run.wallSeconds);
    return res;
  }
  const ReadResult rr = readImageBytes(p.picture, res.picture);
  if (!rr.ok) {
    res.status = 3;
    res.message = name + ": its picture could not be read: " + rr.error;
    return res;
  }
  std::string said = labglutLine(p.output, "renderer ");
  if (said.empty()) said = "unknown";
  auto& md = res.picture.metadata;
  md["lab:program"] = name;
  md["lab:source_sha256"] = sha256Hex(source);
  md["lab:compiler"] = compilerVersion;
  md["lab:renderer"] = said;
  md["lab:backend"] = "labglut";
  md["lab:size"] = std::to_string(res.picture.width) + "x" + std::to_string(res.picture.height);
  md["lab:frames"] = std::to_string(o.frames);
  if (!o.keys.empty()) md["lab:keys"] = o.keys;
  res.status = 0;
  res.message = name + ": " + md["lab:size"] + ", " + std::to_string(o.frames) + " frames, " + said;
  return res;
}

bool runForRow(const RunOptions& o, Image& picture, std::string& reason) {
  try {
    RunResult run = runStudentProgram(o);
    if (run.status != 0) {
      reason = (run.status == 2 ? "does not compile: " : "no picture: ") + run.message;
      return false;
    }
    picture = std::move(run.picture);
    return true;
  } catch (const std::exception& e) {
    reason = std::string("cannot run the program: ") + e.what();
    return false;
  }
}

int cmdRun(const RunOptions& o, const std::string& screenshot, bool quiet) {
  if (fs::path(screenshot).extension() != ".png")
    throw std::invalid_argument("--screenshot '" + screenshot + "' must end in .png");
  if (const std::string why = checkWritable(screenshot); !why.empty())
    throw std::invalid_argument("cannot write --screenshot '" + screenshot + "': " + why);
  RunResult r = runStudentProgram(o);
  if (r.status != 0) {
    std::cerr << "labgrade: " << r.message << "\n";
    return r.status;
  }
  if (const std::string e = writePng(screenshot, r.picture); !e.empty()) throw std::runtime_error(e);
  if (!quiet) std::cerr << "labgrade: " << r.message << " -> " << screenshot << "\n";
  return 0;
}

}  // namespace lab::grade
