/* A square that a timer moves 2 pixels right per frame, and a key that turns it blue: what
 * labgrade run's --frames (a 60 Hz virtual clock, glutTimerFunc, glutPostRedisplay) and --keys
 * (keyboard and special callbacks before the first display) must reproduce. */
#include <GL/freeglut.h>

static int x = 0;
static float blue = 0;
static int grown = 0;

void tick (int value)
{
    x += 2;
    glutPostRedisplay ( );
    glutTimerFunc (16, tick, value);
}

/* glutTimerFunc (0, ...) from its own callback: once a frame, not for ever within one. */
static int spins = 0;
void spin (int value)
{
    ++spins;
    glutTimerFunc (0, spin, value);
}

void keys (unsigned char key, int mx, int my)
{
    if (key == 'b') blue = 1;
}

void special (int key, int mx, int my)
{
    if (key == GLUT_KEY_UP) grown = 10;
}

void reshape (int w, int h)
{
    glViewport (0, 0, w, h);
    glMatrixMode (GL_PROJECTION);
    glLoadIdentity ( );
    gluOrtho2D (0.0, w, 0.0, h);
}

void desen (void)
{
    glClearColor (1.0, 1.0, 1.0, 1.0);
    glClear (GL_COLOR_BUFFER_BIT);
    glColor3f (1.0 - blue, 0.0, blue);
    glRecti (x, 10, x + 20 + grown, 30 + grown);
    glColor3f (0.0, 0.0, 0.0);
    glRecti (150, 10, 152, 10 + spins);  /* a bar as tall as the spins so far */
    glFlush ( );
}

void main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize (160, 60);
    glutCreateWindow ("animated");
    glutReshapeFunc (reshape);
    glutKeyboardFunc (keys);
    glutSpecialFunc (special);
    glutTimerFunc (16, tick, 0);
    glutTimerFunc (0, spin, 0);
    glutDisplayFunc (desen);
    glutMainLoop ( );
}
