// The printer: the model's calls written out as the course writes them (section 1.1's style:
// `glColor3f (0.0, 0.0, 1.0);`), with the current values. --print-gl prints a scene's frame;
// --export-glut wraps it into a complete freeglut program (init / desen / main). GL-free.
#pragma once
#include <string>

#include "common/ff/model.hpp"

namespace lab::ff {

// The calls of one frame (init section, then the display section), as C statements.
std::string printGl(const FrameDesc& frame, int width, int height);

struct ExportOptions {
  std::string title = "lab";
  std::string header;  // more comment lines (the scene's description, its parameters)
};
// A self-contained C program (C99 and C++) in the course's shape: #include <GL/freeglut.h>,
// init (), desen (), main () with glutInit ... glutMainLoop; textures as arrays.
std::string exportGlut(const FrameDesc& frame, int width, int height, const ExportOptions& o);

// A number as printed code writes it: the shortest text that reads back as the same float, with a
// decimal point (3.5, 70.0, 0.1); for the arguments of a Procedure's call.
std::string cNumber(float x);
std::string cDouble(double x);  // the same for a double: the shortest text strtod reads back exactly

// C code's comments in the run's language (issue 32): each /* ... */ whose words (its lines
// stripped, a continuation's leading "*" dropped, joined by spaces) have a translation, rewritten
// and wrapped as it was; the rest as written. The definitions an export writes go through it (their
// comments are messages: po/code_comments.py).
std::string translateComments(const std::string& code);

// GL names, for printing and for the panel.
std::string enumName(const char* context, unsigned value);

}  // namespace lab::ff
