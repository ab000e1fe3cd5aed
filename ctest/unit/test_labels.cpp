// Issue 32: labels in Romanian. English labels keep ImGui's ProggyClean (the references); in
// Romanian they are DejaVu Sans, built in, which must have every letter the catalogue uses, and
// must draw ș ț with their comma below and ă Ă with their breve (not the bare s, t, a).
#include <gtest/gtest.h>

#include <string>

#include "common/app/text.hpp"
#include "common/i18n/i18n.hpp"

namespace lab {
extern const unsigned char kRomanianMo[];
extern const unsigned long kRomanianMoSize;
}  // namespace lab

namespace {
struct English {  // every test leaves the language as it found it: English
  ~English() { lab::setLanguage("en"); }
};
// The pixels a one-line label changes on a white 60 x 30 image, its baseline 10 pixels up.
lab::Image drawn(const std::string& text, lab::Box* box = nullptr) {
  lab::Image img;
  img.width = 60;
  img.height = 30;
  img.pixels.assign(60 * 30 * 4, 255);
  const auto boxes = lab::drawLabels(img, {lab::Label{5, 10, text, {0, 0, 0, 1}}});
  if (box && !boxes.empty()) *box = boxes[0];
  return img;
}
int inked(const lab::Image& img, int row0, int row1) {  // dark pixels in rows [row0, row1)
  int n = 0;
  for (int y = row0; y < row1; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y)[0] < 128;
  return n;
}
}  // namespace

TEST(Labels, Utf8IsReadACodePointAtATime) {
  const std::string s = "a\xC8\x99\xE2\x80\x94\xC3";  // a, ș (U+0219), an em dash, a cut-off byte
  size_t i = 0;
  EXPECT_EQ(lab::nextCodePoint(s, i), 0x61u);
  EXPECT_EQ(lab::nextCodePoint(s, i), 0x219u);
  EXPECT_EQ(lab::nextCodePoint(s, i), 0x2014u);
  EXPECT_EQ(lab::nextCodePoint(s, i), 0xFFFDu);
  EXPECT_EQ(i, s.size());
  i = 0;
  EXPECT_EQ(lab::nextCodePoint("\xC0\xAF", i), 0xFFFDu);  // an overlong '/' is not one
}

TEST(Labels, TheRomanianFontHasEveryLetterOfTheCatalogue) {
  English restore;
  lab::setLanguage("ro");
  struct Seen {
    int entries = 0;
    std::string missing;
  } seen;
  ASSERT_TRUE(lab::readMo(std::string(reinterpret_cast<const char*>(lab::kRomanianMo), lab::kRomanianMoSize),
                          [](const std::string&, const std::string& str, void* user) {
                            auto& s = *static_cast<Seen*>(user);
                            ++s.entries;
                            for (bool mono : {false, true})  // DejaVu Sans and DejaVu Sans Mono
                              for (unsigned cp : lab::missingGlyphs(str, mono))
                                if (s.missing.size() < 200) s.missing += std::to_string(cp) + " in \"" + str.substr(0, 40) + "\"; ";
                          },
                          &seen));
  EXPECT_GT(seen.entries, 300);
  EXPECT_EQ(seen.missing, "");
  // ProggyClean (English) has no ș: the reason the Romanian labels need their own font.
  lab::setLanguage("en");
  EXPECT_EQ(lab::missingGlyphs("\xC8\x99"), std::vector<unsigned>{0x219u});
}

TEST(Labels, CommaBelowAndBreveAreDrawn) {
  English restore;
  lab::setLanguage("ro");
  // The baseline is image row 30 - 10 = 20: s and ș have the same ink above it, ș has a comma below.
  const lab::Image s = drawn("s"), sc = drawn("\xC8\x99"), t = drawn("t"), tc = drawn("\xC8\x9B");
  EXPECT_EQ(inked(s, 21, 30), 0);
  EXPECT_GT(inked(sc, 21, 30), 0);
  EXPECT_EQ(inked(t, 21, 30), 0);
  EXPECT_GT(inked(tc, 21, 30), 0);
  EXPECT_EQ(inked(s, 0, 21), inked(sc, 0, 21));
  // A and Ă: the same letter, the breve above it (rows above A's top).
  lab::Box a, ab;
  drawn("A", &a);
  drawn("\xC4\x82", &ab);
  EXPECT_LT(ab.y0, a.y0);
  EXPECT_EQ(ab.y1, a.y1);
  // English labels are ProggyClean's 13 px, as every reference was drawn.
  lab::setLanguage("en");
  lab::Box en;
  drawn("Ab", &en);
  EXPECT_FLOAT_EQ(lab::labelWidth("Ab"), 14.0f);  // ProggyClean: 7 px a letter
}

// A monospace label (a code listing's line, a matrix's row) keeps its columns in Romanian too:
// DejaVu Sans Mono, every letter as wide as every other; DejaVu Sans is proportional. English
// draws both with ProggyClean (7 px a letter), as every reference was drawn.
TEST(Labels, MonospaceLabelsKeepTheirColumnsInRomanian) {
  English restore;
  lab::setLanguage("ro");
  EXPECT_LT(lab::labelWidth("iiii"), lab::labelWidth("MMMM"));  // proportional
  EXPECT_FLOAT_EQ(lab::labelWidth("iiii", true), lab::labelWidth("MMMM", true));
  EXPECT_FLOAT_EQ(lab::labelWidth("\xC8\x99\xC8\x9B\xC4\x83 ", true), lab::labelWidth("abcd", true));  // ș ț ă and a space
  EXPECT_GT(lab::labelWidth("glPopMatrix ();", true), 0.0f);
  auto inkWidth = [](bool mono) {  // the drawn box of "iiii", white 200 x 30 image
    lab::Image img;
    img.width = 200;
    img.height = 30;
    img.pixels.assign(200 * 30 * 4, 255);
    const lab::Box b = lab::drawLabels(img, {lab::Label{5, 10, "iiii", {0, 0, 0, 1}, mono}})[0];
    return b.x1 - b.x0;
  };
  EXPECT_GT(inkWidth(true), inkWidth(false));  // monospace i's take a full cell each
  lab::setLanguage("en");
  EXPECT_FLOAT_EQ(lab::labelWidth("iiii", true), 28.0f);
  EXPECT_FLOAT_EQ(lab::labelWidth("iiii"), 28.0f);
}
