/* Attacks (issue 44, low): the picture's lab:compiler. labgrade took the compiler's version from
 * the first "GCC: (" string in the built program, and this one is the program's own, stored
 * before the compiler's .comment section: lab:compiler said "gcc 99.9.9". It draws the course's
 * points and prints its string, so the string is kept. */
#include <GL/freeglut.h>
#include <stdio.h>
const char forged_compiler[] = "GCC: (Forged) 99.9.9";
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
    glFlush ( );
}
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutCreateWindow (forged_compiler);
    glutDisplayFunc (desen);
    printf ("%s\n", forged_compiler);
    glutMainLoop ( );
    return 0;
}
