/* tex_checker.c - a procedural checkerboard texture on two quads in perspective.
 *
 * The texture is 64x64 RGB, GL_UNSIGNED_BYTE, uploaded with glTexImage2D under
 * GL_UNPACK_ALIGNMENT 1 into the default texture object (name 0).  Its checks are
 * 16 texels wide, cream and teal, and the first check of every tile (s and t in
 * [0, 0.25)) is red, so the picture shows where (s, t) = (0, 0) is and which way s
 * and t run.  Both quads use GL_NEAREST (min and mag) and GL_REPEAT with
 * coordinates 0..4, i.e. 4x4 repetitions of the tile.
 *
 *   left:  a floor tilted back about x, GL_MODULATE over glColor (1, 0.75, 0.35):
 *          the checks are tinted orange
 *   right: a wall turned about y, GL_REPLACE: the texture colours exactly, the
 *          current colour (green) is ignored
 *
 * Spec rules exercised: unpacking with GL_UNPACK_ALIGNMENT (rows of 192 bytes);
 * the texture is complete without mipmaps only because the min filter is not a
 * mipmap filter; GL_REPEAT takes the fractional part of s and t; GL_NEAREST picks
 * texel floor(u), floor(v); the texture coordinates are interpolated perspective-
 * correctly (each quad is one polygon, so straight check edges stay straight and
 * the checks shrink towards the far edge); GL_MODULATE multiplies, GL_REPLACE
 * replaces the RGB of an RGB texture and keeps the fragment's alpha.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 128
#define TEX 64

static GLubyte checker[TEX][TEX][3];

static void make_checker(void)
{
    int i, j;
    for (i = 0; i < TEX; i++) {          /* i: row, t direction */
        for (j = 0; j < TEX; j++) {      /* j: column, s direction */
            int odd = ((i / 16) + (j / 16)) & 1;
            GLubyte *p = checker[i][j];
            if (i < 16 && j < 16) {
                p[0] = 220; p[1] = 40; p[2] = 30;      /* the tile's origin check */
            } else if (odd) {
                p[0] = 20; p[1] = 110; p[2] = 120;     /* teal */
            } else {
                p[0] = 240; p[1] = 230; p[2] = 200;    /* cream */
            }
        }
    }
}

static void init(void)
{
    make_checker();
    glClearColor(0.12f, 0.12f, 0.18f, 1.0f);
    glEnable(GL_DEPTH_TEST);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TEX, TEX, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)WIDTH / HEIGHT, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A unit square in the xy plane, centred, with texture coordinates 0..4. */
static void textured_square(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-1.0f, -1.0f, 0.0f);
    glTexCoord2f(4.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f);
    glTexCoord2f(4.0f, 4.0f); glVertex3f(1.0f, 1.0f, 0.0f);
    glTexCoord2f(0.0f, 4.0f); glVertex3f(-1.0f, 1.0f, 0.0f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: the floor, tilted back 62 degrees, modulated by an orange colour. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.75f, 0.35f);
    glPushMatrix();
    glTranslatef(-1.21f, -0.08f, -4.9f);
    glRotatef(-62.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.15f, 1.6f, 1.0f);
    textured_square();
    glPopMatrix();

    /* Right: a wall turned 55 degrees about y; GL_REPLACE ignores the green. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor3f(0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glTranslatef(1.33f, 0.07f, -4.6f);
    glRotatef(-55.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(8.0f, 1.0f, 0.0f, 0.0f);
    textured_square();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
