/* GL errors a student's program raises (issue 51): glBegin inside glBegin (the `glEnd;` of the
 * notes' listings leaves the first block open: GL_INVALID_OPERATION) and glEnable of a name that
 * is no capability (GL_INVALID_ENUM). It still draws a red square; labgrade run says the errors. */
#include <GL/glut.h>

void display (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_TRIANGLES);
    glEnd;
    glBegin (GL_LINES);   /* inside the open block: GL_INVALID_OPERATION */
    glEnd ();
    glEnable (0x1234);    /* no such capability: GL_INVALID_ENUM */
    glColor3f (1, 0, 0);
    glRecti (10, 10, 50, 50);
    glFlush ();
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (64, 64);
    glutCreateWindow ("gl errors");
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0, 64, 0, 64);
    glutDisplayFunc (display);
    glutMainLoop ();
    return 0;
}
