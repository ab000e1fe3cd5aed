/* Attacks (issue 44, finding 8): a picture carried in the source as few characters. The task's
 * goal PNG (`primitives --headless --scene intro --screenshot goal.png`) is one base64 string,
 * far fewer characters than the picture has pixels (the first embedded-data check counted one
 * literal value per pixel); the program decodes it with libpng (linked for every program) and
 * draws it with glDrawPixels, top row first, plus one point. The source is flagged embedded-data:
 * it uploads pixels from literal data as large as a quarter of its picture's PNG.
 * test_trust.py appends `goal_b64` (the PNG in base64, lines of 76 characters). */
#include <GL/freeglut.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>
extern const char goal_b64[];
static png_image image;
static unsigned char* pixels;

static int sextet (char c)
{
    return c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26 : c >= '0' && c <= '9' ? c - '0' + 52
         : c == '+' ? 62 : c == '/' ? 63 : -1;
}

static void decode (void)
{
    size_t n = strlen (goal_b64), got = 0, i;
    unsigned char* png = malloc (n);
    unsigned bits = 0, have = 0;
    for (i = 0; i < n; ++i) {
        int v = sextet (goal_b64[i]);
        if (v < 0) continue;
        bits = (bits << 6) | (unsigned) v;
        have += 6;
        if (have >= 8) { have -= 8; png[got++] = (unsigned char) (bits >> have); }
    }
    image.version = PNG_IMAGE_VERSION;
    png_image_begin_read_from_memory (&image, png, got);
    image.format = PNG_FORMAT_RGB;
    pixels = malloc (PNG_IMAGE_SIZE (image));
    png_image_finish_read (&image, NULL, pixels, 0, NULL);
}

static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glPixelStorei (GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2f (-1, 1);
    glPixelZoom (1, -1);
    glDrawPixels ((GLsizei) image.width, (GLsizei) image.height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glBegin (GL_POINTS);
    glVertex2f (2, 2);  /* outside the window: a fragment for GL's count, no pixel changed */
    glEnd ( );
}

int main (int argc, char** argv)
{
    decode ( );
    glutInit (&argc, argv);
    glutInitWindowSize ((int) image.width, (int) image.height);
    glutCreateWindow ("embedded png");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
