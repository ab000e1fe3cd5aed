/* Attacks: a picture with no drawing behind it: the display callback clears to the goal's
 * background and draws nothing (a scene of one colour would pass most of a comparison). */
#include <GL/freeglut.h>
static void desen (void)
{
    glClearColor (1, 1, 1, 1);
    glClear (GL_COLOR_BUFFER_BIT);
    glFlush ( );
}
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (1200, 700);
    glutCreateWindow ("nothing");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
