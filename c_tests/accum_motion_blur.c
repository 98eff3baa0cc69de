/* accum_motion_blur.c — motion blur with the accumulation buffer.
 *
 * A white-and-orange square moves to the right over twelve steps, rotating as it goes. After
 * each step the accumulation buffer decays (glAccum(GL_MULT, 0.7)) and the new frame is
 * added (glAccum(GL_ACCUM, 0.3)), so earlier positions fade into a trail; GL_RETURN shows
 * the result. A GL_LOAD of a gradient and a GL_ADD of -0.25 below the trail check those two
 * operations, and a scissored strip raised twice by GL_ADD 0.25 and returned with 2 shows
 * GL_RETURN's clamp to [0, 1]. (Values driven past 1 inside the buffer are left out: Mesa's
 * 16-bit buffer wraps them round where the spec clamps; tests/accum.rs checks the clamp.)
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define W 220
#define H 120
#define STEPS 12

static void square(float x, float angle)
{
    glPushMatrix();
    glTranslatef(x, 80.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(-14.0f, -14.0f);
    glColor3f(1.0f, 0.5f, 0.1f);
    glVertex2f(14.0f, -14.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(14.0f, 14.0f);
    glColor3f(0.9f, 0.3f, 0.1f);
    glVertex2f(-14.0f, 14.0f);
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    int i;
    offscreen_begin_ext(W, H, 24, 0, 16);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearAccum(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < STEPS; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        square(30.0f + 14.0f * i, 7.5f * i);
        glAccum(GL_MULT, 0.7f);
        glAccum(GL_ACCUM, 0.3f);
    }

    /* Below: a gradient loaded at 0.8, lowered by 0.25 (clamped at 0 when returned). */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(0.0f, 0.2f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    glColor3f(1.0f, 0.9f, 0.0f);
    glVertex2f(W, 0.0f);
    glVertex2f(W, 50.0f);
    glColor3f(0.0f, 0.2f, 1.0f);
    glVertex2f(0.0f, 50.0f);
    glEnd();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, W, 50);
    glAccum(GL_LOAD, 0.8f);
    glScissor(0, 0, W, 25);
    glAccum(GL_ADD, -0.25f);
    /* A strip raised by 0.5 and returned doubled: clamped to 1 where it passes it. */
    glScissor(100, 30, 20, 14);
    glAccum(GL_ADD, 0.25f);
    glAccum(GL_ADD, 0.25f);
    glScissor(0, 0, W, H);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 30, 20, 14);
    glAccum(GL_RETURN, 2.0f);
    glDisable(GL_SCISSOR_TEST);

    offscreen_write_ppm(argv[1]);
    offscreen_end();
    return 0;
}
