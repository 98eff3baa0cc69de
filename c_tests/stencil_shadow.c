/* stencil_shadow.c - planar shadows blended once per pixel with the stencil buffer.
 *
 * A lit floor, and a sphere and a ring of cubes above it; their shadows are the objects
 * squashed onto the floor by the projection from a point light (the classic "shadow
 * matrix"), drawn as translucent black with culling off, so front and back faces both
 * cover every shadow pixel. Plain blending (left half) darkens such pixels twice or more,
 * and shadow falls beyond the floor's edge. The right half marks the floor with stencil 1
 * and draws the shadow with GL_EQUAL 1 and GL_ZERO on pass: every floor pixel is
 * darkened once, and nothing falls off the floor.
 * A scissor box per half keeps the halves apart; glClear(GL_STENCIL_BUFFER_BIT) with the
 * scissor on clears each half's stencil only (the left half clears to 1, which the right
 * half must not see).
 */
#include <math.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"
#include "common/shapes.h"

#define WIDTH 256
#define HEIGHT 128

static const GLfloat light_pos[] = {1.0f, 4.0f, 1.5f, 1.0f};

/* The projection onto the plane y = 0 from the point light l: p' = (l.y) p - (p.y) l for
 * w = 1, as a column-major matrix. */
static void shadow_matrix(const GLfloat l[4], GLfloat m[16])
{
    int i;
    for (i = 0; i < 16; i++)
        m[i] = 0.0f;
    m[0] = l[1];
    m[4] = -l[0];
    m[6] = -l[2];
    m[7] = -l[3];
    m[10] = l[1];
    m[15] = l[1];
}

static void objects(void)
{
    int k;
    glPushMatrix();
    glTranslatef(0.0f, 1.1f, 0.0f);
    draw_sphere(0.45f, 20, 14);
    glPopMatrix();
    for (k = 0; k < 8; k++) {
        glPushMatrix();
        glRotatef(45.0f * k, 0.0f, 1.0f, 0.0f);
        glTranslatef(0.9f, 0.6f + 0.15f * (k % 2), 0.0f);
        glRotatef(20.0f * k, 1.0f, 0.0f, 0.0f);
        draw_cube(0.35f);
        glPopMatrix();
    }
}

static void scene(int stencilled)
{
    GLfloat floor_col[] = {0.75f, 0.7f, 0.55f, 1.0f};
    GLfloat obj_col[] = {0.3f, 0.6f, 0.9f, 1.0f};
    GLfloat m[16];

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.5f, -4.5f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    /* The floor; on the right it also writes stencil 1. */
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_col);
    if (stencilled) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    }
    draw_floor(-1.1f, -1.1f, 1.1f, 1.1f, 8);

    /* The shadow: on the floor (no depth test), translucent black. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.0f, 0.45f);
    if (stencilled) {
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    }
    glPushMatrix();
    shadow_matrix(light_pos, m);
    glMultMatrixf(m);
    objects();
    glPopMatrix();
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    /* The objects. */
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, obj_col);
    objects();
}

int main(int argc, char **argv)
{
    int half;
    offscreen_begin_ext(WIDTH, HEIGHT, 24, 8, 0);
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    for (half = 0; half < 2; half++) {
        glViewport(half * WIDTH / 2, 0, WIDTH / 2, HEIGHT);
        glScissor(half * WIDTH / 2, 0, WIDTH / 2, HEIGHT);
        glClearStencil(half ? 0 : 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
        scene(half);
    }
    glDisable(GL_SCISSOR_TEST);
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
