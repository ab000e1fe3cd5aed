/* GL's suffixed names, as older programs and tutorials write them (issue 51): glActiveTextureARB,
 * glMultiTexCoord2fARB, glPointParameterfvEXT, glFogCoordfEXT and glMultiDrawElementsEXT, from
 * GL_GLEXT_PROTOTYPES. The quad is red, drawn through glMultiDrawElementsEXT with fog coordinate
 * 1 under linear fog from 0 to 1: f = 0, so it shows the fog colour, green, only where
 * glFogCoordfEXT reached GL. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static const GLfloat corners[] = {10, 10, 70, 10, 70, 50, 10, 50};
static const GLubyte quad[] = {0, 1, 2, 3};

void display (void)
{
    const GLvoid* indices[1] = {quad};
    GLsizei count[1] = {4};
    GLfloat attenuation[3] = {1, 0, 0};
    GLfloat green[4] = {0, 1, 0, 1};
    glClear (GL_COLOR_BUFFER_BIT);
    glActiveTextureARB (GL_TEXTURE0_ARB);
    glMultiTexCoord2fARB (GL_TEXTURE0_ARB, 0.5f, 0.5f);
    glPointParameterfvEXT (GL_DISTANCE_ATTENUATION_EXT, attenuation);
    glFogi (GL_FOG_MODE, GL_LINEAR);
    glFogf (GL_FOG_START, 0);
    glFogf (GL_FOG_END, 1);
    glFogfv (GL_FOG_COLOR, green);
    glFogi (GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT);
    glEnable (GL_FOG);
    glFogCoordfEXT (1.0f);
    glColor3f (1, 0, 0);
    glEnableClientState (GL_VERTEX_ARRAY);
    glVertexPointer (2, GL_FLOAT, 0, corners);
    glMultiDrawElementsEXT (GL_QUADS, count, GL_UNSIGNED_BYTE, indices, 1);
    glFlush ();
}

int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowPosition (100, 100);
    glutInitWindowSize (80, 60);
    glutCreateWindow ("suffixed names");
    glClearColor (1, 1, 1, 1);
    glMatrixMode (GL_PROJECTION);
    gluOrtho2D (0, 80, 0, 60);
    glutDisplayFunc (display);
    glutMainLoop ();
    return 0;
}
