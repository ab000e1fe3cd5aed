/* freeglut_fonts: labglut's seven bitmap fonts held against freeglut's own, glyph by glyph.
 *
 * freeglut keeps its fonts in libglut.so as SFG_Font records (freeglut 3.x, fg_internal.h: name,
 * count, height, glyphs, xorig, yorig; a glyph is its width, then its rows bottom first), exported
 * as fgFontFixed8x13 ... fgFontTimesRoman24. This program opens the library, reads them, and
 * compares every code 1..255 with labglut_fonts.h (written from today's X11 fonts by
 * common/glut/labglut_fonts.py): the same height and baseline everywhere, the same width for every
 * code, the same pixels except in the glyphs the X fonts redrew after GLUT's copy was taken. Those
 * are listed here for printable ASCII, and no glyph anywhere may differ by more than MAX_PIXELS:
 * a glyph placed one row or one column off differs in every glyph.
 * Exit 0 pass, 1 fail, 77 skip (no freeglut library). */
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#include "labglut_fonts.h"

#define MAX_PIXELS 26

typedef struct {
  char* name;
  int count, height;
  const unsigned char** glyphs;
  float xorig, yorig;
} freeglut_font;

static int bits_set(unsigned v) {
  int n = 0;
  for (; v; v >>= 1) n += v & 1;
  return n;
}

int main(void) {
  static const struct {
    const char* symbol;
    const struct labglut_bitmap_font* ours;
    const char* ascii_redrawn; /* printable ASCII glyphs today's X font draws otherwise */
  } fonts[] = {
      {"fgFontFixed8x13", &fixed_8x13, "'*-BD`"},       {"fgFontFixed9x15", &fixed_9x15, "$'*7BDEF`"},
      {"fgFontHelvetica10", &helvetica_10, "`"},        {"fgFontHelvetica12", &helvetica_12, ""},
      {"fgFontHelvetica18", &helvetica_18, ""},         {"fgFontTimesRoman10", &times_roman_10, "`"},
      {"fgFontTimesRoman24", &times_roman_24, "'/`"},
  };
  /* freeglut3-dev's link name, then the library's own names (Debian 12: libglut.so.3.12). */
  void* lib = dlopen("libglut.so", RTLD_NOW | RTLD_LOCAL);
  int failed = 0;
  size_t f;
  if (!lib) lib = dlopen("libglut.so.3.12", RTLD_NOW | RTLD_LOCAL);
  if (!lib) lib = dlopen("libglut.so.3", RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    printf("skip: freeglut's library does not open: %s\n", dlerror());
    return 77;
  }
  for (f = 0; f < sizeof fonts / sizeof fonts[0]; ++f) {
    const freeglut_font* theirs = (const freeglut_font*)dlsym(lib, fonts[f].symbol);
    const struct labglut_bitmap_font* ours = fonts[f].ours;
    char redrawn[256] = "";
    int c, worst = 0, others = 0;
    if (!theirs || theirs->count != 256) {
      printf("skip: freeglut's library has no font %s as freeglut 3.x lays it out\n", fonts[f].symbol);
      return 77;
    }
    if (theirs->height != ours->height || theirs->yorig != ours->yorig || theirs->xorig != 0.0f) {
      printf("FAIL: %s: height %d, baseline %g in freeglut; labglut's %s: %d, %g\n", fonts[f].symbol, theirs->height,
             theirs->yorig, ours->name, ours->height, ours->yorig);
      failed = 1;
      continue;
    }
    for (c = 1; c < 256; ++c) {
      const unsigned char* g = theirs->glyphs[c];
      const unsigned char* o = ours->bits + ours->starts[c];
      int i, pixels = 0, bytes = (g[0] + 7) / 8 * theirs->height;
      if (g[0] != ours->widths[c]) {
        printf("FAIL: %s: code %d is %d wide in freeglut, %d in labglut\n", fonts[f].symbol, c, g[0], ours->widths[c]);
        failed = 1;
        continue;
      }
      for (i = 0; i < bytes; ++i) pixels += bits_set(g[1 + i] ^ o[i]);
      if (!pixels) continue;
      if (pixels > worst) worst = pixels;
      if (c >= 32 && c < 127)
        redrawn[strlen(redrawn)] = (char)c;
      else
        ++others;
    }
    if (strcmp(redrawn, fonts[f].ascii_redrawn) != 0 || worst > MAX_PIXELS) {
      printf("FAIL: %s: printable glyphs unlike freeglut's: \"%s\" (expected \"%s\"), the worst %d pixels (at most %d)\n",
             fonts[f].symbol, redrawn, fonts[f].ascii_redrawn, worst, MAX_PIXELS);
      failed = 1;
    } else {
      printf("ok: %s: as freeglut's but for \"%s\" and %d Latin-1 glyphs redrawn since (at most %d pixels each)\n",
             fonts[f].symbol, redrawn, others, worst);
    }
  }
  return failed;
}
