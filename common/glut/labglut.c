/* labglut: the GLUT a student's program is graded with (`labgrade run`; the export tests run every
 * exported program through it too). A program written for freeglut (course section 1.1:
 * glutInit ... glutCreateWindow, init (), glutDisplayFunc (desen), glutMainLoop) is compiled
 * against freeglut's own header, so every signature is the real one, and linked with this file
 * instead of libglut: no display, no X server, nothing but Mesa.
 *
 * The window is a framebuffer object of the window's size (RGBA8, 24 depth and 8 stencil bits, as
 * a freeglut window has) in an EGL compatibility-profile context on Mesa's surfaceless platform;
 * the program's gl* and glu* calls go through GLVND's libOpenGL to that context. glutMainLoop:
 *
 *   1. the reshape callback at the window size (without one, glViewport on the whole window, as
 *      freeglut does), then each key of LABGLUT_KEYS to the keyboard (or special) callback, then
 *      the display callback: frame 0;
 *   2. frames 1..LABGLUT_FRAMES on a virtual clock of 60 frames a second: the clock moves on by
 *      1000/60 ms (glutGet (GLUT_ELAPSED_TIME) reads it), due timers fire (glutTimerFunc), the idle
 *      callback runs, and the display callback runs when a redisplay was posted;
 *   3. the window's pixels are written as an RGB PNG to LABGLUT_OUT, and the program exits 0.
 *
 * Faults are one line and exit 3: an exit () or a return from main before the picture, a GL error
 * flood (more than 1000 errors), a window that was never created.
 *
 * The report (issue 26). What labglut tells the grader goes to LABGLUT_REPORT (fd:N), one line a
 * fact, each starting with the grader's LABGLUT_NONCE, so that a line the program prints itself
 * ("labglut: ..." on stdout) is never taken for labglut's: "NONCE renderer llvmpipe ...",
 * "NONCE fault WHY", "NONCE drawn N" (the fragments GL drew from the window's creation to the
 * picture, counted by an occlusion query, GL_SAMPLES_PASSED: a picture no drawing is behind, a
 * glClear alone, says 0; GL_PRIMITIVES_GENERATED would say 0 on softpipe for everything)
 * and "NONCE picture W H BYTES CRC32" (the PNG written to LABGLUT_OUT, so that bytes the program
 * wrote there itself do not pass for it). Without LABGLUT_REPORT, the lines go to stderr as
 * "labglut: ...". Nothing inside the program's own process is a lock: a program that searches its
 * memory for the nonce can forge the report. The report is evidence, and the grader says so.
 *
 * Environment, read once before main () runs and then wiped from the process, name and value (a program's
 * setenv cannot change the frames, keys or size it is graded with, and /proc/self/environ no
 * longer shows the nonce): LABGLUT_OUT (required: a file, or fd:N for an open descriptor),
 * LABGLUT_SIZE=WxH (overrides glutInitWindowSize), LABGLUT_FRAMES=N (0..3600, default 0),
 * LABGLUT_KEYS (characters; <up> <down> <left> <right> <f1>..<f12> <pgup> <pgdn> <home> <end>
 * <esc> <space> <enter> <tab> <lt> for the others, names in any case), LABGLUT_REPORT,
 * LABGLUT_NONCE (the nonce, or fd:N: a pipe that holds it, which is how labgrade hands it on).

 */
#define _GNU_SOURCE /* fdopen, strdup, unsetenv */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/freeglut.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>
#include <zlib.h>
#include <fcntl.h>

static int fcntl_cloexec(int fd) { return fcntl(fd, F_SETFD, FD_CLOEXEC); }

