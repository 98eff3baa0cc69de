/* pixels_depth.c — a depth image drawn with glDrawPixels(GL_DEPTH_COMPONENT), then geometry
 * depth-tested against it.
 *
 * The depth buffer is cleared to 1, then a 128 x 96 depth image (a ramp from 0.2 on the
 * left to 0.9 on the right, with a 0.1-deep square "hole" in the middle) is drawn with the
 * colour mask off, so only depth is written. A flat, yellow quad at depth 0.5 and a
 * smooth-shaded quad sloping from 0 to 1 are then drawn with GL_LESS: each shows only where
 * it is nearer than the image. A second depth image of floats is drawn with colour on (the
 * raster colour, blue, fills it), zoomed 2x with GL_DEPTH_SCALE 0.5.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define W 192
#define H 128
#define DW 128
#define DH 96

static GLushort depth16[DH][DW];
static GLfloat depthf[16][24];

int main(int argc, char **argv)
{
    int x, y;
    for (y = 0; y < DH; y++)
        for (x = 0; x < DW; x++) {
            double d = 0.2 + 0.7 * x / (DW - 1);
            if (x >= 48 && x < 80 && y >= 32 && y < 64)
                d = 0.1;
            depth16[y][x] = (GLushort)(d * 65535.0 + 0.5);
        }
    for (y = 0; y < 16; y++)
        for (x = 0; x < 24; x++)
            depthf[y][x] = (x + y) % 8 < 4 ? 0.2f : 1.6f;

    offscreen_begin(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Near 0 and far -1: a vertex's z is its window depth. */
    glOrtho(0.0, W, 0.0, H, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);

    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glWindowPos2i(8, 8);
    glDrawPixels(DW, DH, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depth16);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.85f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(4.0f, 60.0f, 0.5f);
    glVertex3f(188.0f, 60.0f, 0.5f);
    glVertex3f(188.0f, 120.0f, 0.5f);
    glVertex3f(4.0f, 120.0f, 0.5f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(4.0f, 4.0f, 0.0f);
    glColor3f(0.2f, 1.0f, 0.3f);
    glVertex3f(188.0f, 4.0f, 1.0f);
    glVertex3f(188.0f, 56.0f, 1.0f);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(4.0f, 56.0f, 0.0f);
    glEnd();

    /* Float depths, halved by GL_DEPTH_SCALE (1.6 -> 0.8, 0.2 -> 0.1), zoomed 2x, drawn in
     * the raster colour where they pass GL_LESS. */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelZoom(2.0f, 2.0f);
    glColor3f(0.2f, 0.4f, 1.0f);
    glWindowPos2i(136, 8);
    glDrawPixels(24, 16, GL_DEPTH_COMPONENT, GL_FLOAT, depthf);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);

    offscreen_write_ppm(argv[1]);
    offscreen_end();
    return 0;
}
