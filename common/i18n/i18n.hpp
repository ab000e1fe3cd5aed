// The students' language (issue 32): every user-visible string goes through tr(); the English
// text is the msgid, po/ro.po holds the Romanian (the source of truth), compiled by msgfmt at
// build time into the .mo catalogue that is built into every program (cmake/EmbedBytes.cmake),
// so that a program needs no file and no installed locale to speak Romanian (the Windows zip
// neither). po/gl-course-labs.pot is what xgettext extracts (keywords tr, LAB_TEXT, LAB_SCENE:4,
// LAB_MAIN:1: po/extract.sh); the tests fail when it is out of date or ro.po is incomplete.
// Numbers keep the C locale's decimal point: only the words are translated.
#pragma once
#include <initializer_list>
#include <string>
#include <vector>

namespace lab {

// The languages the suite speaks: "en" (the msgids) and "ro".
bool knownLanguage(const std::string& lang);
// The language gettext would pick from the environment: LANGUAGE (a colon list; its first known
// entry) unless the locale is C / POSIX, else LC_ALL, LC_MESSAGES, LANG, the first one set;
// "ro_RO.UTF-8" and "ro" are Romanian, anything else English. getenv is the lookup (a test passes
// its own).
std::string languageFromEnvironment(const char* (*getenv)(const char*) = nullptr);
// Sets the language every tr() answers in ("en" or "ro"; std::invalid_argument otherwise).
void setLanguage(const std::string& lang);
const std::string& language();
// The language of a command line: its --lang (or --lang=), else the environment's; sets it. An
// empty string, or the one-line error for a --lang value that is not en or ro. Read before the
// parser is built, so that its help and messages are already in the language.
std::string chooseLanguage(int argc, char** argv);

// The text in the current language: the catalogue's translation, or msgid itself (English, or a
// string with no entry). The pointer stays valid for the program's life.
const char* tr(const char* msgid);
std::string tr(const std::string& msgid);
// The Romanian of msgid whatever the language chosen (the glossary pairs both), or msgid.
std::string romanianOf(const std::string& msgid);
// A translated pattern with its values: each "{}" replaced by the next value, in order (the words
// around a number move with the language; the number keeps its C-locale form). A translation
// writes "{de}" where Romanian needs "de" after a whole number of 20 or more ("{} {de}pixeli":
// "19 pixeli", "20 de pixeli", "101 pixeli"); it is empty after any other value.
std::string fill(const std::string& pattern, std::initializer_list<std::string> values);

// A count with its noun in the current language: plural("{} student", "{} students", n) fills n
// into the form its number takes, as ngettext picks it: English 1 / other; Romanian (po/ro.po's
// Plural-Forms) "1 student", "2 studenți" (0 and 2..19 after each hundred), "20 de studenți".
// xgettext reads it as an ngettext (keyword plural:1,2).
std::string plural(const char* singular, const char* pluralForm, long long n);
// The same form for n, with `shown` filled in instead of n ("2.5 points": the form of 2).
std::string plural(const char* singular, const char* pluralForm, long long n, const std::string& shown);
// Which of Romanian's three forms a number takes (0, 1, 2): po/ro.po's Plural-Forms formula.
int romanianPluralForm(long long n);

// The catalogue's entries (msgid -> msgstr) as read from a .mo file's bytes; false on a file that
// is not one (a test's own bytes, the built-in catalogue).
bool readMo(const std::string& bytes, void (*entry)(const std::string& id, const std::string& str, void*), void* user);

// "Did you mean ...?" (issue 46): Levenshtein's distance of two words (bytes), and the candidate
// closest to `word` when it is close (at most a quarter of the shorter's length, at least 1, 2 for
// words of 6 or more), else "". A student's typo, an instructor's roster id.
size_t editDistance(const std::string& a, const std::string& b);
std::string closestWord(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace lab

// LAB_TEXT("text"): a string marked for the catalogue where it is written (a table's entry) and
// translated with tr() where it is shown.
#define LAB_TEXT(s) s
