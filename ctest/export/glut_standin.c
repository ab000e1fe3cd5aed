/* A stand-in for the few GLUT calls an exported program makes (--export-glut), for tests without a
 * display: glutCreateWindow opens an OSMesa compatibility context of the window's size,
 * glutMainLoop calls the reshape and display callbacks once and writes the pixels to
 * $GLUT_STANDIN_OUT as a binary PPM (top row first), then exits. Compiled against freeglut's
 * own header, so every signature is the real one. */
#include <GL/osmesa.h>
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static int width = 300, height = 300;
static void (*display)(void);
static void (*reshape)(int, int);
static OSMesaContext context;
static unsigned char* pixels;

void glutInit(int* argc, char** argv) { (void)argc; (void)argv; }
void glutInitDisplayMode(unsigned int mode) { (void)mode; }
void glutInitWindowPosition(int x, int y) { (void)x; (void)y; }
void glutInitWindowSize(int w, int h) { width = w; height = h; }
int glutCreateWindow(const char* title) {
  (void)title;
  context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  pixels = malloc((size_t)width * (size_t)height * 4);
  if (!context || !pixels || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, width, height)) {
    fprintf(stderr, "glut stand-in: no OSMesa context\n");
    exit(3);
  }
  glViewport(0, 0, width, height);
  return 1;
}
void glutDisplayFunc(void (*f)(void)) { display = f; }
void glutReshapeFunc(void (*f)(int, int)) { reshape = f; }
void glutSwapBuffers(void) {}
void glutPostRedisplay(void) {}
void glutMainLoop(void) {
  const char* out = getenv("GLUT_STANDIN_OUT");
  FILE* f;
  int x, y;
  if (reshape) reshape(width, height);
  if (display) display();
  glFinish();
  if (!out || !(f = fopen(out, "wb"))) {
    fprintf(stderr, "glut stand-in: set GLUT_STANDIN_OUT to a writable .ppm path\n");
    exit(3);
  }
  fprintf(f, "P6\n%d %d\n255\n", width, height);
  for (y = height - 1; y >= 0; --y) /* OSMesa's row 0 is the bottom row */
    for (x = 0; x < width; ++x) fwrite(pixels + ((size_t)y * (size_t)width + (size_t)x) * 4, 1, 3, f);
  fclose(f);
  exit(0);
}
