/* tex_objects_env.c - texture objects, the texture environments, wrap modes and
 * glTexSubImage2D, on a 4x3 grid of quads (glOrtho, 64x64-pixel cells).
 *
 * Five texture objects (glGenTextures / glBindTexture), switched between draws:
 * "disc" RGBA 32x32 (yellow and purple rings, alpha 1 inside a circle fading to 0),
 * "xor" LUMINANCE 32x32 (the i XOR j pattern), "cross" INTENSITY 16x16, "arrow" RGB
 * 8x8 (red grows with s, green with t, a white texel at the origin), "patched" RGB
 * 16x16 checks.  Cells, left to right, top row first:
 *
 *   0 disc, GL_DECAL over a smooth-coloured quad: the rings inside, the vertex
 *     colours outside (C = Cf (1 - At) + Ct At, alpha Af)
 *   1 disc, GL_MODULATE with blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over stripes
 *   2 xor, GL_MODULATE over a cyan colour (C = Cf Lt)
 *   3 cross, GL_BLEND with GL_TEXTURE_ENV_COLOR yellow over a smooth blue-magenta
 *     quad (C = Cf (1 - It) + Cc It)
 *   4 xor, GL_ADD over dark red (C = Cf + Lt, clamped)
 *   5 arrow, GL_CLAMP_TO_EDGE, coordinates -0.5..1.5: edge texels stretched out
 *   6 arrow, GL_MIRRORED_REPEAT, coordinates -1..2: mirrored copies around the middle
 *   7 arrow, GL_CLAMP_TO_BORDER with a green border colour, GL_LINEAR: the image
 *     framed by the border colour, blended into it over half a texel
 *   8 patched, before glTexSubImage2D
 *   9 patched, after glTexSubImage2D wrote a 7x5 orange-to-red gradient patch at
 *     texel (5, 3) (rows of 21 bytes, GL_UNPACK_ALIGNMENT 1): cell 8 must still
 *     show the old checks, as the draw came before the update
 *  10 an ALPHA texture (vertical bars of alpha), GL_MODULATE with blending over
 *     stripes: colour from glColor, alpha from the texture (Av = Af At)
 *  11 after glDeleteTextures of the bound "xor" texture: the binding reverts to the
 *     default texture 0, which has no image, so it is incomplete and texturing acts
 *     as if disabled: the plain smooth colours
 *
 * The wrap mode and filters are per texture object; "arrow" changes its wrap mode
 * between cells 5, 6 and 7.  All images are magnified (LINEAR or NEAREST as said),
 * and the quads start off the pixel grid so NEAREST never samples at a texel edge.
 * glDeleteTextures at the end also gets 0 and a never-used name (both ignored).
 */
#include <math.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 192
#define CELL 64

enum { DISC, XOR, CROSS, ARROW, PATCHED, BARS, N_TEX };
static GLuint tex[N_TEX];

static GLubyte disc[32][32][4];
static GLubyte xor_image[32][32];
static GLubyte cross[16][16];
static GLubyte arrow[8][8][3];
static GLubyte checks[16][16][3];
static GLubyte patch[5][7][3];
static GLubyte bars[8][16];

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 32; i++) {
        for (j = 0; j < 32; j++) {
            double r = sqrt((i - 15.5) * (i - 15.5) + (j - 15.5) * (j - 15.5));
            double a = (15.0 - r) / 3.0;
            int ring = ((int)(r / 3.0)) & 1;
            disc[i][j][0] = ring ? 250 : 120;
            disc[i][j][1] = ring ? 220 : 40;
            disc[i][j][2] = ring ? 40 : 170;
            disc[i][j][3] = (GLubyte)(255.0 * (a < 0.0 ? 0.0 : a > 1.0 ? 1.0 : a));
            xor_image[i][j] = (GLubyte)((i ^ j) * 8);
        }
    }
    for (i = 0; i < 16; i++) {
        for (j = 0; j < 16; j++) {
            int in_cross = (i >= 6 && i < 10) || (j >= 6 && j < 10);
            cross[i][j] = in_cross ? 255 : 30;
            checks[i][j][0] = (((i / 4) + (j / 4)) & 1) ? 40 : 230;
            checks[i][j][1] = (((i / 4) + (j / 4)) & 1) ? 70 : 230;
            checks[i][j][2] = (((i / 4) + (j / 4)) & 1) ? 160 : 240;
            bars[i / 2][j] = (GLubyte)((j & 2) ? 255 : 60);
        }
    }
    for (i = 0; i < 8; i++) {
        for (j = 0; j < 8; j++) {
            arrow[i][j][0] = (GLubyte)(30 + 32 * j);
            arrow[i][j][1] = (GLubyte)(30 + 32 * i);
            arrow[i][j][2] = 90;
        }
    }
    arrow[0][0][0] = arrow[0][0][1] = arrow[0][0][2] = 255;
    for (i = 0; i < 5; i++) {
        for (j = 0; j < 7; j++) {
            patch[i][j][0] = 255;
            patch[i][j][1] = (GLubyte)(200 - 30 * j);
            patch[i][j][2] = (GLubyte)(40 * i);
        }
    }
}

