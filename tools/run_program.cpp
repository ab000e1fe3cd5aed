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
#include "tools/run_program.hpp"

#include "tools/grade.hpp"
#include "tools/roster.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <zlib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <atomic>
#include <mutex>
#include <random>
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

// A file handed into the jail: its bytes in a memory file that bubblewrap copies to `dest`.
struct JailFile {
  std::string bytes, dest, perms = "0644";
};

struct Jail {
  std::vector<JailFile> files;
  std::vector<std::string> dirs;  // made in the jail's root before the files
  std::vector<std::pair<std::string, std::string>> env;
  std::string chdir = "/tmp";
  int wallSeconds = kRunWallSeconds;
  int cpuSeconds = kRunCpuSeconds;
  bool report = false;  // descriptor 4: labglut's report
};

struct JailResult {
  bool started = false;
  std::string startError;
  int exitCode = -1, signal = 0;
  bool timedOut = false, outputOverflow = false, memoryLimit = false;
  std::string output, picture, report;  // picture: descriptor 3 (the picture, or the compiled program)
};

// A user of its own for each jail (as root): RLIMIT_NPROC counts a user's processes, so that one
// student's fork bomb cannot use up another's. Drawn from a range no account uses, different for
// each jail of this process and, by the pid, likely so across processes; the limit still leaves
// room for whatever that user already runs.
uid_t jailUid() {
  static std::atomic<unsigned> next{0};
  const unsigned n = next++;
  return uid_t(100000000u + (unsigned(getpid()) * 4099u + n) % 1000000000u);  // below 2^31: bwrap maps no larger uid
}

// Processes the limit must leave room for: the jail user's, else the user's own.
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

bool writeFile(const fs::path& p, const std::string& text) {
  const int fd = open(p.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = write(fd, text.data(), text.size()) == ssize_t(text.size());
  return close(fd) == 0 && ok;
}

// The jail's control groups: one memory limit and one process limit for everything it starts
// (cgroup v2, or the v1 memory and pids hierarchies), made by root only; removed, with anything
// still in them killed, when the run is over. Where none can be made, the rlimits alone hold.
struct JailGroups {
  std::vector<fs::path> dirs;
  std::string procs;  // lab-jail's argument: "-" or the cgroup.procs files joined by ':'
  fs::path memoryDir;  // where the memory limit's events are counted
  bool v2 = false;

  JailGroups() {
    procs = "-";
    if (geteuid() != 0) return;
    static std::once_flag swept;
    std::call_once(swept, removeStale);
    static std::atomic<unsigned> serial{0};
    const std::string name = "labgrade-jail-" + std::to_string(getpid()) + "-" + std::to_string(serial++);
    std::error_code ec;
    const fs::path root("/sys/fs/cgroup");
    if (fs::exists(root / "cgroup.controllers", ec)) {  // cgroup v2: /sys/fs/cgroup/labgrade/<jail>
      const fs::path parent = root / "labgrade";
      fs::create_directory(parent, ec);
      writeFile(root / "cgroup.subtree_control", "+memory +pids");
      writeFile(parent / "cgroup.subtree_control", "+memory +pids");
      const fs::path d = parent / name;
      if (!fs::create_directory(d, ec)) return;
      dirs.push_back(d);
      if (!writeFile(d / "memory.max", std::to_string(kRunMemoryBytes)) || !writeFile(d / "memory.swap.max", "0") ||
          !writeFile(d / "pids.max", std::to_string(kRunProcesses))) {
        // memory.swap.max is absent without swap accounting: the other two are enough
        if (!fs::exists(d / "memory.max", ec) || !writeFile(d / "pids.max", std::to_string(kRunProcesses))) { clear(); return; }
      }
      v2 = true;
      memoryDir = d;
      procs = (d / "cgroup.procs").string();
      return;
    }
    const fs::path mem = root / "memory", pids = root / "pids";  // cgroup v1
    if (!fs::exists(mem / "cgroup.procs", ec) || !fs::exists(pids / "cgroup.procs", ec)) return;
    if (!fs::create_directory(mem / name, ec)) return;
    dirs.push_back(mem / name);
    if (!fs::create_directory(pids / name, ec)) { clear(); return; }
    dirs.push_back(pids / name);
    if (!writeFile(mem / name / "memory.limit_in_bytes", std::to_string(kRunMemoryBytes)) ||
        !writeFile(pids / name / "pids.max", std::to_string(kRunProcesses))) {
      clear();
      return;
    }
    if (fs::exists(mem / name / "memory.memsw.limit_in_bytes", ec))  // no swapping past the limit either
      writeFile(mem / name / "memory.memsw.limit_in_bytes", std::to_string(kRunMemoryBytes));
    memoryDir = mem / name;
    procs = (mem / name / "cgroup.procs").string() + ":" + (pids / name / "cgroup.procs").string();
  }
  ~JailGroups() { clear(); }
  // Groups a labgrade that was killed could not remove: "labgrade-jail-PID-N" of a PID that is
  // gone, removed when empty (rmdir refuses a group with a process in it).
  static void removeStale() {
    std::error_code ec;
    for (const char* dir : {"/sys/fs/cgroup/labgrade", "/sys/fs/cgroup/memory", "/sys/fs/cgroup/pids"})
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("labgrade-jail-", 0) != 0) continue;
        const long pid = std::atol(n.c_str() + 14);
        if (pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH) rmdir(e.path().c_str());
      }
  }
  // Whether the memory limit stopped something in the jail.
  bool hitMemoryLimit() const {
    if (memoryDir.empty()) return false;
    if (v2) {
      const std::string ev = readBytes(memoryDir / "memory.events");
      const size_t at = ev.find("oom_kill ");
      return at != std::string::npos && std::atol(ev.c_str() + at + 9) > 0;
    }
    const std::string oom = readBytes(memoryDir / "memory.oom_control");
    const size_t at = oom.find("oom_kill ");
    return at != std::string::npos && std::atol(oom.c_str() + at + 9) > 0;
  }
  void clear() {
    for (int round = 0; round < 50 && !dirs.empty(); ++round) {
      bool busy = false;
      for (const fs::path& d : dirs) {
        std::istringstream in(readBytes(d / "cgroup.procs"));
        for (long pid; in >> pid;) {
          busy = true;
          kill(pid_t(pid), SIGKILL);
        }
      }
      if (!busy) break;
      usleep(10000);
    }
    for (const fs::path& d : dirs) rmdir(d.c_str());
    dirs.clear();
    procs = "-";
  }
};

