/* labglut's text: GLUT's bitmap fonts, drawn as freeglut draws them (glBitmap at the raster
 * position, which each glyph moves on by its width), and its stroke fonts (below), so that a
 * program labelling its picture with glutBitmapString or glutStrokeString is graded on the
 * picture it shows in a freeglut window.
 *
 *   glutBitmapCharacter (font, c)  one glyph at the raster position (glRasterPos*), then the
 *                                  position moves right by its width; codes 1..255
 *   glutBitmapString (font, s)     the glyphs of s; '\n' goes back to where the line started and
 *                                  down one font height
 *   glutBitmapWidth / Length / Height   a glyph's width, a string's widest line, the font height
 *
 * The glyphs (labglut_fonts.h, written at build time by labglut_fonts.py) are the X11 fonts GLUT's
 * were made from, laid out as GLUT lays them out; ctest/run/freeglut_fonts.c compares them with
 * freeglut's own, glyph by glyph, and ctest/run/freeglut_shapes.sh a picture of all seven with a
 * freeglut window's. */
#include <GL/freeglut.h>
#include <stdio.h>

#include "labglut_fonts.h"

/* The fonts' handles: freeglut's header names a font by the address of one of these
 * (GLUT_BITMAP_8_BY_13 is &glutBitmap8By13); what they hold does not matter. */
void* glutBitmap8By13;
void* glutBitmap9By15;
void* glutBitmapHelvetica10;
void* glutBitmapHelvetica12;
void* glutBitmapHelvetica18;
void* glutBitmapTimesRoman10;
void* glutBitmapTimesRoman24;

/* A handle that names no font of the kind asked for: freeglut warns and draws nothing; so does
 * labglut, once a run. */
static void not_a_font(const char* function, void* id, const char* kind) {
  static int warned;
  if (!warned++)
    fprintf(stderr, "labglut: %s: %p is not one of the %s fonts: nothing drawn, as in freeglut\n", function, id, kind);
}

static const struct labglut_bitmap_font* bitmap_font(void* id, const char* function) {
  if (id == GLUT_BITMAP_8_BY_13) return &fixed_8x13;
  if (id == GLUT_BITMAP_9_BY_15) return &fixed_9x15;
  if (id == GLUT_BITMAP_HELVETICA_10) return &helvetica_10;
  if (id == GLUT_BITMAP_HELVETICA_12) return &helvetica_12;
  if (id == GLUT_BITMAP_HELVETICA_18) return &helvetica_18;
  if (id == GLUT_BITMAP_TIMES_ROMAN_10) return &times_roman_10;
  if (id == GLUT_BITMAP_TIMES_ROMAN_24) return &times_roman_24;
  not_a_font(function, id, "GLUT_BITMAP_* (a stroke font?)");
  return NULL;
}

/* glBitmap reads the glyph as GLUT packs it: one bit a pixel, most significant first, rows of
 * whole bytes. The unpack state the program set is kept aside and put back. */
