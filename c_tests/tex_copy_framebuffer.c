/* tex_copy_framebuffer.c - render to the framebuffer, copy it into textures with
 * glCopyTexImage2D and glCopyTexSubImage2D, and texture quads with the result.
 *
 *  1. In a 64x64 viewport at the lower left, a smooth red-green-blue triangle on
 *     dark grey; glCopyTexImage2D copies that square (x 0..63, y 0..63) into two
 *     texture objects, "whole" and "patched" (internal format GL_RGB).
 *  2. Clear, draw four small coloured squares (yellow, magenta, cyan, white) in a
 *     32x32 region whose lower left corner is at window (8, 4), then
 *     glCopyTexSubImage2D copies that region into "patched" at texel (24, 28).
 *  3. Clear the whole window and draw "whole" (left) and "patched" (right) on two
 *     quads turned by a few degrees, GL_REPLACE, GL_LINEAR, about 1.6x magnified.
 *
 * Spec rules exercised: glCopyTexImage2D takes the rectangle whose lower left corner
 * is (x, y) in window coordinates, and the first row copied is texture row t = 0
 * (so the picture stays upright on a quad with t going up); glCopyTexSubImage2D
 * replaces only the given sub-rectangle (the triangle around the patch is kept) and
 * reads from a source offset other than (0, 0); the texture holds the pixels as they
 * were when copied, later drawing does not change it.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 128

static GLuint whole_tex, patched_tex;

static void ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void square(float x, float y, float size, float r, float g, float b)
{
    glColor3f(r, g, b);
    glRectf(x, y, x + size, y + size);
}

static void render_and_copy(void)
{
    /* 1: the triangle, copied whole into both textures. */
    ortho(64, 64);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(4.3f, 5.2f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(59.6f, 12.7f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(21.4f, 58.9f);
    glEnd();

    glGenTextures(1, &whole_tex);
    glBindTexture(GL_TEXTURE_2D, whole_tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glGenTextures(1, &patched_tex);
    glBindTexture(GL_TEXTURE_2D, patched_tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    /* 2: four squares at (8, 4)..(40, 36), copied into the middle of "patched". */
    ortho(WIDTH, HEIGHT);
    glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    square(8.0f, 4.0f, 16.0f, 1.0f, 1.0f, 0.0f);
    square(24.0f, 4.0f, 16.0f, 1.0f, 0.0f, 1.0f);
    square(8.0f, 20.0f, 16.0f, 0.0f, 1.0f, 1.0f);
    square(24.0f, 20.0f, 16.0f, 1.0f, 1.0f, 1.0f);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 24, 28, 8, 4, 32, 32);
}

/* A 100x100 quad centred at (cx, cy), turned by angle degrees, texture 0..1. */
static void textured_quad(float cx, float cy, float angle)
{
    glPushMatrix();
    glTranslatef(cx, cy, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-50.0f, -50.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(50.0f, -50.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(50.0f, 50.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(-50.0f, 50.0f);
    glEnd();
    glPopMatrix();
}

static void display(void)
{
    glClearColor(0.3f, 0.32f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, whole_tex);
    textured_quad(64.3f, 63.6f, 7.0f);
    glBindTexture(GL_TEXTURE_2D, patched_tex);
    textured_quad(191.7f, 64.2f, -11.0f);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    render_and_copy();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    glDeleteTextures(1, &whole_tex);
    glDeleteTextures(1, &patched_tex);
    offscreen_end();
    return 0;
}
