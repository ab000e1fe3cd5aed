// labgrade's batch grading: a class folder of screenshots against the reference images.
#pragma once
#include <string>

namespace lab {

struct BatchOptions {
  std::string submissions, references, out;
  int jobs = 0;  // 0: one per core
  bool quiet = false;
};

// Returns the exit status: 0 all passed, 1 something failed or was in error.
// Throws std::invalid_argument for usage errors (exit 2).
int gradeBatch(const BatchOptions& opt);

std::string base64(const std::string& bytes);
std::string htmlEscape(const std::string& s);

}  // namespace lab
