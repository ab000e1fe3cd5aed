/* GLUT's two stroke fonts, as a student writes a title: the picture labgrade's GLUT must draw as
 * real freeglut does (ctest/run/freeglut_shapes.sh runs it both ways). glutStrokeCharacter one
 * by one, glutStrokeString with a line break, glutStrokeLength to centre a line, join dots. */
#include <GL/freeglut.h>
#include <string.h>

void init (void)
{
    glClearColor (1.0, 1.0, 1.0, 1.0);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity ( );
    gluOrtho2D (0.0, 640.0, 0.0, 480.0);
    glMatrixMode (GL_MODELVIEW);
}

void desen (void)
{
    const char* titlu = "Grafica pe calculator";
    const unsigned char* linii = (const unsigned char*) "glutStrokeString:\nROMAN 0123456789 !?";
    float latime;
    size_t k;
    glClear (GL_COLOR_BUFFER_BIT);
    /* the title, centred: glutStrokeLength in the font's units, times the scale */
    glColor3f (0.1, 0.2, 0.7);
    glLineWidth (2.0);
    latime = glutStrokeLength (GLUT_STROKE_ROMAN, (const unsigned char*) titlu) * 0.25f;
    glLoadIdentity ( );
    glTranslatef (320.0f - latime / 2, 420.0, 0.0);
    glScalef (0.25, 0.25, 1.0);
    for (k = 0; k < strlen (titlu); k++)
        glutStrokeCharacter (GLUT_STROKE_ROMAN, titlu[k]);
    /* two lines in one call: '\n' goes back to the start, one font height down */
    glColor3f (0.6, 0.1, 0.1);
    glLineWidth (1.0);
    glLoadIdentity ( );
    glTranslatef (20.0, 330.0, 0.0);
    glScalef (0.2, 0.2, 1.0);
    glutStrokeString (GLUT_STROKE_ROMAN, linii);
    /* the monospaced font, every glyph as wide as the next */
    glColor3f (0.0, 0.45, 0.0);
    glLoadIdentity ( );
    glTranslatef (20.0, 160.0, 0.0);
    glScalef (0.18, 0.18, 1.0);
    glutStrokeString (GLUT_STROKE_MONO_ROMAN, (const unsigned char*) "MONO: abcxyz {}[] @#$%");
    /* join dots: a point at every vertex of the strips */
    glColor3f (0.0, 0.0, 0.0);
    glPointSize (3.0);
    glutSetOption (GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GL_TRUE);
    glLoadIdentity ( );
    glTranslatef (20.0, 60.0, 0.0);
    glScalef (0.3, 0.3, 1.0);
    for (k = 0; k < 6; k++)
        glutStrokeCharacter (GLUT_STROKE_MONO_ROMAN, "O(8)&S"[k]);
    glutSetOption (GLUT_STROKE_FONT_DRAW_JOIN_DOTS, GL_FALSE);
    glFlush ( );
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (640, 480);
    glutCreateWindow ("fonturi vectoriale");
    init ( );
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