static void begin_glyphs(void) {
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

/* One glyph: its image with the baseline yorig rows up, drawn where the raster position is, which
 * then moves right by the glyph's width. */
static float glyph(const struct labglut_bitmap_font* font, unsigned char c) {
  const float width = font->widths[c];
  glBitmap(font->widths[c], font->height, 0.0f, font->yorig, width, 0.0f, font->bits + font->starts[c]);
  return width;
}

void glutBitmapCharacter(void* id, int character) {
  const struct labglut_bitmap_font* font = bitmap_font(id, "glutBitmapCharacter");
  if (!font || character < 1 || character > 255) return;
  begin_glyphs();
  glyph(font, (unsigned char)character);
  glPopClientAttrib();
}

void glutBitmapString(void* id, const unsigned char* string) {
  const struct labglut_bitmap_font* font = bitmap_font(id, "glutBitmapString");
  float line = 0.0f;  /* how far the raster position moved along this line */
  if (!font || !string || !*string) return;
  begin_glyphs();
  for (; *string; ++string) {
    if (*string == '\n') {  /* back to the line's start, one font height down */
      glBitmap(0, 0, 0.0f, 0.0f, -line, (float)-font->height, NULL);
      line = 0.0f;
    } else {
      line += glyph(font, *string);
    }
  }
  glPopClientAttrib();
}

int glutBitmapWidth(void* id, int character) {
  const struct labglut_bitmap_font* font = bitmap_font(id, "glutBitmapWidth");
  return font && character >= 1 && character <= 255 ? font->widths[character] : 0;
}

int glutBitmapLength(void* id, const unsigned char* string) {
  const struct labglut_bitmap_font* font = bitmap_font(id, "glutBitmapLength");
  int widest = 0, line = 0;
  if (!font || !string) return 0;
  for (; *string; ++string) {
    if (*string == '\n') {
      if (line > widest) widest = line;
      line = 0;
    } else {
      line += font->widths[*string];
    }
  }
  return line > widest ? line : widest;
}

int glutBitmapHeight(void* id) {
  const struct labglut_bitmap_font* font = bitmap_font(id, "glutBitmapHeight");
  return font ? font->height : 0;
}

/* ---- the stroke fonts ------------------------------------------------------------------------------
 * GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN: each glyph a few GL_LINE_STRIPs in the font's own
 * units (about 119 high: glScalef makes them any size), drawn where the modelview puts them, which
 * then moves right by the glyph's advance (glTranslatef), as freeglut does; the strips are
 * freeglut's own (labglut_strokes.h). glutSetOption (GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 1) draws a
 * point at every vertex too. */
#include "labglut_strokes.h"

void* glutStrokeRoman;
void* glutStrokeMonoRoman;
int labglut_stroke_join_dots; /* GLUT_STROKE_FONT_DRAW_JOIN_DOTS, set by glutSetOption */

static const struct labglut_stroke_font* stroke_font(void* id, const char* function) {
  if (id == GLUT_STROKE_ROMAN) return &stroke_roman;
  if (id == GLUT_STROKE_MONO_ROMAN) return &stroke_mono_roman;
  not_a_font(function, id, "GLUT_STROKE_* (a bitmap font?)");
  return NULL;
}

/* One glyph's strips at the origin, then the origin moved to where the next glyph starts; the
 * advance (0 for a code with no glyph, which draws nothing and moves nothing). */
static float stroke(const struct labglut_stroke_font* font, int c, int dots) {
  const struct labglut_stroke_char* ch = &font->chars[c];
  int s, v;
  if (!ch->drawn) return 0.0f;
  for (s = 0; s < ch->count; ++s) {
    const int first = font->strips[ch->first + s][0], n = font->strips[ch->first + s][1];
    glBegin(GL_LINE_STRIP);
    for (v = 0; v < n; ++v) glVertex2f(font->xy[2 * (first + v)], font->xy[2 * (first + v) + 1]);
    glEnd();
    if (dots) {
      glBegin(GL_POINTS);
      for (v = 0; v < n; ++v) glVertex2f(font->xy[2 * (first + v)], font->xy[2 * (first + v) + 1]);
      glEnd();
    }
  }
  glTranslatef(ch->right, 0.0f, 0.0f);
  return ch->right;
}

void glutStrokeCharacter(void* id, int character) {
  const struct labglut_stroke_font* font = stroke_font(id, "glutStrokeCharacter");
  if (!font || character < 0 || character >= font->count) return;
  stroke(font, character, labglut_stroke_join_dots);
}

void glutStrokeString(void* id, const unsigned char* string) {
  const struct labglut_stroke_font* font = stroke_font(id, "glutStrokeString");
  float line = 0.0f;  /* how far the origin moved along this line */
  if (!font || !string) return;
  for (; *string; ++string) {
    if (*string >= font->count) continue;
    if (*string == '\n') {  /* back to the line's start, one font height down */
      glTranslatef(-line, -font->height, 0.0f);
      line = 0.0f;
    } else {
      line += stroke(font, *string, 0);  /* freeglut's glutStrokeString draws no join dots */
    }
  }
}

GLfloat glutStrokeWidthf(void* id, int character) {
  const struct labglut_stroke_font* font = stroke_font(id, "glutStrokeWidth");
  if (!font || character < 0 || character >= font->count || !font->chars[character].drawn) return 0.0f;
  return font->chars[character].right;
}

int glutStrokeWidth(void* id, int character) { return (int)(glutStrokeWidthf(id, character) + 0.5f); }

GLfloat glutStrokeLengthf(void* id, const unsigned char* string) {
  const struct labglut_stroke_font* font = stroke_font(id, "glutStrokeLength");
  float widest = 0.0f, line = 0.0f;
  if (!font || !string) return 0.0f;
  for (; *string; ++string) {
    if (*string >= font->count) continue;
    if (*string == '\n') {
      if (line > widest) widest = line;
      line = 0.0f;
    } else if (font->chars[*string].drawn) {
      line += font->chars[*string].right;
    }
  }
  return line > widest ? line : widest;
}

int glutStrokeLength(void* id, const unsigned char* string) { return (int)(glutStrokeLengthf(id, string) + 0.5f); }

GLfloat glutStrokeHeight(void* id) {
  const struct labglut_stroke_font* font = stroke_font(id, "glutStrokeHeight");
  return font ? font->height : 0.0f;
}
