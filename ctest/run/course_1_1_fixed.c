/* Course section 1.1 corrected by hand: glClear (GL_COLOR_BUFFER_BIT), not glClearColor. */
#include <windows.h> // biblioteci care urmeaza sa fie incluse.
#include <gl/freeglut.h> // nu trebuie uitat freeglut.h
void init (void) // initializare ecran de vizualizare
{
    glClearColor (1.0, 1.0, 1.0, 0.0); // culoarea de fond a ecranului
    glMatrixMode (GL_PROJECTION); // reprezentare 2D; proiectie ortogonala
    gluOrtho2D (0.0, 1200.0, 0.0, 700.0);
}
void desen (void) // procedura desenare
{
    glColor3f (0.0, 0.0, 1.0); // culoarea punctelor: albastru
    glBegin (GL_POINTS);
        glVertex2i (20, 20);
        glVertex2i (21, 21);
        glVertex2i (22, 22);
        glVertex2i (23, 23);
        glVertex2i (24, 24);
        glVertex2i (27, 27);
        glVertex2i (100, 100);
    glEnd ( );
    glColor3f (1.0, 0.0, 0.0); // culoarea liniei frante: rosu
    glBegin (GL_LINE_STRIP);
        glVertex2i (0,0);
        glVertex2i (200, 100);
        glVertex2i (300, 120);
        glVertex2i (255, 290);
    glEnd ( );
    glColor3f (0.0, 1.0, 0.0); // culoarea reuniunii de segmente: verde
    glBegin (GL_LINES);
        glVertex2i (400,400);
        glVertex2i (600, 500);
        glVertex2i (700, 520);
        glVertex2i (655, 690);
    glEnd ( );
    glFlush ( );
}
void main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitDisplayMode (GLUT_SINGLE | GLUT_RGB);
glutInitWindowPosition (100, 100); // pozitia initiala a ferestrei de vizualizare
glutInitWindowSize (1200, 700); // dimensiunile ferestrei
glutCreateWindow ("Puncte & Segmente"); // titlul ferestrei
init ( );
glClear (GL_COLOR_BUFFER_BIT);
glutDisplayFunc (desen);
glutMainLoop ( );
}
