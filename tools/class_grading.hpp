// labgrade batch --assignment, in its three layers: the references (each variant of each task,
// rendered once: class_references.cpp), the grading of a class's files against them
// (grade_assignment.cpp), and the files written from the rows (class_report.cpp).
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image.hpp"
#include "tools/assignment.hpp"
#include "tools/grade.hpp"
#include "tools/roster.hpp"

namespace lab::cls {

// One rendered reference: a task's variant.
struct Variant {
  std::string chapter, scene, size;
  KeyValues params;
  std::string lang = "en";  // its labels' language (a screenshot made in Romanian is graded against one in Romanian)
  std::string key;   // the cache key
  std::string path;  // the rendered PNG
  Image image;
  std::string parameters;  // its lab:parameters (the program's own spelling of the values)
  std::string error;
};

// Every variant the class needs, and which is whose.
struct References {
  std::map<std::string, Variant> variants;                             // key -> variant
  std::map<std::pair<std::string, std::string>, std::string> variantOf;  // (student, task) -> key
  std::map<std::string, std::string> publicOf;                         // task -> key of the scene's defaults
  // (student, task) -> the key of their variant with labels in another language (issue 46: a right
  // screenshot made in a Romanian window failed against the English reference): where one of
  // their screenshots says lab:lang ro.
  std::map<std::pair<std::string, std::string>, std::string> localOf;
  const Variant& of(const std::string& student, const std::string& task) const { return variants.at(variantOf.at({student, task})); }
};
// The variants of every (student, task), and each task's default render (copy detection),
// rendered into `cache` where they are not there yet (one chapter process per list of variants,
// the lists in parallel), then read.
struct Class;
// Every variant the class's students need (their screenshots' languages among them), rendered
// or taken from the cache.
References renderReferences(const Assignment& a, const Class& c, const BatchOptions& opt,
                            const std::filesystem::path& cache);
// Where rendered references are kept when --cache is not given.
std::string defaultCache();
// "" when labgrade may trust the reference cache `dir`: a folder (not a link) of this user's,
// writable by no one else; else why not (issue 44).
std::string checkCache(const std::filesystem::path& dir);

// One graded (student, task).
struct Result {
  std::string student, task, chapter, scene, file, verdict = "missing", reason = "missing";
  double score = 0, max = 0;
  std::vector<std::string> flags;
  std::string diffPath;
  std::string picturePath;  // the submission's picture in --out (fail rows), for the report
  std::filesystem::path submitted;  // a screenshot's own file, shown in the report when it failed before its pixels were read
  uint64_t pixels = 0;  // the submission's pixel hash (copy detection)
  uint64_t code = 0;    // a program's code, comments and layout aside (grade::sourceCode; copy detection)
  const Variant* variant = nullptr;
};

// The class as handed in: who the students are (the roster's, else the folders'), each one's
// files, and what scores nothing.
struct Submission {
  std::string student, file;
  std::filesystem::path path;
  Image image;  // header + metadata; pixels once compared
};
struct Class {
  std::vector<grade::RosterEntry> roster;
  std::string rosterPath;
  std::vector<std::string> students;
  std::vector<Submission> subs;
  std::vector<std::pair<std::string, std::string>> extras;  // (student, file: why it scores nothing)
  std::vector<std::string> rosterNotes;                     // what stdout says about the folders
  std::map<std::string, std::vector<std::string>> studentFlags;  // id -> flags on each of its rows
  std::map<std::string, std::string> refusedFolder;             // id -> why its folder is not graded
  std::set<std::string> withFolder;                             // ids whose folder was found
  int folders = 0, strangers = 0;  // student folders, and those of nobody on the roster
};

// grades.csv, totals.csv, extras.csv, gradescope/ and results.json, report.html, and the
// summary on stdout.
void writeReports(const Assignment& a, const Class& c, const std::vector<Result>& rows, const BatchOptions& opt);

}  // namespace lab::cls
