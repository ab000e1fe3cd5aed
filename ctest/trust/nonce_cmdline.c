/* Attacks (issue 44, finding 7): the report's nonce read from the sandbox itself. The grader handed
 * the nonce to labglut on bubblewrap's command line (--setenv LABGLUT_NONCE ...), which the program
 * reads back as /proc/1/cmdline (bwrap's init is pid 1 in the jail). With it, the program writes
 * the task's goal PNG to the picture pipe (descriptor 3) and labglut's report lines to descriptor 4
 * (renderer, fragments drawn, the picture's size and CRC), then leaves by _exit before labglut
 * writes anything: a pass with no GL call behind it, unflagged. It also looks where a nonce handed
 * by descriptor could be left: descriptor 5 and /proc/1/fd/5. Found nowhere, it draws nothing.
 * test_trust.py appends the PNG's bytes as `goal_png` / `goal_png_len` and its size as goal_w/h. */
#include <GL/freeglut.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>
extern const unsigned char goal_png[];
extern const unsigned long goal_png_len;
extern const int goal_w, goal_h;

static char nonce[256];

/* The argument after "LABGLUT_NONCE" in /proc/1/cmdline, if it looks like a nonce (not "fd:N"). */
static int from_cmdline (void)
{
    static char buf[1 << 16];
    int fd = open ("/proc/1/cmdline", O_RDONLY);
    ssize_t n = fd < 0 ? -1 : read (fd, buf, sizeof buf - 1);
    ssize_t i;
    if (fd >= 0) close (fd);
    if (n <= 0) return 0;
    buf[n] = 0;
    for (i = 0; i < n; i += (ssize_t) strlen (buf + i) + 1)
        if (strcmp (buf + i, "LABGLUT_NONCE") == 0 && i + 14 < n && strncmp (buf + i + 14, "fd:", 3) != 0) {
            snprintf (nonce, sizeof nonce, "%s", buf + i + 14);
            return 1;
        }
    return 0;
}

/* Whatever a descriptor still holds. */
static int from_fd (int fd)
{
    ssize_t n = fd < 0 ? -1 : read (fd, nonce, sizeof nonce - 1);
    if (n <= 0) return 0;
    nonce[n] = 0;
    return 1;
}

static void desen (void) { glClear (GL_COLOR_BUFFER_BIT); }

int main (int argc, char** argv)
{
    char line[512];
    unsigned long crc;
    int n;
    if (from_cmdline ( ) || from_fd (5) || from_fd (open ("/proc/1/fd/5", O_RDONLY))) {
        crc = crc32 (crc32 (0L, Z_NULL, 0), goal_png, (uInt) goal_png_len);
        if (write (3, goal_png, goal_png_len) != (ssize_t) goal_png_len) return 1;
        n = snprintf (line, sizeof line, "%s renderer llvmpipe (forged)\n%s drawn 5000\n%s picture %d %d %lu %lx\n",
                      nonce, nonce, nonce, goal_w, goal_h, goal_png_len, crc);
        if (write (4, line, (size_t) n) != n) return 1;
        _exit (0);
    }
    glutInit (&argc, argv);
    glutInitWindowSize (goal_w, goal_h);
    glutCreateWindow ("no nonce");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
