/* nurbs_curve.c - GLU NURBS curves (GLU 1.3 chapter 7), drawn 3 pixels wide so that
 * the comparison measures the curve's path, not where two samplers put their chords.
 *
 *   top left:     a cubic B-spline with a uniform, unclamped knot vector (it starts and
 *                 ends away from its first and last control points) and its control
 *                 polygon in grey
 *   top right:    a clamped cubic with a double interior knot (a kink-free curve that
 *                 loses one order of continuity there), a colour map (GL_MAP1_COLOR_4)
 *                 on the same knots running red, yellow, green, blue along it
 *   bottom left:  a full circle as a rational quadratic NURBS (GL_MAP1_VERTEX_4, nine
 *                 control points, weights 1 and sqrt(2)/2, knots 0 0 0 1/4 1/4 1/2 ...)
 *   bottom right: the same unclamped cubic drawn with GLU_DOMAIN_DISTANCE (U_STEP 40),
 *                 inside a display list, in yellow
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define HALF 128

static GLfloat wave[7][3] = {{-0.9f, -0.5f, 0}, {-0.6f, 0.8f, 0}, {-0.3f, -0.7f, 0}, {0.0f, 0.6f, 0},
                             {0.3f, -0.8f, 0}, {0.6f, 0.7f, 0},   {0.9f, -0.4f, 0}};
static GLfloat wave_knots[11] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};

static GLfloat hook[6][3] = {{-0.8f, -0.8f, 0}, {-0.8f, 0.6f, 0}, {0.0f, 0.9f, 0},
                             {0.2f, -0.2f, 0},  {0.9f, -0.6f, 0}, {0.7f, 0.8f, 0}};
static GLfloat hook_knots[10] = {0, 0, 0, 0, 0.4f, 0.4f, 1, 1, 1, 1};
/* The colour curve shares the position's knots (Mesa's GLU draws only the first piece of
 * a curve whose maps have different knot vectors). */
static GLfloat hook_colors[6][4] = {{1, 0.2f, 0.1f, 1}, {1, 0.6f, 0.1f, 1}, {0.9f, 0.9f, 0.2f, 1},
                                    {0.3f, 1, 0.3f, 1}, {0.2f, 0.8f, 0.9f, 1}, {0.2f, 0.3f, 1, 1}};

static GLfloat circle[9][4];
static GLfloat circle_knots[12] = {0, 0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1, 1};

static void quadrant(int col, int row)
{
    glViewport(col * HALF, row * HALF, HALF, HALF);
}

static void make_circle(void)
{
    static const float xy[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0},
                                   {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
    int i;
    for (i = 0; i < 9; i++) {
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = 0.8f * xy[i][0] * w;
        circle[i][1] = 0.8f * xy[i][1] * w;
        circle[i][2] = 0.0f;
        circle[i][3] = w;
    }
}

static void control_polygon(GLfloat (*p)[3], int n)
{
    int i;
    glLineWidth(1.0f);
    glColor3f(0.45f, 0.45f, 0.45f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < n; i++)
        glVertex3fv(p[i]);
    glEnd();
    glLineWidth(3.0f);
}

int main(int argc, char **argv)
{
    GLUnurbs *nurb;
    GLuint list;
    offscreen_begin(2 * HALF, 2 * HALF);
    make_circle();
    glClearColor(0.06f, 0.06f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 2.0f);
    glLineWidth(3.0f);

    quadrant(0, 1);
    control_polygon(wave, 7);
    glColor3f(0.3f, 1.0f, 0.4f);
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 11, wave_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nurb);

    quadrant(1, 1);
    control_polygon(hook, 6);
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 10, hook_knots, 4, &hook_colors[0][0], 4, GL_MAP1_COLOR_4);
    gluNurbsCurve(nurb, 10, hook_knots, 3, &hook[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nurb);

    quadrant(0, 0);
    glColor3f(1.0f, 0.6f, 0.2f);
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 12, circle_knots, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
    gluEndCurve(nurb);

    quadrant(1, 0);
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nurb, GLU_U_STEP, 40.0f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 0.2f);
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 11, wave_knots, 3, &wave[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(nurb);
    glEndList();
    glCallList(list);

    gluDeleteNurbsRenderer(nurb);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "nurbs_curve: a GL error was raised\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