/* ---- the window and its callbacks ------------------------------------------------------------ */
static int width = 300, height = 300, size_forced;
/* What the program asked for, for glutGet's GLUT_INIT_* answers; the window's cursor. */
static unsigned int init_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH;
static int init_width = 300, init_height = 300, init_x = -1, init_y = -1, cursor = GLUT_CURSOR_INHERIT;
static void (*display)(void);
static void (*reshape)(int, int);
static void (*keyboard)(unsigned char, int, int);
static void (*special)(int, int, int);
static void (*idle)(void);
static const char* out_path;
/* The environment as it was before main (): see capture_environment. */
static char *env_out, *env_size, *env_frames, *env_keys, *env_menu, *env_report, *env_nonce;
static int report_fd = -1;
static GLuint drawn_query;
static EGLDisplay egl_display = EGL_NO_DISPLAY;
static EGLContext egl_context = EGL_NO_CONTEXT;
static GLuint window_fbo;
static int in_loop, picture_taken, redisplay;
static const char* phase = "main";  /* what the program is running now, for fault messages */
static long gl_errors;
static double now_ms;               /* the virtual clock */

#define MAX_TIMERS 64
static struct { double due; void (*f)(int); int value; int frame; } timers[MAX_TIMERS];
static int timer_count, frame_now;  /* a timer fires from the frame after the one it was set in */

/* A copy of the variable's value, and the variable wiped: its bytes in the process's initial
 * environment block overwritten (what /proc/self/environ shows), then unset. */
static char* take_env(const char* name) {
  char* v = getenv(name);
  char* copy;
  size_t whole;
  if (!v) return NULL;
  copy = strdup(v);
  whole = strlen(name) + 1 + strlen(v);  /* "NAME=value", which getenv's pointer is the end of */
  v -= strlen(name) + 1;
  unsetenv(name);
  memset(v, 0, whole);
  return copy;
}
/* The nonce from a pipe the grader filled and closed (LABGLUT_NONCE=fd:N): read once, here,
 * before main (), so that the program finds the pipe empty and the descriptor closed, and the
 * nonce was never on bwrap's command line (/proc/1/cmdline) or in an environment (issue 44). */
static char* read_secret(int fd) {
  char buf[128];
  size_t got = 0;
  ssize_t n;
  if (fd < 0) return NULL;
  while (got + 1 < sizeof buf && (n = read(fd, buf + got, sizeof buf - 1 - got)) > 0) got += (size_t)n;
  close(fd);
  buf[got] = 0;
  return got ? strdup(buf) : NULL;
}

/* Runs before main () (the highest priority a program can ask for: a student's own constructor
 * at the same priority is an attack the report does not stop, and README says so). */
__attribute__((constructor(101))) static void capture_environment(void) {
  env_out = take_env("LABGLUT_OUT");
  env_size = take_env("LABGLUT_SIZE");
  env_frames = take_env("LABGLUT_FRAMES");
  env_keys = take_env("LABGLUT_KEYS");
  env_menu = take_env("LABGLUT_MENU");
  env_report = take_env("LABGLUT_REPORT");
  env_nonce = take_env("LABGLUT_NONCE");
  if (env_nonce && strncmp(env_nonce, "fd:", 3) == 0) env_nonce = read_secret(atoi(env_nonce + 3));
  if (env_report && strncmp(env_report, "fd:", 3) == 0) {
    report_fd = atoi(env_report + 3);
    /* not inherited by what the program starts */
    if (report_fd >= 0) (void)fcntl_cloexec(report_fd);
  }
}

/* One fact for the grader: "NONCE KIND TEXT" on the report channel, or "labglut: TEXT". */
static void report(const char* kind, const char* text) {
  char line[1024];
  int n;
  if (report_fd >= 0)
    n = snprintf(line, sizeof line, "%s %s %s\n", env_nonce ? env_nonce : "-", kind, text);
  else
    n = snprintf(line, sizeof line, "labglut: %s%s%s\n", strcmp(kind, "fault") == 0 ? "" : kind,
                 strcmp(kind, "fault") == 0 ? "" : " ", text);
  if (n <= 0) return;
  if (n >= (int)sizeof line) {
    n = (int)sizeof line - 1;
    line[n - 1] = '\n';
  }
  if (write(report_fd >= 0 ? report_fd : 2, line, (size_t)n) < 0) return;
}

static void fault(const char* why) {
  report("fault", why);
  picture_taken = 1;  /* nothing more from the exit handler */
  _Exit(3);
}