// The descriptor moved to 100 or above (close-on-exec): the child's descriptors 0..20 are
// dup2's targets, and a source among them could be overwritten before it is copied.
int highFd(int fd) {
  if (fd < 0 || fd >= 100) return fd;
  const int high = fcntl(fd, F_DUPFD_CLOEXEC, 100);
  close(fd);
  return high;
}

// A memory file holding `bytes`, read from its start.
int memoryFile(const std::string& bytes) {
  const int fd = highFd(memfd_create("labgrade-jail-file", MFD_CLOEXEC));
  if (fd < 0) return -1;
  size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t w = write(fd, bytes.data() + off, bytes.size() - off);
    if (w <= 0) { close(fd); return -1; }
    off += size_t(w);
  }
  lseek(fd, 0, SEEK_SET);
  return fd;
}

JailResult runJailed(const Jail& j, const std::vector<std::string>& command, const std::string& binDir) {
  JailResult r;
  // lab-jail (tools/lab_jail.c) joins the groups, sets the limits and becomes the jail's user,
  // then execs bwrap with its seccomp filter.
  const std::string jail = (fs::path(binDir) / "lab-jail").string(), bwrap = findTool("bwrap");
  const bool root = geteuid() == 0;
  const uid_t uid = root ? jailUid() : geteuid();
  const int procs = processesOf(uid) + kRunProcesses;
  JailGroups groups;
  std::vector<std::string> argv = {
      jail, std::to_string(j.cpuSeconds), std::to_string(kRunMemoryBytes), std::to_string(kRunFileBytes),
      std::to_string(procs), root ? std::to_string(uid) : "-", groups.procs, "--",
      bwrap, "--unshare-all", "--unshare-user", "--disable-userns", "--die-with-parent", "--new-session", "--clearenv",
      "--ro-bind", "/usr", "/usr", "--tmpfs", "/usr/local", "--symlink", "usr/lib", "/lib", "--symlink", "usr/lib64", "/lib64",
      "--symlink", "usr/bin", "/bin", "--ro-bind", "/etc/ld.so.cache", "/etc/ld.so.cache",
      "--proc", "/proc", "--dev", "/dev", "--size", std::to_string(64 << 20), "--tmpfs", "/dev/shm", "--remount-ro", "/dev",
      "--size", std::to_string(256 << 20), "--tmpfs", "/tmp"};
  // The files: descriptors 10, 11, ... in the child, each copied by bwrap and closed.
  std::vector<int> fileFds;
  for (const std::string& d : j.dirs) argv.insert(argv.end(), {"--dir", d});
  for (size_t i = 0; i < j.files.size(); ++i) {
    const int fd = memoryFile(j.files[i].bytes);
    if (fd < 0) {
      for (int f : fileFds) close(f);
      r.startError = "cannot hand a file to the sandbox";
      return r;
    }
    fileFds.push_back(fd);
    argv.insert(argv.end(), {"--perms", j.files[i].perms, "--file", std::to_string(10 + i), j.files[i].dest});
  }
  argv.insert(argv.end(), {"--remount-ro", "/"});
  for (const auto& [k, v] : j.env) argv.insert(argv.end(), {"--setenv", k, v});
  argv.insert(argv.end(), {"--setenv", "PATH", "/usr/bin", "--setenv", "LC_ALL", "C", "--setenv", "HOME", "/tmp",
                           "--setenv", "TMPDIR", "/tmp", "--chdir", j.chdir, "--"});
  argv.insert(argv.end(), command.begin(), command.end());

  int out[2], pic[2] = {-1, -1}, rep[2] = {-1, -1};
  auto closeAll = [&] {
    for (int f : fileFds) close(f);
    for (int f : {out[0], out[1], pic[0], pic[1], rep[0], rep[1]})
      if (f >= 0) close(f);
  };
  out[0] = out[1] = -1;
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(pic, O_CLOEXEC) != 0 || (j.report && pipe2(rep, O_CLOEXEC) != 0)) {
    closeAll();
    r.startError = "cannot create a pipe";
    return r;
  }
  for (int* f : {&out[0], &out[1], &pic[0], &pic[1], &rep[0], &rep[1]}) *f = highFd(*f);
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, out[1], 2);
  posix_spawn_file_actions_adddup2(&fa, pic[1], 3);
  if (j.report) posix_spawn_file_actions_adddup2(&fa, rep[1], 4);
  for (size_t i = 0; i < fileFds.size(); ++i) posix_spawn_file_actions_adddup2(&fa, fileFds[i], int(10 + i));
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
  for (int* w : {&out[1], &pic[1], &rep[1]})
    if (*w >= 0) { close(*w); *w = -1; }
  for (int f : fileFds) close(f);
  fileFds.clear();
  if (spawned != 0) {
    closeAll();
    r.startError = "cannot start " + argv[0] + ": " + std::strerror(spawned);
    return r;
  }
  r.started = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(j.wallSeconds);
  int fds[3] = {out[0], pic[0], rep[0]};
  std::string* into[3] = {&r.output, &r.picture, &r.report};
  const size_t caps[3] = {size_t(kRunOutputBytes), size_t(kRunFileBytes), 64 * 1024};
  out[0] = pic[0] = rep[0] = -1;
  bool exited = false;
  int status = 0;
  std::vector<char> buf(65536);
  auto stop = [&] {
    if (!exited) {
      kill(pid, SIGKILL);  // bwrap's jail dies with it (--die-with-parent, its pid namespace)
      waitpid(pid, &status, 0);
      exited = true;
    }
  };
  while (true) {
    if (!exited && waitpid(pid, &status, WNOHANG) == pid) exited = true;
    if (exited && fds[0] < 0 && fds[1] < 0 && fds[2] < 0) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      if (!exited) r.timedOut = true;
      stop();
      break;
    }
    pollfd p[3];
    int which[3], n = 0;
    for (int k = 0; k < 3; ++k)
      if (fds[k] >= 0) { which[n] = k; p[n++] = {fds[k], POLLIN, 0}; }
    if (n == 0) {  // every pipe closed: wait for the exit
      usleep(5000);
      continue;
    }
    if (poll(p, nfds_t(n), int(std::min<long long>(left, 50))) <= 0) continue;
    for (int i = 0; i < n; ++i) {
      if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const int k = which[i];
      const ssize_t got = read(fds[k], buf.data(), buf.size());
      if (got <= 0) {
        close(fds[k]);
        fds[k] = -1;
        continue;
      }
      into[k]->append(buf.data(), size_t(got));
      if (into[k]->size() > caps[k]) {
        into[k]->resize(caps[k]);
        close(fds[k]);
        fds[k] = -1;
        if (k == 0) {  // a flood of output: stopped now, whatever the program does with SIGPIPE
          r.outputOverflow = true;
          stop();
        }
      }
    }
  }
  for (int f : fds)
    if (f >= 0) close(f);
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  // bwrap's pid 1 exits 128 + N when the program was killed by signal N.
  if (r.exitCode > 128 && r.exitCode < 128 + 65) {
    r.signal = r.exitCode - 128;
    r.exitCode = -1;
  }
  r.memoryLimit = groups.hitMemoryLimit();
  return r;
}

