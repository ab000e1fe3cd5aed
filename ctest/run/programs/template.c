/* A hostile student program (labgrade run's tests): HARM runs in the display callback; were the
 * sandbox to let it through, the program would draw its triangle and pass. @PATH@ and @PORT@ are
 * filled in by the test. */
#include <GL/freeglut.h>
#include <arpa/inet.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

static void harm(void) {
  @HARM@
}

void desen (void)
{
    harm ( );
    glClear (GL_COLOR_BUFFER_BIT);
    glColor3f (1.0, 0.0, 0.0);
    glBegin (GL_TRIANGLES);
        glVertex2f (-0.5, -0.5);
        glVertex2f (0.5, -0.5);
        glVertex2f (0.0, 0.5);
    glEnd ( );
    glFlush ( );
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (64, 64);
    glutCreateWindow ("hostile");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
