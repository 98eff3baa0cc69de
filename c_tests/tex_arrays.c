/* tex_arrays.c - textured cubes from vertex arrays, and the texture matrix.
 *
 *   left:  glVertexPointer + glTexCoordPointer + glColorPointer (a colour per face)
 *          and glDrawArrays(GL_QUADS, 0, 24): each face shows the whole 32x32 tile
 *          (a 4x4 checker in a dark frame with a yellow corner mark at s, t = 0),
 *          GL_MODULATE by the face's colour
 *   right: one interleaved array set by glInterleavedArrays(GL_T2F_V3F, ...) and
 *          glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, ...) once per face,
 *          with glColor changed between the faces; the GL_TEXTURE matrix is
 *          T(0.5, 0.5) R(30 degrees about z) S(1.6, 1.6) T(-0.5, -0.5), so every face
 *          shows the tile turned 30 degrees about its centre and repeated (GL_REPEAT)
 *          at 1/1.6 of the size
 *
 * Spec rules exercised: the texture coordinate array supplies (s, t) per vertex
 * (r = 0, q = 1); glInterleavedArrays sets the texture-coordinate and vertex
 * pointers with the computed stride (20 bytes) and disables the colour and normal
 * arrays; glDrawElements fetches the same array entries by index; the texture
 * matrix (glMatrixMode(GL_TEXTURE)) transforms (s, t, r, q) before the lookup and
 * is independent of the modelview; GL_LINEAR magnification with GL_REPEAT.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 128

static GLubyte tile[32][32][3];
static GLuint tile_tex;

/* The cube of side 1.4: 6 faces x 4 corners, counter-clockwise from outside. */
static const GLfloat cube_xyz[24][3] = {
    {-0.7f, -0.7f, 0.7f}, {0.7f, -0.7f, 0.7f}, {0.7f, 0.7f, 0.7f}, {-0.7f, 0.7f, 0.7f},
    {0.7f, -0.7f, -0.7f}, {-0.7f, -0.7f, -0.7f}, {-0.7f, 0.7f, -0.7f}, {0.7f, 0.7f, -0.7f},
    {0.7f, -0.7f, 0.7f}, {0.7f, -0.7f, -0.7f}, {0.7f, 0.7f, -0.7f}, {0.7f, 0.7f, 0.7f},
    {-0.7f, -0.7f, -0.7f}, {-0.7f, -0.7f, 0.7f}, {-0.7f, 0.7f, 0.7f}, {-0.7f, 0.7f, -0.7f},
    {-0.7f, 0.7f, 0.7f}, {0.7f, 0.7f, 0.7f}, {0.7f, 0.7f, -0.7f}, {-0.7f, 0.7f, -0.7f},
    {-0.7f, -0.7f, -0.7f}, {0.7f, -0.7f, -0.7f}, {0.7f, -0.7f, 0.7f}, {-0.7f, -0.7f, 0.7f},
};
static const GLfloat face_st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
static const GLfloat face_rgb[6][3] = {
    {1.0f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.6f}, {0.6f, 1.0f, 0.6f},
    {0.6f, 0.7f, 1.0f}, {1.0f, 1.0f, 0.5f}, {0.6f, 1.0f, 1.0f},
};

static GLfloat cube_st[24][2];
static GLfloat cube_rgb[24][3];
static GLfloat interleaved[24][5]; /* GL_T2F_V3F: s, t, x, y, z */
static GLushort face_indices[6][6];

static void make_data(void)
{
    int i, j, v;
    for (i = 0; i < 32; i++) {
        for (j = 0; j < 32; j++) {
            GLubyte *p = tile[i][j];
            if (i < 3 || j < 3 || i >= 29 || j >= 29) {
                p[0] = 40; p[1] = 30; p[2] = 30;             /* frame */
            } else if (i < 10 && j < 10) {
                p[0] = 250; p[1] = 210; p[2] = 0;            /* the s, t = 0 corner */
            } else if (((i / 8) + (j / 8)) & 1) {
                p[0] = 110; p[1] = 110; p[2] = 120;
            } else {
                p[0] = 245; p[1] = 245; p[2] = 245;
            }
        }
    }
    for (v = 0; v < 24; v++) {
        cube_st[v][0] = face_st[v % 4][0];
        cube_st[v][1] = face_st[v % 4][1];
        for (j = 0; j < 3; j++) cube_rgb[v][j] = face_rgb[v / 4][j];
        interleaved[v][0] = cube_st[v][0];
        interleaved[v][1] = cube_st[v][1];
        for (j = 0; j < 3; j++) interleaved[v][2 + j] = cube_xyz[v][j];
    }
    for (i = 0; i < 6; i++) {
        static const int corner[6] = {0, 1, 2, 0, 2, 3};
        for (j = 0; j < 6; j++) face_indices[i][j] = (GLushort)(4 * i + corner[j]);
    }
}

static void init(void)
{
    make_data();
    glClearColor(0.15f, 0.17f, 0.2f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tile_tex);
    glBindTexture(GL_TEXTURE_2D, tile_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, tile);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(32.0, (double)WIDTH / HEIGHT, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void place_cube(float x, float turn)
{
    glLoadIdentity();
    glTranslatef(x, 0.0f, -5.5f);
    glRotatef(28.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(turn, 0.0f, 1.0f, 0.0f);
}

static void display(void)
{
    int face;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: separate arrays, one glDrawArrays. */
    place_cube(-1.55f, -37.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, cube_xyz);
    glTexCoordPointer(2, GL_FLOAT, 0, cube_st);
    glColorPointer(3, GL_FLOAT, 0, cube_rgb);
    glDrawArrays(GL_QUADS, 0, 24);

    /* Right: interleaved texture coordinates and vertices, indexed, with the
     * texture matrix turning and shrinking the tile on every face. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.6f, 1.6f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    place_cube(1.55f, -58.0f);
    glInterleavedArrays(GL_T2F_V3F, 0, interleaved); /* also disables the colour array */
    for (face = 0; face < 6; face++) {
        glColor3fv(face_rgb[face]);
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, face_indices[face]);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    glDeleteTextures(1, &tile_tex);
    offscreen_end();
    return 0;
}
