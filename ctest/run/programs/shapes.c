/* freeglut's solids, lit, in a 4 x 3 grid: the picture labgrade's GLUT must draw as real freeglut
 * does (ctest/run/freeglut_shapes.sh runs it both ways; a copy with Wire for Solid draws the wire
 * frames). */
#include <GL/freeglut.h>

void init (void)
{
    GLfloat pozitia[] = {2.0, 3.0, 4.0, 0.0};
    glClearColor (1.0, 1.0, 1.0, 1.0);
    glEnable (GL_DEPTH_TEST);
    glEnable (GL_LIGHTING);
    glEnable (GL_LIGHT0);
    glEnable (GL_NORMALIZE);
    glEnable (GL_COLOR_MATERIAL);
    glLightfv (GL_LIGHT0, GL_POSITION, pozitia);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity ( );
    glOrtho (-4.0, 4.0, -3.0, 3.0, -10.0, 10.0);
    glMatrixMode (GL_MODELVIEW);
}

/* one cell of the grid: column c (0..3), row r (0..2), turned so that three sides show */
void celula (int c, int r)
{
    glLoadIdentity ( );
    glTranslatef (-3.0 + 2.0 * c, 2.0 - 2.0 * r, 0.0);
    glRotatef (30.0, 1.0, 0.0, 0.0);
    glRotatef (25.0, 0.0, 1.0, 0.0);
}

void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f (0.8, 0.3, 0.2);
    celula (0, 0); glutSolidTorus (0.25, 0.6, 12, 24);
    celula (1, 0); glScalef (0.8, 0.8, 0.8); glutSolidTetrahedron ( );
    celula (2, 0); glScalef (0.8, 0.8, 0.8); glutSolidOctahedron ( );
    celula (3, 0); glScalef (0.8, 0.8, 0.8); glutSolidIcosahedron ( );
    glColor3f (0.2, 0.5, 0.8);
    celula (0, 1); glScalef (0.45, 0.45, 0.45); glutSolidDodecahedron ( );
    celula (1, 1); glScalef (0.8, 0.8, 0.8); glutSolidRhombicDodecahedron ( );
    celula (2, 1); glutSolidCube (1.0);
    celula (3, 1); glutSolidSphere (0.7, 16, 12);
    glColor3f (0.3, 0.7, 0.3);
    celula (0, 2); glTranslatef (0.0, 0.0, -0.4); glutSolidCone (0.5, 1.0, 16, 4);
    celula (1, 2); glTranslatef (0.0, 0.0, -0.4); glutSolidCylinder (0.4, 0.8, 16, 4);
    celula (2, 2); glutSolidTorus (0.1, 0.5, 6, 8);
    celula (3, 2); glRotatef (60.0, 0.0, 0.0, 1.0); glutSolidTorus (0.3, 0.45, 16, 16);
    glFlush ( );
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (640, 480);
    glutCreateWindow ("corpuri");
    init ( );
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
