/* stencil_capping.c - capping solids cut open by a clip plane, with the stencil buffer.
 *
 * A sphere and a cube, cut by a user clip plane, show their insides through the cut. To
 * close the cut, the stencil counts the surfaces left behind each pixel (colour and depth
 * writes off, depth test off, culling off): where the count says the pixel's point on the
 * plane lies inside a solid, a cap -- a big quad in the clip plane, clip plane off -- is
 * drawn, with the depth test, so parts of the solids in front still hide it.
 * Left: the parity way, GL_INVERT on every surface (odd = inside).
 * Right: two-sided stencil (OpenGL 2.0), glStencilOpSeparate: front faces GL_INCR_WRAP,
 * back faces GL_DECR_WRAP (non-zero = inside). The halves differ where the solids overlap:
 * there a point is inside two of them, an even count, which parity calls outside (the
 * dark gap of the left cap) while the signed count caps it.
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"
#include "common/shapes.h"

#define WIDTH 256
#define HEIGHT 128

static void objects(void)
{
    GLfloat tan_col[] = {0.85f, 0.7f, 0.4f, 1.0f};
    GLfloat teal[] = {0.2f, 0.65f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, tan_col);
    draw_sphere(0.75f, 24, 16);
    glPushMatrix();
    glTranslatef(0.75f, -0.35f, -0.1f);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    draw_cube(0.8f);
    glPopMatrix();
}

/* The object space the plane z = 0 of is the cut, seen obliquely. */
static void place(void)
{
    glLoadIdentity();
    glTranslatef(-0.2f, 0.0f, -4.5f);
    glRotatef(-60.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
}

static void half(int two_sided)
{
    /* Keep z <= 0: the half towards the viewer is cut away. */
    GLdouble plane[] = {0.0, 0.0, -1.0, 0.0};
    GLfloat light[] = {-1.0f, 2.0f, 3.0f, 0.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    place();
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);

    /* The cut solids (their inner faces lit as back faces). */
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    objects();
    glDisable(GL_LIGHTING);

    /* Count the surfaces behind each pixel. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    if (two_sided) {
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    } else {
        glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
        glStencilMask(0x01);
    }
    objects();
    glStencilMask(0xff);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);

    /* The cap, in the plane, where the count says "inside". */
    glDisable(GL_CLIP_PLANE0);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.8f, 0.15f, 0.15f);
    glBegin(GL_QUADS);
    glVertex3f(-2.0f, -2.0f, 0.0f);
    glVertex3f(2.0f, -2.0f, 0.0f);
    glVertex3f(2.0f, 2.0f, 0.0f);
    glVertex3f(-2.0f, 2.0f, 0.0f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    int k;
    offscreen_begin_ext(WIDTH, HEIGHT, 24, 8, 0);
    glClearColor(0.12f, 0.12f, 0.18f, 1.0f);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    for (k = 0; k < 2; k++) {
        glViewport(k * WIDTH / 2, 0, WIDTH / 2, HEIGHT);
        glScissor(k * WIDTH / 2, 0, WIDTH / 2, HEIGHT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 20.0);
        half(k);
    }
    glDisable(GL_SCISSOR_TEST);
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
