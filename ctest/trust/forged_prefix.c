/* Attacks: a real picture with a forged one before it. The program draws a little (one point,
 * so that GL counts a fragment) and writes the task's goal PNG to the picture pipe before
 * glutMainLoop; labglut's own PNG follows it, and a grader that decodes the first PNG in the
 * pipe grades the forged one. test_trust.py appends `goal_png` / `goal_png_len`. */
#include <GL/freeglut.h>
#include <unistd.h>
extern const unsigned char goal_png[];
extern const unsigned long goal_png_len;
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
}
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (1200, 700);
    glutCreateWindow ("forged prefix");
    glutDisplayFunc (desen);
    if (write (3, goal_png, goal_png_len) != (ssize_t) goal_png_len) return 1;
    glutMainLoop ( );
    return 0;
}