static void filters(GLenum filter, GLenum wrap)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

static void init(void)
{
    make_images();
    glClearColor(0.2f, 0.2f, 0.22f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(N_TEX, tex);

    glBindTexture(GL_TEXTURE_2D, tex[DISC]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, disc);
    filters(GL_LINEAR, GL_CLAMP_TO_EDGE);

    glBindTexture(GL_TEXTURE_2D, tex[XOR]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 32, 32, 0, GL_LUMINANCE,
                 GL_UNSIGNED_BYTE, xor_image);
    filters(GL_NEAREST, GL_REPEAT);

    glBindTexture(GL_TEXTURE_2D, tex[CROSS]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 16, 16, 0, GL_LUMINANCE,
                 GL_UNSIGNED_BYTE, cross);
    filters(GL_LINEAR, GL_REPEAT);

    glBindTexture(GL_TEXTURE_2D, tex[ARROW]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, arrow);
    filters(GL_NEAREST, GL_CLAMP_TO_EDGE);

    glBindTexture(GL_TEXTURE_2D, tex[PATCHED]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checks);
    filters(GL_NEAREST, GL_REPEAT);

    glBindTexture(GL_TEXTURE_2D, tex[BARS]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 16, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, bars);
    filters(GL_NEAREST, GL_REPEAT);

    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

/* The quad of cell (col, row) (row 0 at the top), texture coordinates s0..s1,
 * t0..t1, with the four vertex colours given (or the current colour if NULL). */
static void cell_quad(int col, int row, float s0, float t0, float s1, float t1,
                      const GLfloat colours[4][4])
{
    float x0 = col * CELL + 4.3f, x1 = col * CELL + 59.7f;
    float y0 = HEIGHT - (row + 1) * CELL + 4.4f, y1 = HEIGHT - row * CELL - 4.2f;
    glBegin(GL_QUADS);
    if (colours) glColor4fv(colours[0]);
    glTexCoord2f(s0, t0); glVertex2f(x0, y0);
    if (colours) glColor4fv(colours[1]);
    glTexCoord2f(s1, t0); glVertex2f(x1, y0);
    if (colours) glColor4fv(colours[2]);
    glTexCoord2f(s1, t1); glVertex2f(x1, y1);
    if (colours) glColor4fv(colours[3]);
    glTexCoord2f(s0, t1); glVertex2f(x0, y1);
    glEnd();
}

/* Untextured diagonal stripes behind a blended cell. */
static void stripes(int col, int row)
{
    float x0 = col * CELL + 2.0f, y0 = HEIGHT - (row + 1) * CELL + 2.0f;
    int k;
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    for (k = 0; k < 6; k++) {
        float y = y0 + k * 10.0f;
        glColor3f(k & 1 ? 0.9f : 0.1f, 0.5f, k & 1 ? 0.1f : 0.9f);
        glVertex2f(x0, y);
        glVertex2f(x0 + 60.0f, y + 3.0f);
        glVertex2f(x0 + 60.0f, y + 13.0f);
        glVertex2f(x0, y + 10.0f);
    }
    glEnd();
    glEnable(GL_TEXTURE_2D);
}

static void env(GLenum mode)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
}

static void display(void)
{
    /* Red, green, cyan, magenta: the colour at each corner is affine in x and y
     * (c2 = c1 + c3 - c0), so the quad looks the same whichever diagonal splits it
     * into triangles (the split is the implementation's choice). */
    static const GLfloat rgcm[4][4] = {
        {0.9f, 0.1f, 0.1f, 1}, {0.1f, 0.9f, 0.1f, 1}, {0.1f, 0.9f, 0.9f, 1},
        {0.9f, 0.1f, 0.9f, 1}};
    static const GLfloat blue_magenta[4][4] = {
        {0.1f, 0.1f, 0.8f, 1}, {0.7f, 0.1f, 0.7f, 1}, {0.7f, 0.1f, 0.7f, 1},
        {0.1f, 0.1f, 0.8f, 1}};
    GLfloat yellow[4] = {1.0f, 0.85f, 0.1f, 1.0f};
    GLfloat green_border[4] = {0.1f, 0.8f, 0.3f, 1.0f};
    GLuint unused_names[2] = {0, 4000};

    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);

    glBindTexture(GL_TEXTURE_2D, tex[DISC]);
    env(GL_DECAL);
    cell_quad(0, 0, 0, 0, 1, 1, rgcm);

    stripes(1, 0);
    env(GL_MODULATE);
    glEnable(GL_BLEND);
    glColor4f(1, 1, 1, 1);
    cell_quad(1, 0, 0, 0, 1, 1, NULL);
    glDisable(GL_BLEND);

    glBindTexture(GL_TEXTURE_2D, tex[XOR]);
    glColor3f(0.3f, 0.8f, 1.0f);
    cell_quad(2, 0, 0.02f, 0.03f, 1.02f, 1.03f, NULL);

    glBindTexture(GL_TEXTURE_2D, tex[CROSS]);
    env(GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, yellow);
    cell_quad(3, 0, 0, 0, 1, 1, blue_magenta);

    glBindTexture(GL_TEXTURE_2D, tex[XOR]);
    env(GL_ADD);
    glColor3f(0.35f, 0.0f, 0.05f);
    cell_quad(0, 1, 0.02f, 0.03f, 1.02f, 1.03f, NULL);

    glBindTexture(GL_TEXTURE_2D, tex[ARROW]);
    env(GL_REPLACE);
    cell_quad(1, 1, -0.5f, -0.5f, 1.5f, 1.5f, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    cell_quad(2, 1, -1.0f, -1.0f, 2.0f, 2.0f, NULL);
    filters(GL_LINEAR, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, green_border);
    cell_quad(3, 1, -0.5f, -0.5f, 1.5f, 1.5f, NULL);

    glBindTexture(GL_TEXTURE_2D, tex[PATCHED]);
    cell_quad(0, 2, 0.01f, 0.02f, 1.01f, 1.02f, NULL);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 3, 7, 5, GL_RGB, GL_UNSIGNED_BYTE, patch);
    cell_quad(1, 2, 0.01f, 0.02f, 1.01f, 1.02f, NULL);

    glBindTexture(GL_TEXTURE_2D, tex[BARS]);
    env(GL_MODULATE);
    stripes(2, 2);
    glEnable(GL_BLEND);
    glColor4f(1.0f, 0.95f, 0.6f, 1.0f);
    cell_quad(2, 2, 0.01f, 0.02f, 1.01f, 1.02f, NULL);
    glDisable(GL_BLEND);

    glBindTexture(GL_TEXTURE_2D, tex[XOR]);
    glDeleteTextures(1, &tex[XOR]); /* bound: GL_TEXTURE_2D reverts to texture 0 */
    cell_quad(3, 2, 0, 0, 1, 1, rgcm);

    glDeleteTextures(2, unused_names);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    glDeleteTextures(N_TEX, tex); /* the deleted XOR name is silently ignored */
    offscreen_end();
    return 0;
}
