// Scene labels, drawn on the CPU into the read-back image. English labels use Dear ImGui's
// built-in pixel font (ProggyClean, 13 px: the references are drawn with it); in Romanian
// (issue 32) the labels use DejaVu Sans at 13 px, built into the program, which has ă â î ș ț
// (comma below) and their capitals, and DejaVu Sans Mono for a monospace label (a listing's
// line, a matrix's row: ProggyClean is of fixed width, DejaVu Sans is not). The same code serves the modern render, the legacy twin,
// headless runs and window screenshots, so labels never make two renders of one scene differ.
// Label texts are UTF-8.
#pragma once
#include <string>
#include <vector>

#include "common/image/image.hpp"
#include "common/app/scene.hpp"

struct ImFont;
struct ImFontAtlas;

namespace lab {

// Returns each label's box: the pixels it changed lie inside (a student program draws no labels:
// the grader leaves these boxes out, from the screenshot's "lab:labels").
// `outside` (when given) gets the text of every label whose letters run past the picture's edge
// (drawn cut off: a label too long for its place, e.g. a longer translation).
std::vector<Box> drawLabels(Image& img, const std::vector<Label>& labels, std::vector<std::string>* outside = nullptr);
float labelWidth(const std::string& text, bool monospace = false);  // pixels, in the current language's font
constexpr float kLabelHeight = 13.0f;

// The code points the Romanian font is loaded with (ImGui's range pairs, 0-terminated): Latin-1,
// Latin Extended-A (ă â î), ș ț with comma below, dashes, Romanian quotes, Greek.
const unsigned short* unicodeGlyphRanges();
// Adds DejaVu Sans (monospace: DejaVu Sans Mono) at `pixels` to an ImGui atlas (the window's, for
// the panel in Romanian; the monospace one for its code view).
ImFont* addUnicodeFont(ImFontAtlas& atlas, float pixels, bool monospace = false);
// The characters of `text` (UTF-8) the label font of the current language has no glyph for;
// bytes that are not UTF-8 count as U+FFFD.
std::vector<unsigned> missingGlyphs(const std::string& text, bool monospace = false);
// The next code point of UTF-8 `s` at `i` (advanced past it); U+FFFD for a malformed byte.
unsigned nextCodePoint(const std::string& s, size_t& i);

}  // namespace lab
