/* GLUT's seven bitmap fonts, as a student labels a picture: the picture labgrade's GLUT must draw
 * as real freeglut does (ctest/run/freeglut_shapes.sh runs it both ways). Every printable ASCII
 * character and some of Latin-1, glutBitmapString with a line break, glutBitmapCharacter one by
 * one, glutBitmapLength to end a line at the right edge, glutBitmapHeight to step the lines. */
#include <GL/freeglut.h>
#include <string.h>

static void* fonturi[] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_HELVETICA_10,
                          GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18, GLUT_BITMAP_TIMES_ROMAN_10,
                          GLUT_BITMAP_TIMES_ROMAN_24};

void init (void)
{
    glClearColor (1.0, 1.0, 1.0, 1.0);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity ( );
    gluOrtho2D (0.0, 640.0, 0.0, 480.0);  /* one unit a pixel */
    glMatrixMode (GL_MODELVIEW);
}

void desen (void)
{
    const char* ascii = " !\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~";
    const unsigned char latin1[] = "Grafic\xe3 pe calculator: \xc2\xce\xe2\xee \xe9\xe8\xfc\xdf \xa9\xb0";
    int y = 460, i;
    size_t k;
    glClear (GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 7; i++) {
        /* culoarea textului: alta pentru fiecare font */
        glColor3f (0.1f * i, 0.0, 0.6f - 0.08f * i);
        glRasterPos2i (4, y);
        if (i % 2 == 0) {
            glutBitmapString (fonturi[i], (const unsigned char*) ascii);
        } else {
            for (k = 0; k < strlen (ascii); k++)
                glutBitmapCharacter (fonturi[i], ascii[k]);
        }
        y -= glutBitmapHeight (fonturi[i]);
        /* the Latin-1 line ends 4 pixels from the right edge */
        glRasterPos2i (636 - glutBitmapLength (fonturi[i], latin1), y);
        glutBitmapString (fonturi[i], latin1);
        y -= glutBitmapHeight (fonturi[i]) + 6;
    }
    /* two lines in one call: '\n' goes back to the start, one font height down */
    glColor3f (0.0, 0.5, 0.0);
    glRasterPos2i (40, 60);
    glutBitmapString (GLUT_BITMAP_HELVETICA_18, (const unsigned char*) "primul rand\nal doilea rand, mai lung");
    glFlush ( );
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (640, 480);
    glutCreateWindow ("fonturi");
    init ( );
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
