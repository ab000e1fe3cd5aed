// Issue 32: the language chosen as gettext chooses it from the environment, the built-in
// catalogue read from msgfmt's .mo bytes, and tr() answering in the language set.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <map>
#include <string>

#include "common/ff/print.hpp"
#include "common/ff/procedures.hpp"
#include "common/i18n/i18n.hpp"

namespace {
std::map<std::string, std::string> env;
const char* fake(const char* name) {
  const auto it = env.find(name);
  return it == env.end() ? nullptr : it->second.c_str();
}
std::string pick(std::map<std::string, std::string> e) {
  env = std::move(e);
  return lab::languageFromEnvironment(fake);
}
}  // namespace

TEST(I18n, TheEnvironmentAsGettextReadsIt) {
  EXPECT_EQ(pick({}), "en");
  EXPECT_EQ(pick({{"LANG", "ro_RO.UTF-8"}}), "ro");
  EXPECT_EQ(pick({{"LANG", "ro"}}), "ro");
  EXPECT_EQ(pick({{"LANG", "de_DE.UTF-8"}}), "en");             // no German: the msgids
  EXPECT_EQ(pick({{"LANG", "C"}, {"LANGUAGE", "ro"}}), "en");    // the C locale ignores LANGUAGE
  EXPECT_EQ(pick({{"LANG", "C.UTF-8"}, {"LANGUAGE", "ro"}}), "en");
  EXPECT_EQ(pick({{"LANG", "en_US.UTF-8"}, {"LANGUAGE", "fr:ro:en"}}), "ro");  // the first known entry
  EXPECT_EQ(pick({{"LANG", "ro_RO.UTF-8"}, {"LANGUAGE", "en"}}), "en");
  EXPECT_EQ(pick({{"LC_ALL", "ro_RO.UTF-8"}, {"LANG", "en_US.UTF-8"}}), "ro");  // LC_ALL first
  EXPECT_EQ(pick({{"LC_MESSAGES", "en_GB.UTF-8"}, {"LANG", "ro_RO.UTF-8"}}), "en");
  EXPECT_EQ(pick({{"LC_ALL", ""}, {"LANG", "ro_RO@euro"}}), "ro");  // an empty variable is unset
}

TEST(I18n, TrAnswersInTheLanguageSet) {
  lab::setLanguage("ro");
  EXPECT_STREQ(lab::tr("Usage"), "Utilizare");
  EXPECT_STREQ(lab::tr("quit"), "ieșire");  // UTF-8, comma-below s
  EXPECT_STREQ(lab::tr("no such message"), "no such message");
  EXPECT_EQ(lab::tr(std::string("Options")), "Opțiuni");
  lab::setLanguage("en");
  EXPECT_STREQ(lab::tr("Usage"), "Usage");
  EXPECT_THROW(lab::setLanguage("fr"), std::invalid_argument);
  EXPECT_EQ(lab::language(), "en");
}

// Counts take the form their number asks for: English 1 / other; Romanian (Plural-Forms of
// po/ro.po) 1 student, 2..19 studenți (and 0, and 101..119 ...), 20 de studenți (and 100, 120).
TEST(I18n, PluralFormsFollowTheNumber) {
  for (const auto& [n, form] : std::vector<std::pair<long long, int>>{
           {1, 0}, {0, 1}, {2, 1}, {19, 1}, {20, 2}, {21, 2}, {99, 2}, {100, 2}, {101, 1}, {119, 1}, {120, 2}, {-1, 0}, {-5, 1}})
    EXPECT_EQ(lab::romanianPluralForm(n), form) << n;
  EXPECT_EQ(lab::plural("{} file", "{} files", 1), "1 file");
  EXPECT_EQ(lab::plural("{} file", "{} files", 0), "0 files");
  EXPECT_EQ(lab::plural("{} file", "{} files", 3), "3 files");
  lab::setLanguage("ro");
  EXPECT_EQ(lab::plural("{} student", "{} students", 1), "1 student");
  EXPECT_EQ(lab::plural("{} student", "{} students", 3), "3 studenți");
  EXPECT_EQ(lab::plural("{} student", "{} students", 20), "20 de studenți");
  EXPECT_EQ(lab::plural("{} student", "{} students", 112), "112 studenți");
  EXPECT_EQ(lab::plural("{} error", "{} error", 2), "2 erori");
  EXPECT_EQ(lab::plural("no such {}", "no such {}s", 2), "no such 2s");  // no entry: the English forms
  EXPECT_STREQ(lab::tr("{} file"), "{} fișier");                       // tr of a plural's msgid: its first form
  lab::setLanguage("en");
}

TEST(I18n, ReadsMoBytesInEitherOrderAndRefusesOthers) {
  // A .mo of one message ("a" -> "b") written by hand in both byte orders: magic, revision 0,
  // N = 1, the originals' table at 28, the translations' at 36, no hash table; the strings at 44.
  auto mo = [](bool big) {
    std::string b;
    auto word = [&](uint32_t v) {
      for (int k = 0; k < 4; ++k) b += char(big ? (v >> (24 - 8 * k)) & 0xFF : (v >> (8 * k)) & 0xFF);
    };
    for (uint32_t v : {0x950412deu, 0u, 1u, 28u, 36u, 0u, 0u, 1u, 44u, 1u, 46u}) word(v);
    b += "a";
    b += '\0';
    b += "b";
    b += '\0';
    return b;
  };
  for (bool big : {false, true}) {
    std::map<std::string, std::string> got;
    EXPECT_TRUE(lab::readMo(mo(big), [](const std::string& id, const std::string& str, void* u) {
      (*static_cast<std::map<std::string, std::string>*>(u))[id] = str;
    }, &got)) << big;
    EXPECT_EQ(got, (std::map<std::string, std::string>{{"a", "b"}})) << big;
  }
  auto none = [](const std::string&, const std::string&, void*) {};
  EXPECT_FALSE(lab::readMo("not a catalogue at all, not at all", none, nullptr));
  std::string cut = mo(false);
  cut.resize(40);  // the tables point past the end
  EXPECT_FALSE(lab::readMo(cut, none, nullptr));
}

