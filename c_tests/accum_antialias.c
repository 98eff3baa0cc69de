/* accum_antialias.c — full-scene antialiasing with the accumulation buffer.
 *
 * A lit scene (a tilted cube, a thin triangle fan and a few lines) is drawn eight times with
 * the projection jittered by sub-pixel offsets; each frame is added with
 * glAccum(GL_ACCUM, 1/8) and the sum written back with glAccum(GL_RETURN, 1). The left half
 * shows the accumulated picture, the right half (scissored) the accumulation of the same
 * frames returned with a value of 1.5 and the red channel masked off.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include "common/offscreen.h"

#define W 200
#define H 120
#define FRAMES 8

/* Sub-pixel offsets (in pixels) of an 8-sample pattern. */
static const float jitter[FRAMES][2] = {
    {0.5625f, 0.4375f}, {0.0625f, 0.9375f}, {0.3125f, 0.6875f}, {0.6875f, 0.8125f},
    {0.8125f, 0.1875f}, {0.9375f, 0.5625f}, {0.4375f, 0.0625f}, {0.1875f, 0.3125f},
};

static void scene(void)
{
    int i;
    float light[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    float red[4] = {0.9f, 0.25f, 0.2f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glPushMatrix();
    glTranslatef(-1.2f, 0.0f, -5.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.7f, -0.7f, 0.7f); glVertex3f(0.7f, -0.7f, 0.7f);
    glVertex3f(0.7f, 0.7f, 0.7f); glVertex3f(-0.7f, 0.7f, 0.7f);
    glNormal3f(0, 1, 0);
    glVertex3f(-0.7f, 0.7f, 0.7f); glVertex3f(0.7f, 0.7f, 0.7f);
    glVertex3f(0.7f, 0.7f, -0.7f); glVertex3f(-0.7f, 0.7f, -0.7f);
    glNormal3f(1, 0, 0);
    glVertex3f(0.7f, -0.7f, 0.7f); glVertex3f(0.7f, -0.7f, -0.7f);
    glVertex3f(0.7f, 0.7f, -0.7f); glVertex3f(0.7f, 0.7f, 0.7f);
    glEnd();
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0.2f, 0.9f, 0.4f);
    glVertex3f(1.2f, -0.2f, -5.0f);
    for (i = 0; i <= 12; i++) {
        float a = 0.5236f * i;
        glColor3f(0.2f + 0.06f * i, 0.9f - 0.05f * i, 0.4f);
        glVertex3f(1.2f + 1.3f * cosf(a), -0.2f + 1.3f * sinf(a) * 0.3f, -5.0f);
    }
    glEnd();
    glColor3f(1.0f, 1.0f, 0.6f);
    glBegin(GL_LINES);
    for (i = 0; i < 5; i++) {
        glVertex3f(-2.4f + 0.3f * i, -1.4f, -5.0f);
        glVertex3f(2.2f, -0.9f + 0.2f * i, -5.0f);
    }
    glEnd();
}

static void jittered_frustum(float dx, float dy)
{
    /* glFrustum(-1.667, 1.667, -1, 1, 2, 20) shifted by (dx, dy) pixels. */
    double l = -1.6667, r = 1.6667, b = -1.0, t = 1.0, n = 2.0;
    double sx = dx * (r - l) / W, sy = dy * (t - b) / H;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(l - sx, r - sx, b - sy, t - sy, n, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    int i;
    GLint bits = 0;
    offscreen_begin_ext(W, H, 24, 0, 16);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    if (bits < 16) {
        fprintf(stderr, "accum_antialias: %d accumulation bits\n", bits);
        return 1;
    }
    glClearColor(0.05f, 0.05f, 0.15f, 1.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < FRAMES; i++) {
        jittered_frustum(jitter[i][0] - 0.5f, jitter[i][1] - 0.5f);
        scene();
        glAccum(GL_ACCUM, 1.0f / FRAMES);
    }
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(W / 2, 0, W / 2, H);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.5f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    offscreen_write_ppm(argv[1]);
    offscreen_end();
    return 0;
}
