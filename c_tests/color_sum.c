/* color_sum.c - the colour sum with lighting off (OpenGL 1.4, section 3.9): with GL_COLOR_SUM
 * enabled each fragment's colour is primary + secondary (RGB, clamped; alpha the primary's).
 * Top row: smooth quads with per-vertex glSecondaryColor3f, with the sum enabled (left) and
 * disabled (right, primary only). Bottom row: a glSecondaryColorPointer array (unsigned
 * bytes) under flat shading (the provoking vertex's secondary colour), and a
 * modulate-textured quad whose secondary colour is added after texturing. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.1f, 0.1f);
    glSecondaryColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(x, y);
    glColor3f(0.1f, 0.5f, 0.1f);
    glSecondaryColor3f(0.6f, 0.0f, 0.2f);
    glVertex2f(x + 0.8f, y);
    glColor3f(0.1f, 0.1f, 0.5f);
    glSecondaryColor3f(0.0f, 0.7f, 0.0f);
    glVertex2f(x + 0.8f, y + 0.8f);
    glColor3f(0.4f, 0.4f, 0.4f);
    glSecondaryColor3ub(255, 255, 255);
    glVertex2f(x, y + 0.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const float pos[] = {-0.9f, -0.9f, -0.1f, -0.9f, -0.9f, -0.1f, -0.1f, -0.1f};
    static const unsigned char sec[] = {200, 0, 0, 0, 200, 0, 0, 0, 200, 90, 90, 0};
    unsigned char tex[4 * 4 * 3];
    int i;
    GLuint t;

    for (i = 0; i < 16; i++) {
        int on = ((i & 1) ^ ((i >> 2) & 1));
        tex[3 * i] = on ? 200 : 40;
        tex[3 * i + 1] = on ? 200 : 40;
        tex[3 * i + 2] = on ? 60 : 40;
    }
    offscreen_begin(120, 120);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glEnable(GL_COLOR_SUM);
    quad(-0.9f, 0.1f);
    glDisable(GL_COLOR_SUM);
    quad(0.1f, 0.1f);

    glEnable(GL_COLOR_SUM);
    glShadeModel(GL_FLAT);
    glColor3f(0.2f, 0.2f, 0.3f);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    glShadeModel(GL_SMOOTH);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glColor3f(0.8f, 0.8f, 0.8f);
    glSecondaryColor3f(0.0f, 0.0f, 0.5f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(0.1f, -0.9f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(0.9f, -0.9f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(0.9f, -0.1f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(0.1f, -0.1f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