// labglut's report: the lines marked with this run's nonce, each "NONCE KIND TEXT". Lines
// without the nonce (a program that writes to descriptor 4 itself) are not labglut's.
struct Report {
  std::string renderer, fault, picture;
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

// A compiler's first error as one line: "NAME:LINE: error: MESSAGE", the jail's paths taken out.
// Read by hand, in one pass (a 40 KB line is no regular expression's recursion).
std::string compileMessage(const std::string& output, const std::string& name) {
  std::istringstream in(output);
  std::string first;
  static const std::string prefix = "/work/src/", undefinedRef = "undefined reference to `";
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
      const size_t from = u + undefinedRef.size(), to = line.find('\'', from);
      return name + ": undefined reference to " + line.substr(from, to == std::string::npos ? std::string::npos : to - from) +
             " (not a GL, GLU or freeglut function that labgrade's GLUT provides)";
    }
    if (first.empty() && !line.empty()) first = line;
  }
  return name + ": does not compile: " + (first.empty() ? "the compiler said nothing" : first);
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
  const std::string printed = last.empty() ? "" : " (its last line: " + last + ")";
  if (r.timedOut)
    return "no picture after " + std::to_string(wallSeconds) + " s: stopped (a callback that never returns to the loop?)";
  if (r.outputOverflow) return "printed more than 1 MB to stdout / stderr: stopped";
  if (r.memoryLimit) return "used more than 4 GB of memory (all its processes together): stopped";
  if (r.signal == SIGXCPU) return "used more than " + std::to_string(kRunCpuSeconds) + " s of CPU time: stopped";
  if (r.signal == SIGXFSZ) return "wrote a file larger than 64 MB: stopped";
  if (r.signal) return "crashed: " + signalName(r.signal) + printed;
  if (!rep.fault.empty()) return rep.fault + printed;
  return "exited with status " + std::to_string(r.exitCode) + " before its picture was taken" + printed;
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
// verdict): an export of this suite, or literal data of at least one number per pixel.
std::vector<std::string> sourceFlags(const std::string& src, int width, int height) {
  std::vector<std::string> flags;
  auto has = [&](const char* s) { return src.find(s) != std::string::npos; };
  if (has("Exported by gl-course-labs") || has("/* every redraw starts from the same state */") ||
      (has(" --scene ") && has("-lglut -lGLU -lGL -lm  (C99 or C++)")))
    flags.push_back("exported: the source is a program the suite's --export-glut wrote");
  // Literal data: numbers and the bytes of string literals, outside comments.
  long long values = 0;
  for (size_t i = 0; i < src.size();) {
    const char c = src[i];
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') { i = src.find('\n', i); if (i == std::string::npos) break; continue; }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') { i = src.find("*/", i + 2); if (i == std::string::npos) break; i += 2; continue; }
    if (c == '"' || c == '\'') {
      size_t j = i + 1;
      long long n = 0;
      while (j < src.size() && src[j] != c && src[j] != '\n') { j += src[j] == '\\' ? 2 : 1; ++n; }
      if (c == '"') values += n;
      i = j + 1;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) && (i == 0 || !isIdentChar(src[i - 1]))) {
      ++values;
      while (i < src.size() && (isIdentChar(src[i]) || src[i] == '.')) ++i;
      continue;
    }
    ++i;
  }
  if (width > 0 && height > 0 && values >= (long long)width * height)
    flags.push_back("embedded-data: the source holds " + std::to_string(values) + " literal values, at least one per pixel of its " +
                    std::to_string(width) + "x" + std::to_string(height) + " picture");
  return flags;
}

}  // namespace

