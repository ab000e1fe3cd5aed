// labgrade batch --assignment's references: each variant of each task rendered once by its
// chapter program and kept in a cache (by chapter, scene, size, parameters and the program's
// build), never taken from a public file.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/math/hash.hpp"
#include "common/i18n/i18n.hpp"
#include "tools/class_grading.hpp"
#include "tools/report.hpp"
#include "tools/run_program.hpp"

namespace fs = std::filesystem;

namespace lab::cls {
using namespace grade;

namespace {

std::string hex(uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)h);
  return b;
}
// The chapter program's arguments that render `v` into `out`.
std::vector<std::string> renderArgs(const Variant& v, const std::string& out) {
  // --lang en: the references' labels in English, as the task sheet's lines render them, whatever
  // the grading machine's language; another language only for a student whose screenshot has it.
  std::vector<std::string> args{"--headless", "--lang", v.lang, "--scene", v.scene};
  if (!v.size.empty()) args.insert(args.end(), {"--size", v.size});
  for (const auto& [k, val] : v.params) args.insert(args.end(), {"--set", k + "=" + val});
  args.insert(args.end(), {"--screenshot", out});
  return args;
}

std::string renderFailed(const Variant& v, const std::string& err) {
  return "the reference could not be rendered (" + v.chapter + " --scene " + v.scene + " failed" +
         (err.empty() ? "" : ": " + err) + ")";
}

// A cached reference is used only when it is this user's regular file (no link) and its
// checksum file says its SHA-256 and its key (issue 44: a cache another user could write to was
// trusted as it was); anything else is rendered again.
bool ownRegularFile(const fs::path& p) {
  struct stat st {};
  return lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == geteuid() && !(st.st_mode & 002);
}
std::string sumLine(const std::string& pngBytes, const std::string& key) { return sha256Hex(pngBytes) + " " + key + "\n"; }
fs::path sumOf(const Variant& v, const fs::path& cache) { return cache / (v.key + ".sha256"); }
bool cachedIntact(const Variant& v, const fs::path& cache) {
  const fs::path png = v.path, sum = sumOf(v, cache);
  return ownRegularFile(png) && ownRegularFile(sum) && readBytes(sum) == sumLine(readBytes(png), v.key);
}
// The checksum of a reference just rendered into the cache (written whole, then renamed).
void keepSum(const Variant& v, const fs::path& cache, const std::string& tag) {
  const fs::path sum = sumOf(v, cache), tmp = cache / ("." + v.key + "." + tag + ".sha256");
  { std::ofstream(tmp, std::ios::binary) << sumLine(readBytes(v.path), v.key); }
  std::error_code ec;
  fs::rename(tmp, sum, ec);
  if (ec) fs::remove(tmp, ec);
}

// Renders the variants of one chapter that are not in the cache yet, all with one process of the
// chapter program (--render-list: Mesa's driver is loaded and a context made once, most of a
// small render's time), then reads every variant's picture.
void renderChapter(const std::vector<Variant*>& vs, const std::string& binDir, const fs::path& cache) {
  std::error_code ec;
  std::vector<Variant*> missing;
  static std::atomic<int> lists{0};  // a name of its own for each list of this process
  const std::string tag = std::to_string(getpid()) + "-" + std::to_string(lists++);
  for (Variant* v : vs) {
    v->path = (cache / (v->key + ".png")).string();
    if (!cachedIntact(*v, cache)) missing.push_back(v);
  }
  auto tmpOf = [&](const Variant& v) { return (cache / ("." + v.key + "." + tag + ".png")).string(); };
  // A list line is split at blanks: a cache folder with blanks in its name renders one by one.
  const std::string where = cache.string();
  const bool listable = where.find_first_of(" \t#") == std::string::npos;
  if (!missing.empty()) {
    const std::string exe = (fs::path(binDir) / missing.front()->chapter).string();
    std::map<size_t, std::string> lineError;  // list line (1-based) -> its message
    if (listable) {
      const fs::path list = cache / (".render-" + tag + ".list");
      std::string text;
      for (const Variant* v : missing) {
        for (const std::string& a : renderArgs(*v, tmpOf(*v))) text += a + " ";
        text += "\n";
      }
      { std::ofstream(list, std::ios::binary) << text; }
      std::string all;
      const auto [rc, first] = runProgram(exe, {"--render-list", list.string()}, &all);
      fs::remove(list, ec);
      // "chapter: --render-list line N failed": its message is the error line before it.
      std::istringstream lines(all);
      std::string line, lastError = first;
      for (std::string l; std::getline(lines, l);) {
        if (const size_t e = l.find("error: "); e != std::string::npos) lastError = l.substr(e + 7);
        if (const size_t k = l.find("--render-list line "); k != std::string::npos)
          lineError[size_t(std::atol(l.c_str() + k + 19))] = lastError;
      }
      for (size_t i = 0; i < missing.size(); ++i) {
        Variant& v = *missing[i];
        if (!fs::exists(tmpOf(v), ec)) {
          v.error = renderFailed(v, lineError.count(i + 1) ? lineError[i + 1] : (rc ? first : "no picture written"));
          continue;
        }
        fs::rename(tmpOf(v), v.path, ec);
        if (ec) v.error = "cannot keep the reference in " + where + ": " + ec.message();
        else keepSum(v, cache, tag);
      }
    } else {
      for (Variant* v : missing) {
        const auto [rc, err] = runProgram(exe, renderArgs(*v, tmpOf(*v)));
        if (rc != 0) {
          std::remove(tmpOf(*v).c_str());
          v->error = renderFailed(*v, err);
          continue;
        }
        fs::rename(tmpOf(*v), v->path, ec);
        if (ec) v->error = "cannot keep the reference in " + where + ": " + ec.message();
        else keepSum(*v, cache, tag);
      }
    }
  }
  for (Variant* v : vs) {
    if (!v->error.empty()) continue;
    const ReadResult r = readImage(v->path, v->image);
    if (!r.ok) { v->error = "the rendered reference is unreadable: " + r.error; continue; }
    v->parameters = v->image.metadata["lab:parameters"];
  }
}