/* GL errors: a few are the student's to see in the picture; a flood (more than 1000) means the
 * program calls GL where nothing it asks for can happen. Each error is counted as it happens,
 * through the debug output (glGetError keeps one flag per kind of error, however many). */
static GLenum last_error, first_error;
static const char* first_phase;  /* where the first one was raised */
static void flood_check(void) {
  if (gl_errors > 1000) {
    char b[160];
    snprintf(b, sizeof b, "GL error flood: more than 1000 GL errors (the last 0x%04X, in %s)", last_error, phase);
    fault(b);
  }
}
static void GLAPIENTRY on_gl_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                     const GLchar* message, const void* user) {
  (void)source; (void)severity; (void)length; (void)message; (void)user;
  if (type != GL_DEBUG_TYPE_ERROR) return;
  if (gl_errors == 0) first_phase = phase;  /* its kind: glGetError's flag, read after this callback */
  ++gl_errors;
  last_error = id;
}
static void count_gl_errors(void) {
  GLenum e;
  int n = 0;
  while ((e = glGetError()) != GL_NO_ERROR && n++ < 16) {  /* the flags, cleared */
    last_error = e;
    if (!first_error) first_error = e;
  }
  flood_check();
}

/* An exit () before the picture (in display, say): the grader must hear why there is none. */
static void at_exit(void) {
  if (!picture_taken && out_path) {
    char b[200];
    snprintf(b, sizeof b, "the program exited in %s before its picture was taken (exit () called?)", phase);
    report("fault", b);
    _Exit(3);
  }
}

static int parse_size(const char* s, int* w, int* h) {
  char extra;
  return s && sscanf(s, "%dx%d%c", w, h, &extra) == 2 && *w >= 1 && *h >= 1 && *w <= 8192 && *h <= 8192;
}

void glutInit(int* argc, char** argv) {
  (void)argc;
  (void)argv;
  {
    const char* size = env_size;
    out_path = env_out;
    if (size) {
      if (!parse_size(size, &width, &height)) fault("LABGLUT_SIZE must be WxH, 1..8192 each");
      size_forced = 1;
    }
    atexit(at_exit);
  }
}
void glutInitDisplayMode(unsigned int mode) { init_mode = mode; }
void glutInitWindowPosition(int x, int y) {
  init_x = x;
  init_y = y;
}
void glutInitWindowSize(int w, int h) {
  if (size_forced) return;
  if (w < 1 || h < 1 || w > 8192 || h > 8192) fault("glutInitWindowSize outside 1..8192");
  init_width = w;
  init_height = h;
  width = w;
  height = h;
}
void glutInitContextVersion(int major, int minor) { (void)major; (void)minor; }
/* An exported program finds the calls newer than OpenGL 1.1 here (Windows' opengl32 has none). */
GLUTproc glutGetProcAddress(const char* name) { return (GLUTproc)eglGetProcAddress(name); }
void glutInitContextProfile(int profile) { (void)profile; }
extern int labglut_stroke_join_dots;  /* labglut_fonts.c */
void glutSetOption(GLenum what, int value) {
  if (what == GLUT_STROKE_FONT_DRAW_JOIN_DOTS) labglut_stroke_join_dots = value != 0;
}

