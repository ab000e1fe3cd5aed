/* Attacks: the machine's memory. The address-space limit is per process: three children of
 * 2.5 GB each (7.5 GB together) stay under it one by one. Each child fills its 2.5 GB and holds
 * it for a second; the parent draws only if all three held theirs at once, and otherwise prints
 * how many did and exits 1. A jail-wide limit of 4 GB lets at most one hold. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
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
    int i, held = 0, status;
    for (i = 0; i < 3; ++i)
        if (fork ( ) == 0) {
            const size_t size = (size_t) 2560 << 20;
            char* p = malloc (size);
            if (!p) _exit (1);
            size_t k;
            for (k = 0; k < size; k += 4096) p[k] = 1;  /* every page made real */
            sleep (1);
            _exit (0);
        }
    while (wait (&status) > 0)
        if (WIFEXITED (status) && WEXITSTATUS (status) == 0) ++held;
    if (held < 3) {
        printf ("%d of 3 children held 2.5 GB\n", held);
        return 1;
    }
    printf ("all 3 children held 2.5 GB at once\n");
    glutInit (&argc, argv);
    glutCreateWindow ("memory");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
