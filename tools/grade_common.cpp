// What labgrade's graders share that is not a report: parameters, folders, workers.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

#include "tools/grade.hpp"
#include "common/i18n/i18n.hpp"

namespace fs = std::filesystem;

namespace lab {

// "width=2 factor=3" -> {width: 2, factor: 3}
std::map<std::string, std::string> grade::parseParameters(const std::string& s) {
  std::map<std::string, std::string> m;
  size_t i = 0;
  while (i < s.size()) {
    size_t j = s.find(' ', i);
    if (j == std::string::npos) j = s.size();
    const std::string kv = s.substr(i, j - i);
    const size_t eq = kv.find('=');
    if (eq != std::string::npos) m[kv.substr(0, eq)] = kv.substr(eq + 1);
    i = j + 1;
  }
  return m;
}
// How `got` differs from `want`: "width=2 where the task asks width=3"; "" when they agree.
std::string grade::parameterDifference(const std::string& got, const std::string& want) {
  const auto g = parseParameters(got), w = parseParameters(want);
  std::string d;
  for (const auto& [k, v] : w) {
    auto it = g.find(k);
    const std::string have = it == g.end() ? tr("(none)") : it->second;
    if (have != v) d += std::string(d.empty() ? "" : ", ") + fill(tr("{}={} where the task asks {}={}"), {k, have, k, v});
  }
  return d;
}

std::string grade::languageNote(const Image& submitted) {
  const auto it = submitted.metadata.find("lab:lang");
  if (it == submitted.metadata.end() || it->second == "en") return "";
  std::string lang;  // a hostile value is shown short and printable
  for (char c : it->second.substr(0, 16)) lang += c >= 0x20 && c < 0x7f ? c : '?';
  return fill(tr("its labels are in another language (lab:lang = {}) than the references' (en): render it again with --lang en, "
                 "as the task sheet's line does"), {lang});
}

namespace grade {

std::string readBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool isInside(const fs::path& child, const fs::path& parent) {
  auto c = fs::weakly_canonical(child), p = fs::weakly_canonical(parent);
  auto ci = c.begin();
  for (auto pi = p.begin(); pi != p.end(); ++pi, ++ci)
    if (ci == c.end() || *ci != *pi) return false;
  return true;
}

// The files under a student's folder, walked without following links; what cannot be graded
// (an unreadable folder, a link, a FIFO, a folder named like an image) is listed too, so that
// it becomes an error row instead of stopping the batch or vanishing.
// Deeper folders are one problem row, not searched: no course task needs more than two levels,
// and a tree nested past PATH_MAX (or a very deep one) must cost its student's row only.
constexpr int kMaxFolderDepth = 16;

static void listFiles(const fs::path& dir, std::vector<fs::path>& files, std::vector<std::pair<fs::path, std::string>>& problems,
                      int depth) {
  if (depth > kMaxFolderDepth) {
    problems.push_back({dir, "folders nested deeper than " + std::to_string(kMaxFolderDepth) + " levels: not searched"});
    return;
  }
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  if (ec) {
    problems.push_back({dir, "cannot read the folder: " + ec.message()});
    return;
  }
  std::vector<fs::path> entries;
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    entries.push_back(it->path());
  }
  if (ec) problems.push_back({dir, "cannot read the whole folder: " + ec.message()});
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    const auto st = fs::symlink_status(p, ec);
    if (fs::is_symlink(st)) files.push_back(p);  // readImage says why it is not graded
    else if (fs::is_directory(st)) {
      if (p.extension() == ".png" || p.extension() == ".jpg") problems.push_back({p, "a folder named like an image"});
      listFiles(p, files, problems, depth + 1);
    } else {
      files.push_back(p);  // regular files, and FIFOs and sockets (readImage names them)
    }
  }
}

void listFiles(const fs::path& dir, std::vector<fs::path>& files, std::vector<std::pair<fs::path, std::string>>& problems) {
  listFiles(dir, files, problems, 1);
}

unsigned jobsFor(int jobs) { return jobs > 0 ? unsigned(jobs) : std::max(1u, std::thread::hardware_concurrency()); }

void parallelFor(size_t n, int jobs, const std::function<void(size_t)>& work, const std::function<bool()>& stop) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < n && !(stop && stop()); i = next++) work(i);
  };
  const unsigned threads = unsigned(std::min<size_t>(jobsFor(jobs), std::max<size_t>(n, 1)));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();  // this thread is one of the workers
  for (auto& t : pool) t.join();
}

}  // namespace grade
}  // namespace lab