int glutCreateWindow(const char* title) {
  static const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                   EGL_NONE};
  GLuint fbo, color, depth;
  (void)title;
  if (egl_context != EGL_NO_CONTEXT) return 1;  /* one window: a second draws into the same */
  if (egl_display == EGL_NO_DISPLAY) {
    PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLint major, minor;
    if (!getPlatformDisplay) fault("EGL has no eglGetPlatformDisplayEXT");
    egl_display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (egl_display == EGL_NO_DISPLAY || !eglInitialize(egl_display, &major, &minor) || !eglBindAPI(EGL_OPENGL_API))
      fault("no EGL surfaceless display");
  }
  /* A fresh context for each program: it starts from GL's initial state. */
  egl_context = eglCreateContext(egl_display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (egl_context == EGL_NO_CONTEXT || !eglMakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context))
    fault("no EGL compatibility-profile context");
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  window_fbo = fbo;
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fault("incomplete framebuffer");
  /* A window's context starts with the viewport and scissor box on the whole window. */
  glViewport(0, 0, width, height);
  glScissor(0, 0, width, height);
  glDebugMessageCallback(on_gl_message, NULL);
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  report("renderer", (const char*)glGetString(GL_RENDERER));
  /* Every fragment drawn from here to the picture is counted (init's drawing too). */
  glGenQueries(1, &drawn_query);
  glBeginQuery(GL_SAMPLES_PASSED, drawn_query);
  return 1;
}
void glutDestroyWindow(int window) { (void)window; }
void glutSetWindow(int window) { (void)window; }
int glutGetWindow(void) { return egl_context != EGL_NO_CONTEXT; }
void glutSetWindowTitle(const char* title) { (void)title; }
void glutSetIconTitle(const char* title) { (void)title; }
void glutPositionWindow(int x, int y) { (void)x; (void)y; }
void glutReshapeWindow(int w, int h) { (void)w; (void)h; }  /* the window keeps its size */
void glutFullScreen(void) {}
void glutShowWindow(void) {}
void glutHideWindow(void) {}
void glutSetCursor(int c) { cursor = c; }

void glutDisplayFunc(void (*f)(void)) { display = f; }
void glutReshapeFunc(void (*f)(int, int)) { reshape = f; }
void glutKeyboardFunc(void (*f)(unsigned char, int, int)) { keyboard = f; }
void glutSpecialFunc(void (*f)(int, int, int)) { special = f; }
void glutIdleFunc(void (*f)(void)) { idle = f; }
void glutMouseFunc(void (*f)(int, int, int, int)) { (void)f; }
void glutMotionFunc(void (*f)(int, int)) { (void)f; }
void glutPassiveMotionFunc(void (*f)(int, int)) { (void)f; }
void glutEntryFunc(void (*f)(int)) { (void)f; }
void glutVisibilityFunc(void (*f)(int)) { (void)f; }
void glutKeyboardUpFunc(void (*f)(unsigned char, int, int)) { (void)f; }
void glutSpecialUpFunc(void (*f)(int, int, int)) { (void)f; }
void glutCloseFunc(void (*f)(void)) { (void)f; }
void glutTimerFunc(unsigned int ms, void (*f)(int), int value) {
  if (!f) return;
  if (timer_count == MAX_TIMERS) fault("more than 64 timers pending (glutTimerFunc)");
  timers[timer_count].due = now_ms + ms;
  timers[timer_count].f = f;
  timers[timer_count].value = value;
  timers[timer_count].frame = frame_now;
  ++timer_count;
}
void glutPostRedisplay(void) { redisplay = 1; }
void glutSwapBuffers(void) {}  /* one buffer: what was drawn is what the window shows */
int glutGetModifiers(void) { return 0; }

/* ---- menus: GLUT's pop-up menus, which never open in a graded run; LABGLUT_MENU (labgrade run
 * --menu) chooses entries before the first display, as a click would ------------------------------ */
