// The corpus replay driver (when the compiler has no libFuzzer, e.g. GCC): runs the target's
// LLVMFuzzerTestOneInput once on every file named, or in every folder named, as
// `fuzz_x -runs=0 corpus/` does with libFuzzer. CTest's fuzz.replay.* tests use it: a crash,
// a sanitizer report or an exception that escapes fails the test with the file's name.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (p.string().rfind("-", 0) == 0) continue;  // libFuzzer flags (-runs=0 ...) mean nothing here
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  if (files.empty()) {
    std::cerr << argv[0] << ": error: no corpus files (give files or folders)\n";
    return 2;
  }
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    std::cerr << "replay " << f.filename().string() << " (" << bytes.size() << " bytes)\n";
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << argv[0] << ": " << files.size() << " inputs replayed, none failed\n";
  return 0;
}
