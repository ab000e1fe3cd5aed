// A class roster (issue 28): who is in the class, so that a student who hands in nothing is
// listed with 0, and a folder named as students name folders ("Ana Popescu" for ana.popescu) is
// graded as its student.
#pragma once
#include <string>
#include <vector>

namespace lab::grade {

struct RosterEntry {
  std::string id, name, email;  // id: what variants are drawn from (labgrade assignment --student)
};

// A CSV with a header row holding a `student` column (optional `name`, `email`), or a plain text
// file of one id per line (blank lines and lines starting with '#' skipped). Throws
// std::invalid_argument with one line naming the file and the problem (no ids, an id twice, a
// row without an id, a file over 4 MB).
// As Excel saves it, too: columns separated by ';' (a Romanian locale) or a tab, UTF-8 with or
// without a BOM, or Windows-1250; a header of several columns without `student` is refused. What
// was guessed (the separator, the encoding) is added to notes, for the summary.
std::vector<RosterEntry> loadRoster(const std::string& path, std::vector<std::string>* notes = nullptr);

// A name as students write it, for matching: case folded, diacritics removed (ş ș -> s, ă â -> a,
// é -> e, ...), spaces, dots, underscores and hyphens dropped. "Ana Popescu " -> "anapopescu".
std::string foldName(const std::string& s);
// A name's words folded and sorted, for a name in either order: "Bîrsan Ana-Maria" and
// "Ana-Maria Bîrsan" -> "ana birsan maria".
std::string nameWords(const std::string& s);
// ASCII letters in lower case, everything else as it is ("Lab1.C" -> "lab1.c"): file names and
// CSV headers compared as Windows compares them.
std::string lowerAscii(std::string s);

// Which roster entry a submission folder belongs to.
struct FolderMatch {
  int entry = -1;       // index into the roster, -1: none (or several)
  bool exact = false;   // the folder is the id itself
  std::vector<int> several;  // the entries it matches when it matches more than one
  int closest = -1;     // not on the roster: the entry whose id is plausibly meant (-1: none)
};
FolderMatch matchFolder(const std::vector<RosterEntry>& roster, const std::string& folder);

}  // namespace lab::grade