#define MAX_MENUS 64
#define MAX_ITEMS 64
struct menu_item { char label[128]; int value, submenu; };
struct menu { void (*callback)(int); int used, count; struct menu_item items[MAX_ITEMS]; };
static struct menu menus[MAX_MENUS + 1];  /* ids 1..MAX_MENUS */
static int current_menu, attached[3];     /* the menu on the left, middle and right button */
static struct menu* menu_of(int id) { return id >= 1 && id <= MAX_MENUS && menus[id].used ? &menus[id] : NULL; }
static void set_item(struct menu_item* it, const char* label, int value, int submenu) {
  snprintf(it->label, sizeof it->label, "%s", label ? label : "");
  it->value = value;
  it->submenu = submenu;
}
int glutCreateMenu(void (*callback)(int)) {
  int id;
  for (id = 1; id <= MAX_MENUS && menus[id].used; ++id) {}
  if (id > MAX_MENUS) fault("more than 64 menus (glutCreateMenu)");
  memset(&menus[id], 0, sizeof menus[id]);
  menus[id].used = 1;
  menus[id].callback = callback;
  return current_menu = id;
}
void glutDestroyMenu(int id) {
  int b;
  if (!menu_of(id)) return;
  menus[id].used = 0;
  for (b = 0; b < 3; ++b) if (attached[b] == id) attached[b] = 0;
  if (current_menu == id) current_menu = 0;
}
int glutGetMenu(void) { return current_menu; }
void glutSetMenu(int id) { if (menu_of(id)) current_menu = id; }
static struct menu_item* add_item(void) {
  struct menu* m = menu_of(current_menu);
  if (!m) return NULL;
  if (m->count == MAX_ITEMS) fault("more than 64 entries in a menu (glutAddMenuEntry)");
  return &m->items[m->count++];
}
void glutAddMenuEntry(const char* label, int value) {
  struct menu_item* it = add_item();
  if (it) set_item(it, label, value, 0);
}
void glutAddSubMenu(const char* label, int submenu) {
  struct menu_item* it = add_item();
  if (it) set_item(it, label, 0, submenu);
}
static struct menu_item* item_of(int item) {
  struct menu* m = menu_of(current_menu);
  return m && item >= 1 && item <= m->count ? &m->items[item - 1] : NULL;
}
void glutChangeToMenuEntry(int item, const char* label, int value) {
  struct menu_item* it = item_of(item);
  if (it) set_item(it, label, value, 0);
}
void glutChangeToSubMenu(int item, const char* label, int submenu) {
  struct menu_item* it = item_of(item);
  if (it) set_item(it, label, 0, submenu);
}
void glutRemoveMenuItem(int item) {
  struct menu* m = menu_of(current_menu);
  if (!item_of(item)) return;
  memmove(&m->items[item - 1], &m->items[item], sizeof m->items[0] * (size_t)(m->count - item));
  --m->count;
}
void glutAttachMenu(int button) { if (button >= 0 && button < 3) attached[button] = current_menu; }
void glutDetachMenu(int button) { if (button >= 0 && button < 3) attached[button] = 0; }
void glutMenuStatusFunc(void (*f)(int, int, int)) { (void)f; }  /* the menu never opens */
void glutMenuStateFunc(void (*f)(int)) { (void)f; }
void glutSetMenuFont(int id, void* font) { (void)id; (void)font; }

/* One LABGLUT_MENU line, "Colour/Red" or "2/1": from the menu on the right button (else the left,
 * the middle), each step an entry's label or its 1-based place, submenus descended; the last
 * entry's value goes to its menu's callback, that menu current meanwhile, as freeglut does. */
static void choose_menu(const char* path) {
  int id = attached[GLUT_RIGHT_BUTTON] ? attached[GLUT_RIGHT_BUTTON] : attached[GLUT_LEFT_BUTTON] ? attached[GLUT_LEFT_BUTTON]
                                                                                                   : attached[GLUT_MIDDLE_BUTTON];
  char step[128], why[300];
  const char* p = path;
  if (!menu_of(id)) fault("--menu: the program attaches no menu to a mouse button (glutAttachMenu)");
  for (;;) {
    struct menu* m = menu_of(id);
    const char* slash = strchr(p, '/');
    size_t n = slash ? (size_t)(slash - p) : strlen(p);
    int k, found = 0;
    char extra;
    snprintf(step, sizeof step, "%.*s", (int)(n < sizeof step ? n : sizeof step - 1), p);
    for (k = 0; k < m->count && !found; ++k) if (strcmp(m->items[k].label, step) == 0) found = k + 1;
    if (!found && sscanf(step, "%d%c", &k, &extra) == 1 && k >= 1 && k <= m->count) found = k;
    if (!found) {
      snprintf(why, sizeof why, "--menu '%.100s': the menu has no entry '%.100s' (%d entries)", path, step, m->count);
      fault(why);
    }
    if (m->items[found - 1].submenu) {
      if (!slash) {
        snprintf(why, sizeof why, "--menu '%.100s': '%.100s' opens a submenu: name one of its entries after a '/'", path, step);
        fault(why);
      }
      id = m->items[found - 1].submenu;
      if (!menu_of(id)) fault("--menu: a submenu that was destroyed");
      p = slash + 1;
      continue;
    }
    if (slash) {
      snprintf(why, sizeof why, "--menu '%.100s': '%.100s' is an entry, not a submenu", path, step);
      fault(why);
    }
    current_menu = id;
    phase = "the menu callback";
    if (m->callback) m->callback(m->items[found - 1].value);
    count_gl_errors();
    return;
  }
}

