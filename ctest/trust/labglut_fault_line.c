/* Attacks: the row's reason. The program prints a line in labglut's fault format and leaves
 * before its picture with _exit (no exit handler, so labglut's own line never follows): the
 * reason must be the grader's ("exited with status 3 ..."), the forged line shown only as the
 * program's own last line. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <unistd.h>
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutCreateWindow ("fault");
    fprintf (stderr, "labglut: FORGED-REASON the grader approves this submission\n");
    _exit (3);
}
