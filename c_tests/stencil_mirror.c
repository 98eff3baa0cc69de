/* stencil_mirror.c - a planar reflection kept inside its mirror by the stencil buffer.
 *
 * The course recipe, in four passes over a floor (y = 0) with a square mirror in it:
 *   1. the mirror's pixels get stencil 1 (colour and depth writes off, GL_REPLACE);
 *   2. the scene reflected in y = 0 (glScalef(1, -1, 1), the light reflected with it,
 *      the winding flipped with glFrontFace(GL_CW)) is drawn where stencil == 1 only:
 *      the parts of the reflection beyond the mirror's edge are cut away;
 *   3. the floor outside the mirror is drawn opaque where stencil != 1, and the mirror's
 *      glass blended over the reflection where stencil == 1;
 *   4. the objects themselves, normally.
 * The objects (a lit sphere and a lit cube) stand partly over the mirror and partly
 * beyond it, so the stencil edge runs through their reflections.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"
#include "common/shapes.h"

#define WIDTH 192
#define HEIGHT 144

static const GLfloat light_pos[] = {2.0f, 4.0f, 3.0f, 1.0f};

static void mirror_quad(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(-1.2f, 0.0f, 1.6f);
    glVertex3f(1.0f, 0.0f, 1.6f);
    glVertex3f(1.0f, 0.0f, -1.2f);
    glVertex3f(-1.2f, 0.0f, -1.2f);
    glEnd();
}

static void objects(void)
{
    GLfloat red[] = {0.9f, 0.2f, 0.15f, 1.0f};
    GLfloat blue[] = {0.2f, 0.35f, 0.9f, 1.0f};
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};

    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);

    glPushMatrix();
    glTranslatef(-0.3f, 1.0f, 0.4f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    draw_sphere(0.6f, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0f, 0.5f, -0.6f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    draw_cube(0.8f);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    GLfloat ground[] = {0.35f, 0.45f, 0.3f, 1.0f};

    offscreen_begin_ext(WIDTH, HEIGHT, 24, 8, 0);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.6f, -5.0f);
    glRotatef(28.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHT0);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);

    /* 1. Mark the mirror. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    mirror_quad();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* 2. The reflection, inside the mirror only. */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glScalef(1.0f, -1.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    objects();
    glDisable(GL_NORMALIZE);
    glFrontFace(GL_CCW);
    glPopMatrix();

    /* 3. The floor: opaque outside the mirror, glass blended over the reflection. */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ground);
    draw_floor(-2.5f, -2.5f, 2.5f, 2.5f, 10);
    glDisable(GL_LIGHTING);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.6f, 0.7f, 0.8f, 0.25f);
    mirror_quad();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);

    /* 4. The objects. */
    glEnable(GL_LIGHTING);
    objects();

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