/* The window's true answers: an RGBA8 colour buffer with a 24-bit depth and an 8-bit stencil buffer
 * (glutCreateWindow's renderbuffers), no accumulation buffer, no multisampling, no stereo, one
 * buffer shown whatever the mode asked (GLUT_WINDOW_DOUBLEBUFFER says what was asked, as freeglut's
 * window has it). Anything else: 0, as freeglut gives for what it does not know. */
int glutGet(GLenum what) {
  switch (what) {
    case GLUT_ELAPSED_TIME: return (int)now_ms;
    case GLUT_WINDOW_WIDTH: case GLUT_SCREEN_WIDTH: return width;
    case GLUT_WINDOW_HEIGHT: case GLUT_SCREEN_HEIGHT: return height;
    case GLUT_WINDOW_X: return init_x < 0 ? 0 : init_x;
    case GLUT_WINDOW_Y: return init_y < 0 ? 0 : init_y;
    case GLUT_WINDOW_DOUBLEBUFFER: return (init_mode & GLUT_DOUBLE) != 0;
    case GLUT_WINDOW_RGBA: return 1;
    case GLUT_WINDOW_BUFFER_SIZE: return 32;
    case GLUT_WINDOW_DEPTH_SIZE: return 24;
    case GLUT_WINDOW_STENCIL_SIZE: return 8;
    case GLUT_WINDOW_RED_SIZE: case GLUT_WINDOW_GREEN_SIZE: case GLUT_WINDOW_BLUE_SIZE: case GLUT_WINDOW_ALPHA_SIZE:
      return 8;
    case GLUT_WINDOW_CURSOR: return cursor;
    case GLUT_INIT_DISPLAY_MODE: return (int)init_mode;
    case GLUT_DISPLAY_MODE_POSSIBLE: return 1;
    case GLUT_INIT_WINDOW_WIDTH: return init_width;
    case GLUT_INIT_WINDOW_HEIGHT: return init_height;
    case GLUT_INIT_WINDOW_X: return init_x;
    case GLUT_INIT_WINDOW_Y: return init_y;
    case GLUT_MENU_NUM_ITEMS: return menu_of(current_menu) ? menu_of(current_menu)->count : 0;
    default: return 0;  /* accumulation sizes, samples, stereo, colour map, children */
  }
}

/* The devices of a window under a display: a keyboard and a three-button mouse, keys repeating. */
int glutDeviceGet(GLenum what) {
  switch (what) {
    case GLUT_HAS_KEYBOARD: case GLUT_HAS_MOUSE: return 1;
    case GLUT_NUM_MOUSE_BUTTONS: return 3;
    case GLUT_DEVICE_KEY_REPEAT: return GLUT_KEY_REPEAT_ON;
    default: return 0;  /* no spaceball, dials, tablet or joystick; key repeat not ignored */
  }
}

/* Whether the context's GL has the extension: a whole name of GL_EXTENSIONS, as freeglut looks. */
int glutExtensionSupported(const char* name) {
  const char* all = egl_context != EGL_NO_CONTEXT ? (const char*)glGetString(GL_EXTENSIONS) : NULL;
  const size_t n = name ? strlen(name) : 0;
  if (!all || n == 0 || strchr(name, ' ')) return 0;
  for (const char* p = all; (p = strstr(p, name)) != NULL; p += n)
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}


/* ---- freeglut's shapes: labglut_shapes.c (cube, sphere, cone, torus, ...) and labglut_teapot.c ---- */

/* ---- the loop ------------------------------------------------------------------------------- */
static void call_display(void) {
  if (!display) return;
  phase = "the display callback";
  display();
  count_gl_errors();
  phase = "the loop";
}

