/* blend_func_separate.c - glBlendFuncSeparate (OpenGL 1.4): separate RGB and alpha factors.
 * Four translucent quads over a striped background are blended with RGB factors
 * (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) and different alpha factors each; the destination
 * alpha they leave is then made visible by a second pass that blends a white quad with
 * (GL_DST_ALPHA, GL_ZERO) over the bottom half of each. glBlendFunc afterwards sets all
 * four factors again (the rightmost strip). */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum alpha_src[5] = {GL_ONE, GL_ZERO, GL_SRC_ALPHA, GL_DST_ALPHA, 0};
    static const GLenum alpha_dst[5] = {GL_ZERO, GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, 0};
    int i;

    offscreen_begin(160, 80);
    glClearColor(0.2f, 0.2f, 0.2f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, 5.0, 0.0, 2.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 10; i++) {
        glColor4f(i & 1 ? 0.9f : 0.1f, 0.3f, i & 1 ? 0.1f : 0.8f, i & 1 ? 1.0f : 0.25f);
        rect(0.5f * i, 0.0f, 0.5f * i + 0.5f, 2.0f);
    }
    glEnable(GL_BLEND);
    for (i = 0; i < 5; i++) {
        if (i < 4)
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, alpha_src[i], alpha_dst[i]);
        else
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(0.2f + 0.15f * i, 0.9f, 0.4f, 0.6f);
        rect(i + 0.1f, 0.1f, i + 0.9f, 1.9f);
    }
    /* Show the destination alpha in the bottom half. */
    glBlendFuncSeparate(GL_DST_ALPHA, GL_ZERO, GL_ONE, GL_ZERO);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    rect(0.0f, 0.0f, 5.0f, 0.8f);
    glDisable(GL_BLEND);
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
