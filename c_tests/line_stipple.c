/* line_stipple.c - dashed and dotted lines with glLineStipple.
 *
 *   top:     GL_LINES with four patterns (dashes 0x00FF, dots 0xAAAA, dash-dot 0x1C47,
 *            0x0F0F with factor 3): the counter restarts at every segment
 *   middle:  a GL_LINE_STRIP zigzag and a GL_LINE_LOOP square: the counter runs on
 *            from segment to segment; a 3-pixel-wide stippled line
 *   bottom:  a quad and a triangle in glPolygonMode(GL_LINE) with stippling: the counter
 *            runs around each polygon's outline; then stippling off again
 *
 * glOrtho in pixel units, end points off the pixel centres.  The scene is about which
 * pixels a stippled line keeps, so every line has one colour.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 128
#define HEIGHT 128

static void init(void)
{
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void dashed_lines(void)
{
    static const unsigned short patterns[4] = {0x00FF, 0xAAAA, 0x1C47, 0x0F0F};
    static const int factors[4] = {1, 1, 2, 3};
    int i;
    for (i = 0; i < 4; i++) {
        float y = 120.37f - 7.3f * i;
        glLineStipple(factors[i], patterns[i]);
        glColor3f(1.0f, 0.9f - 0.2f * i, 0.2f + 0.2f * i);
        glBegin(GL_LINES);
        glVertex2f(3.4f, y);
        glVertex2f(60.7f, y);
        /* A second segment of the same glBegin: its pattern starts over. */
        glVertex2f(66.2f, y - 0.6f);
        glVertex2f(124.9f, y + 2.3f);
        glEnd();
    }
    /* A steep line drawn top down: the pattern starts at its first vertex. */
    glLineStipple(2, 0x3333);
    glColor3f(0.3f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(122.6f, 92.7f);
    glVertex2f(110.3f, 60.2f);
    glEnd();
}

static void strips(void)
{
    int i;
    glLineStipple(1, 0x0FFF);
    glColor3f(0.4f, 1.0f, 0.4f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++)
        glVertex2f(4.3f + 7.9f * i, (i % 2) ? 88.6f : 66.2f);
    glEnd();

    glLineStipple(2, 0x5F5F);
    glColor3f(1.0f, 0.5f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(70.4f, 64.3f);
    glVertex2f(100.6f, 64.3f);
    glVertex2f(100.6f, 88.7f);
    glVertex2f(70.4f, 88.7f);
    glEnd();

    glLineWidth(3.0f);
    glLineStipple(1, 0xF0F0);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(6.2f, 58.4f);
    glVertex2f(120.7f, 52.1f);
    glEnd();
    glLineWidth(1.0f);
}

static void outlines(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x33FF);
    glColor3f(1.0f, 0.6f, 0.2f);
    glBegin(GL_QUADS);
    glVertex2f(8.3f, 8.4f);
    glVertex2f(50.6f, 10.2f);
    glVertex2f(46.8f, 42.5f);
    glVertex2f(10.1f, 40.7f);
    glEnd();
    glColor3f(0.5f, 0.7f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(60.2f, 8.6f);
    glVertex2f(100.4f, 12.3f);
    glVertex2f(78.7f, 44.1f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Stippling off: solid again, whatever the pattern. */
    glDisable(GL_LINE_STIPPLE);
    glColor3f(0.9f, 0.9f, 0.3f);
    glBegin(GL_LINES);
    glVertex2f(106.3f, 8.2f);
    glVertex2f(123.8f, 44.6f);
    glEnd();
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    dashed_lines();
    strips();
    outlines();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