// The C code an export writes keeps its statements and speaks the run's language in its comments
// (lab::ff::translateComments; the comments are catalogue messages: po/code_comments.py).
TEST(I18n, CodeCommentsAreTranslatedAndTheCodeIsNot) {
  const std::string halve = lab::ff::halveProcedure().definition;
  const std::string floor = "    glNormal3f (0.0, 1.0, 0.0);  /* the floor faces up */\n    glBegin (GL_QUADS);\n";
  const std::string unknown = "int n;  /* no message says this */\n";
  EXPECT_EQ(lab::ff::translateComments(halve), halve);  // English: as written
  EXPECT_EQ(lab::ff::translateComments(floor), floor);
  lab::setLanguage("ro");
  EXPECT_EQ(lab::ff::translateComments(floor), "    glNormal3f (0.0, 1.0, 0.0);  /* podeaua privește în sus */\n    glBegin (GL_QUADS);\n");
  EXPECT_EQ(lab::ff::translateComments(unknown), unknown);  // no translation: as written
  const std::string ro = lab::ff::translateComments(halve);
  EXPECT_EQ(ro.find("/* Nivelul mipmap următor: fiecare texel e media (rotunjită) a celor 2 x 2 texeli de deasupra lui. */\n"), 0u) << ro;
  EXPECT_EQ(ro.substr(ro.find("*/")), halve.substr(halve.find("*/")));  // the function itself unchanged
  // A long comment is wrapped under its "/*", each line within the original's width.
  const std::string block = "/* The next mipmap level: each texel the mean (rounded) of the 2 x 2 texels above it. */";
  const std::string wide = lab::ff::translateComments("                        x = 1;  " + block);
  EXPECT_EQ(wide,  // 134 columns on one line: wrapped at 116, its continuation under the "/*"
            "                        x = 1;  /* Nivelul mipmap următor: fiecare texel e media (rotunjită) a celor 2 x 2 texeli\n"
            "                                 * de deasupra lui. */");
  EXPECT_EQ(lab::ff::translateComments("        x = 1;  " + block),  // 118 columns: one line still
            "        x = 1;  /* Nivelul mipmap următor: fiecare texel e media (rotunjită) a celor 2 x 2 texeli de deasupra lui. */");
  EXPECT_EQ(lab::ff::translateComments("x = 1;  " + block),
            "x = 1;  /* Nivelul mipmap următor: fiecare texel e media (rotunjită) a celor 2 x 2 texeli de deasupra lui. */");
  const std::string ground = lab::ff::translateComments(
      "/* The ground (5.4): the square -half..half of the plane y = 0, cut into n x n quads, each\n"
      " * counter-clockwise seen from above. GL lights the vertices only (Gouraud), so a light's cone\n"
      " * or its falloff shows on a floor cut this finely, and not on one big quad. */\nvoid ground (float half, int n)\n");
  EXPECT_EQ(ground.find("/* Solul (5.4): pătratul -half..half al planului y = 0"), 0u) << ground;
  EXPECT_NE(ground.find("\n * "), std::string::npos) << ground;
  EXPECT_NE(ground.find(" */\nvoid ground (float half, int n)\n"), std::string::npos) << ground;
  for (size_t b = 0, e; b < ground.size(); b = e + 1) {
    e = ground.find('\n', b);
    if (e == std::string::npos) e = ground.size();
    size_t chars = 0;  // UTF-8 characters, not bytes
    for (size_t i = b; i < e; ++i) chars += (static_cast<unsigned char>(ground[i]) & 0xC0) != 0x80;
    EXPECT_LE(chars, 100u) << ground.substr(b, e - b);
  }
  lab::setLanguage("en");
}

// Romanian's "de" after a number from 20 on, written "{de}" in a translation (fill).
TEST(I18n, FillPutsDeAfterTwentyAndMore) {
  for (const auto& [n, said] : std::vector<std::pair<std::string, std::string>>{
           {"1", "1 pixel"}, {"19", "19 pixeli"}, {"20", "20 de pixeli"}, {"100", "100 de pixeli"}, {"101", "101 pixeli"},
           {"119", "119 pixeli"}, {"120", "120 de pixeli"}, {"2.5", "2.5 pixeli"}, {"-40", "-40 de pixeli"}, {"x", "x pixeli"}})
    EXPECT_EQ(lab::fill(n == "1" ? "{} pixel" : "{} {de}pixeli", {n}), said) << n;
  EXPECT_EQ(lab::fill("{} {de}pixeli din {} {de}desenați", {"3", "2000"}), "3 pixeli din 2000 de desenați");
  EXPECT_EQ(lab::fill("int p1[] = {150, 100}; {}", {"x"}), "int p1[] = {150, 100}; x");  // the text's own braces
  EXPECT_EQ(lab::fill("{} and {}", {"a"}), "a and {}");                                 // a hole with no value left
}
