/* logic_op.c - glLogicOp: all sixteen operations, and the XOR rubber band.
 *
 * Top: a 4 x 4 grid, one cell per operation in table 4.2's order (GL_CLEAR ... GL_SET,
 * left to right, bottom row first). Each cell has a background of four flat colour
 * bands and, drawn with the cell's operation, a square of two flat colours across them:
 * every (source, destination) pair of bits shows up. Blending is enabled throughout to
 * show that the logic op takes its place.
 * Bottom: over stripes of colour, an XOR "rubber band" rectangle outline drawn twice at
 * one place (it erases itself: the stripes come back untouched), and once at another,
 * plus a filled XOR rectangle with green masked off (glColorMask), all inside
 * glPushAttrib / glPopAttrib(GL_COLOR_BUFFER_BIT): the last square, drawn after the
 * pop, must be plain again (no logic op, every channel).
 * Flat colours only: a logic op turns a one-level rounding difference into large ones.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define CELL 40
#define WIDTH (4 * CELL)
#define HEIGHT (4 * CELL + 64)

static const GLenum ops[16] = {
    GL_CLEAR, GL_AND,  GL_AND_REVERSE,  GL_COPY, GL_AND_INVERTED, GL_NOOP,
    GL_XOR,   GL_OR,   GL_NOR,          GL_EQUIV, GL_INVERT,      GL_OR_REVERSE,
    GL_COPY_INVERTED,  GL_OR_INVERTED,  GL_NAND, GL_SET,
};

static const GLubyte bands[4][3] = {
    {255, 0, 0}, {0, 200, 255}, {40, 255, 90}, {250, 250, 250},
};

static void rect_outline(int x0, int y0, int x1, int y1)
{
    glBegin(GL_LINE_LOOP);
    glVertex2f(x0 + 0.5f, y0 + 0.5f);
    glVertex2f(x1 - 0.5f, y0 + 0.5f);
    glVertex2f(x1 - 0.5f, y1 - 0.5f);
    glVertex2f(x0 + 0.5f, y1 - 0.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    int i, k;
    offscreen_begin(WIDTH, HEIGHT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);

    /* The grid. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (i = 0; i < 16; i++) {
        int x = (i % 4) * CELL, y = 64 + (i / 4) * CELL;
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        for (k = 0; k < 4; k++) {
            glColor3ubv(bands[k]);
            glRecti(x, y + k * CELL / 4, x + CELL, y + (k + 1) * CELL / 4);
        }
        glEnable(GL_BLEND);
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(ops[i]);
        glColor3ub(0xcc, 0x55, 0xf0);
        glRecti(x + 6, y + 6, x + CELL / 2, y + CELL - 6);
        glColor3ub(0x0f, 0xaa, 0x33);
        glRecti(x + CELL / 2, y + 6, x + CELL - 6, y + CELL - 6);
    }
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);

    /* The rubber band. */
    for (k = 0; k < 8; k++) {
        glColor3ub((GLubyte)(k * 32), (GLubyte)(255 - k * 28), (GLubyte)(k % 2 ? 200 : 40));
        glRecti(k * WIDTH / 8, 0, (k + 1) * WIDTH / 8, 64);
    }
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3ub(255, 255, 255);
    rect_outline(8, 8, 70, 56);
    rect_outline(8, 8, 70, 56); /* erased again */
    rect_outline(24, 14, 120, 50);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3ub(0x80, 0x40, 0xff);
    glRecti(96, 20, 150, 44);
    glPopAttrib();
    glColor3ub(255, 255, 0);
    glRecti(140, 4, 156, 16);

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
