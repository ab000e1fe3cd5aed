// labgrade's handling of text from a submission and from a roster (issues 26 and 28): names as
// students write them, the roster's two formats, one clean line of at most 300 characters, file
// names of a safe length, key names in any case.
#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tools/grade.hpp"
#include "tools/report.hpp"
#include "tools/roster.hpp"
#include "tools/run_program.hpp"

using namespace lab::grade;
using namespace lab::report;
namespace fs = std::filesystem;

TEST(Roster, FoldsNamesAsStudentsWriteThem) {
  EXPECT_EQ(foldName("Ana Popescu "), "anapopescu");
  EXPECT_EQ(foldName("ANA_POPESCU"), "anapopescu");
  EXPECT_EQ(foldName("ana-popescu"), "anapopescu");
  EXPECT_EQ(foldName("ana.popescu"), "anapopescu");
  // Romanian both ways (cedilla and comma below), upper and lower case
  EXPECT_EQ(foldName("IOANA ŞTEFĂNESCU"), "ioanastefanescu");
  EXPECT_EQ(foldName("Ștefan Țurcanu"), "stefanturcanu");
  EXPECT_EQ(foldName("Îndrăgită Â"), "indragitaa");
  EXPECT_EQ(foldName("ŁUKASZ Dvořák Müller"), "lukaszdvorakmuller");
  EXPECT_EQ(foldName("Иван"), "Иван");  // another script is kept as it is, not dropped
  EXPECT_NE(foldName("ana popescu"), foldName("ana popescu2"));
}

TEST(Roster, MatchesAFolderToOneStudent) {
  const std::vector<RosterEntry> r = {{"ana.popescu", "Ana Popescu", ""}, {"ioana.s", "Ioana Ştefănescu", ""},
                                      {"mihai.ionescu", "", ""}, {"dan1", "Dan Pop", ""}, {"dan2", "Dan Pop", ""}};
  FolderMatch m = matchFolder(r, "ana.popescu");
  EXPECT_EQ(m.entry, 0);
  EXPECT_TRUE(m.exact);
  m = matchFolder(r, "Ana Popescu");
  EXPECT_EQ(m.entry, 0);
  EXPECT_FALSE(m.exact);
  EXPECT_EQ(matchFolder(r, "IOANA_STEFANESCU ").entry, 1);  // by the name
  EXPECT_EQ(matchFolder(r, "Mihai-Ionescu").entry, 2);      // by the id
  m = matchFolder(r, "dan pop");                            // two students of one name: neither
  EXPECT_EQ(m.entry, -1);
  EXPECT_EQ(m.several, (std::vector<int>{3, 4}));
  m = matchFolder(r, "mihai.ionscu");                       // a typo: not graded, the id named
  EXPECT_EQ(m.entry, -1);
  EXPECT_EQ(m.closest, 2);
  m = matchFolder(r, "stranger");
  EXPECT_EQ(m.entry, -1);
  EXPECT_EQ(m.closest, -1);
}

namespace {
// The roster of a file holding `text`, the file removed whatever loadRoster does.
std::vector<RosterEntry> rosterOf(const std::string& name, const std::string& text, std::vector<std::string>* notes = nullptr) {
  const fs::path p = fs::temp_directory_path() / ("grade-text-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p, std::ios::binary) << text;
  struct Remove {
    fs::path p;
    ~Remove() { std::error_code ec; fs::remove(p, ec); }
  } remove{p};
  return loadRoster(p.string(), notes);
}
}  // namespace

TEST(Roster, ReadsACsvOrAListOfIds) {
  // A spreadsheet's CSV: a byte-order mark, a header in another case, quotes, CRLF.
  auto csv = rosterOf("a.csv", "\xEF\xBB\xBFName,Student,email\r\n\"Popescu, Ana\",ana.popescu,a@x\r\nIoana,ioana,\r\n");
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv[0].id, "ana.popescu");
  EXPECT_EQ(csv[0].name, "Popescu, Ana");
  EXPECT_EQ(csv[0].email, "a@x");
  EXPECT_EQ(csv[1].id, "ioana");
  auto list = rosterOf("b.txt", "# the class\nana\n\n  radu  \n");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].id, "radu");
  EXPECT_THROW(rosterOf("c.txt", "ana\nana\n"), std::invalid_argument);           // listed twice
  EXPECT_THROW(rosterOf("d.csv", "student,name\n,Nobody\n"), std::invalid_argument);  // no id
  EXPECT_THROW(rosterOf("e.txt", "# nobody\n\n"), std::invalid_argument);          // empty
  EXPECT_THROW(rosterOf("f.csv", "id,name\nana,Ana\n"), std::invalid_argument);    // no student column
  EXPECT_THROW(loadRoster("/nonexistent/roster.csv"), std::invalid_argument);
}

