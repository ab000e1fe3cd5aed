/* xcapture X Y W H OUT.ppm: the pixels of a rectangle of the X screen ($DISPLAY), as a binary
 * PPM, top row first. The window test runs an exported freeglut program under Xvfb (no window
 * manager, so the window lies exactly where glutInitWindowPosition put it) and reads it back. */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  Display* d;
  XImage* img;
  FILE* f;
  int x, y, w, h, i, j;
  if (argc != 6) {
    fprintf(stderr, "usage: xcapture X Y W H OUT.ppm\n");
    return 2;
  }
  x = atoi(argv[1]); y = atoi(argv[2]); w = atoi(argv[3]); h = atoi(argv[4]);
  if (!(d = XOpenDisplay(NULL))) {
    fprintf(stderr, "xcapture: cannot open the display\n");
    return 3;
  }
  img = XGetImage(d, DefaultRootWindow(d), x, y, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
  if (!img || !(f = fopen(argv[5], "wb"))) {
    fprintf(stderr, "xcapture: cannot read the screen or write %s\n", argv[5]);
    return 3;
  }
  fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (j = 0; j < h; ++j)
    for (i = 0; i < w; ++i) {
      const unsigned long p = XGetPixel(img, i, j);
      const unsigned char rgb[3] = {(unsigned char)((p & img->red_mask) >> 16), (unsigned char)((p & img->green_mask) >> 8),
                                    (unsigned char)(p & img->blue_mask)};
      fwrite(rgb, 1, 3, f);
    }
  fclose(f);
  XDestroyImage(img);
  XCloseDisplay(d);
  return 0;
}
