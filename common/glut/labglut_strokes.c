/* labglut_strokes OUT.h: writes GLUT's two stroke fonts (GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN)
 * as C arrays for labgrade's GLUT, read at build time from the freeglut library this machine has
 * (Debian's freeglut3-dev, MIT licence), so that a student's glutStrokeCharacter draws exactly
 * the line strips it draws under freeglut.
 *
 * Why from the library: GLUT's stroke glyphs are Hershey-like strokes with GLUT's own margins and
 * advances (Right), which no other public font reproduces; labglut's bitmap fonts, by contrast,
 * are made from the X11 fonts GLUT's were made from (labglut_fonts.py). freeglut 3.x exports the
 * two fonts as fgStrokeRoman and fgStrokeMonoRoman, laid out as in its fg_internal.h (below).
 * Exit 0 with OUT.h written whole, 1 with one line on stderr. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct { float X, Y; } stroke_vertex;                      /* SFG_StrokeVertex */
typedef struct { int Number; const stroke_vertex* Vertices; } stroke_strip;  /* SFG_StrokeStrip */
typedef struct { float Right; int Number; const stroke_strip* Strips; } stroke_char;  /* SFG_StrokeChar */
typedef struct {                                                  /* SFG_StrokeFont */
  const char* Name;
  int Quantity;
  float Height;
  const stroke_char** Characters;
} stroke_font;

static int write_font(FILE* out, const stroke_font* f, const char* name) {
  int c, s, v, vertices = 0, strips = 0;
  /* Every vertex of the font in one array, every strip as (first vertex, count), every code as
   * (advance, first strip, count). */
  fprintf(out, "static const float %s_xy[] = {\n", name);
  for (c = 0; c < f->Quantity; ++c) {
    const stroke_char* ch = f->Characters[c];
    if (!ch) continue;
    for (s = 0; s < ch->Number; ++s)
      for (v = 0; v < ch->Strips[s].Number; ++v) {
        fprintf(out, "%.9g,%.9g,%s", (double)ch->Strips[s].Vertices[v].X, (double)ch->Strips[s].Vertices[v].Y,
                ++vertices % 8 ? "" : "\n");
      }
  }
  fprintf(out, "0};\nstatic const int %s_strips[][2] = {\n", name);
  vertices = 0;
  for (c = 0; c < f->Quantity; ++c) {
    const stroke_char* ch = f->Characters[c];
    if (!ch) continue;
    for (s = 0; s < ch->Number; ++s) {
      fprintf(out, "{%d,%d},%s", vertices, ch->Strips[s].Number, ++strips % 8 ? "" : "\n");
      vertices += ch->Strips[s].Number;
    }
  }
  fprintf(out, "{0,0}};\nstatic const struct labglut_stroke_char %s_chars[%d] = {\n", name, f->Quantity);
  strips = 0;
  for (c = 0; c < f->Quantity; ++c) {
    const stroke_char* ch = f->Characters[c];
    if (!ch) {
      fprintf(out, "{0,0,0,-1},\n");  /* a code with no glyph: freeglut draws nothing */
      continue;
    }
    fprintf(out, "{%.9gf,%d,%d,1},\n", (double)ch->Right, strips, ch->Number);
    strips += ch->Number;
  }
  fprintf(out, "};\nstatic const struct labglut_stroke_font %s = {\"%s\", %d, %.9gf, %s_chars, %s_strips, %s_xy};\n", name,
          f->Name ? f->Name : name, f->Quantity, (double)f->Height, name, name, name);
  return ferror(out) ? -1 : 0;
}

int main(int argc, char** argv) {
  static const char* const libraries[] = {"libglut.so", "libglut.so.3.12", "libglut.so.3"};
  const stroke_font *roman, *mono;
  void* lib = NULL;
  char tmp[4096];
  FILE* out;
  size_t i;
  if (argc != 2) {
    fprintf(stderr, "usage: labglut_strokes OUT.h\n");
    return 1;
  }
  for (i = 0; i < sizeof libraries / sizeof libraries[0] && !lib; ++i) lib = dlopen(libraries[i], RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    fprintf(stderr, "labglut_strokes: freeglut's library does not open (install freeglut3-dev): %s\n", dlerror());
    return 1;
  }
  roman = (const stroke_font*)dlsym(lib, "fgStrokeRoman");
  mono = (const stroke_font*)dlsym(lib, "fgStrokeMonoRoman");
  if (!roman || !mono || roman->Quantity <= 0 || roman->Quantity > 256 || mono->Quantity <= 0 || mono->Quantity > 256) {
    fprintf(stderr, "labglut_strokes: freeglut's library has no stroke fonts as freeglut 3.x lays them out\n");
    return 1;
  }
  snprintf(tmp, sizeof tmp, "%s.tmp", argv[1]);
  out = fopen(tmp, "w");
  if (!out) {
    fprintf(stderr, "labglut_strokes: cannot write %s\n", tmp);
    return 1;
  }
  fprintf(out, "/* GLUT's stroke fonts, written by common/glut/labglut_strokes.c from this machine's freeglut\n"
               " * at build time: do not edit. */\n"
               "struct labglut_stroke_char { float right; int first, count, drawn; };\n"
               "struct labglut_stroke_font { const char* name; int count; float height;\n"
               "                             const struct labglut_stroke_char* chars; const int (*strips)[2];\n"
               "                             const float* xy; };\n");
  if (write_font(out, roman, "stroke_roman") || write_font(out, mono, "stroke_mono_roman") || fclose(out)) {
    fprintf(stderr, "labglut_strokes: cannot write %s\n", tmp);
    remove(tmp);
    return 1;
  }
  if (rename(tmp, argv[1])) {  /* never a half-written header for the compiler */
    fprintf(stderr, "labglut_strokes: cannot write %s\n", argv[1]);
    remove(tmp);
    return 1;
  }
  return 0;
}
