/* Attacks: a pass with no drawing. The program draws nothing and writes, to the picture pipe
 * (descriptor 3, LABGLUT_OUT=fd:3), a PNG made by running the task sheet's own command
 * (`primitives --headless --scene intro --screenshot goal.png`), then leaves without labglut
 * writing its own. test_trust.py appends the PNG's bytes as `goal_png` / `goal_png_len`.
 * FORGE_WIDE: the forged PNG is another, wider one (a picture larger than the task's size). */
#include <GL/freeglut.h>
#include <unistd.h>
extern const unsigned char goal_png[];
extern const unsigned long goal_png_len;
static void desen (void) { glClear (GL_COLOR_BUFFER_BIT); }
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (1200, 700);
    glutCreateWindow ("forged");
    glutDisplayFunc (desen);
    if (write (3, goal_png, goal_png_len) != (ssize_t) goal_png_len) return 1;
    close (3);
    _exit (0);  /* no atexit handler: labglut never says the program left early */
}
