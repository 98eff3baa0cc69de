/* eval_bezier.c - evaluators (section 5.1): Bézier curves and surfaces.
 *
 *   top left:     a cubic Bézier curve from glMap1f(GL_MAP1_VERTEX_3) drawn with
 *                 glMapGrid1f + glEvalMesh1(GL_LINE), its control polygon in grey and
 *                 the control points as big points
 *   top right:    a quartic curve in doubles with a colour map (GL_MAP1_COLOR_4) through
 *                 glEvalCoord1d inside glBegin(GL_LINE_STRIP), then glEvalMesh1(GL_POINT)
 *                 of the same curve shifted down; a glVertex between the glEvalCoords
 *                 takes the current colour (blue), not the evaluated one
 *   bottom left:  a bicubic patch (glMap2f GL_MAP2_VERTEX_3) lit with GL_AUTO_NORMAL,
 *                 glMapGrid2f + glEvalMesh2(GL_FILL), compiled into a display list; u runs
 *                 along x and v along y, so the normal ∂p/∂u × ∂p/∂v faces +z (the light)
 *                 while the strips' triangles wind clockwise (one-sided lighting)
 *   bottom right: a rational patch (GL_MAP2_VERTEX_4) textured through
 *                 GL_MAP2_TEXTURE_COORD_2 with a smooth 8x8 texture, GL_LINEAR, and its
 *                 grid as glEvalMesh2(GL_LINE) on top
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define HALF 128
#define WIDTH (2 * HALF)
#define HEIGHT (2 * HALF)

static const GLfloat curve[4][3] = {
    {-0.8f, -0.6f, 0.0f}, {-0.4f, 0.9f, 0.0f}, {0.5f, -0.9f, 0.0f}, {0.8f, 0.7f, 0.0f}};

static const GLdouble quartic[5][3] = {
    {-0.85, 0.1, 0.0}, {-0.5, 0.95, 0.0}, {0.0, -0.4, 0.0}, {0.45, 0.9, 0.0}, {0.85, 0.2, 0.0}};
static const GLdouble quartic_colors[2][4] = {{1.0, 0.2, 0.1, 1.0}, {0.1, 1.0, 0.3, 1.0}};

static GLfloat patch[4][4][3];
static GLfloat rational[3][3][4];

static void quadrant(int col, int row)
{
    glViewport(col * HALF, row * HALF, HALF, HALF);
}

static void make_patches(void)
{
    int i, j;
    for (i = 0; i < 4; i++) {
        for (j = 0; j < 4; j++) {
            GLfloat u = (GLfloat)i / 3.0f, v = (GLfloat)j / 3.0f;
            patch[i][j][0] = 1.6f * u - 0.8f;
            patch[i][j][1] = 1.6f * v - 0.8f;
            /* A saddle with a bump: the normals vary across the patch. */
            patch[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 0.9f
                             : (i == j ? -0.3f : 0.25f);
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            GLfloat w = (i == 1 && j == 1) ? 2.0f : (i == 1 || j == 1 ? 1.4f : 1.0f);
            GLfloat x = 0.8f * (GLfloat)(i - 1), y = 0.8f * (GLfloat)(j - 1);
            rational[i][j][0] = x * w;
            rational[i][j][1] = y * w;
            rational[i][j][2] = 0.0f;
            rational[i][j][3] = w;
        }
    }
}

static void curve_with_control_polygon(void)
{
    int i;
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 4; i++)
        glVertex3fv(curve[i]);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.3f);
    glMapGrid1f(30, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 30);
    glPointSize(5.0f);
    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(curve[i]);
    glEnd();
    glPointSize(1.0f);
    glDisable(GL_MAP1_VERTEX_3);
}

static void coloured_quartic(void)
{
    int i;
    /* Domain [2, 6]; the colour map runs over the same domain. */
    glMap1d(GL_MAP1_VERTEX_3, 2.0, 6.0, 3, 5, &quartic[0][0]);
    glMap1d(GL_MAP1_COLOR_4, 2.0, 6.0, 4, 2, &quartic_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glColor3f(0.2f, 0.4f, 1.0f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 40; i++) {
        glEvalCoord1d(2.0 + 4.0 * i / 40.0);
        if (i == 20)
            glVertex3f(0.0f, -0.9f, 0.0f); /* the current (blue) colour */
    }
    glEnd();
    glLineWidth(1.0f);
    glPushMatrix();
    glTranslatef(0.0f, -0.6f, 0.0f);
    glPointSize(3.0f);
    glMapGrid1d(16, 2.0, 6.0);
    glEvalMesh1(GL_POINT, 0, 16);
    glPointSize(1.0f);
    glPopMatrix();
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_3);
}

static void lit_patch(void)
{
    static const GLfloat light_pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.6f, 0.2f, 1.0f};
    static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLuint list = glGenLists(1);

    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
    glNewList(list, GL_COMPILE);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_VERTEX_3);
    glEndList();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glPushMatrix();
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glCallList(list);
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glDeleteLists(list, 1);
}

static void textured_rational_patch(void)
{
    static const GLfloat tex_points[2][2][2] = {{{0.0f, 0.0f}, {0.0f, 1.0f}}, {{1.0f, 0.0f}, {1.0f, 1.0f}}};
    GLubyte texels[8][8][3];
    GLuint tex;
    int i, j;

    for (i = 0; i < 8; i++) {
        for (j = 0; j < 8; j++) {
            texels[i][j][0] = (GLubyte)(40 + 25 * j);
            texels[i][j][1] = (GLubyte)(40 + 25 * i);
            texels[i][j][2] = (GLubyte)((i + j) % 2 ? 200 : 120);
        }
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 4, 3, 0.0f, 1.0f, 12, 3, &rational[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0f, 1.0f, 2, 2, 0.0f, 1.0f, 4, 2, &tex_points[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid2f(10, 0.0f, 1.0f, 10, 0.0f, 1.0f);
    glEnable(GL_TEXTURE_2D);
    glEvalMesh2(GL_FILL, 0, 10, 0, 10);
    glDisable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMapGrid2f(5, 0.0f, 1.0f, 5, 0.0f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 5, 0, 5);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_VERTEX_4);
    glDeleteTextures(1, &tex);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    make_patches();
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    quadrant(0, 1);
    curve_with_control_polygon();
    quadrant(1, 1);
    coloured_quartic();
    quadrant(0, 0);
    lit_patch();
    quadrant(1, 0);
    textured_rational_patch();

    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "eval_bezier: a GL error was raised\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
