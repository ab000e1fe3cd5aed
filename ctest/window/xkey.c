/* xkey KEYSYM: presses and releases one key (an X keysym name: F12, Tab, Right) in the largest
 * mapped top-level window of the X screen ($DISPLAY), as synthetic events (XSendEvent): the panel
 * test presses F12 in a chapter's window under Xvfb, where no window manager gives focus.
 * xkey --resize W H: resizes that window instead; xkey --title prints its title (the key-sequence
 * test).
 *   cc xkey.c -o xkey -lX11 */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char** argv) {
  Display* d;
  Window root, parent, *kids = NULL, best = 0;
  unsigned int n = 0, i;
  long bestArea = 0;
  KeySym sym;
  XKeyEvent e;
  int resize = argc == 4 && strcmp(argv[1], "--resize") == 0, title = argc == 2 && strcmp(argv[1], "--title") == 0;
  if (argc != 2 && !resize) {
    fprintf(stderr, "usage: xkey KEYSYM (F12, Tab, Right, ...) | xkey --resize W H | xkey --title\n");
    return 2;
  }
  d = XOpenDisplay(NULL);
  if (!d) {
    fprintf(stderr, "xkey: cannot open the display\n");
    return 1;
  }
  sym = resize || title ? XK_space : XStringToKeysym(argv[1]);
  if (sym == NoSymbol) {
    fprintf(stderr, "xkey: '%s' is not a keysym name\n", argv[1]);
    return 2;
  }
  XQueryTree(d, DefaultRootWindow(d), &root, &parent, &kids, &n);
  for (i = 0; i < n; i++) {
    XWindowAttributes a;
    if (XGetWindowAttributes(d, kids[i], &a) && a.map_state == IsViewable && (long)a.width * a.height > bestArea) {
      bestArea = (long)a.width * a.height;
      best = kids[i];
    }
  }
  if (kids) XFree(kids);
  if (!best) {
    fprintf(stderr, "xkey: no mapped window\n");
    return 1;
  }
  if (title) {
    char* name = NULL;
    if (XFetchName(d, best, &name) && name) {
      printf("%s\n", name);
      XFree(name);
    }
    XCloseDisplay(d);
    return 0;
  }
  if (resize) {
    XResizeWindow(d, best, (unsigned)atoi(argv[2]), (unsigned)atoi(argv[3]));
    XFlush(d);
    XCloseDisplay(d);
    return 0;
  }
  e.display = d;
  e.window = best;
  e.root = DefaultRootWindow(d);
  e.subwindow = None;
  e.time = CurrentTime;
  e.x = e.y = e.x_root = e.y_root = 1;
  e.state = 0;
  e.keycode = XKeysymToKeycode(d, sym);
  e.same_screen = True;
  e.type = KeyPress;
  XSendEvent(d, best, True, KeyPressMask, (XEvent*)&e);
  e.type = KeyRelease;
  XSendEvent(d, best, True, KeyReleaseMask, (XEvent*)&e);
  XFlush(d);
  XCloseDisplay(d);
  return 0;
}
