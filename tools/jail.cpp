// labgrade run's sandbox (jail.hpp): bubblewrap started by lab-jail, control groups, a user of
// its own, the files handed in through memory files, the output read back through pipes.
#include "tools/jail.hpp"

#include "tools/grade.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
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
#include <sstream>
#include <stdexcept>
#include <vector>


namespace fs = std::filesystem;

namespace lab::grade {

// "SIGSEGV (segmentation fault)".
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

namespace {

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


}  // namespace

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

  int out[2], pic[2] = {-1, -1}, rep[2] = {-1, -1}, sec[2] = {-1, -1};
  auto closeAll = [&] {
    for (int f : fileFds) close(f);
    for (int f : {out[0], out[1], pic[0], pic[1], rep[0], rep[1], sec[0], sec[1]})
      if (f >= 0) close(f);
  };
  out[0] = out[1] = -1;
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(pic, O_CLOEXEC) != 0 || (j.report && pipe2(rep, O_CLOEXEC) != 0) ||
      (!j.secret.empty() && pipe2(sec, O_CLOEXEC) != 0)) {
    closeAll();
    r.startError = "cannot create a pipe";
    return r;
  }
  for (int* f : {&out[0], &out[1], &pic[0], &pic[1], &rep[0], &rep[1], &sec[0], &sec[1]}) *f = highFd(*f);
  // The secret is in the pipe before the jail starts (a few bytes: far below a pipe's capacity),
  // and the pipe's end is closed here, so its reader sees the bytes and then the end.
  if (!j.secret.empty()) {
    const bool whole = j.secret.size() <= 4096 && write(sec[1], j.secret.data(), j.secret.size()) == ssize_t(j.secret.size());
    close(sec[1]);
    sec[1] = -1;
    if (!whole) {
      closeAll();
      r.startError = "cannot hand the secret to the sandbox";
      return r;
    }
  }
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
  else posix_spawn_file_actions_addopen(&fa, 4, "/dev/null", O_WRONLY, 0);  // never an inherited descriptor
  if (sec[0] >= 0) posix_spawn_file_actions_adddup2(&fa, sec[0], 5);
  else posix_spawn_file_actions_addopen(&fa, 5, "/dev/null", O_RDONLY, 0);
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
  // The jail's environment is its own: bwrap's init keeps the one it started with, readable in
  // the sandbox as /proc/1/environ (--clearenv clears only the program's), and labgrade's held the
  // instructor's whole environment (issue 44). lab-jail and bwrap need none of it.
  char lcAll[] = "LC_ALL=C";
  char* jailEnv[] = {lcAll, nullptr};
  const int spawned = posix_spawn(&pid, argv[0].c_str(), &fa, &attr, cargv.data(), jailEnv);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  for (int* w : {&out[1], &pic[1], &rep[1], &sec[0]})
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

}  // namespace lab::grade