// The cache key of a task's variant: what the picture depends on, the chapter program's build
// included (a rebuilt program renders its references anew).
std::string keyOf(const Task& t, const KeyValues& p, const std::string& binDir, const std::string& lang = "en") {
  std::string k = t.chapter + '\0' + t.scene + '\0' + t.size + (lang == "en" ? "" : '\0' + std::string("lang=") + lang);
  for (const auto& [pk, pv] : p) k += '\0' + pk + '=' + pv;
  struct stat st {};
  const std::string exe = (fs::path(binDir) / t.chapter).string();
  if (stat(exe.c_str(), &st) == 0) k += '\0' + std::to_string(st.st_size) + '.' + std::to_string(st.st_mtime);
  return t.chapter + "-" + t.scene + "-" + hex(fnv1a(k + '\0' + LAB_VERSION));
}

// Each chapter's variants in as many lists as there are workers, one process per list.
std::vector<std::vector<Variant*>> renderLists(std::map<std::string, Variant>& variants, unsigned jobs) {
  std::map<std::string, std::vector<std::vector<Variant*>>> byChapter;
  for (auto& [k, v] : variants) {
    auto& lists = byChapter[v.chapter];
    if (lists.empty()) lists.resize(jobs);
    size_t n = 0;
    for (auto& l : lists) n += l.size();
    lists[n % jobs].push_back(&v);
  }
  std::vector<std::vector<Variant*>> todo;
  for (auto& [ch, lists] : byChapter)
    for (auto& l : lists)
      if (!l.empty()) todo.push_back(l);
  return todo;
}

}  // namespace

std::string defaultCache() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "labgrade").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "labgrade").string();
  // Without either, a folder of this user's own name in the shared temporary folder: another
  // user who made it first is refused by checkCache, not trusted.
  return (fs::temp_directory_path() / ("labgrade-cache-" + std::to_string(geteuid()))).string();
}

std::string checkCache(const fs::path& dir) {
  struct stat st {};
  if (lstat(dir.c_str(), &st) != 0) return std::string("cannot read it: ") + std::strerror(errno);
  if (!S_ISDIR(st.st_mode)) return "it is not a folder (a symbolic link is not followed)";
  if (st.st_uid != geteuid()) return "another user owns it";
  if (st.st_mode & 022) return "others can write to it";
  return "";
}

References renderReferences(const Assignment& a, const Class& c, const BatchOptions& opt, const fs::path& cache) {
  References refs;
  auto add = [&](const Task& t, const KeyValues& p, const std::string& lang = "en") {
    const std::string k = keyOf(t, p, opt.binDir, lang);
    if (!refs.variants.count(k)) refs.variants[k] = Variant{t.chapter, t.scene, t.size, p, lang, k, "", {}, "", ""};
    return k;
  };
  for (const std::string& s : c.students)
    for (const Task& t : a.tasks) refs.variantOf[{s, t.name}] = add(t, parametersFor(a, t, s));
  // A screenshot made in another language the suite speaks: its student's screenshot tasks get a
  // reference in that language too (the interface's language never costs marks).
  // (Each screenshot's header is read here for it, before the references are rendered in one go.)
  for (const Submission& sub : c.subs) {
    if (lowerAscii(sub.path.extension().string()) != ".png") continue;
    Image head;
    if (!probeImage(sub.path.string(), head).ok) continue;
    const auto it = head.metadata.find("lab:lang");
    if (it == head.metadata.end() || it->second == "en" || !knownLanguage(it->second)) continue;
    for (const Task& t : a.tasks)
      if (t.source.empty() && !refs.localOf.count({sub.student, t.name}))
        refs.localOf[{sub.student, t.name}] = add(t, parametersFor(a, t, sub.student), it->second);
  }
  // The public reference's variant (the scene at its defaults), for copy detection.
  for (const Task& t : a.tasks) refs.publicOf[t.name] = add(t, {});
  const std::vector<std::vector<Variant*>> todo = renderLists(refs.variants, jobsFor(opt.jobs));
  parallelFor(todo.size(), opt.jobs, [&](size_t j) {
    try {
      renderChapter(todo[j], opt.binDir, cache);
    } catch (const std::exception& e) {
      for (Variant* v : todo[j])
        if (v->error.empty() && v->image.width == 0)
          v->error = report::oneLine(std::string("the reference could not be rendered: ") + e.what());
    }
  });
  if (!opt.quiet)
    std::cerr << "labgrade: " << fill(tr("{} (one per variant) in {}"), {plural("{} reference", "{} references", (long long)refs.variants.size()), cache.string()}) << "\n";
  return refs;
}

}  // namespace lab::cls
