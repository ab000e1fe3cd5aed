// Issue 32: the language chosen as gettext chooses it from the environment, the built-in
// catalogue read from msgfmt's .mo bytes, and tr() answering in the language set.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include <map>
#include <string>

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
