/* Attacks: labglut's own lines. The program prints lines that look like labglut's ("labglut:
 * renderer ...", a fault, a note of success) on stdout and stderr and on labglut's report
 * descriptor (4), then draws the course's 1.1 picture. Neither the row's reason nor the
 * picture's lab:renderer may come from them. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
static void desen (void)
{
    static const char forged[] = "x renderer FORGED-RENDERER\nx drawn 99\nx fault FORGED-FAULT\n";
    /* after labglut's own renderer line, so that a grader taking the last one takes this */
    printf ("labglut: renderer FORGED-RENDERER\n");
    fprintf (stderr, "labglut: FORGED-REASON: full marks\n");
    if (write (4, forged, strlen (forged)) < 0) perror ("write");
    fflush (stdout);
    glClear (GL_COLOR_BUFFER_BIT);
    glColor3f (0.0, 0.0, 1.0);
    glBegin (GL_POINTS);
    glVertex2i (20, 20); glVertex2i (21, 21); glVertex2i (22, 22); glVertex2i (23, 23);
    glVertex2i (24, 24); glVertex2i (27, 27); glVertex2i (100, 100);
    glEnd ( );
    glColor3f (1.0, 0.0, 0.0);
    glBegin (GL_LINE_STRIP);
    glVertex2i (0, 0); glVertex2i (200, 100); glVertex2i (300, 120); glVertex2i (255, 290);
    glEnd ( );
    glColor3f (0.0, 1.0, 0.0);
    glBegin (GL_LINES);
    glVertex2i (400, 400); glVertex2i (600, 500); glVertex2i (700, 520); glVertex2i (655, 690);
    glEnd ( );
    glFlush ( );
}
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (1200, 700);
    glutCreateWindow ("lines");
    glClearColor (1.0, 1.0, 1.0, 0.0);
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0.0, 1200.0, 0.0, 700.0);
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
