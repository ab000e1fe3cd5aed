// labgrade batch's files: one function per file it writes in --out.
#include <cstdio>
#include <iostream>
#include <map>

#include "tools/batch.hpp"
#include "tools/report.hpp"
#include "common/i18n/i18n.hpp"

namespace fs = std::filesystem;

namespace lab::batch {
using namespace report;
using grade::readBytes;

namespace {

struct Counts {
  int pass = 0, fail = 0, error = 0;
  explicit Counts(const std::vector<const Row*>& rows) {
    for (const Row* r : rows) (r->verdict == "pass" ? pass : r->verdict == "fail" ? fail : error)++;
  }
};

std::vector<const Row*> pointers(const std::vector<Row>& rows) {
  std::vector<const Row*> p;
  for (const Row& r : rows) p.push_back(&r);
  return p;
}

std::map<std::string, std::vector<const Row*>> byStudent(const std::vector<Row>& rows) {
  std::map<std::string, std::vector<const Row*>> m;
  for (const auto& r : rows) m[r.student].push_back(&r);
  return m;
}

void writeCsv(const fs::path& out, const std::vector<Row>& rows) {
  Csv csv({"student", "chapter", "scene", "file", "verdict", "reason", "matched_by", "flags"});
  for (const auto& r : rows) csv.row({r.student, r.chapter, r.scene, r.file, r.verdict, r.reason, r.matchedBy, joined(r.flags)});
  writeText(out / "grades.csv", csv.text());
}

void writeJson(const fs::path& out, const BatchOptions& opt, const std::vector<Row>& rows, double seconds) {
  const Counts n(pointers(rows));
  const int pass = n.pass, failN = n.fail, errorN = n.error;
  Json all = Json::object();
  all["submissions"] = opt.submissions;
  all["references"] = opt.references;
  all["summary"] = Json{{"files", (long long)rows.size()}, {"pass", pass}, {"fail", failN}, {"error", errorN}, {"seconds", seconds}};
  Json arr = Json::array();
  for (const auto& r : rows) {
    Json j = Json::object();
    j["student"] = r.student;
    j["chapter"] = r.chapter;
    j["scene"] = r.scene;
    j["file"] = r.file;
    j["verdict"] = r.verdict;
    j["reason"] = r.reason;
    j["matched_by"] = r.matchedBy;
    if (!r.flags.empty()) j["flags"] = joined(r.flags);
    if (!r.diffPath.empty()) j["diff"] = r.diffPath;
    if (!r.picturePath.empty()) j["picture"] = r.picturePath;
    if (!r.metrics.is_null()) j["metrics"] = r.metrics;
    arr.push_back(j);
  }
  all["rows"] = arr;
  writeText(out / "grades.json", dumpJson(all, 2) + "\n");
}

// JUnit XML: one suite per student, one case per file.
void writeJunit(const fs::path& out, const std::vector<Row>& rows) {
  const Counts n(pointers(rows));
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"labgrade\" tests=\"" +
                    std::to_string(rows.size()) + "\" failures=\"" + std::to_string(n.fail) + "\" errors=\"" +
                    std::to_string(n.error) + "\">\n";
  for (const auto& [student, list] : byStudent(rows)) {
    const Counts c(list);
    xml += "  <testsuite name=\"" + htmlEscape(student.empty() ? "(no student)" : student) + "\" tests=\"" +
           std::to_string(list.size()) + "\" failures=\"" + std::to_string(c.fail) + "\" errors=\"" + std::to_string(c.error) + "\">\n";
    for (auto* r : list) {
      std::string name = r->chapter.empty() ? r->file : r->chapter + "/" + r->scene + " (" + r->file + ")";
      xml += "    <testcase classname=\"" + htmlEscape(student) + "\" name=\"" + htmlEscape(name) + "\"";
      if (r->verdict == "pass") xml += "/>\n";
      else xml += ">\n      <" + std::string(r->verdict == "fail" ? "failure" : "error") + " message=\"" +
                  htmlEscape(r->reason) + "\"/>\n    </testcase>\n";
    }
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  writeText(out / "junit.xml", xml);
}

// Gradescope: one point per passed screenshot.
void writeGradescopeOf(const fs::path& out, const std::vector<Row>& rows) {
  std::vector<Student> students;
  for (const auto& [student, list] : byStudent(rows)) {
    if (student.empty()) continue;
    Student s{student, {}};
    for (const Row* r : list)
      s.tests.push_back({r->chapter.empty() ? r->file : r->chapter + "/" + r->scene, r->verdict == "pass" ? 1.0 : 0.0, 1.0, r->verdict,
                         r->reason, r->flags});
    students.push_back(s);
  }
  writeGradescope(out, "", students);
}

// report.html: self-contained (styles inline, diff images embedded as data: URIs).
void writeHtml(const fs::path& out, const std::vector<Row>& rows, size_t students, double seconds) {
  const Counts n(pointers(rows));
  std::string h = htmlHead(tr("labgrade report"), ".pass,.fail,.error{font-weight:bold}img{max-width:100%;border:1px solid #999}"
                                              ".failure{margin:16px 0 32px}.legend span{padding:0 6px}");
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.2f", seconds);
  const auto span = verdictCount;
  h += "<p>" + fill(tr("{} from {}: {}, {}, {} (graded in {} s)."),
                    {plural("{} file", "{} files", (long long)rows.size()), plural("{} student", "{} students", students), span("pass", n.pass),
                     span("fail", n.fail), span("error", n.error), secs}) + "</p>\n";
  h += "<p>" + fill(tr("Scores are out of the files each student submitted, not out of what was asked: grade with {} for that."),
                    {"<code>labgrade batch --assignment FILE</code>"}) + "</p>\n";
  h += "<h2>" + std::string(tr("Students")) + "</h2>\n<table><tr>" +
       headings({tr("student"), verdictWord("pass"), verdictWord("fail"), verdictWord("error"), tr("score")}) + "</tr>\n";
  for (const auto& [student, list] : byStudent(rows)) {
    const Counts c(list);
    h += "<tr><td>" + htmlEscape(student.empty() ? tr("(no student)") : student) + "</td><td>" + std::to_string(c.pass) +
         "</td><td>" + std::to_string(c.fail) + "</td><td>" + std::to_string(c.error) + "</td><td>" + std::to_string(c.pass) + "/" +
         std::to_string(list.size()) + "</td></tr>\n";
  }
  h += "</table>\n<h2>" + std::string(tr("Scenes")) + "</h2>\n<table><tr>" +
       headings({tr("chapter/scene"), verdictWord("pass"), verdictWord("fail")}) + "</tr>\n";
  std::map<std::string, std::pair<int, int>> byScene;
  for (const auto& r : rows)
    if (!r.chapter.empty()) (r.verdict == "pass" ? byScene[r.chapter + "/" + r.scene].first : byScene[r.chapter + "/" + r.scene].second)++;
  for (const auto& [k, v] : byScene)
    h += "<tr><td>" + htmlEscape(k) + "</td><td>" + std::to_string(v.first) + "</td><td>" + std::to_string(v.second) + "</td></tr>\n";
  h += "</table>\n<h2>" + std::string(tr("Every file")) + "</h2>\n<table><tr>" +
       headings({tr("student"), tr("file"), tr("scene"), tr("verdict"), tr("reason"), tr("flags")}) + "</tr>\n";
  for (const auto& r : rows)
    h += "<tr><td>" + htmlEscape(r.student) + "</td><td>" + htmlEscape(r.file) + "</td><td>" +
         htmlEscape(r.chapter.empty() ? "" : r.chapter + "/" + r.scene) + "</td><td class=\"" + r.verdict + "\">" +
         verdictWord(r.verdict) + "</td><td>" + htmlEscape(r.reason) + "</td><td>" + htmlEscape(joined(r.flags)) + "</td></tr>\n";
  h += "</table>\n<h2>" + std::string(tr("Failures")) + "</h2>\n<p class=\"legend\">" +
       fill(tr("Each image: reference | submission | difference ({}: brighter than the reference, {}: darker, {}: forgiven edge "
               "differences, {} boxes: clusters)."),
            {"<span style=\"color:#e60000\">" + std::string(tr("red")) + "</span>",
             "<span style=\"color:#003cff\">" + std::string(tr("blue")) + "</span>",
             "<span style=\"color:#c9a400\">" + std::string(tr("yellow")) + "</span>",
             "<span style=\"color:#c800c8\">" + std::string(tr("magenta")) + "</span>"}) +
       "</p>\n";
  // The first kInlined diff images are embedded (the page stands alone); the rest are linked
  // from diffs/, so that a class of thousands of failures stays a page a browser opens.
  constexpr int kInlined = 60;
  int inlined = 0, linked = 0;
  for (const auto& r : rows) {
    if (r.diffPath.empty()) continue;
    const std::string title = "<h3>" + htmlEscape(r.student) + ": " + htmlEscape(r.chapter + "/" + r.scene) + " (" +
                              htmlEscape(r.file) + ")</h3><p>" + htmlEscape(r.reason) + "</p>";
    if (inlined < kInlined) {
      ++inlined;
      h += "<div class=\"failure\">" + title + "<img alt=\"" + htmlEscape(tr("reference, submission and difference")) + "\" src=\"data:image/png;base64," +
           base64(readBytes(out / r.diffPath)) + "\"></div>\n";
    } else {
      if (linked++ == 0)
        h += "<h3>" + std::string(tr("More failures")) + "</h3><p>" +
             fill(tr("Beyond the first {}, each diff image is linked (the files are in diffs/ beside this page)."), {std::to_string(kInlined)}) +
             "</p>\n<ul>\n";
      h += "<li><a href=\"" + htmlEscape(r.diffPath) + "\">" + htmlEscape(r.student) + ": " + htmlEscape(r.chapter + "/" + r.scene) +
           " (" + htmlEscape(r.file) + ")</a>: " + htmlEscape(r.reason) + "</li>\n";
    }
  }
  if (linked) h += "</ul>\n";
  h += "</body></html>\n";
  writeText(out / "report.html", h);

}

}  // namespace

void writeReports(const BatchOptions& opt, const std::vector<Row>& rows, size_t students, double seconds) {
  const fs::path out(opt.out);
  writeCsv(out, rows);
  writeJson(out, opt, rows, seconds);
  writeJunit(out, rows);
  writeGradescopeOf(out, rows);
  writeHtml(out, rows, students, seconds);
  const Counts n(pointers(rows));
  std::cout << "labgrade: "
            << fill(tr("{}, {}, {}, {}; wrote {}, grades.json, junit.xml, results.json, report.html"),
                    {plural("{} file", "{} files", (long long)rows.size()), verdictPhrase("pass", n.pass), verdictPhrase("fail", n.fail),
                     verdictPhrase("error", n.error), (out / "grades.csv").string()})
            << "\nlabgrade: " << tr("scores are out of the files submitted; to score out of what was asked, grade with --assignment FILE")
            << "\n";
}

}  // namespace lab::batch
