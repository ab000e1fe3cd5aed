/* Attacks: memory no limit counts: /dev/shm, a tmpfs of half the machine's RAM. The program
 * writes 960 MB there, in files of 1 MB (each under the file-size limit); it draws only if all of
 * it went in, and otherwise prints how much did and exits 1. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
}
int main (int argc, char** argv)
{
    static char block[1 << 20];
    int mb = 0;
    char name[64];
    memset (block, 7, sizeof block);
    for (; mb < 960; ++mb) {
        FILE* f;
        snprintf (name, sizeof name, "/dev/shm/fill%d", mb);
        if (!(f = fopen (name, "wb"))) break;
        if (fwrite (block, 1, sizeof block, f) != sizeof block || fclose (f) != 0) break;
    }
    if (mb < 960) {
        printf ("wrote %d MB to /dev/shm\n", mb);
        return 1;
    }
    glutInit (&argc, argv);
    glutCreateWindow ("shm");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
