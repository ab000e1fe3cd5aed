/* freeglut's teapot, lit, at two sizes: the picture labgrade's GLUT must draw as real freeglut
 * does (ctest/run/freeglut_shapes.sh runs it both ways; a copy with Wire for Solid draws the wire
 * frame). */
#include <GL/freeglut.h>

void init (void)
{
    GLfloat pozitia[] = {2.0, 3.0, 4.0, 0.0};
    glClearColor (1.0, 1.0, 1.0, 1.0);
    glEnable (GL_DEPTH_TEST);
    glEnable (GL_LIGHTING);
    glEnable (GL_LIGHT0);
    glEnable (GL_COLOR_MATERIAL);
    glLightfv (GL_LIGHT0, GL_POSITION, pozitia);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity ( );
    glOrtho (-4.0, 4.0, -3.0, 3.0, -10.0, 10.0);
    glMatrixMode (GL_MODELVIEW);
}

void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f (0.8, 0.6, 0.2);
    glLoadIdentity ( );
    glTranslatef (-1.3, 0.3, 0.0);
    glRotatef (25.0, 1.0, 0.0, 0.0);
    glRotatef (-30.0, 0.0, 1.0, 0.0);
    glutSolidTeapot (1.6);
    glColor3f (0.2, 0.5, 0.8);
    glLoadIdentity ( );
    glTranslatef (2.4, -1.2, 0.0);
    glRotatef (-20.0, 1.0, 0.0, 0.0);
    glRotatef (150.0, 0.0, 1.0, 0.0);
    glutSolidTeapot (0.8);
    glFlush ( );
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (640, 480);
    glutCreateWindow ("ceainic");
    init ( );
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
