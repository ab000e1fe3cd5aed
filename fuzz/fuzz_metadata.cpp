// Fuzz target: the screenshot metadata parser of the grader (tools/grade_batch.cpp and
// grade_assignment.cpp): lab:parameters as written in a PNG text chunk, split and compared
// with what a task asks (the bytes before the first NUL are the file's, after it the task's).
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "tools/grade.hpp"
#include "tools/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const size_t nul = all.find('\0');
  const std::string got = all.substr(0, nul), want = nul == std::string::npos ? got : all.substr(nul + 1);
  (void)lab::grade::parseParameters(got);
  const std::string d = lab::grade::parameterDifference(got, want);
  if (!lab::grade::parameterDifference(want, want).empty()) std::abort();  // a thing agrees with itself
  (void)d;
  (void)lab::report::csvField(got);
  const std::string name = lab::report::safeName(got);
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) std::abort();
  return 0;
}
