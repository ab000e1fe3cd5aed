/* GLUT's pop-up menus as a student's program builds them (issue 51): a "Colour" submenu and a
 * "Shape" submenu on the right button, an entry renamed (glutChangeToMenuEntry), one removed.
 * The square is grey until a menu entry changes it: --menu "Colour/Green" turns it green,
 * --menu "Shape/2" (the second entry: "Wide") widens it; without --menu the first picture is
 * the grey square, as freeglut's window shows before any click. */
#include <GL/freeglut.h>

static float r = 0.5f, g = 0.5f, b = 0.5f;
static int wide, colours, chosen_menu;

void colour (int value)
{
    chosen_menu = glutGetMenu ();
    r = value == 1; g = value == 2; b = value == 3;
    glutPostRedisplay ();
}

void shape (int value)
{
    wide = value == 2;
    glutPostRedisplay ();
}

void top (int value) { (void)value; }

void display (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    /* the submenu's callback ran with its own menu current */
    if (chosen_menu && chosen_menu != colours) glColor3f (1, 0, 1); else glColor3f (r, g, b);
    glRecti (20, 10, wide ? 100 : 50, 40);
    glFlush ();
}

int main (int argc, char** argv)
{
    int shapes, menu;
    glutInit (&argc, argv);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (120, 50);
    glutCreateWindow ("menus");
    glClearColor (1, 1, 1, 1);
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0, 120, 0, 50);
    colours = glutCreateMenu (colour);
    glutAddMenuEntry ("Red", 1);
    glutAddMenuEntry ("Blue", 3);
    glutAddMenuEntry ("Yellow", 4);
    glutChangeToMenuEntry (2, "Green", 2);   /* "Blue" becomes "Green" */
    glutRemoveMenuItem (3);                  /* no "Yellow" */
    shapes = glutCreateMenu (shape);
    glutAddMenuEntry ("Square", 1);
    glutAddMenuEntry ("Wide", 2);
    menu = glutCreateMenu (top);
    glutAddSubMenu ("Colour", colours);
    glutAddSubMenu ("Shape", shapes);
    glutAttachMenu (GLUT_RIGHT_BUTTON);
    if (glutGet (GLUT_MENU_NUM_ITEMS) != 2 || glutGetMenu () != menu) return 1;
    glutDisplayFunc (display);
    glutMainLoop ();
    return 0;
}
