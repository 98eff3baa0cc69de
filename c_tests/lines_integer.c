/* lines_integer.c - lines at integer coordinates, as course code draws axes and grids.
 *
 * With glOrtho in pixel units and integer end points, a horizontal line lies exactly on the
 * boundary between two pixel rows (and a vertical one between two columns): the spec's
 * diamond rule leaves the choice to the implementation.  This scene checks the choice on
 * every kind of tie: a grid of horizontal and vertical lines, a box as a GL_LINE_LOOP,
 * rising and falling lines of slope 1/2 and 2 through pixel corners, 45-degree diagonals,
 * lines of width 2 and 3, and points of size 1-3 at integer positions.  Last, lines of
 * even widths (2 and 4) off the grid: their columns of fragments are centred on the line
 * (section 3.4.2), which puts the extra row below for a line just above a pixel centre.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 128
#define HEIGHT 128

int main(int argc, char **argv)
{
    int i;
    offscreen_begin(WIDTH, HEIGHT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* A grid: every 8 pixels, horizontal lines left to right, vertical ones top down. */
    glColor3f(0.3f, 0.3f, 0.5f);
    glBegin(GL_LINES);
    for (i = 0; i <= 8; i++) {
        glVertex2i(4, 64 + 8 * i);
        glVertex2i(68, 64 + 8 * i);
        glVertex2i(4 + 8 * i, 128);
        glVertex2i(4 + 8 * i, 64);
    }
    glEnd();

    /* Axes through the grid's middle, drawn right to left and bottom up. */
    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_LINES);
    glVertex2i(68, 96);
    glVertex2i(4, 96);
    glVertex2i(36, 64);
    glVertex2i(36, 128);
    glEnd();

    /* A box. */
    glColor3f(0.3f, 1.0f, 0.3f);
    glBegin(GL_LINE_LOOP);
    glVertex2i(76, 70);
    glVertex2i(122, 70);
    glVertex2i(122, 120);
    glVertex2i(76, 120);
    glEnd();

    /* Slopes 1/2 and 2, rising and falling, and 45-degree diagonals, both directions. */
    glColor3f(1.0f, 1.0f, 0.3f);
    glBegin(GL_LINES);
    glVertex2i(4, 4);
    glVertex2i(44, 24);
    glVertex2i(44, 30);
    glVertex2i(4, 50);
    glVertex2i(50, 4);
    glVertex2i(60, 24);
    glVertex2i(70, 24);
    glVertex2i(60, 4);
    glVertex2i(80, 4);
    glVertex2i(100, 24);
    glVertex2i(124, 4);
    glVertex2i(104, 24);
    glEnd();

    /* Wide lines and points at integer positions. */
    glColor3f(0.4f, 0.8f, 1.0f);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glVertex2i(50, 40);
    glVertex2i(90, 40);
    glVertex2i(96, 30);
    glVertex2i(96, 58);
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glVertex2i(50, 52);
    glVertex2i(90, 52);
    glVertex2i(110, 30);
    glVertex2i(110, 58);
    glEnd();
    glColor3f(1.0f, 0.8f, 0.4f);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glVertex2f(4.3f, 33.2f);
    glVertex2f(44.6f, 33.2f);
    glVertex2f(4.3f, 36.3f);
    glVertex2f(44.6f, 44.4f);
    glEnd();
    glLineWidth(4.0f);
    glBegin(GL_LINES);
    glVertex2f(118.2f, 30.3f);
    glVertex2f(118.2f, 60.6f);
    glVertex2f(60.3f, 60.2f);
    glVertex2f(86.6f, 58.1f);
    glEnd();
    glLineWidth(1.0f);
    glColor3f(1.0f, 0.6f, 1.0f);
    for (i = 1; i <= 3; i++) {
        glPointSize((float)i);
        glBegin(GL_POINTS);
        glVertex2i(10 * i, 58);
        glVertex2i(10 * i + 4, 54);
        glEnd();
    }
    glPointSize(1.0f);

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
