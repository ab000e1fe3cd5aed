// The glossary of the notes' terms (issue 32): `--glossary` prints it, docs/glosar.md is its
// Romanian output.
#pragma once
#include <string>
#include <vector>

namespace lab {

struct GlossaryEntry {
  const char* term;   // "term: what it means", English: the catalogue's msgid
  const char* gl;     // the GL names it goes with, "-" for none
  const char* where;  // "chapter scene, scene (section); chapter scene (section)"
};
const std::vector<GlossaryEntry>& glossary();
// The table in Markdown, sorted by the Romanian term; its words in the language chosen.
std::string glossaryMarkdown();

}  // namespace lab