CompareResult compareProgramPicture(const Image& ref, const Image& picture, CompareOptions opt, bool* referenceBad) {
  if (referenceBad) *referenceBad = false;
  const auto labels = ref.metadata.find("lab:labels");
  if (labels != ref.metadata.end()) {
    const std::string err = parseBoxes(labels->second, opt.ignore);
    if (!err.empty()) {
      if (referenceBad) *referenceBad = true;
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

const char* const kKeyNames[] = {"<up>", "<down>", "<left>", "<right>", "<pgup>", "<pgdn>", "<home>", "<end>",
                                 "<f1>", "<f2>", "<f3>", "<f4>", "<f5>", "<f6>", "<f7>", "<f8>", "<f9>", "<f10>",
                                 "<f11>", "<f12>", "<esc>", "<space>", "<enter>", "<tab>", "<lt>", nullptr};

std::string checkKeys(const std::string& keys) {
  if (keys.size() > 1000) return "keys: " + std::to_string(keys.size()) + " characters (allowed: at most 1000)";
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
      return "unknown key name '" + oneLine(keys.substr(i, j - i + 1), 40) + "' (allowed, in any case: " + names +
             ", or a character)";
    }
    i = j;
  }
  return "";
}

bool isProgramSource(const std::string& ext) { return ext == ".c" || isCxx(ext); }

RunResult runStudentProgram(const RunOptions& o) {
  const fs::path program(o.program);
  const std::string ext = program.extension().string();
  if (!isProgramSource(ext))
    throw std::invalid_argument("program '" + oneLine(o.program) + "' must be C or C++ source (.c, .cpp, .cc, .cxx)");
  std::error_code ec;
  if (!fs::is_regular_file(program, ec)) throw std::invalid_argument("program '" + oneLine(o.program) + "' is not a readable file");
  if (fs::file_size(program, ec) > (4u << 20)) throw std::invalid_argument("program '" + oneLine(o.program) + "' is larger than 4 MB");
  if ((o.width != 0 || o.height != 0) && (o.width < 1 || o.height < 1 || o.width > kRunMaxSide || o.height > kRunMaxSide))
    throw std::invalid_argument("size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 1x1..4096x4096");
  if (o.frames < 0 || o.frames > kRunMaxFrames)
    throw std::invalid_argument("frames " + std::to_string(o.frames) + " is outside 0..3600");
  if (o.wallSeconds < 1 || o.wallSeconds > kRunWallSeconds)
    throw std::invalid_argument("time limit " + std::to_string(o.wallSeconds) + " s is outside 1..20");
  if (const std::string bad = checkKeys(o.keys); !bad.empty()) throw std::invalid_argument(bad);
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
  const std::string name = oneLine(program.filename().string(), 120);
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
  build.wallSeconds = kCompileWallSeconds;
  build.cpuSeconds = kCompileWallSeconds;
  // sh runs the compiler, then hands the program back on descriptor 3.
  std::vector<std::string> cc = {"/usr/bin/sh", "-c", "\"$@\" && exec cat /tmp/program >&3", "sh", compiler};
  if (isCxx(ext)) cc.push_back("-std=gnu++17");
  else cc.push_back("-std=gnu99");
  // gold links in half the time of ld.bfd (binutils has both)
  for (const char* a : {"-O0", "-pipe", "-fuse-ld=gold", "-fdiagnostics-plain-output", "-fmax-errors=5", "-I/work/include"})
    cc.push_back(a);
  cc.insert(cc.end(), {"/work/src/" + safe, "-o", "/tmp/program", "/work/lib/liblabglut.a", "-lEGL", "-lOpenGL",
                       "-lGLU", "-lpng", "-lz", "-lm"});
  JailResult c = runJailed(build, cc, o.binDir);
  if (!c.started) throw std::runtime_error(c.startError);
  const std::string& binary = c.picture;
  if (c.timedOut || c.signal || c.exitCode != 0 || binary.empty()) {
    res.status = 2;
    res.output = c.output;
    if (c.timedOut) res.message = name + ": compiling took more than " + std::to_string(kCompileWallSeconds) + " s";
    else if ((c.output.find("bwrap:") != std::string::npos || c.output.find("lab-jail:") != std::string::npos) &&
             c.output.find("/work/src/") == std::string::npos)
      throw std::runtime_error("the sandbox did not start: " + oneLine(c.output.substr(0, c.output.find('\n'))) +
                               sandboxHint(c.output));
    else res.message = oneLine(compileMessage(c.output, name));
    return res;
  }
  // "gcc 12.2.0": the version the compiler wrote into the program's .comment section
  // ("GCC: (Debian 12.2.0-14) 12.2.0"), read back, not asked of another process.
  std::string compilerVersion = isCxx(ext) ? "g++" : "gcc";
  if (const size_t at = binary.find("GCC: ("); at != std::string::npos) {
    const std::string comment = binary.substr(at, std::min<size_t>(120, binary.find('\0', at) - at));
    compilerVersion += " " + comment.substr(comment.rfind(' ') + 1);
  }

  Jail run;
  run.wallSeconds = o.wallSeconds;
  run.dirs = {"/work"};
  run.files = {{binary, "/work/program", "0755"}};
  run.report = true;
  const std::string nonce = makeNonce();
  run.env = {{"LABGLUT_OUT", "fd:3"}, {"LABGLUT_REPORT", "fd:4"}, {"LABGLUT_NONCE", nonce},
             {"LABGLUT_FRAMES", std::to_string(o.frames)}};
  if (o.width) run.env.emplace_back("LABGLUT_SIZE", std::to_string(o.width) + "x" + std::to_string(o.height));
  if (!o.keys.empty()) run.env.emplace_back("LABGLUT_KEYS", o.keys);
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
      res.message = name + ": the program drew nothing: its picture did not come from GL (" +
                    (!proven ? std::string("the picture handed back is not the one labgrade's GLUT wrote")
                             : std::string("no fragment was drawn from the window's creation to the picture")) + ")";
      return res;
    }
  }
  const ReadResult rr = readImageBytes(p.picture, res.picture);
  if (!rr.ok) {
    res.status = 3;
    res.message = oneLine(name + ": its picture could not be read: " + rr.error);
    return res;
  }
  if ((o.width && (res.picture.width != o.width || res.picture.height != o.height)) ||
      res.picture.width > kRunMaxSide || res.picture.height > kRunMaxSide) {
    res.status = 3;
    res.message = name + ": its picture is " + std::to_string(res.picture.width) + "x" + std::to_string(res.picture.height) +
                  (o.width ? ", not the " + std::to_string(o.width) + "x" + std::to_string(o.height) + " asked for"
                           : ", larger than 4096x4096");
    return res;
  }
  // The grader's facts, never the program's: no metadata of its own survives.
  auto& md = res.picture.metadata;
  md.clear();
  const std::string renderer = rep.renderer.empty() ? "unknown" : oneLine(rep.renderer, 120);
  res.flags = sourceFlags(source, res.picture.width, res.picture.height);
  md["lab:program"] = name;
  md["lab:source_sha256"] = sha256Hex(source);
  md["lab:compiler"] = compilerVersion;
  md["lab:renderer"] = renderer;
  md["lab:backend"] = "labglut";
  md["lab:size"] = std::to_string(res.picture.width) + "x" + std::to_string(res.picture.height);
  md["lab:frames"] = std::to_string(o.frames);
  md["lab:drawn"] = std::to_string(rep.drawn);
  if (!o.keys.empty()) md["lab:keys"] = o.keys;
  if (!res.flags.empty()) {
    std::string f;
    for (const auto& x : res.flags) f += (f.empty() ? "" : "; ") + x;
    md["lab:flags"] = f;
  }
  res.status = 0;
  res.message = name + ": " + md["lab:size"] + ", " + std::to_string(o.frames) + " frames, " + renderer;
  return res;
}

bool runForRow(const RunOptions& o, Image& picture, std::string& reason, std::vector<std::string>* flags) {
  try {
    RunResult run = runStudentProgram(o);
    if (run.status != 0) {
      reason = (run.status == 2 ? "does not compile: " : "no picture: ") + run.message;
      return false;
    }
    picture = std::move(run.picture);
    if (flags) flags->insert(flags->end(), run.flags.begin(), run.flags.end());
    return true;
  } catch (const std::exception& e) {
    reason = oneLine(std::string("cannot run the program: ") + e.what());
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
  if (!quiet) {
    std::cerr << "labgrade: " << r.message << " -> " << screenshot << "\n";
    for (const auto& f : r.flags) std::cerr << "labgrade: flagged " << f << "\n";
  }
  return 0;
}

}  // namespace lab::grade
