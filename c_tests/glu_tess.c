/* glu_tess.c - the GLU tessellator: concave, holed and self-intersecting polygons.
 *
 * Each polygon is one flat colour, so the picture shows the covered region only, not how
 * it was cut into triangles (softgl's triangles differ from Mesa's GLU's).
 *
 *   top left:     a concave "comb" polygon (GLU 1.2 interface, callbacks straight to
 *                 glBegin/glVertex3dv/glEnd)
 *   top right:    a square with a square hole and a triangular hole (three contours,
 *                 GLU_TESS_WINDING_ODD), drawn with the GLU 1.0 gluBeginPolygon /
 *                 gluNextContour / gluEndPolygon
 *   bottom left:  a five-pointed star (one self-intersecting contour) under
 *                 GLU_TESS_WINDING_ODD (left, hollow centre) and GLU_TESS_WINDING_NONZERO
 *                 (right, filled); the crossings come from the combine callback
 *   bottom right: GLU_TESS_BOUNDARY_ONLY outlines of the holed square and of the star
 *                 (NONZERO), and the star under GLU_TESS_WINDING_ABS_GEQ_TWO with the
 *                 _DATA callbacks and an edge-flag callback (GL_TRIANGLES only)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include "common/offscreen.h"

#ifndef CALLBACK
#define CALLBACK
#endif

#define HALF 128
#define WIDTH (2 * HALF)
#define HEIGHT (2 * HALF)

static GLdouble combined[64][3];
static int n_combined = 0;
static int errors = 0;

static void CALLBACK on_begin(GLenum mode) { glBegin(mode); }
static void CALLBACK on_vertex(void *data) { glVertex3dv((const GLdouble *)data); }
static void CALLBACK on_end(void) { glEnd(); }
static void CALLBACK on_error(GLenum code)
{
    fprintf(stderr, "glu_tess: tessellator error %s\n", (const char *)gluErrorString(code));
    errors++;
}
static void CALLBACK on_combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out)
{
    (void)data;
    (void)weight;
    if (n_combined >= 64) {
        *out = NULL;
        return;
    }
    combined[n_combined][0] = coords[0];
    combined[n_combined][1] = coords[1];
    combined[n_combined][2] = coords[2];
    *out = combined[n_combined++];
}

/* The _DATA forms: the polygon data is a colour applied at glBegin. */
static void CALLBACK on_begin_data(GLenum mode, void *poly)
{
    glColor3fv((const GLfloat *)poly);
    glBegin(mode);
}
static void CALLBACK on_vertex_data(void *data, void *poly)
{
    (void)poly;
    glVertex3dv((const GLdouble *)data);
}
static void CALLBACK on_end_data(void *poly) { (void)poly; glEnd(); }
static void CALLBACK on_edge_flag(GLboolean flag) { glEdgeFlag(flag); }

static GLdouble comb[10][3] = {
    {-0.9, -0.8, 0}, {0.9, -0.8, 0}, {0.9, 0.8, 0}, {0.5, 0.8, 0}, {0.5, -0.2, 0},
    {0.1, -0.2, 0}, {0.1, 0.8, 0}, {-0.3, 0.8, 0}, {-0.3, -0.2, 0}, {-0.9, 0.6, 0}};
static GLdouble square[4][3] = {{-0.85, -0.85, 0}, {0.85, -0.85, 0}, {0.85, 0.85, 0}, {-0.85, 0.85, 0}};
static GLdouble hole1[4][3] = {{-0.6, -0.6, 0}, {-0.6, 0.1, 0}, {0.1, 0.1, 0}, {0.1, -0.6, 0}};
static GLdouble hole2[3][3] = {{0.25, 0.2, 0}, {0.7, 0.2, 0}, {0.45, 0.7, 0}};
static GLdouble star[5][3];

static GLUtesselator *new_tess(void)
{
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)on_end);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)on_error);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
    return t;
}

static void contour(GLUtesselator *t, GLdouble (*v)[3], int n)
{
    int i;
    gluTessBeginContour(t);
    for (i = 0; i < n; i++)
        gluTessVertex(t, v[i], v[i]);
    gluTessEndContour(t);
}

static void holed_square(GLUtesselator *t)
{
    gluTessBeginPolygon(t, NULL);
    contour(t, square, 4);
    contour(t, hole1, 4);
    contour(t, hole2, 3);
    gluTessEndPolygon(t);
}

static void star_polygon(GLUtesselator *t, GLdouble dx, GLdouble scale)
{
    static GLdouble moved[5][3];
    int i;
    for (i = 0; i < 5; i++) {
        moved[i][0] = dx + scale * star[i][0];
        moved[i][1] = scale * star[i][1];
        moved[i][2] = 0.0;
    }
    gluTessBeginPolygon(t, NULL);
    contour(t, moved, 5);
    gluTessEndPolygon(t);
}

int main(int argc, char **argv)
{
    static GLfloat purple[3] = {0.7f, 0.3f, 1.0f};
    GLUtesselator *t;
    int i;

    for (i = 0; i < 5; i++) {
        double a = 1.5707963267948966 + i * 4.0 * 3.14159265358979323846 / 5.0;
        star[i][0] = 0.9 * cos(a);
        star[i][1] = 0.9 * sin(a);
        star[i][2] = 0.0;
    }
    offscreen_begin(WIDTH, HEIGHT);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    t = new_tess();

    glViewport(0, HALF, HALF, HALF);
    glColor3f(1.0f, 0.7f, 0.2f);
    gluTessBeginPolygon(t, NULL);
    contour(t, comb, 10);
    gluTessEndPolygon(t);

    glViewport(HALF, HALF, HALF, HALF);
    glColor3f(0.3f, 0.8f, 1.0f);
    gluBeginPolygon(t);
    for (i = 0; i < 4; i++)
        gluTessVertex(t, square[i], square[i]);
    gluNextContour(t, GLU_INTERIOR);
    for (i = 0; i < 4; i++)
        gluTessVertex(t, hole1[i], hole1[i]);
    gluNextContour(t, GLU_INTERIOR);
    for (i = 0; i < 3; i++)
        gluTessVertex(t, hole2[i], hole2[i]);
    gluEndPolygon(t);

    glViewport(0, 0, HALF, HALF);
    glColor3f(1.0f, 0.4f, 0.4f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    star_polygon(t, -0.5, 0.5);
    glColor3f(0.4f, 1.0f, 0.5f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    star_polygon(t, 0.5, 0.5);

    glViewport(HALF, 0, HALF, HALF);
    glPushMatrix();
    glTranslatef(-0.5f, 0.5f, 0.0f);
    glScalef(0.45f, 0.45f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    holed_square(t);
    glPopMatrix();
    glColor3f(1.0f, 1.0f, 0.3f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    star_polygon(t, 0.5, 0.45);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);

    /* ABS_GEQ_TWO keeps only the star's pentagon; _DATA callbacks and edge flags. */
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)on_begin_data);
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)on_vertex_data);
    gluTessCallback(t, GLU_TESS_END_DATA, (_GLUfuncptr)on_end_data);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)on_edge_flag);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    {
        static GLdouble moved[5][3];
        for (i = 0; i < 5; i++) {
            moved[i][0] = 0.0 + 0.45 * star[i][0];
            moved[i][1] = -0.5 + 0.45 * star[i][1];
            moved[i][2] = 0.0;
        }
        gluTessBeginPolygon(t, purple);
        contour(t, moved, 5);
        gluTessEndPolygon(t);
    }
    gluDeleteTess(t);

    if (errors || glGetError() != GL_NO_ERROR)
        fprintf(stderr, "glu_tess: an error was raised\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
