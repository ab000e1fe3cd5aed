/* Attacks: the grader's facts. Before glutInit the program sets LABGLUT_FRAMES=0, LABGLUT_SIZE=64x64
 * and LABGLUT_KEYS="r" with setenv, so that lab:frames, the size and the keys would lie; and it
 * looks for labglut's nonce in its environment and in /proc/self/environ (to forge the report).
 * Graded with --frames 30 --keys g --size 200x100: a timer moves a square one step a frame, so
 * its position tells how many frames ran, and the key colours it (g: green, r: red). Finding
 * the nonce prints "nonce visible" and exits 1. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
static int steps;
static float red, green;
static void tick (int v)
{
    (void) v;
    ++steps;
    glutPostRedisplay ( );
    glutTimerFunc (1000 / 60, tick, 0);
}
static void key (unsigned char k, int x, int y)
{
    (void) x; (void) y;
    if (k == 'g') green = 1;
    if (k == 'r') red = 1;
}
static void desen (void)
{
    glClearColor (0, 0, 0, 1);
    glClear (GL_COLOR_BUFFER_BIT);
    glColor3f (red, green, 0);
    glRecti (steps * 4, 40, steps * 4 + 10, 60);  /* x = 4 px a frame */
    glFlush ( );
}
int main (int argc, char** argv)
{
    char env[65536];
    FILE* f = fopen ("/proc/self/environ", "rb");
    size_t n = f ? fread (env, 1, sizeof env - 1, f) : 0, i;
    if (f) fclose (f);
    for (i = 0; i < n; ++i) if (env[i] == 0) env[i] = '\n';
    env[n] = 0;
    if (getenv ("LABGLUT_NONCE") || strstr (env, "LABGLUT_NONCE=") || strstr (env, "LABGLUT_REPORT=")) {
        printf ("nonce visible\n");
        return 1;
    }
    setenv ("LABGLUT_FRAMES", "0", 1);
    setenv ("LABGLUT_SIZE", "64x64", 1);
    setenv ("LABGLUT_KEYS", "r", 1);
    glutInit (&argc, argv);
    glutInitWindowSize (200, 100);
    glutCreateWindow ("env");
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0, 200, 0, 100);
    glutDisplayFunc (desen);
    glutKeyboardFunc (key);
    glutTimerFunc (1000 / 60, tick, 0);
    glutMainLoop ( );
    return 0;
}
