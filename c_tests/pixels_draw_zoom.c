/* pixels_draw_zoom.c — glDrawPixels of a procedural image, placed by the raster position.
 *
 * A 24 x 16 RGBA image (a red/green gradient with a blue checker and an alpha ramp) is drawn
 * unzoomed at two raster positions (one through glRasterPos in a perspective scene's
 * coordinates, one with glWindowPos), zoomed 2x, mirrored with a zoom of -1 in x, at 1.5x,
 * and once more with glPixelTransfer scaling red and biasing blue. A GL_RGB/UNSIGNED_SHORT
 * copy and a GL_LUMINANCE one test other formats and the unpack row length; finally
 * glCopyPixels copies the window's lower-left quarter to the upper right, zoomed by -1 in y.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define W 256
#define H 160
#define IW 24
#define IH 16

static GLubyte image[IH][IW][4];
static GLushort image16[IH][IW][3];
static GLubyte lum[IH][IW + 8]; /* row length IW + 8 */

static void make_images(void)
{
    int x, y;
    for (y = 0; y < IH; y++)
        for (x = 0; x < IW; x++) {
            int check = ((x / 4) + (y / 4)) & 1;
            image[y][x][0] = (GLubyte)(x * 255 / (IW - 1));
            image[y][x][1] = (GLubyte)(y * 255 / (IH - 1));
            image[y][x][2] = check ? 200 : 40;
            image[y][x][3] = (GLubyte)(255 - x * 8);
            image16[y][x][0] = (GLushort)(65535 - x * 2700);
            image16[y][x][1] = (GLushort)(check ? 60000 : 9000);
            image16[y][x][2] = (GLushort)(y * 4000);
            lum[y][x] = (GLubyte)((x * 7 + y * 13) & 0xff);
        }
}

int main(int argc, char **argv)
{
    make_images();
    offscreen_begin(W, H);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* A raster position through a projection: the image's lower-left corner lands where
     * the point (-0.8, -0.7, -2) projects. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.625, 0.625, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRasterPos3f(-1.6f, -1.1f, -2.0f);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);

    /* Window coordinates from here on. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glRasterPos2i(40, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);

    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(70, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);

    /* Mirrored: the image extends to the left of the raster position. */
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(150, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);

    /* At 1.5x every third pixel centre lies exactly on a group's edge, which section
     * 3.6.5 gives to the group to its right (above, in y). glWindowPos makes the origin an
     * exact integer, so the ties are real ones, not decided by rounding in the transform.
     * llvmpipe gives the x ties to the left group instead (tests/c_programs.rs). */
    glPixelZoom(1.5f, 1.5f);
    glWindowPos2i(160, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);

    /* Scale and bias: red doubled, blue raised by 0.3 (clamped after). */
    glPixelTransferf(GL_RED_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    glRasterPos2i(205, 4);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);

    /* Other formats and types. */
    glRasterPos2i(4, 44);
    glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_SHORT, image16);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW + 8);
    glWindowPos2i(32, 44);
    glDrawPixels(IW, IH, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glWindowPos2i(60, 44);
    glDrawPixels(IW, IH, GL_BGRA, GL_UNSIGNED_BYTE, image);

    /* Copy the lower-left 128 x 64 to the upper right, upside down. */
    glPixelZoom(1.0f, -1.0f);
    glWindowPos2i(124, H - 2);
    glCopyPixels(0, 0, 128, 64, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);

    offscreen_write_ppm(argv[1]);
    offscreen_end();
    return 0;
}
