// labgrade batch (without --assignment): its rows, between grade_batch.cpp, which grades them,
// and batch_report.cpp, which writes them out.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/image/json.hpp"
#include "tools/grade.hpp"

namespace lab::batch {

// One file of one student's folder (or a problem found where a file was expected).
struct Row {
  std::string student, chapter, scene, file;  // file: path inside the student's folder
  std::string verdict = "error", reason, matchedBy;
  std::vector<std::string> flags;  // evidence about a program's source (exported, embedded-data)
  std::filesystem::path fullPath;
  Json metrics;
  std::string diffPath;  // relative to --out
  std::string picturePath;  // --pictures: the program's picture, relative to --out
  uint64_t code = 0;     // a program's code, comments and layout aside (grade::sourceCode; copy detection)
};

// grades.csv, grades.json, junit.xml, gradescope/ and results.json, report.html in opt.out.
void writeReports(const BatchOptions& opt, const std::vector<Row>& rows, size_t students, double seconds);

}  // namespace lab::batch
