/* A stand-in for the few GLUT calls an exported program makes (--export-glut), for tests without a
 * display and without OSMesa: glutCreateWindow opens an EGL compatibility-profile context on
 * Mesa's surfaceless platform, drawing into a framebuffer object of the window's size (24 depth
 * and 8 stencil bits, as a freeglut window would have); glutMainLoop calls the reshape and display
 * callbacks once, reads the pixels back and writes them to $GLUT_STANDIN_OUT as a PNG (libpng),
 * then exits. Compiled against freeglut's own header, so every signature is the real one; the
 * program's gl* and glu* calls go through GLVND's libOpenGL to the current context.
 *   cc -std=c99 prog.c glut_standin.c -lEGL -lOpenGL -lGLU -lpng -lm */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/freeglut.h>
#include <GL/glext.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

static int width = 300, height = 300;
static void (*display)(void);
static void (*reshape)(int, int);

static void fail(const char* why) {
  fprintf(stderr, "glut stand-in: %s\n", why);
  exit(3);
}

void glutInit(int* argc, char** argv) { (void)argc; (void)argv; }
void glutInitDisplayMode(unsigned int mode) { (void)mode; }
void glutInitWindowPosition(int x, int y) { (void)x; (void)y; }
void glutInitWindowSize(int w, int h) { width = w; height = h; }
int glutCreateWindow(const char* title) {
  static const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                   EGL_NONE};
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  EGLDisplay d;
  EGLContext c;
  GLuint fbo, color, depth;
  EGLint major, minor;
  (void)title;
  if (!getPlatformDisplay) fail("EGL has no eglGetPlatformDisplayEXT");
  d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor) || !eglBindAPI(EGL_OPENGL_API))
    fail("no EGL surfaceless display");
  c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c))
    fail("no EGL compatibility-profile context");
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("incomplete framebuffer");
  /* A window's context starts with the viewport and scissor box on the whole window. */
  glViewport(0, 0, width, height);
  glScissor(0, 0, width, height);
  return 1;
}
void glutDisplayFunc(void (*f)(void)) { display = f; }
void glutReshapeFunc(void (*f)(int, int)) { reshape = f; }
void glutSwapBuffers(void) {}
void glutPostRedisplay(void) {}
void glutMainLoop(void) {
  const char* out = getenv("GLUT_STANDIN_OUT");
  png_image image = {0};
  unsigned char* pixels = malloc((size_t)width * (size_t)height * 4);
  if (!pixels) fail("out of memory");
  if (reshape) reshape(width, height);
  if (display) display();
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (!out) fail("set GLUT_STANDIN_OUT to the .png to write");
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)width;
  image.height = (png_uint_32)height;
  image.format = PNG_FORMAT_RGB; /* what a window shows: no alpha */
  {
    /* RGBA rows to RGB; the framebuffer's row 0 is the bottom row, so a negative stride. */
    unsigned char* rgb = malloc((size_t)width * (size_t)height * 3);
    size_t i;
    if (!rgb) fail("out of memory");
    for (i = 0; i < (size_t)width * (size_t)height; ++i) {
      rgb[i * 3] = pixels[i * 4];
      rgb[i * 3 + 1] = pixels[i * 4 + 1];
      rgb[i * 3 + 2] = pixels[i * 4 + 2];
    }
    if (!png_image_write_to_file(&image, out, 0, rgb, -(png_int_32)(width * 3), NULL)) {
      fprintf(stderr, "glut stand-in: cannot write %s: %s\n", out, image.message);
      exit(3);
    }
    free(rgb);
  }
  free(pixels);
  exit(0);
}
