// labgrade run's sandbox: one bubblewrap jail (run_program.cpp says what it holds and why),
// started by lab-jail (tools/lab_jail.c) with its limits, the files it needs handed in by
// descriptor, the picture or the compiled program back through a pipe.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "tools/run_program.hpp"

namespace lab::grade {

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
  // Descriptor 5: a pipe holding these bytes and then its end, read once by whoever reads it first
  // (labglut, before main): a secret is never on a command line or in an environment, which the
  // jail shows as /proc/1/cmdline and /proc/1/environ (issue 44). /dev/null when empty.
  std::string secret;
};

struct JailResult {
  bool started = false;
  std::string startError;
  int exitCode = -1, signal = 0;
  bool timedOut = false, outputOverflow = false, memoryLimit = false;
  std::string output, picture, report;  // picture: descriptor 3 (the picture, or the compiled program)
};

// Runs `command` in the jail (lab-jail and bwrap found beside labgrade in binDir, else on PATH).
JailResult runJailed(const Jail& j, const std::vector<std::string>& command, const std::string& binDir);
// Where a program lives: the real file, so that no /etc/alternatives link is needed in the jail.
std::string findTool(const std::string& name);
// "SIGSEGV (segmentation fault)".
std::string signalName(int s);

}  // namespace lab::grade
