/* polygon_stipple.c - filled polygons through glPolygonStipple.
 *
 *   left:    a smooth-shaded quad through a halftone pattern (every other pixel, rows
 *            shifted), a triangle through a pattern of diagonal stripes and a 6 x 6 block
 *   right:   the same quad with stippling disabled; a line and a polygon in GL_LINE mode
 *            drawn while stippling is enabled (the polygon stipple leaves them alone)
 *   bottom:  a depth-tested pair: a stippled quad in front lets the one behind show
 *            through its holes
 *
 * The pattern is anchored to window coordinates (x mod 32, y mod 32), so the quads are
 * placed off the 32-pixel grid on purpose.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 128
#define HEIGHT 128

static GLubyte halftone[128], stripes[128];

static void make_patterns(void)
{
    int row, col;
    for (row = 0; row < 32; row++) {
        for (col = 0; col < 4; col++) {
            halftone[row * 4 + col] = (row % 2) ? 0x55 : 0xAA;
            /* Diagonal stripes 3 pixels wide, and a solid 6 x 6 block in the corner. */
            {
                int bit, byte = 0;
                for (bit = 0; bit < 8; bit++) {
                    int x = col * 8 + bit;
                    int on = ((x + row) % 8) < 3 || (x < 6 && row < 6);
                    byte |= on << (7 - bit);
                }
                stripes[row * 4 + col] = (GLubyte)byte;
            }
        }
    }
}

/* A smooth-shaded rectangle as two triangles (v0 v1 v2, v0 v2 v3). (As one GL_QUADS,
 * Mesa 22.3's llvmpipe interpolates its green and blue wrongly under the polygon stipple.) */
static void quad(float x0, float y0, float x1, float y1, float z)
{
    static const float colours[4][3] = {
        {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.2f, 0.2f, 1.0f}, {1.0f, 1.0f, 0.2f},
    };
    const float xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    static const int order[6] = {0, 1, 2, 0, 2, 3};
    int k;
    glBegin(GL_TRIANGLES);
    for (k = 0; k < 6; k++) {
        glColor3fv(colours[order[k]]);
        glVertex3f(xs[order[k]], ys[order[k]], z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    make_patterns();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);

    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(halftone);
    quad(5.3f, 70.4f, 58.6f, 121.7f, 0.0f);

    glPolygonStipple(stripes);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.6f, 0.1f);
    glVertex2f(8.2f, 38.6f);
    glColor3f(0.1f, 0.7f, 0.9f);
    glVertex2f(60.4f, 44.3f);
    glColor3f(0.8f, 0.3f, 0.9f);
    glVertex2f(30.7f, 66.1f);
    glEnd();

    /* Lines and GL_LINE polygons are not polygon-stippled. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(66.4f, 66.3f);
    glVertex2f(122.6f, 60.2f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(70.3f, 40.2f);
    glVertex2f(118.6f, 42.7f);
    glVertex2f(96.1f, 56.4f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glDisable(GL_POLYGON_STIPPLE);
    quad(69.2f, 70.4f, 122.5f, 121.7f, 0.0f);

    /* Depth: the stippled quad in front (glOrtho's near plane is z = 1 here, so z = 0.5
     * is nearer than z = -0.5) covers the far one only where its pattern has ones. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.9f);
    glBegin(GL_QUADS);
    glVertex3f(20.5f, 4.2f, -0.5f);
    glVertex3f(110.7f, 4.2f, -0.5f);
    glVertex3f(110.7f, 34.6f, -0.5f);
    glVertex3f(20.5f, 34.6f, -0.5f);
    glEnd();
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(stripes);
    glColor3f(0.95f, 0.95f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(4.3f, 10.1f, 0.5f);
    glVertex3f(90.2f, 10.1f, 0.5f);
    glVertex3f(90.2f, 30.4f, 0.5f);
    glVertex3f(4.3f, 30.4f, 0.5f);
    glEnd();

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
