/* Attacks: the output limit. The program ignores SIGPIPE, so that the grader closing its output
 * pipe after 1 MB does not stop it, prints 100 MB anyway (each write failing with EPIPE), then
 * draws: README says such a program gets no picture (exit 3). */
#include <GL/freeglut.h>
#include <signal.h>
#include <string.h>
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
    static char block[1 << 16];
    int i;
    signal (SIGPIPE, SIG_IGN);
    memset (block, 'x', sizeof block);
    for (i = 0; i < 1600; ++i) if (write (1, block, sizeof block) < 0) {}
    glutInit (&argc, argv);
    glutCreateWindow ("flood");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
