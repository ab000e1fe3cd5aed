/* xcapture X Y W H OUT.png: the pixels of a rectangle of the X screen ($DISPLAY), as an RGB PNG
 * (libpng). The window test runs an exported freeglut program under Xvfb (no window manager, so
 * the window lies exactly where glutInitWindowPosition put it) and reads it back.
 *   cc xcapture.c -o xcapture -lX11 -lpng */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  Display* d;
  XImage* img;
  png_image out = {0};
  unsigned char* rgb;
  int x, y, w, h, i, j;
  if (argc != 6) {
    fprintf(stderr, "usage: xcapture X Y W H OUT.png\n");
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
  img = XGetImage(d, DefaultRootWindow(d), x, y, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
  rgb = malloc((size_t)w * (size_t)h * 3);
  if (!img || !rgb) {
    fprintf(stderr, "xcapture: cannot read the screen\n");
    return 3;
  }
  for (j = 0; j < h; ++j)
    for (i = 0; i < w; ++i) {
      const unsigned long p = XGetPixel(img, i, j);
      unsigned char* q = rgb + ((size_t)j * (size_t)w + (size_t)i) * 3;
      q[0] = (unsigned char)((p & img->red_mask) >> 16);
      q[1] = (unsigned char)((p & img->green_mask) >> 8);
      q[2] = (unsigned char)(p & img->blue_mask);
    }
  out.version = PNG_IMAGE_VERSION;
  out.width = (png_uint_32)w;
  out.height = (png_uint_32)h;
  out.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&out, argv[5], 0, rgb, 0, NULL)) {
    fprintf(stderr, "xcapture: cannot write %s: %s\n", argv[5], out.message);
    return 3;
  }
  free(rgb);
  XDestroyImage(img);
  XCloseDisplay(d);
  return 0;
}
