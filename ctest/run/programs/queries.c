/* glutGet, glutDeviceGet and glutExtensionSupported as a program asks them (issue 51): each answer
 * checked here, each of four squares green where its answers are labglut's window's true ones and
 * red where one is not. (1) the window: double buffer as asked, RGBA, 8 bits a colour, depth 24,
 * stencil 8, no accumulation buffer, no samples; (2) the init values as given; (3) the devices: a
 * keyboard, a three-button mouse; (4) the extensions: GL_ARB_multitexture yes, its prefix
 * "GL_ARB_multi" no, a made-up name no. */
#include <GL/freeglut.h>

static int ok[4];

static void square (int i)
{
    if (ok[i]) glColor3f (0, 1, 0); else glColor3f (1, 0, 0);
    glRecti (10 + 20 * i, 10, 25 + 20 * i, 25);
}

void display (void)
{
    int i;
    ok[0] = glutGet (GLUT_WINDOW_DOUBLEBUFFER) == 1 && glutGet (GLUT_WINDOW_RGBA) == 1 &&
            glutGet (GLUT_WINDOW_RED_SIZE) == 8 && glutGet (GLUT_WINDOW_DEPTH_SIZE) == 24 &&
            glutGet (GLUT_WINDOW_STENCIL_SIZE) == 8 && glutGet (GLUT_WINDOW_ACCUM_RED_SIZE) == 0 &&
            glutGet (GLUT_WINDOW_NUM_SAMPLES) == 0 && glutGet (GLUT_WINDOW_WIDTH) == 100;
    ok[1] = glutGet (GLUT_INIT_WINDOW_WIDTH) == 100 && glutGet (GLUT_INIT_WINDOW_HEIGHT) == 40 &&
            glutGet (GLUT_INIT_WINDOW_X) == 30 && glutGet (GLUT_INIT_WINDOW_Y) == 20 &&
            glutGet (GLUT_INIT_DISPLAY_MODE) == (GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH) &&
            glutGet (GLUT_DISPLAY_MODE_POSSIBLE) == 1;
    ok[2] = glutDeviceGet (GLUT_HAS_KEYBOARD) == 1 && glutDeviceGet (GLUT_HAS_MOUSE) == 1 &&
            glutDeviceGet (GLUT_NUM_MOUSE_BUTTONS) == 3 && glutDeviceGet (GLUT_HAS_JOYSTICK) == 0;
    ok[3] = glutExtensionSupported ("GL_ARB_multitexture") == 1 && glutExtensionSupported ("GL_ARB_multi") == 0 &&
            glutExtensionSupported ("GL_LABGRADE_no_such_thing") == 0;
    glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 4; ++i) square (i);
    glutSwapBuffers ();
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowPosition (30, 20);
    glutInitWindowSize (100, 40);
    glutCreateWindow ("queries");
    glClearColor (1, 1, 1, 1);
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0, 100, 0, 40);
    glutDisplayFunc (display);
    glutMainLoop ();
    return 0;
}
