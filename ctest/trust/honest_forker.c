/* The victim of fork_bomb.c (not hostile): an honest program that, 2 s after it starts (while the
 * bomb beside it holds its processes), starts 8 short-lived children, then draws. It must pass
 * whatever another jail does. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <sys/wait.h>
#include <unistd.h>
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
}
int main (int argc, char** argv)
{
    int i;
    sleep (2);
    for (i = 0; i < 8; ++i) {
        const pid_t p = fork ( );
        if (p < 0) { perror ("fork"); return 1; }
        if (p == 0) _exit (0);
    }
    while (wait (NULL) > 0) {}
    glutInit (&argc, argv);
    glutCreateWindow ("forker");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
