// The legacy twins: the course's own fixed-function code for every scene of the chapter, drawn
// in an OSMesa compatibility context. This is the oracle that proves the shaders reproduce
// OpenGL's definitions, and the code a student sees in the notes. No glad here: <GL/gl.h>.
#include <GL/gl.h>
#include <GL/glu.h>

#include "labs/primitives/scenes.hpp"

namespace primitives {

// 1.1 — init() and desen() of the course's first program, as printed.
void legacyIntro(const IntroParams& p, lab::Frame& f) {
  glViewport(0, 0, f.width, f.height);
  glClearColor(1.0, 1.0, 1.0, 0.0);  // init
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 1200.0, 0.0, 700.0);
  glClear(GL_COLOR_BUFFER_BIT);      // main() wrote glClearColor(GL_COLOR_BUFFER_BIT)
  glPointSize(p.pointSize);

  glColor3f(0.0, 0.0, 1.0);  // desen: the points, blue
  glBegin(GL_POINTS);
  glVertex2i(20, 20);
  glVertex2i(21, 21);
  glVertex2i(22, 22);
  glVertex2i(23, 23);
  glVertex2i(24, 24);
  glVertex2i(27, 27);
  glVertex2i(100, 100);
  glEnd();
  glColor3f(1.0, 0.0, 0.0);  // the line strip, red
  glBegin(GL_LINE_STRIP);
  glVertex2i(0, 0);
  glVertex2i(200, 100);
  glVertex2i(300, 120);
  glVertex2i(255, 290);
  glEnd();
  glColor3f(0.0, 1.0, 0.0);  // the separate segments, green
  glBegin(GL_LINES);
  glVertex2i(400, 400);
  glVertex2i(600, 500);
  glVertex2i(700, 520);
  glVertex2i(655, 690);
  glEnd();
  glFlush();
}

}  // namespace primitives
