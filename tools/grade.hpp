// labgrade's batch grading: a class folder of screenshots against the reference images.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image.hpp"

namespace lab {

struct BatchOptions {
  std::string submissions, references, out;
  std::string assignment;  // an assignment file: grade against its tasks (references rendered on the fly)
  std::string roster;      // with assignment: the class's roster (overrides the assignment's roster = "...")
  std::string cache;       // where rendered references are kept ("" : $XDG_CACHE_HOME/labgrade or ~/.cache/labgrade)
  std::string binDir;      // the chapter programs (labgrade's own folder)
  int jobs = 0;  // 0: one per core
  int timeLimit = 20;  // seconds of wall time a submitted program may run (labgrade run's limit)
  int compileLimit = 30;  // seconds its compiler may take (labgrade run's --compile-limit)
  bool quiet = false;
  bool pictures = false;  // --pictures: every program's picture kept in pictures/ (grades.json: "picture")
  bool csvExcel = false;  // --csv-excel: grades.csv and totals.csv with ';', a BOM and decimal commas
};

// Returns the exit status: 0 all passed, 1 something failed or was in error.
// Throws std::invalid_argument for usage errors (exit 2).
int gradeBatch(const BatchOptions& opt);
// batch --assignment: one row per (student, task), scores out of the assignment's points.
int gradeAssignment(const BatchOptions& opt);

// What batch grading and assignment grading share.
namespace grade {
// A screenshot's lab:parameters ("width=2 factor=3") as a map, and how `got` differs from
// `want` ("width=2 where the task asks width=3"; "" when they agree).
std::map<std::string, std::string> parseParameters(const std::string& s);
std::string parameterDifference(const std::string& got, const std::string& want);
// Why a failing screenshot may be failing for its labels alone: it was rendered in another
// language (its lab:lang is not "en") than the references (English); "" when it was not.
std::string languageNote(const Image& submitted);
// Runs exe with args: its exit status and the message of its first stderr line (the part after
// "error: "); allErr, when given, receives the whole of stderr.
// withStdout: stdout goes into allErr too (a program's listing, e.g. --list-params).
std::pair<int, std::string> runProgram(const std::string& exe, const std::vector<std::string>& args,
                                       std::string* allErr = nullptr, bool withStdout = false);
std::string readBytes(const std::filesystem::path& p);
bool isInside(const std::filesystem::path& child, const std::filesystem::path& parent);
// The files under a student's folder (links not followed), and what cannot be graded there.
void listFiles(const std::filesystem::path& dir, std::vector<std::filesystem::path>& files,
               std::vector<std::pair<std::filesystem::path, std::string>>& problems);
// Runs work(i) once for each i in [0, n) on `jobs` threads (0: one per core), the indices taken
// in order; stops taking new ones once stop() is true. work must not throw (a submission costs
// only its own row: catch inside).
void parallelFor(size_t n, int jobs, const std::function<void(size_t)>& work, const std::function<bool()>& stop = {});
// The number of threads --jobs N means (0: one per core).
unsigned jobsFor(int jobs);
}  // namespace grade

}  // namespace lab
