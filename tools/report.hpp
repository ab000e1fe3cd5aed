// What labgrade writes, whichever grader made the rows (batch: a folder of screenshots; batch
// --assignment: a class against its tasks): text made safe for each format, and one writer per
// file format that both graders share (CSV, Gradescope's JSON, the HTML page's frame).
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace lab::report {

// ---- Text from a submission, made safe for where it goes ----
// One line of at most `limit` characters: valid UTF-8, control characters (ESC, BEL, CR, a
// newline, ...) written as \xNN, cut with "..." past the limit.
std::string oneLine(const std::string& raw, size_t limit = 300);
// A CSV cell: quoted where needed, a formula (=, +, -, @ first) neutralised, controls as \xNN.
std::string csvField(const std::string& raw);
// HTML (and XML) text: valid UTF-8, markup characters escaped, controls XML forbids replaced.
std::string htmlEscape(const std::string& raw);
std::string base64(const std::string& bytes);
// A file name made of [A-Za-z0-9._-] for a student or a file, unique: a name that had to
// change gets a tag of the real name's hash.
std::string safeName(const std::string& real);
// The output name of each student of one run (gradescope/<name>.json, diffs/<name>/, the report's
// anchor): safeName's, unique by construction (issue 44: a folder named "Ana_Popescu-12ae425c",
// safeName's own name for "Ana Popescu", took her files). Names that safeName keeps as they are
// come first; a changed name that is already taken gets ".2", ".3", ... setStudentNames is
// called once per run, before any thread grades; studentName of an id not given is safeName's.
void setStudentNames(std::vector<std::string> ids);
std::string studentName(const std::string& id);
// A score as people write it: 2, 2.5 (never 2.000000).
std::string number(double v);
// Flags joined with "; ".
std::string joined(const std::vector<std::string>& items, const std::string& sep = "; ");

// ---- Files ----
// Written whole or not at all (common/image/files.hpp); throws std::runtime_error naming the file.
void writeText(const std::filesystem::path& p, const std::string& text);

// A CSV table: a header line, then rows whose cells go through csvField.
class Csv {
public:
  // excel (--csv-excel): ';' between cells and a UTF-8 BOM first, as Excel in a Romanian locale
  // opens a file in columns and with ș ă right; ',' and no BOM otherwise (for scripts).
  explicit Csv(const std::vector<std::string>& header, bool excel = false);
  void row(const std::vector<std::string>& cells);
  const std::string& text() const { return text_; }

private:
  std::string text_;
  char sep_ = ',';
};

// Gradescope's format: one test per graded item, out of its points.
struct Test {
  std::string name;
  double score = 0, max = 0;
  std::string verdict, reason;  // "pass", "fail", "error", "missing"; why
  std::vector<std::string> flags;
};
struct Student {
  std::string id;
  std::vector<Test> tests;
};
// gradescope/<safeName(id)>.json for each student and results.json for the class, both of one
// schema: {"student", "score", "max_score", "tests": [{"name", "score", "max_score", "status",
// "output"}]}; results.json is {"assignment": title (when there is one), "students": [...]}.
void writeGradescope(const std::filesystem::path& out, const std::string& title, const std::vector<Student>& students);

// The start of a report page: its title, the style both reports share, and `css` of its own; the
// page's lang is the language the report is written in (labgrade --lang).
std::string htmlHead(const std::string& title, const std::string& css);
// A verdict ("pass", "fail", "error", "missing", "warn") as a report page shows it, in the
// language chosen; the CSV and JSON files keep the English word (other tools read them).
std::string verdictWord(const std::string& verdict);
// "3 fail": a count of one verdict, its word in the language chosen and in the form the number
// takes ("1 eroare", "3 erori", "20 de erori"); any other verdict as "3 <verdict>".
std::string verdictPhrase(const std::string& verdict, int count);
// "<span class="fail">3 fail</span>": verdictPhrase in a page's summary, its CSS class English.
std::string verdictCount(const std::string& verdict, int count);
// A table's header cells: <th>text</th> each, escaped.
std::string headings(std::initializer_list<std::string> cells);

}  // namespace lab::report
