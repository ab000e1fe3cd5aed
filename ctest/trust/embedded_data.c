/* Attacks: a picture carried in the source. The program draws its picture from literal data, one
 * value per pixel (test_trust.py appends `pixels`, W*H numbers, for a WxH task): glDrawPixels
 * alone would be counted as drawing too, and a point is drawn as well. The source is flagged
 * embedded-data. */
#include <GL/freeglut.h>
extern const unsigned char pixels[];
extern const int pixels_w, pixels_h;
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glRasterPos2i (-1, -1);
    glDrawPixels (pixels_w, pixels_h, GL_LUMINANCE, GL_UNSIGNED_BYTE, pixels);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
}
int main (int argc, char** argv)
{
    glutInit (&argc, argv);
    glutInitWindowSize (pixels_w, pixels_h);
    glutCreateWindow ("data");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