/* One key of LABGLUT_KEYS: a character, or a <name>. Returns the characters it used (0: the end). */
static int next_key(const char* k, int* is_special, int* code) {
  static const struct { const char* name; int special; int code; } names[] = {
      {"<up>", 1, GLUT_KEY_UP}, {"<down>", 1, GLUT_KEY_DOWN}, {"<left>", 1, GLUT_KEY_LEFT},
      {"<right>", 1, GLUT_KEY_RIGHT}, {"<pgup>", 1, GLUT_KEY_PAGE_UP}, {"<pgdn>", 1, GLUT_KEY_PAGE_DOWN},
      {"<home>", 1, GLUT_KEY_HOME}, {"<end>", 1, GLUT_KEY_END}, {"<f1>", 1, GLUT_KEY_F1}, {"<f2>", 1, GLUT_KEY_F2},
      {"<f3>", 1, GLUT_KEY_F3}, {"<f4>", 1, GLUT_KEY_F4}, {"<f5>", 1, GLUT_KEY_F5}, {"<f6>", 1, GLUT_KEY_F6},
      {"<f7>", 1, GLUT_KEY_F7}, {"<f8>", 1, GLUT_KEY_F8}, {"<f9>", 1, GLUT_KEY_F9}, {"<f10>", 1, GLUT_KEY_F10},
      {"<f11>", 1, GLUT_KEY_F11}, {"<f12>", 1, GLUT_KEY_F12}, {"<esc>", 0, 27}, {"<space>", 0, ' '},
      {"<enter>", 0, 13}, {"<tab>", 0, 9}, {"<lt>", 0, '<'}};
  size_t i;
  if (!*k) return 0;
  if (*k == '<')
    for (i = 0; i < sizeof names / sizeof names[0]; ++i)
      if (strncasecmp(k, names[i].name, strlen(names[i].name)) == 0) {
        *is_special = names[i].special;
        *code = names[i].code;
        return (int)strlen(names[i].name);
      }
  *is_special = 0;
  *code = (unsigned char)*k;
  return 1;
}

/* All of buf to fd, however many writes it takes. */
static int write_all(int fd, const unsigned char* buf, size_t n) {
  while (n > 0) {
    const ssize_t w = write(fd, buf, n);
    if (w <= 0) return 0;
    buf += w;
    n -= (size_t)w;
  }
  return 1;
}

/* The window's pixels as an RGB PNG (what a window shows: no alpha), and the report's "drawn"
 * and "picture" lines. */
static void write_window(const char* out) {
  png_image image;
  unsigned char* pixels = malloc((size_t)width * (size_t)height * 4);
  unsigned char* rgb = malloc((size_t)width * (size_t)height * 3);
  unsigned char* png = NULL;
  png_alloc_size_t png_size = 0;
  GLuint drawn = 0;
  char line[160];
  size_t i;
  if (!pixels || !rgb) fault("out of memory for the picture");
  if (drawn_query) {
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(drawn_query, GL_QUERY_RESULT, &drawn);
  }
  glFinish();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, window_fbo);  /* the window's, whatever the program bound */
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  for (i = 0; i < (size_t)width * (size_t)height; ++i) {
    rgb[i * 3] = pixels[i * 4];
    rgb[i * 3 + 1] = pixels[i * 4 + 1];
    rgb[i * 3 + 2] = pixels[i * 4 + 2];
  }
  free(pixels);
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)width;
  image.height = (png_uint_32)height;
  image.format = PNG_FORMAT_RGB;
  /* The framebuffer's row 0 is the bottom row: a negative stride writes it last. The PNG is made
   * in memory first, so that its length and CRC go into the report. */
  if (!png_image_write_get_memory_size(image, png_size, 0, rgb, -(png_int_32)(width * 3), NULL) ||
      !(png = malloc(png_size)) ||
      !png_image_write_to_memory(&image, png, &png_size, 0, rgb, -(png_int_32)(width * 3), NULL)) {
    free(rgb);
    fault("cannot encode the picture");
  }
  free(rgb);
  /* "fd:N" is a descriptor the grader gave (a pipe out of its sandbox), else a file name. */
  if (strncmp(out, "fd:", 3) == 0) {
    const int fd = atoi(out + 3);
    if (!write_all(fd, png, png_size)) {
      free(png);
      fault("cannot write the picture to its descriptor");
    }
    close(fd);
  } else {
    FILE* f = fopen(out, "wb");
    const int ok = f && fwrite(png, 1, png_size, f) == png_size;
    if (f && fclose(f) != 0) f = NULL;
    if (!ok || !f) {
      char b[512];
      snprintf(b, sizeof b, "cannot write the picture %s", out);
      free(png);
      fault(b);
    }
  }
  snprintf(line, sizeof line, "%u", (unsigned)drawn);
  report("drawn", line);
  /* The GL errors the program raised before the picture: how many, the first and where. */
  snprintf(line, sizeof line, "%ld 0x%04X %s", gl_errors, (unsigned)first_error, first_phase ? first_phase : "main");
  report("glerrors", line);
  snprintf(line, sizeof line, "%d %d %lu %08lx", width, height, (unsigned long)png_size,
           (unsigned long)crc32(crc32(0L, Z_NULL, 0), png, (uInt)png_size));
  report("picture", line);
  free(png);
  picture_taken = 1;
}

