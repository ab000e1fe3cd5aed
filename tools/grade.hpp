// labgrade's batch grading: a class folder of screenshots against the reference images.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace lab {

struct BatchOptions {
  std::string submissions, references, out;
  std::string assignment;  // an assignment file: grade against its tasks (references rendered on the fly)
  std::string roster;      // with assignment: the class's roster (overrides the assignment's roster = "...")
  std::string cache;       // where rendered references are kept ("" : $XDG_CACHE_HOME/labgrade or ~/.cache/labgrade)
  std::string binDir;      // the chapter programs (labgrade's own folder)
  int jobs = 0;  // 0: one per core
  int timeLimit = 20;  // seconds of wall time a submitted program may run (labgrade run's limit)
  bool quiet = false;
};

// Returns the exit status: 0 all passed, 1 something failed or was in error.
// Throws std::invalid_argument for usage errors (exit 2).
int gradeBatch(const BatchOptions& opt);
// batch --assignment: one row per (student, task), scores out of the assignment's points.
int gradeAssignment(const BatchOptions& opt);

std::string base64(const std::string& bytes);
std::string htmlEscape(const std::string& s);

// What batch grading and assignment grading share.
namespace grade {
// FNV-1a, 64 bits: variant draws, cache keys, pixel hashes and output-name tags use this one.
uint64_t fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull);
// A screenshot's lab:parameters ("width=2 factor=3") as a map, and how `got` differs from
// `want` ("width=2 where the task asks width=3"; "" when they agree).
std::map<std::string, std::string> parseParameters(const std::string& s);
std::string parameterDifference(const std::string& got, const std::string& want);
// Runs `exe args...` (its stdout discarded); its exit status (128 + signal when killed) and the
// first line of its stderr, without the "program: error: " prefix.
// Runs exe with args: its exit status and the message of its first stderr line (the part after
// "error: "); allErr, when given, receives the whole of stderr.
std::pair<int, std::string> runProgram(const std::string& exe, const std::vector<std::string>& args,
                                       std::string* allErr = nullptr);
// Text from a submission (a compiler's message, a program's output, a file or folder name) as
// one line of at most `limit` characters: valid UTF-8, control characters (ESC, BEL, CR, a
// newline, ...) written as \xNN, cut with "..." past the limit.
std::string oneLine(const std::string& raw, size_t limit = 300);
std::string csvField(const std::string& raw);          // a CSV cell: quoted, formulas neutralised
std::string readBytes(const std::filesystem::path& p);
void writeText(const std::filesystem::path& p, const std::string& text);  // atomic (temp + rename)
bool isInside(const std::filesystem::path& child, const std::filesystem::path& parent);
std::string safeName(const std::string& real);         // a unique [A-Za-z0-9._-] file name
// The files under a student's folder (links not followed), and what cannot be graded there.
void listFiles(const std::filesystem::path& dir, std::vector<std::filesystem::path>& files,
               std::vector<std::pair<std::filesystem::path, std::string>>& problems);
}  // namespace grade

}  // namespace lab
