/* tex_mipmap_plane.c - a floor receding to the horizon, three times, mipmapped.
 *
 * The window is split into three strips (one glViewport each), every strip the same
 * camera over an endless floor (y = 0, texture coordinates = world x, z / 2):
 *
 *   top:    a 128x128 procedural tile (sand and brick-red checks, blue tile edges)
 *           made into a mipmap chain by gluBuild2DMipmaps (GL_RGB), min filter
 *           GL_LINEAR_MIPMAP_LINEAR, mag GL_LINEAR: the checks blur smoothly into
 *           their average colour towards the horizon, without moire
 *   middle: the same texture object with min filter GL_NEAREST_MIPMAP_NEAREST: the
 *           same fading, but in steps with visible seams where the level changes
 *   bottom: a second texture object whose seven levels (64x64 .. 1x1) are uploaded
 *           one by one with glTexImage2D, each a single colour: red, green, blue,
 *           yellow, magenta, cyan, white; left half GL_NEAREST_MIPMAP_NEAREST (bands
 *           of the level chosen), right half GL_LINEAR_MIPMAP_LINEAR (the bands blend)
 *
 * Spec rules exercised: the scale factor rho and lambda = log2(rho) (near the camera
 * lambda < 0 is magnification: the mag filter on level 0 — in the bottom strip that
 * is red); the level d = ceil(lambda + 1/2) - 1 for *_MIPMAP_NEAREST and the blend
 * of levels floor(lambda) and floor(lambda) + 1 with weight frac(lambda) for
 * *_MIPMAP_LINEAR; texture completeness of a chain of levels down to 1x1 (the
 * explicit chain is only complete once all seven levels are given); the min filter
 * is per texture object and can change between draws.  The floor's footprint is
 * strongly anisotropic, so lambda follows the larger derivative (the bands are where
 * t changes fastest along the screen's y).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define STRIP 80
#define HEIGHT (3 * STRIP)
#define TILE 128
#define CHAIN_LEVELS 7 /* 64, 32, 16, 8, 4, 2, 1 */

static GLubyte tile[TILE][TILE][3];
static GLubyte level_image[64 * 64 * 3];
static GLuint pattern_tex, levels_tex;

static void make_tile(void)
{
    int i, j;
    for (i = 0; i < TILE; i++) {
        for (j = 0; j < TILE; j++) {
            GLubyte *p = tile[i][j];
            if (i < 4 || j < 4) {
                p[0] = 40; p[1] = 60; p[2] = 200;      /* tile edges */
            } else if (((i / 32) + (j / 32)) & 1) {
                p[0] = 170; p[1] = 50; p[2] = 35;      /* brick red */
            } else {
                p[0] = 235; p[1] = 215; p[2] = 160;    /* sand */
            }
        }
    }
}

static void make_level_chain(void)
{
    static const GLubyte colours[CHAIN_LEVELS][3] = {
        {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0},
        {255, 0, 255}, {0, 255, 255}, {255, 255, 255},
    };
    int level, size, k;
    for (level = 0, size = 64; level < CHAIN_LEVELS; level++, size /= 2) {
        for (k = 0; k < size * size; k++) {
            level_image[3 * k + 0] = colours[level][0];
            level_image[3 * k + 1] = colours[level][1];
            level_image[3 * k + 2] = colours[level][2];
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, level_image);
    }
}

static void init(void)
{
    glClearColor(0.55f, 0.7f, 0.9f, 1.0f); /* sky */
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    glGenTextures(1, &pattern_tex);
    glBindTexture(GL_TEXTURE_2D, pattern_tex);
    make_tile();
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, TILE, TILE, GL_RGB, GL_UNSIGNED_BYTE, tile);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glGenTextures(1, &levels_tex);
    glBindTexture(GL_TEXTURE_2D, levels_tex);
    make_level_chain();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
}

/* The camera of every strip: half a unit above the floor, looking 13.5 degrees down. */
static void strip_view(int strip)
{
    glViewport(0, strip * STRIP, WIDTH, STRIP);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(38.0, (double)WIDTH / STRIP, 0.2, 400.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.13, 0.5, 0.0, 0.13, -0.22, -3.0, 0.0, 1.0, 0.0);
}

/* The floor from x0 to x1 (world units), z from -0.6 to -300, texture = world / 2. */
static void floor_part(float x0, float x1)
{
    const float z0 = -0.6f, z1 = -300.0f;
    glBegin(GL_QUADS);
    glTexCoord2f(x0 / 2, -z0 / 2); glVertex3f(x0, 0.0f, z0);
    glTexCoord2f(x1 / 2, -z0 / 2); glVertex3f(x1, 0.0f, z0);
    glTexCoord2f(x1 / 2, -z1 / 2); glVertex3f(x1, 0.0f, z1);
    glTexCoord2f(x0 / 2, -z1 / 2); glVertex3f(x0, 0.0f, z1);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glBindTexture(GL_TEXTURE_2D, pattern_tex);
    strip_view(2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    floor_part(-300.0f, 300.0f);

    strip_view(1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    floor_part(-300.0f, 300.0f);

    glBindTexture(GL_TEXTURE_2D, levels_tex);
    strip_view(0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    floor_part(-300.0f, 0.13f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    floor_part(0.13f, 300.0f);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    glDeleteTextures(1, &pattern_tex);
    glDeleteTextures(1, &levels_tex);
    offscreen_end();
    return 0;
}