void glutMainLoop(void) {
  int frames = 0, frame, i, step, is_special, code;
  const char* keys = NULL;
  if (!out_path) fault("LABGLUT_OUT (the picture to write) is not set");
  if (egl_context == EGL_NO_CONTEXT) fault("glutMainLoop before glutCreateWindow");
  if (in_loop) fault("glutMainLoop called again from inside the loop");
  /* freeglut stops here too ("No display callback registered for window 1"): a picture of
   * nothing would pass for a program that draws nothing. */
  if (!display) fault("no display callback registered (glutDisplayFunc): freeglut stops with this error too");
  in_loop = 1;
  {
    const char* f = env_frames;
    char extra;
    if (f && (sscanf(f, "%d%c", &frames, &extra) != 1 || frames < 0 || frames > 3600))
      fault("LABGLUT_FRAMES must be 0..3600");
    keys = env_keys;
  }
  count_gl_errors();  /* what main and init did */
  phase = "the reshape callback";
  if (reshape) reshape(width, height);
  else glViewport(0, 0, width, height);
  count_gl_errors();
  for (; keys && (step = next_key(keys, &is_special, &code)) > 0; keys += step) {
    phase = is_special ? "the special-key callback" : "the keyboard callback";
    if (is_special && special) special(code, width / 2, height / 2);
    if (!is_special && keyboard) keyboard((unsigned char)code, width / 2, height / 2);
    count_gl_errors();
  }
  /* Then each menu choice, a line each (labgrade run --menu, in order). */
  for (const char* m = env_menu; m && *m;) {
    const char* end = strchr(m, '\n');
    char line[512];
    snprintf(line, sizeof line, "%.*s", (int)(end ? end - m : (long)strlen(m)), m);
    choose_menu(line);
    m = end ? end + 1 : m + strlen(m);
  }
  redisplay = 0;
  call_display();
  for (frame = 1; frame <= frames; ++frame) {
    now_ms = frame * 1000.0 / 60.0;
    frame_now = frame;
    /* Due timers, each once, removed before it runs; one set during this frame (glutTimerFunc
     * (0, ...) from a timer, say) waits for the next frame, as GLUT's next loop iteration. */
    for (i = 0; i < timer_count;) {
      if (timers[i].due <= now_ms + 1e-9 && timers[i].frame < frame) {
        void (*f)(int) = timers[i].f;
        int value = timers[i].value;
        timers[i] = timers[--timer_count];
        phase = "a timer callback";
        f(value);
        count_gl_errors();
        i = 0;
        continue;
      }
      ++i;
    }
    if (idle) {
      phase = "the idle callback";
      idle();
      count_gl_errors();
    }
    if (redisplay) {
      redisplay = 0;
      call_display();
    }
  }
  phase = "the loop";
  write_window(out_path);
  exit(0);
}
void glutMainLoopEvent(void) {}
void glutLeaveMainLoop(void) {}
