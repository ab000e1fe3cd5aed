/* A stand-in for the few GLUT calls an exported program makes (--export-glut), for tests without a
 * display and without OSMesa: glutCreateWindow opens an EGL compatibility-profile context on
 * Mesa's surfaceless platform, drawing into a framebuffer object of the window's size (24 depth
 * and 8 stencil bits, as a freeglut window would have); glutMainLoop calls the reshape and display
 * callbacks once, reads the pixels back and writes them as a PNG (libpng). Compiled against
 * freeglut's own header, so every signature is the real one; the program's gl* and glu* calls go
 * through GLVND's libOpenGL to the current context. Two ways to use it:
 *
 *   one program:  cc -std=c99 prog.c glut_standin.c -lEGL -lOpenGL -lGLU -lpng -lm
 *                 GLUT_STANDIN_OUT=prog.png ./prog        (glutMainLoop writes it, then exits)
 *   many (runner): cc -std=c99 -DGLUT_STANDIN_RUNNER glut_standin.c -o runner -rdynamic -ldl -Wl,--no-as-needed \
 *                    -lEGL -lOpenGL -lGLU -lpng -lm
 *                 cc -std=c99 -shared -fPIC prog.c -o prog.so
 *                 ./runner a.so a.png b.so b.png ...
 *   The runner loads Mesa's driver once (most of a small program's run) and runs each program's
 *   main in a fresh context of its own; glutMainLoop returns to the runner instead of exiting. */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/freeglut.h>
#include <GL/glext.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef GLUT_STANDIN_RUNNER
#include <dlfcn.h>
#include <setjmp.h>
static jmp_buf back_to_runner;
static int program_failed;
#endif

static int width = 300, height = 300;
static void (*display)(void);
static void (*reshape)(int, int);
static const char* out_path;
static EGLDisplay egl_display = EGL_NO_DISPLAY;
static EGLContext egl_context = EGL_NO_CONTEXT;

static void fail(const char* why) {
  fprintf(stderr, "glut stand-in: %s\n", why);
#ifdef GLUT_STANDIN_RUNNER
  program_failed = 1;
  longjmp(back_to_runner, 1);
#else
  exit(3);
#endif
}

void glutInit(int* argc, char** argv) { (void)argc; (void)argv; }
void glutInitDisplayMode(unsigned int mode) { (void)mode; }
void glutInitWindowPosition(int x, int y) { (void)x; (void)y; }
void glutInitWindowSize(int w, int h) { width = w; height = h; }
int glutCreateWindow(const char* title) {
  static const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                   EGL_NONE};
  GLuint fbo, color, depth;
  (void)title;
  if (egl_display == EGL_NO_DISPLAY) {
    PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLint major, minor;
    if (!getPlatformDisplay) fail("EGL has no eglGetPlatformDisplayEXT");
    egl_display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (egl_display == EGL_NO_DISPLAY || !eglInitialize(egl_display, &major, &minor) || !eglBindAPI(EGL_OPENGL_API))
      fail("no EGL surfaceless display");
  }
  /* A fresh context for each window: a program starts from GL's initial state. */
  egl_context = eglCreateContext(egl_display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (egl_context == EGL_NO_CONTEXT || !eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context))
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

/* The window's pixels as an RGB PNG (what a window shows: no alpha). */
static void write_window(const char* out) {
  png_image image = {0};
  unsigned char* pixels = malloc((size_t)width * (size_t)height * 4);
  unsigned char* rgb = malloc((size_t)width * (size_t)height * 3);
  size_t i;
  if (!pixels || !rgb) fail("out of memory");
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  for (i = 0; i < (size_t)width * (size_t)height; ++i) {
    rgb[i * 3] = pixels[i * 4];
    rgb[i * 3 + 1] = pixels[i * 4 + 1];
    rgb[i * 3 + 2] = pixels[i * 4 + 2];
  }
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)width;
  image.height = (png_uint_32)height;
  image.format = PNG_FORMAT_RGB;
  /* The framebuffer's row 0 is the bottom row: a negative stride writes it last. */
  if (!png_image_write_to_file(&image, out, 0, rgb, -(png_int_32)(width * 3), NULL)) {
    fprintf(stderr, "glut stand-in: cannot write %s: %s\n", out, image.message);
    free(pixels);
    free(rgb);
    fail("no picture");
  }
  free(pixels);
  free(rgb);
}

void glutMainLoop(void) {
  if (!out_path) fail("set GLUT_STANDIN_OUT to the .png to write");
  if (egl_context == EGL_NO_CONTEXT) fail("glutMainLoop before glutCreateWindow");
  if (reshape) reshape(width, height);
  if (display) display();
  write_window(out_path);
#ifdef GLUT_STANDIN_RUNNER
  longjmp(back_to_runner, 1);
#else
  exit(0);
#endif
}

#ifndef GLUT_STANDIN_RUNNER
/* One program: the output path comes from the environment before its main runs. */
__attribute__((constructor)) static void standin_out(void) { out_path = getenv("GLUT_STANDIN_OUT"); }
#else
/* runner PROG.so OUT.png ...: each program's main, in turn; exit 1 when any of them failed. */
int main(int argc, char** argv) {
  int i, failures = 0;
  if (argc < 3 || argc % 2 == 0) {
    fprintf(stderr, "usage: runner PROG.so OUT.png [PROG.so OUT.png ...]\n");
    return 2;
  }
  for (i = 1; i + 1 < argc; i += 2) {
    void* lib = dlopen(argv[i], RTLD_NOW | RTLD_LOCAL);
    int (*program_main)(int, char**);
    char* args[2];
    if (!lib) {
      fprintf(stderr, "glut runner: %s\n", dlerror());
      ++failures;
      continue;
    }
    program_main = (int (*)(int, char**))dlsym(lib, "main");
    width = 300;
    height = 300;
    display = NULL;
    reshape = NULL;
    out_path = argv[i + 1];
    program_failed = 0;
    args[0] = argv[i];
    args[1] = NULL;
    if (!program_main) {
      fprintf(stderr, "glut runner: %s has no main\n", argv[i]);
      program_failed = 1;
    } else if (setjmp(back_to_runner) == 0) {
      program_main(1, args);
      fprintf(stderr, "glut runner: %s returned from main without glutMainLoop\n", argv[i]);
      program_failed = 1;
    }
    if (program_failed) ++failures;
    if (egl_context != EGL_NO_CONTEXT) {
      eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(egl_display, egl_context);
      egl_context = EGL_NO_CONTEXT;
    }
    dlclose(lib);
  }
  return failures ? 1 : 0;
}
#endif
