/* nurbs_trim.c - trimmed GLU NURBS surfaces: the region to the left of each trimming
 * loop is kept (counter-clockwise loops keep their inside, clockwise ones cut holes).
 *
 *   left:  a lit bicubic bump (4 x 4 control points) with an outer counter-clockwise
 *          piecewise-linear boundary, a clockwise triangular hole made of two
 *          gluPwlCurves and a cubic NURBS trimming curve joined end to end, and a
 *          clockwise round hole (a rational quadratic GLU_MAP1_TRIM_3 circle) holding a
 *          counter-clockwise square island (nested loops)
 *   right: a flat green patch with a star-shaped clockwise hole inside an outer
 *          boundary given as one cubic NURBS trimming curve per side (straight, but
 *          parametrized unevenly), seen at an angle
 */
#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define W 320
#define H 200

static GLfloat bump[4][4][3];
static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat flat[2][2][3] = {{{-1, -1, 0}, {-1, 1, 0}}, {{1, -1, 0}, {1, 1, 0}}};
static GLfloat flat_knots[4] = {0, 0, 1, 1};

static GLfloat outer[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
/* Clockwise triangle: down the left side as a polyline, across the bottom, back up as a
 * cubic curve. */
static GLfloat tri_a[3][2] = {{0.15f, 0.85f}, {0.25f, 0.55f}, {0.3f, 0.5f}};
static GLfloat tri_b[2][2] = {{0.3f, 0.5f}, {0.6f, 0.55f}};
static GLfloat tri_c[4][2] = {{0.6f, 0.55f}, {0.55f, 0.75f}, {0.35f, 0.9f}, {0.15f, 0.85f}};
static GLfloat cubic_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat ring[9][3];
static GLfloat ring_knots[12] = {0, 0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1, 1};
static GLfloat island[5][2] = {{0.66f, 0.2f}, {0.74f, 0.2f}, {0.74f, 0.28f}, {0.66f, 0.28f}, {0.66f, 0.2f}};
static GLfloat star[11][2];
static GLfloat sides[4][4][2] = {{{0, 0}, {0.1f, 0}, {0.2f, 0}, {1, 0}},
                                 {{1, 0}, {1, 0.7f}, {1, 0.8f}, {1, 1}},
                                 {{1, 1}, {0.5f, 1}, {0.4f, 1}, {0, 1}},
                                 {{0, 1}, {0, 0.9f}, {0, 0.2f}, {0, 0}}};

static void make_data(void)
{
    static const float xy[9][2] = {{1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0},
                                   {-1, 1}, {0, 1}, {1, 1}, {1, 0}};
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            bump[i][j][0] = 2.0f * ((GLfloat)i - 1.5f);
            bump[i][j][1] = 2.0f * ((GLfloat)j - 1.5f);
            bump[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 3.0f : -3.0f;
        }
    /* Clockwise circle of radius 0.18 around (0.7, 0.24): y runs negative first. */
    for (i = 0; i < 9; i++) {
        float w = (i % 2) ? 0.70710678f : 1.0f;
        ring[i][0] = (0.7f + 0.18f * xy[i][0] * w / w) * w;
        ring[i][1] = (0.24f + 0.18f * xy[i][1] * w / w) * w;
        ring[i][2] = w;
    }
    /* A clockwise five-pointed star around (0.5, 0.5). */
    for (i = 0; i < 10; i++) {
        float a = -3.14159265f * 2.0f * (float)i / 10.0f + 1.5707963f;
        float r = (i % 2) ? 0.16f : 0.4f;
        star[i][0] = 0.5f + r * cosf(a);
        star[i][1] = 0.5f + r * sinf(a);
    }
    star[10][0] = star[0][0];
    star[10][1] = star[0][1];
}

int main(int argc, char **argv)
{
    static const GLfloat light_pos[4] = {0.5f, 1.0f, 2.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.6f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLUnurbs *nurb;
    int i;
    offscreen_begin(W, H);
    make_data();
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)(W / 2) / H, 3.0, 30.0);
    glMatrixMode(GL_MODELVIEW);

    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 5.0f);

    glViewport(0, 0, W / 2, H);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -12.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &bump[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 5, &outer[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 3, &tri_a[0][0], 2, GLU_MAP1_TRIM_2);
    gluPwlCurve(nurb, 2, &tri_b[0][0], 2, GLU_MAP1_TRIM_2);
    gluNurbsCurve(nurb, 8, cubic_knots, 2, &tri_c[0][0], 4, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluNurbsCurve(nurb, 12, ring_knots, 3, &ring[0][0], 3, GLU_MAP1_TRIM_3);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 5, &island[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluEndSurface(nurb);

    glDisable(GL_LIGHTING);
    glViewport(W / 2, 0, W / 2, H);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(0.3f, 0.9f, 0.4f);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 4, flat_knots, 4, flat_knots, 2 * 3, 3, &flat[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
    gluBeginTrim(nurb);
    for (i = 0; i < 4; i++)
        gluNurbsCurve(nurb, 8, cubic_knots, 2, &sides[i][0][0], 4, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluBeginTrim(nurb);
    gluPwlCurve(nurb, 11, &star[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
    gluEndSurface(nurb);

    gluDeleteNurbsRenderer(nurb);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "nurbs_trim: a GL error was raised\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
