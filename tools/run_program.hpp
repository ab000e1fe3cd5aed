// labgrade run: a student's freeglut program (C or C++, section 1.1's shape) compiled against
// freeglut's header and labgrade's own GLUT (common/glut/labglut.c: an EGL context, no display),
// and run, both inside a bubblewrap sandbox with limits; its window's picture comes back.
#pragma once
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"

namespace lab::grade {

struct RunOptions {
  std::string program;      // PROGRAM.c / .cpp / .cc / .cxx
  int width = 0, height = 0;  // 0: the program's own glutInitWindowSize (GLUT's 300x300 without)
  int frames = 0;           // frames after the first display, on a virtual 60 Hz clock
  std::string keys;         // key presses sent before the first display (labglut.c's names)
  std::vector<std::string> menu;  // menu entries chosen after the keys, before the first display ("Colour/Red", "2/1")
  std::string binDir;       // labgrade's folder: liblabglut.a is in ../lib
  int wallSeconds = 20;     // the run's wall-clock limit, 1..kRunWallSeconds
  int compileSeconds = 30;  // the compiler's wall-clock and CPU limit, 1..kCompileMaxSeconds (--compile-limit)
  // The scene's own --export-glut program (sceneExport), when a grader knows the scene: a source
  // that is most of its code is flagged `exported`, comments and layout aside. "": by its header.
  std::string exportOf;
};

// Exit statuses, as `labgrade run` returns them: 0 a picture, 2 the program does not compile (or
// bad options), 3 it compiled but gave no picture (crash, limit, exit before the picture, ...).
struct RunResult {
  int status = 3;
  std::string message;   // one line: "lab1.c:23: error: too few arguments to function 'glClearColor'"
  Image picture;         // with its metadata (lab:source_sha256, lab:compiler, lab:renderer, ...)
  std::string output;    // what the program printed (at most the first 1 MB)
  std::vector<std::string> flags;  // evidence about the source ("exported: ...", "embedded-data: ...")
  // The notes' habits seen in the source, each one line, said by labgrade run: a `glEnd;` that
  // calls nothing (the 2.3 listings print it so), `void main` run as int main.
  std::vector<std::string> notes;
  // Those that can make the picture wrong (the `glEnd;`s), joined: a failure's line and a failing
  // row's reason end with them. "" when there are none.
  std::string why;  uint64_t code = 0;  // sourceCode of the source, once it was read (copy detection), whatever came next
};

// The limits a program runs under, said in --help and in the messages.
constexpr int kRunWallSeconds = 20, kRunCpuSeconds = 30, kCompileMaxSeconds = 120;
constexpr long long kRunMemoryBytes = 4ll << 30, kRunFileBytes = 64ll << 20, kRunOutputBytes = 1 << 20;
constexpr int kRunProcesses = 64, kRunMaxFrames = 3600, kRunMaxSide = 4096;
constexpr unsigned long long kMaxSourceBytes = 4u << 20;  // a program larger is refused

// Checks the options (one line naming the value, std::invalid_argument), then compiles and runs.
RunResult runStudentProgram(const RunOptions& o);
// For a grader's row (labgrade batch): the program's picture, or false with the row's reason
// ("does not compile: ...", "no picture: ...", "cannot run the program: ..."). Never throws.
// `why`: RunResult::why, for a row whose picture then fails.
// `code`: the source's sourceCode when it was read (0 for a link or an option refused first).
bool runForRow(const RunOptions& o, Image& picture, std::string& reason, std::vector<std::string>* flags = nullptr,
               std::string* why = nullptr, uint64_t* code = nullptr);
// The key names --keys and a task's keys take, in any case (labglut.c reads the same list).
extern const char* const kKeyNames[];
// "" when every <name> in `keys` is one of kKeyNames (a '<' that starts no <word> is the key '<')
// and it is at most 1,000 characters; else one line naming what is wrong.
std::string checkKeys(const std::string& keys);
// The command: the picture to OUT.png (atomically, nothing on failure), the message on stderr.
int cmdRun(const RunOptions& o, const std::string& screenshot, bool quiet);

// A program's picture against a reference: the reference's label boxes (its "lab:labels" text)
// are not compared, since a program draws no labels. Unreadable boxes are a Fail that says so,
// and *referenceBad (when given) is set: the fault is the reference's, an error row, not the
// student's fail.
CompareResult compareProgramPicture(const Image& ref, const Image& picture, CompareOptions opt = {},
                                    bool* referenceBad = nullptr);
// A program row's reason: "warn: " for a warning, the comparator's reason, "[the program's picture]".
std::string programReason(const CompareResult& r);

std::string sha256Hex(const std::string& bytes);
// The program `CHAPTER --scene SCENE [--size SIZE] --set K=V ... --export-glut` writes (binDir's
// chapter program), or "" when it cannot be made (no such program, a bad parameter): each made
// once per grading run (students of one variant share it), from any worker thread.
class SceneExports {
public:
  explicit SceneExports(std::string binDir) : binDir_(std::move(binDir)) {}
  std::string of(const std::string& chapter, const std::string& scene, const std::string& size,
                 const std::vector<std::pair<std::string, std::string>>& params);

private:
  std::string binDir_;
  std::mutex m_;
  std::map<std::string, std::string> made_;  // the command's words, joined -> the program
};
// The share (0..1) of `exported`'s code found in `source`: runs of 6 tokens, comments and layout
// left out, names of the program's own (not gl*, GL_*, glu*, glut*, C's keywords) counted as
// one name, numbers by value, every string literal as one.
double sharedCode(const std::string& source, const std::string& exported);
// A program's code, comments and layout left out (names and literals as written): equal for two
// sources that differ only there; 0 for a source with no code.
uint64_t sourceCode(const std::string& source);
// Copy detection of programs (issue 44): for each source, "" or the flag naming every other
// student who handed in the same code for the same task.
struct SourceOf {
  std::string task, student;
  uint64_t code = 0;  // sourceCode
};
std::vector<std::string> sameSourceFlags(const std::vector<SourceOf>& sources);
// Whether a file's extension (".c", ".cpp", ".cc", ".cxx") makes it a program labgrade run builds.
bool isProgramSource(const std::string& ext);

}  // namespace lab::grade
