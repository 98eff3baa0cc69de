/* nurbs_surface.c - lit GLU NURBS surfaces (GLU draws through GL's evaluators, so the
 * normals are GL_AUTO_NORMAL's, made unit length by GL_NORMALIZE).
 *
 *   left:  a bicubic B-spline hill, 6 x 6 control points over [-1.5, 1.5]^2 with knots
 *          0 0 0 0 0.3 0.7 1 1 1 1 in both directions (three pieces each way), tilted
 *          towards the viewer, one white light from the upper right with a specular
 *          highlight; GLU_SAMPLING_TOLERANCE 4 pixels
 *   right: a rational biquadratic quarter cylinder (GL_MAP2_VERTEX_4, weights sqrt(2)/2 on
 *          the middle row) with GL_MAP2_COLOR_4 colours under GL_COLOR_MATERIAL, drawn with
 *          GLU_PARAMETRIC_ERROR 0.5 pixel
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define W 320
#define H 200

static GLfloat hill[6][6][3];
static GLfloat knots[10] = {0, 0, 0, 0, 0.3f, 0.7f, 1, 1, 1, 1};
static GLfloat arc[3][2][4];
static GLfloat arc_knots[6] = {0, 0, 0, 1, 1, 1};
static GLfloat line_knots[4] = {0, 0, 1, 1};
static GLfloat arc_colors[2][2][4] = {{{1, 0.3f, 0.2f, 1}, {1, 0.9f, 0.2f, 1}},
                                      {{0.2f, 0.5f, 1, 1}, {0.3f, 1, 0.5f, 1}}};

static void make_surfaces(void)
{
    int i, j;
    for (i = 0; i < 6; i++) {
        for (j = 0; j < 6; j++) {
            hill[i][j][0] = -1.5f + 0.6f * (GLfloat)i;
            hill[i][j][1] = -1.5f + 0.6f * (GLfloat)j;
            hill[i][j][2] = (i >= 2 && i <= 3 && j >= 1 && j <= 3) ? 1.4f : (i == 0 || j == 5 ? -0.6f : 0.0f);
        }
    }
    /* Quarter circle of radius 1 in x-z, extruded along y. */
    {
        static const float xz[3][2] = {{1, 0}, {1, 1}, {0, 1}};
        for (i = 0; i < 3; i++) {
            float w = i == 1 ? 0.70710678f : 1.0f;
            for (j = 0; j < 2; j++) {
                arc[i][j][0] = xz[i][0] * w;
                arc[i][j][1] = (j ? 1.0f : -1.0f) * w;
                arc[i][j][2] = xz[i][1] * w;
                arc[i][j][3] = w;
            }
        }
    }
}

int main(int argc, char **argv)
{
    static const GLfloat light_pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    static const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLUnurbs *nurb;
    offscreen_begin(W, H);
    make_surfaces();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)(W / 2) / H, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);

    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 4.0f);

    glViewport(0, 0, W / 2, H);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -7.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 10, knots, 10, knots, 6 * 3, 3, &hill[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nurb);

    glViewport(W / 2, 0, W / 2, H);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nurb, GLU_PARAMETRIC_TOLERANCE, 0.5f);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 6, arc_knots, 4, line_knots, 2 * 4, 4, &arc[0][0][0], 3, 2, GL_MAP2_VERTEX_4);
    gluNurbsSurface(nurb, 4, line_knots, 4, line_knots, 2 * 4, 4, &arc_colors[0][0][0], 2, 2, GL_MAP2_COLOR_4);
    gluEndSurface(nurb);

    gluDeleteNurbsRenderer(nurb);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "nurbs_surface: a GL error was raised\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
