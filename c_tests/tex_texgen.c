/* tex_texgen.c - texture coordinate generation (glTexGen) on three spheres.
 *
 *   left:   contour lines. A 1D texture of 32 texels (dark lines 4 texels wide, the
 *           rest white) with GL_OBJECT_LINEAR on s, object plane (0, 3.5, 1, 0):
 *           s = 3.5 y + z in the sphere's own coordinates, so the lines are
 *           parallel planar cuts that turn with the (tilted) sphere. The sphere is
 *           lit (gold material) and GL_MODULATE multiplies the lines in.
 *   middle: GL_EYE_LINEAR on s and t with a 2D check texture. The eye planes are
 *           given while the modelview holds a 30-degree turn about z, so GL stores
 *           p M^-1 (spec: the plane is transformed by the inverse of the modelview in
 *           effect when it is specified): the checks are fixed in eye space, tilted
 *           30 degrees, whatever the sphere's own rotation (it is turned 50 degrees
 *           about y, which must not move them). Lit, blue material, GL_MODULATE.
 *   right:  GL_SPHERE_MAP on s and t with a procedural environment image (a sky
 *           gradient above a ground of dark-green and grey polar checks, a sun;
 *           texels outside the unit circle take the rim's colour): the sphere looks like a mirror ball. Unlit,
 *           GL_REPLACE.
 *
 * All spheres are gluSphere (with normals, no texture coordinates: texgen replaces
 * them); texgen is enabled per coordinate with glEnable(GL_TEXTURE_GEN_S/T).
 * 1D and 2D texturing are switched with glEnable(GL_TEXTURE_1D / GL_TEXTURE_2D);
 * the texture objects are bound to their own targets.
 */
#include <math.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 288
#define HEIGHT 112
#define ENV 128

static GLubyte lines[32][3];
static GLubyte checks[16][16][3];
static GLubyte env_image[ENV][ENV][3];
static GLuint lines_tex, checks_tex, env_tex;
static GLUquadric *quadric;

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 32; i++) {
        int dark = i < 4;
        lines[i][0] = dark ? 30 : 255;
        lines[i][1] = dark ? 20 : 255;
        lines[i][2] = dark ? 90 : 255;
    }
    for (i = 0; i < 16; i++) {
        for (j = 0; j < 16; j++) {
            int odd = ((i / 8) + (j / 8)) & 1;
            checks[i][j][0] = checks[i][j][1] = checks[i][j][2] = odd ? 70 : 255;
        }
    }
    /* The sphere map: texel (s, t) shows what a mirror sphere reflects at the point
     * whose eye-space normal is n = (2s - 1, 2t - 1, sqrt(1 - x^2 - y^2)), seen along
     * -z: the reflected direction r = 2 n_z n - (0, 0, 1). */
    for (i = 0; i < ENV; i++) {
        for (j = 0; j < ENV; j++) {
            double nx = 2.0 * (j + 0.5) / ENV - 1.0, ny = 2.0 * (i + 0.5) / ENV - 1.0;
            double q = 1.0 - nx * nx - ny * ny;
            GLubyte *p = env_image[i][j];
            double nz, rx, ry, rz, sun;
            if (q < 0.0)
                q = 0.0; /* outside the circle: the rim's colour, not black */
            nz = sqrt(q);
            rx = 2.0 * nz * nx;
            ry = 2.0 * nz * ny;
            rz = 2.0 * nz * nz - 1.0;
            sun = rx * 0.5 + ry * 0.6 + rz * 0.62; /* towards the upper right */
            if (sun > 0.97) {
                p[0] = 255; p[1] = 250; p[2] = 200;
            } else if (ry >= 0.0) {
                p[0] = (GLubyte)(90 + 100 * (1.0 - ry));
                p[1] = (GLubyte)(140 + 90 * (1.0 - ry));
                p[2] = 250;
            } else {
                /* the ground: polar checks (8 sectors by 4 rings), coarse in
                 * every part of the image so that no texel is a sampling lottery */
                double sector = atan2(rx, rz) * 4.0 / 3.14159265358979;
                int odd = ((int)floor(sector) + (int)floor(-ry * 4.0)) & 1;
                p[0] = odd ? 40 : 150;
                p[1] = odd ? 110 : 150;
                p[2] = odd ? 50 : 140;
            }
        }
    }
}

static void texture_params(GLenum target, GLenum filter)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void init(void)
{
    GLfloat light_pos[] = {-1.0f, 1.5f, 2.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};

    make_images();
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &lines_tex);
    glBindTexture(GL_TEXTURE_1D, lines_tex);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, lines);
    texture_params(GL_TEXTURE_1D, GL_LINEAR);

    glGenTextures(1, &checks_tex);
    glBindTexture(GL_TEXTURE_2D, checks_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checks);
    texture_params(GL_TEXTURE_2D, GL_NEAREST);

    glGenTextures(1, &env_tex);
    glBindTexture(GL_TEXTURE_2D, env_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, ENV, ENV, 0, GL_RGB, GL_UNSIGNED_BYTE, env_image);
    texture_params(GL_TEXTURE_2D, GL_LINEAR);

    quadric = gluNewQuadric();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6 * WIDTH / HEIGHT, 0.6 * WIDTH / HEIGHT, -0.6, 0.6, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
}

static void material(float r, float g, float b)
{
    GLfloat diffuse[4], ambient[4];
    GLfloat specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    ambient[0] = 0.25f * r; ambient[1] = 0.25f * g; ambient[2] = 0.25f * b; ambient[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
}

static void display(void)
{
    GLfloat contour_plane[] = {0.0f, 3.5f, 1.0f, 0.0f};
    GLfloat eye_s[] = {1.3f, 0.0f, 0.0f, 0.1f};
    GLfloat eye_t[] = {0.0f, 1.3f, 0.0f, 0.05f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* Left: contour lines in object space. */
    glEnable(GL_LIGHTING);
    material(0.95f, 0.75f, 0.3f);
    glBindTexture(GL_TEXTURE_1D, lines_tex);
    glEnable(GL_TEXTURE_1D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, contour_plane);
    glEnable(GL_TEXTURE_GEN_S);
    glPushMatrix();
    glTranslatef(-2.45f, 0.02f, -6.0f);
    glRotatef(35.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(quadric, 1.05, 40, 24);
    glPopMatrix();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_1D);

    /* Middle: eye-linear checks; the planes are given under a turn about z. */
    material(0.45f, 0.6f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, checks_tex);
    glEnable(GL_TEXTURE_2D);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, eye_s);
    glTexGenfv(GL_T, GL_EYE_PLANE, eye_t);
    glPopMatrix();
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glPushMatrix();
    glTranslatef(0.03f, 0.0f, -6.0f);
    glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
    gluSphere(quadric, 1.05, 40, 24);
    glPopMatrix();

    /* Right: the mirror ball. */
    glDisable(GL_LIGHTING);
    glBindTexture(GL_TEXTURE_2D, env_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glPushMatrix();
    glTranslatef(2.5f, -0.01f, -6.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    gluSphere(quadric, 1.05, 40, 24);
    glPopMatrix();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    gluDeleteQuadric(quadric);
    glDeleteTextures(1, &lines_tex);
    glDeleteTextures(1, &checks_tex);
    glDeleteTextures(1, &env_tex);
    offscreen_end();
    return 0;
}