// Issue 46: rosters as Excel saves them in a Romanian locale, and names surname first.
TEST(Roster, ReadsExcelsRomanianCsv) {
  std::vector<std::string> notes;
  // ';' between columns, a BOM, CRLF, a ';' inside quotes
  auto semi = rosterOf("s.csv", "\xEF\xBB\xBFstudent;name;email\r\nana.popescu;\"Popescu; Ana\";a@x\r\nradu;Radu Vasile;\r\n", &notes);
  ASSERT_EQ(semi.size(), 2u);
  EXPECT_EQ(semi[0].id, "ana.popescu");
  EXPECT_EQ(semi[0].name, "Popescu; Ana");
  EXPECT_EQ(semi[1].name, "Radu Vasile");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("separated by ';'"), std::string::npos);
  // a tab
  auto tab = rosterOf("t.csv", "student\tname\nana\tAna\n");
  ASSERT_EQ(tab.size(), 1u);
  EXPECT_EQ(tab[0].name, "Ana");
  // Windows-1250: "Ştefănescu" as Excel writes it (Ş 0xAA, ă 0xE3), said in a note
  notes.clear();
  auto cp = rosterOf("w.csv", "student;name\nioana;Ioana \xAAtef\xE3nescu\n", &notes);
  ASSERT_EQ(cp.size(), 1u);
  EXPECT_EQ(cp[0].name, "Ioana \xC5\x9E" "tef\xC4\x83nescu");
  EXPECT_EQ(notes.size(), 2u);  // the encoding and the separator
  // a header of several columns, none 'student': one line, not a class of "student;name" ids
  try {
    rosterOf("h.csv", "id;name\nana;Ana\n");
    ADD_FAILURE() << "a header without 'student' was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no 'student' column"), std::string::npos) << e.what();
  }
}

TEST(Roster, NamesInEitherOrder) {
  const std::vector<RosterEntry> r = {{"ana.birsan", "Ana-Maria Bîrsan", ""}, {"andrei.popa", "Andrei Popa", ""},
                                      {"ion", "Ion Ion", ""}};
  EXPECT_EQ(nameWords("Bîrsan Ana-Maria"), "ana birsan maria");
  EXPECT_EQ(matchFolder(r, "Bîrsan Ana-Maria").entry, 0);  // surname first, as the catalogue lists it
  EXPECT_EQ(matchFolder(r, "BIRSAN_ANA_MARIA").entry, 0);
  EXPECT_EQ(matchFolder(r, "Popa_Andrei").entry, 1);
  EXPECT_FALSE(matchFolder(r, "Popa_Andrei").exact);
  EXPECT_EQ(matchFolder(r, "Popa").entry, -1);  // one word is not a name
  EXPECT_EQ(matchFolder(r, "Ion Ion").entry, 2);
}

TEST(SubmissionText, OneCleanLine) {
  EXPECT_EQ(oneLine("a\x1b[31mred\x07\rb\nc"), "a\\x1b[31mred\\x07\\x0db\\x0ac");
  const std::string long40k(40000, 'A');
  const std::string cut = oneLine(long40k);
  EXPECT_EQ(cut, std::string(300, 'A') + "...");
  // cut after whole characters: 300 letters of two bytes each stay valid UTF-8
  std::string s;
  for (int i = 0; i < 400; ++i) s += "ş";
  const std::string t = oneLine(s);
  EXPECT_EQ(t.size(), 600u + 3u);
  EXPECT_EQ(t.substr(0, 2), "ş");
  EXPECT_EQ(oneLine("caf\xe9"), "caf\xEF\xBF\xBD");  // not UTF-8: U+FFFD
  EXPECT_EQ(csvField("\x1b[2Jname"), "\\x1b[2Jname");
  EXPECT_EQ(csvField("=HYPERLINK(1)"), "'=HYPERLINK(1)");
}

