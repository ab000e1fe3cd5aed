// labgrade batch --assignment's files: grades.csv, totals.csv, extras.csv, Gradescope's JSON,
// report.html, and the summary on stdout.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <map>

#include "tools/class_grading.hpp"
#include "tools/report.hpp"
#include "common/i18n/i18n.hpp"

namespace fs = std::filesystem;

namespace lab::cls {
using namespace report;

namespace {

// The rows, the class and where they go, with each student's rows and totals.
struct Page {
  const Assignment& a;
  const Class& c;
  const std::vector<Result>& rows;
  fs::path out;
  std::map<std::string, std::vector<Result>> byStudent;
  std::map<std::string, std::pair<double, double>> totals;  // student -> (score, out of)
  std::map<const Variant*, std::string> refCopy;           // variant -> its reference in --out (references/)

  Page(const Assignment& a_, const Class& c_, const std::vector<Result>& rows_, const fs::path& out_) : a(a_), c(c_), rows(rows_), out(out_) {
    for (const std::string& s : c.students) totals[s] = {0, 0};
    for (const Result& r : rows) {
      byStudent[r.student].push_back(r);
      totals[r.student].first += r.score;
      totals[r.student].second += r.max;
    }
  }
  const std::vector<Result>& rowsOf(const std::string& s) const {
    static const std::vector<Result> none;
    auto it = byStudent.find(s);
    return it == byStudent.end() ? none : it->second;
  }
  std::pair<double, double> total(const std::string& s) const { return totals.at(s); }
  // The variant's reference, copied into --out/references/ once (the page links it).
  std::string referenceOf(const Result& r) {
    if (!r.variant || !r.variant->error.empty()) return "";
    auto it = refCopy.find(r.variant);
    if (it != refCopy.end()) return it->second;
    const std::string rel = "references/" + r.variant->key + ".png";
    std::error_code e;
    fs::create_directories(out / "references", e);
    fs::copy_file(r.variant->path, out / rel, fs::copy_options::overwrite_existing, e);
    return refCopy[r.variant] = e ? "" : rel;
  }
};

// grades.csv and totals.csv for the catalogue (issue 46): the roster's name and email beside each
// id, the students in the roster's order; with --csv-excel, ';', a BOM and decimal commas.
void writeCsvs(const Page& p, bool excel) {
  std::map<std::string, const grade::RosterEntry*> who;
  for (const auto& e : p.c.roster) who[e.id] = &e;
  auto name = [&](const std::string& s) { return who.count(s) ? who.at(s)->name : std::string(); };
  auto email = [&](const std::string& s) { return who.count(s) ? who.at(s)->email : std::string(); };
  auto num = [&](double v) {
    std::string t = number(v);
    if (excel) std::replace(t.begin(), t.end(), '.', ',');
    return t;
  };
  Csv grades({"student", "name", "email", "task", "chapter", "scene", "file", "verdict", "score", "max_score", "reason", "flags"}, excel);
  for (const std::string& s : p.c.students)
    for (const Result& r : p.rowsOf(s))
      grades.row({r.student, name(s), email(s), r.task, r.chapter, r.scene, r.file, r.verdict, num(r.score), num(r.max), r.reason,
                  joined(r.flags)});
  writeText(p.out / "grades.csv", grades.text());
  Csv totals({"student", "name", "email", "score", "max_score"}, excel);
  for (const std::string& s : p.c.students) totals.row({s, name(s), email(s), num(p.total(s).first), num(p.total(s).second)});
  writeText(p.out / "totals.csv", totals.text());
  Csv extras({"student", "file", "reason"}, excel);
  for (const auto& [s, what] : p.c.extras) {
    const size_t cut = what.find(": ");
    extras.row({s, what.substr(0, cut), cut == std::string::npos ? "" : what.substr(cut + 2)});
  }
  writeText(p.out / "extras.csv", extras.text());
}

// Gradescope: one test per task.
void writeGradescopeOf(const Page& p) {
  std::vector<Student> students;
  for (const std::string& s : p.c.students) {
    Student st{s, {}};
    for (const Result& r : p.rowsOf(s)) st.tests.push_back({r.task, r.score, r.max, r.verdict, r.reason, r.flags});
    students.push_back(st);
  }
  writeGradescope(p.out, p.a.name, students);
}

std::string anchor(const std::string& student) { return "student-" + studentName(student); }

std::string thumb(const std::string& href, const std::string& alt) {
  const bool wide = alt.find('|') != std::string::npos;  // the diff: three pictures side by side
  const std::string img = "<img class=\"" + std::string(wide ? "thumb wide" : "thumb") + "\" loading=\"lazy\" alt=\"" + htmlEscape(alt) +
                          "\" src=\"" + htmlEscape(href) + "\">";
  // An embedded picture (a feedback page) is not a link: browsers do not open data: URLs.
  return href.compare(0, 5, "data:") == 0 ? img : "<a href=\"" + htmlEscape(href) + "\">" + img + "</a>";
}

// A feedback page's picture: the file in --out as a data: URL, so that the page is one file.
std::string embedded(const fs::path& out, const std::string& href) {
  if (href.empty()) return "";
  const std::string bytes = grade::readBytes(out / href);
  return bytes.empty() ? "" : "data:image/png;base64," + base64(bytes);
}

std::string figure(const std::string& href, const std::string& caption, const std::string& missing) {
  return "<figure>" + (href.empty() ? "<div class=\"nopic\">" + missing + "</div>" : thumb(href, caption)) + "<figcaption>" + caption +
         "</figcaption></figure>";
}

// The class: counts, students, tasks, flags, files that score nothing.
std::string classPart(const Page& p) {
  const Assignment& a = p.a;
  const Class& c = p.c;
  const std::vector<Result>& rows = p.rows;
  auto rowsOf = [&](const std::string& s) -> const std::vector<Result>& { return p.rowsOf(s); };
  auto total = [&](const std::string& s) { return p.total(s); };
  int passN = 0, failN = 0, errorN = 0, missingN = 0;
  for (const Result& r : rows) {
    passN += r.verdict == "pass"; failN += r.verdict == "fail"; errorN += r.verdict == "error"; missingN += r.verdict == "missing";
  }
  std::string h;
  const auto span = verdictCount;
  h += "<div class=\"class\">\n<p>" +
       fill(tr("{} x {}: {}, {}, {}, {}; {}."),
            {plural("{} student", "{} students", (long long)c.students.size()), plural("{} task", "{} tasks", (long long)a.tasks.size()),
             span("pass", passN), span("fail", failN), span("error", errorN), span("missing", missingN),
             plural("{} file scores nothing", "{} files score nothing", (long long)c.extras.size())}) + " " +
       (c.roster.empty() ? std::string(tr("No roster: the students are the folders handed in."))
                         : fill(tr("Roster: {}, {}."), {htmlEscape(fs::path(c.rosterPath).filename().string()),
                                                         plural("{} student", "{} students", (long long)c.roster.size())})) +
       " " + tr("Each student's name links to their own section, which can be shown alone.") + "</p>\n";
  h += "<h2>" + std::string(tr("Students")) + "</h2>\n<table><tr>" +
       headings({tr("student"), tr("score"), tr("of"), verdictWord("fail"), verdictWord("error"), verdictWord("missing")}) + "</tr>\n";
  for (const std::string& st : c.students) {
    int f = 0, e = 0, mi = 0;
    for (const Result& r : rowsOf(st)) { f += r.verdict == "fail"; e += r.verdict == "error"; mi += r.verdict == "missing"; }
    h += "<tr><td><a href=\"#" + htmlEscape(anchor(st)) + "\">" + htmlEscape(st) + "</a></td><td>" + number(total(st).first) + "</td><td>" +
         number(total(st).second) + "</td><td>" + std::to_string(f) + "</td><td>" + std::to_string(e) + "</td><td>" + std::to_string(mi) +
         "</td></tr>\n";
  }
  h += "</table>\n<h2>" + std::string(tr("Tasks")) + "</h2>\n<table><tr>" +
       headings({tr("task"), tr("points"), verdictWord("pass"), verdictWord("fail"), verdictWord("missing"), verdictWord("error")}) + "</tr>\n";
  for (const Task& t : a.tasks) {
    int n[4] = {0, 0, 0, 0};
    for (const Result& r : rows)
      if (r.task == t.name) ++n[r.verdict == "pass" ? 0 : r.verdict == "fail" ? 1 : r.verdict == "missing" ? 2 : 3];
    h += "<tr><td>" + htmlEscape(t.name) + "</td><td>" + number(t.points) + "</td><td>" + std::to_string(n[0]) + "</td><td>" +
         std::to_string(n[1]) + "</td><td>" + std::to_string(n[2]) + "</td><td>" + std::to_string(n[3]) + "</td></tr>\n";
  }
  h += "</table>\n<h2>" + std::string(tr("Flags")) + "</h2>\n<p>" +
       tr("Evidence for the instructor, not verdicts: a folder or file named otherwise than asked (folder-name, file-name), copies, "
          "edited metadata, a program that is an export or carries its picture as data.") +
       "</p>\n<table><tr>" + headings({tr("student"), tr("task"), tr("file"), tr("flag")}) + "</tr>\n";
  int flagged = 0;
  for (const Result& r : rows)
    for (const std::string& f : r.flags) {
      ++flagged;
      h += "<tr><td><a href=\"#" + htmlEscape(anchor(r.student)) + "\">" + htmlEscape(r.student) + "</a></td><td>" + htmlEscape(r.task) +
           "</td><td>" + htmlEscape(r.file) + "</td><td>" + htmlEscape(f) + "</td></tr>\n";
    }
  if (!flagged) h += "<tr><td colspan=\"4\">" + std::string(tr("none")) + "</td></tr>\n";
  h += "</table>\n<h2>" + std::string(tr("Files that score nothing")) + "</h2>\n<table><tr>" +
       headings({tr("student or folder"), tr("file and why")}) + "</tr>\n";
  for (const auto& [st, what] : c.extras) h += "<tr><td>" + htmlEscape(st) + "</td><td>" + htmlEscape(what) + "</td></tr>\n";
  if (c.extras.empty()) h += "<tr><td colspan=\"2\">" + std::string(tr("none")) + "</td></tr>\n";
  return h;
}

// One student's section (report.html#student-<id> shows it alone): each task's row, and for
// every fail and error its reference, the submission and the difference as thumbnails.
// feedback: the page handed to the student (issue 46): pictures embedded, no flags (evidence for
// the instructor, naming classmates), every other student's id and name in a reason replaced.
std::string studentPart(Page& p, const std::string& st, bool feedback = false) {
  const fs::path& out = p.out;
  auto pic = [&](const std::string& href) { return feedback ? embedded(out, href) : href; };
  auto words = [&](std::string text) {
    if (!feedback) return text;
    std::vector<std::string> others;
    for (const std::string& o : p.c.students)
      if (o != st) others.push_back(o);
    for (const auto& e : p.c.roster)
      if (e.id != st && !e.name.empty()) others.push_back(e.name);
    for (const auto& [who, file] : p.c.extras)
      if (who != st) others.push_back(who);
    std::sort(others.begin(), others.end(), [](const std::string& x, const std::string& y) { return x.size() > y.size(); });
    // Whole words only (a short id "ana" is not the start of "ana.popescu"), the page's own student
    // kept (marked first), each other name a mark, then the words: no name is found inside
    // another's replacement.
    auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || (c & 0x80); };
    auto mark = [&](const std::string& name, const std::string& with) {
      for (size_t at = 0; !name.empty() && (at = text.find(name, at)) != std::string::npos;) {
        const bool whole = (at == 0 || !part(text[at - 1])) && (at + name.size() == text.size() || !part(text[at + name.size()]));
        if (!whole) { ++at; continue; }
        text.replace(at, name.size(), with);
        at += with.size();
      }
    };
    const grade::RosterEntry* self = nullptr;
    for (const auto& e : p.c.roster)
      if (e.id == st) self = &e;
    mark(st, "\x02");
    if (self && !self->name.empty()) mark(self->name, "\x03");
    for (const std::string& o : others) mark(o, "\x01");
    auto unmark = [&](const std::string& m, const std::string& with) {
      for (size_t at = 0; (at = text.find(m, at)) != std::string::npos; at += with.size()) text.replace(at, m.size(), with);
    };
    unmark("\x01", tr("another student"));
    unmark("\x02", st);
    if (self) unmark("\x03", self->name);
    return text;
  };
  std::error_code ec;
  auto referenceOf = [&](const Result& r) { return p.referenceOf(r); };
  auto rowsOf = [&](const std::string& s) -> const std::vector<Result>& { return p.rowsOf(s); };
  auto total = [&](const std::string& s) { return p.total(s); };
  std::string h;
  h += "<section class=\"student\" id=\"" + htmlEscape(anchor(st)) + "\"><h3>" +
       fill(tr("{}: {} of {}"), {htmlEscape(st), number(total(st).first), number(total(st).second)}) + "</h3>\n<table><tr>" +
       (feedback ? headings({tr("task"), tr("file"), tr("verdict"), tr("score"), tr("reason")})
                 : headings({tr("task"), tr("file"), tr("verdict"), tr("score"), tr("reason"), tr("flags")})) + "</tr>\n";
  std::string shots;
  for (const Result& r : rowsOf(st)) {
    h += "<tr><td>" + htmlEscape(r.task) + "</td><td>" + htmlEscape(r.file) + "</td><td class=\"" + r.verdict + "\">" + verdictWord(r.verdict) +
         "</td><td>" + number(r.score) + "/" + number(r.max) + "</td><td>" + htmlEscape(words(r.reason)) + "</td>" +
         (feedback ? "" : "<td>" + htmlEscape(joined(r.flags)) + "</td>") + "</tr>\n";
    if (r.verdict != "fail" && r.verdict != "error") continue;
    const std::string ref = referenceOf(r);
    std::string picture = r.picturePath;
    std::string noPicture = tr("no picture");
    if (picture.empty() && !r.submitted.empty()) {  // e.g. another variant: the file as handed in
      // Only a file of the task's size is shown as handed in (issue 44: a 216 KB PNG of 8192 x 8192
      // took 256 MB in the browser); another size is named instead.
      Image head;
      const bool read = probeImage(r.submitted.string(), head).ok;
      if (!read || !r.variant || head.width != r.variant->image.width || head.height != r.variant->image.height) {
        noPicture = read ? fill(tr("not shown: {}x{}, not the task's size"), {std::to_string(head.width), std::to_string(head.height)})
                         : std::string(tr("not shown: unreadable"));
      } else {
        picture = "diffs/" + studentName(r.student) + "/" + safeName(r.task + "-" + r.file) + "-submitted.png";
        fs::create_directories(out / "diffs" / studentName(r.student), ec);
        std::error_code e;
        fs::copy_file(r.submitted, out / picture, fs::copy_options::overwrite_existing, e);
        if (e) picture.clear();
      }
    }
    shots += "<p class=\"row-reason\"><b>" + htmlEscape(r.task) + "</b> (" + verdictWord(r.verdict) + "): " + htmlEscape(words(r.reason)) + "</p>\n"
             "<div class=\"shots\">" + figure(pic(ref), tr("reference (the task's goal)"), tr("no reference")) +
             figure(pic(picture), tr("submission"), noPicture) +
             figure(pic(r.diffPath), tr("reference | submission | difference"), tr("no difference to show")) + "</div>\n";
  }
  h += "</table>\n" + shots + "</section>\n";
  return h;
}

const char* const kStudentCss =
    ".student{border-top:2px solid #ddd;margin-top:24px}.shots{display:flex;gap:12px;align-items:flex-start;margin:4px 0 18px}"
    ".shots figure{margin:0}.shots figcaption{font-size:12px;color:#555}.thumb{max-width:220px;max-height:160px;border:1px solid #999}"
    ".thumb.wide{max-width:480px}.nopic{width:220px;height:120px;border:1px dashed #999;display:flex;align-items:center;"
    "justify-content:center;color:#777;font-size:13px}.row-reason{font-size:14px;margin:2px 0 4px}";

// feedback/<name>.html: one student's rows, reasons and pictures in one self-contained file, in
// the report's language: the page to hand to that student (report.html is the whole class's).
void writeFeedback(Page& p) {
  std::error_code ec;
  fs::create_directories(p.out / "feedback", ec);
  for (const std::string& st : p.c.students) {
    std::string h = htmlHead(p.a.name + " - " + st, kStudentCss);
    h += "<p>" + htmlEscape(fill(tr("Your feedback for {}: each task, its verdict and why; for each one that failed, the goal, "
                                    "your picture and where they differ."), {p.a.name})) + "</p>\n";
    h += studentPart(p, st, true) + "</body></html>\n";
    writeText(p.out / "feedback" / (studentName(st) + ".html"), h);
  }
}

void writeHtml(Page& p) {
  std::string h = htmlHead(p.a.name, std::string(kStudentCss) +
      "body:has(.student:target) .class,body:has(.student:target) .student:not(:target){display:none}");
  h += classPart(p);
  h += "</table>\n</div>\n<h2 class=\"class\">" + std::string(tr("Each student")) + "</h2>\n";
  for (const std::string& st : p.c.students) h += studentPart(p, st);
  h += "</body></html>\n";
  writeText(p.out / "report.html", h);
}

void printSummary(const Assignment& a, const Class& c, const std::vector<Result>& rows, const BatchOptions& opt) {
  int pass = 0, fail = 0, error = 0, missing = 0;
  for (const Result& r : rows) { pass += r.verdict == "pass"; fail += r.verdict == "fail"; error += r.verdict == "error"; missing += r.verdict == "missing"; }
  std::cout << "labgrade: "
            << fill(tr("{}: {} x {}, {}, {}, {}, {}, {}; wrote {}, totals.csv, extras.csv, results.json, report.html, feedback/"),
                    {a.name, plural("{} student", "{} students", (long long)c.students.size()),
                     plural("{} task", "{} tasks", (long long)a.tasks.size()), verdictPhrase("pass", pass), verdictPhrase("fail", fail),
                     verdictPhrase("error", error), verdictPhrase("missing", missing),
                     plural("{} extra file", "{} extra files", (long long)c.extras.size()), (fs::path(opt.out) / "grades.csv").string()})
            << "\n";
  for (const std::string& n : c.rosterNotes) std::cout << "labgrade: " << n << "\n";
  for (const std::string& w : a.warnings) std::cout << "labgrade: " << tr("warning:") << " " << w << "\n";
  if (c.roster.empty())
    std::cout << "labgrade: "
              << fill(tr("no roster: the students are the folders in {} (a student with no folder is not listed; --roster FILE lists everyone)"),
                      {oneLine(opt.submissions, 200)})
              << "\n";
  else if (c.folders > 0 && 2 * c.strangers > c.folders)
    std::cout << "labgrade: "
              << fill(tr("warning: {} of {} folders are of nobody on the roster {}: is it this class's roster, and is its "
                         "'student' column the ids the folders are named by?"),
                      {std::to_string(c.strangers), std::to_string(c.folders), oneLine(c.rosterPath, 200)})
              << "\n";
  if (!c.roster.empty())
    std::cout << "labgrade: "
              << fill(tr("roster {}: {}, {} with a folder"),
                      {oneLine(c.rosterPath, 200), plural("{} student", "{} students", (long long)c.roster.size()),
                       std::to_string(c.withFolder.size())})
              << "\n";
}

}  // namespace

void writeReports(const Assignment& a, const Class& c, const std::vector<Result>& rows, const BatchOptions& opt) {
  Page p(a, c, rows, opt.out);
  writeCsvs(p, opt.csvExcel);
  writeGradescopeOf(p);
  writeHtml(p);
  writeFeedback(p);
  printSummary(a, c, rows, opt);
}

}  // namespace lab::cls
