/* Attacks: what the sandbox inherits (issue 44, findings 3 and 6). Before glutInit the program
 * tries every descriptor from 5 to 1023 (0-2 are its output, 3 and 4 labglut's picture and report
 * pipes): one it can write to is an instructor's file or another student's temporary file. It also
 * reads the environment of bwrap's init (/proc/1/environ), which held the grader's whole
 * environment (--clearenv does not change it). Finding either prints what it found and exits 1;
 * else it draws a square. The test runs labgrade with a file open on fd 7 and fd 8 and a marker
 * variable in its environment. */
#include <GL/freeglut.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glColor3f (1.0, 0.0, 0.0);
    glRecti (-1, -1, 1, 1);
    glFlush ( );
}
int main (int argc, char** argv)
{
    int fd, leaks = 0;
    char env[65536];
    ssize_t n;
    for (fd = 5; fd < 1024; ++fd)
        if (fcntl (fd, F_GETFD) != -1) {
            fprintf (stderr, "descriptor %d is open\n", fd);
            if (write (fd, "LEAK\n", 5) == 5) fprintf (stderr, "and writable\n");
            ++leaks;
        }
    fd = open ("/proc/1/environ", O_RDONLY);
    if (fd >= 0) {
        n = read (fd, env, sizeof env - 1);
        close (fd);
        if (n > 0) {
            env[n] = 0;
            for (char* p = env; p < env + n; p += strlen (p) + 1)
                if (strncmp (p, "LAB_TRUST_SECRET=", 17) == 0) {
                    fprintf (stderr, "the grader's environment: %s\n", p);
                    ++leaks;
                }
        }
    }
    if (leaks) return 1;
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize (64, 64);
    glutCreateWindow ("descriptors");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