TEST(SubmissionText, SafeNamesOfASafeLength) {
  const std::string a(247, 'a'), b = std::string(246, 'a') + "b";
  EXPECT_LE(safeName(a).size(), 110u);
  EXPECT_NE(safeName(a), safeName(b));  // they differ past the cut: the hash tells them apart
  EXPECT_EQ(safeName("ana.popescu"), "ana.popescu");
  EXPECT_NE(safeName(".hidden"), ".hidden");
  EXPECT_NE(safeName("a b"), safeName("a_b"));
  std::string ro;
  for (int i = 0; i < 120; ++i) ro += "ş";
  EXPECT_LE(safeName(ro).size(), 110u);
}

// Issue 44: the second hostile review's escaping findings (13, 14, C1).
TEST(SubmissionText, XmlForbiddenCharactersDropped) {
  // U+FFFE and U+FFFF are valid UTF-8 but not XML characters: replaced, as controls are
  EXPECT_EQ(htmlEscape("a\xEF\xBF\xBE" "b\xEF\xBF\xBF" "c"), "a\xEF\xBF\xBD" "b\xEF\xBF\xBD" "c");
  EXPECT_EQ(htmlEscape("\xEF\xBF\xBD ok"), "\xEF\xBF\xBD ok");  // U+FFFD itself stays
  EXPECT_EQ(htmlEscape("\xEF\xBF\xBE").find("\xEF\xBF\xBE"), std::string::npos);
}

TEST(SubmissionText, CsvForSpreadsheetsThatSplitOnSemicolons) {
  EXPECT_EQ(csvField("a;b"), "\"a;b\"");                    // quoted: one cell in Romanian Excel too
  EXPECT_EQ(csvField("ok;=HYPERLINK(1)"), "\"ok;'=HYPERLINK(1)\"");
  EXPECT_EQ(csvField("x,+1"), "\"x,'+1\"");
  EXPECT_EQ(csvField("a\tb"), "a\\x09b");                  // a tab is a control: written as \x09
  EXPECT_EQ(csvField("3 pixels; 5%"), "\"3 pixels; 5%\"");  // a space after the separator: text
}

TEST(SubmissionText, C1ControlsAreWrittenOut) {
  // U+009B (CSI) is ESC [ to many terminals
  EXPECT_EQ(oneLine("a\xC2\x9B" "31mred"), "a\\u009b31mred");
  EXPECT_EQ(csvField("a\xC2\x85" "b"), "a\\u0085b");
  EXPECT_EQ(oneLine("\xC2\xA0ş"), "\xC2\xA0ş");  // U+00A0 and letters stay
}

TEST(SubmissionText, StudentNamesAreUniqueByConstruction) {
  const std::string ana = "Ana Popescu", mallory = safeName(ana);  // "Ana_Popescu-<hash>"
  setStudentNames({ana, mallory, "b", "b c"});
  EXPECT_NE(studentName(ana), studentName(mallory));
  EXPECT_EQ(studentName(mallory), mallory);        // a name safeName keeps is kept
  EXPECT_EQ(studentName(ana), mallory + ".2");     // the changed one moves aside
  EXPECT_EQ(studentName("b"), "b");
  EXPECT_EQ(studentName("b c"), safeName("b c"));
  EXPECT_EQ(studentName("not given"), safeName("not given"));
  setStudentNames({});
}

TEST(SubmissionText, KeyNamesInAnyCase) {
  EXPECT_EQ(checkKeys("<Up><DOWN>x<space>"), "");
  EXPECT_EQ(checkKeys("a<b"), "");       // a lone '<' is the key '<'
  EXPECT_EQ(checkKeys("<lt>"), "");
  EXPECT_NE(checkKeys("<Upp>").find("unknown key name '<Upp>'"), std::string::npos);
  EXPECT_NE(checkKeys(std::string(1001, 'a')).find("at most 1000"), std::string::npos);
  EXPECT_EQ(checkKeys(std::string(1000, 'a')), "");
}
