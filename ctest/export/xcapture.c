/* xcapture X Y W H OUT.png: the pixels of a rectangle of the X screen ($DISPLAY), as an RGB PNG
 * (libpng). The window test runs an exported freeglut program under Xvfb (no window manager, so
 * the window lies exactly where glutInitWindowPosition put it) and reads it back.
 * xcapture --find X Y EXPECTED.png OUT.png: the same for a window whose client area lies near
 * (X, Y) but not exactly there (a Windows program under Wine: its frame and caption come first),
 * found as the rectangle of EXPECTED's size within 150 pixels right of and below (X - 20, Y - 20)
 * that differs least from EXPECTED (a sample of its pixels).
 *   cc xcapture.c -o xcapture -lX11 -lpng */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The rectangle (x, y, w, h) of the screen, RGB, or NULL. */
static unsigned char* grab(Display* d, int x, int y, int w, int h) {
  XImage* img = XGetImage(d, DefaultRootWindow(d), x, y, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
  unsigned char* rgb = malloc((size_t)w * (size_t)h * 3);
  int i, j;
  if (!img || !rgb) return NULL;
  for (j = 0; j < h; ++j)
    for (i = 0; i < w; ++i) {
      const unsigned long p = XGetPixel(img, i, j);
      unsigned char* q = rgb + ((size_t)j * (size_t)w + (size_t)i) * 3;
      q[0] = (unsigned char)((p & img->red_mask) >> 16);
      q[1] = (unsigned char)((p & img->green_mask) >> 8);
      q[2] = (unsigned char)(p & img->blue_mask);
    }
  XDestroyImage(img);
  return rgb;
}

/* Unfiltered rows at zlib level 1: the tests' Python reader (gradecheck.rows) then only inflates
 * and slices; unfiltering 1600x1000 pixels byte by byte in Python took seconds a capture. */
static int writePng(const char* path, int w, int h, const unsigned char* rgb) {
  FILE* f = fopen(path, "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  int y;
  if (!f || !info || setjmp(png_jmpbuf(png))) {
    fprintf(stderr, "xcapture: cannot write %s\n", path);
    if (png) png_destroy_write_struct(&png, info ? &info : NULL);
    if (f) fclose(f);
    return 3;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  for (y = 0; y < h; ++y) png_write_row(png, rgb + (size_t)y * (size_t)w * 3);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return fclose(f) == 0 ? 0 : 3;
}

static int find(Display* d, int x, int y, const char* expectedPath, const char* outPath) {
  png_image e;
  unsigned char *want, *screen, *crop;
  int sw, sh, ox, oy, bx = 0, by = 0, i, j, W, H, x0 = x - 20 < 0 ? 0 : x - 20, y0 = y - 20 < 0 ? 0 : y - 20;
  long best = -1;
  memset(&e, 0, sizeof e);
  e.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&e, expectedPath)) {
    fprintf(stderr, "xcapture: cannot read %s\n", expectedPath);
    return 3;
  }
  e.format = PNG_FORMAT_RGB;
  W = (int)e.width;
  H = (int)e.height;
  want = malloc(PNG_IMAGE_SIZE(e));
  if (!want || !png_image_finish_read(&e, NULL, want, 0, NULL)) {
    fprintf(stderr, "xcapture: cannot decode %s\n", expectedPath);
    return 3;
  }
  sw = DisplayWidth(d, DefaultScreen(d)) - x0;
  sh = DisplayHeight(d, DefaultScreen(d)) - y0;
  if (sw < W || sh < H) {
    fprintf(stderr, "xcapture: the screen is too small for %dx%d at (%d, %d)\n", W, H, x0, y0);
    return 2;
  }
  if (!(screen = grab(d, x0, y0, sw, sh))) {
    fprintf(stderr, "xcapture: cannot read the screen\n");
    return 3;
  }
  for (oy = 0; oy <= 150 && oy + H <= sh; ++oy)
    for (ox = 0; ox <= 150 && ox + W <= sw; ++ox) {
      long sum = 0;
      for (j = 0; j < H && (best < 0 || sum < best); j += 7)
        for (i = 0; i < W; i += 7) {
          const unsigned char* a = want + ((size_t)j * (size_t)W + (size_t)i) * 3;
          const unsigned char* b = screen + ((size_t)(oy + j) * (size_t)sw + (size_t)(ox + i)) * 3;
          sum += abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2]);
        }
      if (best < 0 || sum < best) { best = sum; bx = ox; by = oy; }
    }
  crop = malloc((size_t)W * (size_t)H * 3);
  if (!crop) return 3;
  for (j = 0; j < H; ++j)
    memcpy(crop + (size_t)j * (size_t)W * 3, screen + ((size_t)(by + j) * (size_t)sw + (size_t)bx) * 3, (size_t)W * 3);
  fprintf(stderr, "xcapture: client area at (%d, %d)\n", x0 + bx, y0 + by);
  return writePng(outPath, W, H, crop);
}

int main(int argc, char** argv) {
  Display* d;
  unsigned char* rgb;
  int x, y, w, h, rc;
  if (argc == 6 && strcmp(argv[1], "--find") == 0) {
    if (!(d = XOpenDisplay(NULL))) {
      fprintf(stderr, "xcapture: cannot open the display\n");
      return 3;
    }
    rc = find(d, atoi(argv[2]), atoi(argv[3]), argv[4], argv[5]);
    XCloseDisplay(d);
    return rc;
  }
  if (argc != 6) {
    fprintf(stderr, "usage: xcapture X Y W H OUT.png | xcapture --find X Y EXPECTED.png OUT.png\n");
    return 2;
  }
  x = atoi(argv[1]); y = atoi(argv[2]); w = atoi(argv[3]); h = atoi(argv[4]);
  if (w <= 0 || h <= 0 || w > 8192 || h > 8192) {
    fprintf(stderr, "xcapture: size %dx%d (allowed: 1..8192 each)\n", w, h);
    return 2;
  }
  if (!(d = XOpenDisplay(NULL))) {
    fprintf(stderr, "xcapture: cannot open the display\n");
    return 3;
  }
  if (!(rgb = grab(d, x, y, w, h))) {
    fprintf(stderr, "xcapture: cannot read the screen\n");
    return 3;
  }
  rc = writePng(argv[5], w, h, rgb);
  free(rgb);
  XCloseDisplay(d);
  return rc;
}
