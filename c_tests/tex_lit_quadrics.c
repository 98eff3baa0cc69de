/* tex_lit_quadrics.c - GLU quadrics with texture coordinates (gluQuadricTexture),
 * lit and textured with a mipmapped checker under GL_MODULATE.
 *
 *   top left:     gluSphere, GL_LIGHT_MODEL_COLOR_CONTROL = GL_SINGLE_COLOR: the
 *                 specular highlight is part of the primary colour and so is
 *                 multiplied by the texture (dimmed on the dark checks)
 *   top right:    the same sphere with GL_SEPARATE_SPECULAR_COLOR: the specular
 *                 term is the secondary colour, added after texturing, so the
 *                 highlight is white across dark and light checks alike
 *   bottom left:  gluCylinder (an open tube) receding from the viewer under
 *                 GL_LINEAR fog (start 4.5, end 9.5, the background colour): the far
 *                 end fades out; fog is applied after texturing
 *   bottom right: gluDisk with a hole, tilted back: s and t are the disk's x and y
 *                 mapped from [-outer, outer] to [0, 1], so the checks are straight
 *
 * gluQuadricTexture(GL_TRUE) makes the quadrics emit texture coordinates: s around
 * the sphere and cylinder (0 at the seam, towards +y first), t from the sphere's -z
 * pole (0) to its +z pole (1) and along the cylinder's length.  The texture is
 * 64x64, 8x8 checks (red-brown and cream), mipmapped by gluBuild2DMipmaps, min
 * GL_LINEAR_MIPMAP_LINEAR, mag GL_LINEAR, GL_REPEAT; the material is white so the
 * lit colour carries the texture's colours.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 192
#define TEX 64

static GLubyte checker[TEX][TEX][3];
static GLUquadric *quadric;
static GLuint checker_tex;
static const GLfloat background[4] = {0.55f, 0.6f, 0.7f, 1.0f};

static void make_checker(void)
{
    int i, j;
    for (i = 0; i < TEX; i++) {
        for (j = 0; j < TEX; j++) {
            int odd = ((i / 8) + (j / 8)) & 1;
            checker[i][j][0] = odd ? 120 : 250;
            checker[i][j][1] = odd ? 35 : 240;
            checker[i][j][2] = odd ? 25 : 215;
        }
    }
}

static void init(void)
{
    GLfloat light_pos[] = {-1.0f, 1.2f, 1.6f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat diffuse[] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat ambient[] = {0.25f, 0.25f, 0.25f, 1.0f};
    GLfloat specular[] = {0.9f, 0.9f, 0.9f, 1.0f};

    make_checker();
    glClearColor(background[0], background[1], background[2], background[3]);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(34.0, (double)WIDTH / HEIGHT, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &checker_tex);
    glBindTexture(GL_TEXTURE_2D, checker_tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, TEX, TEX, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 4.5f);
    glFogf(GL_FOG_END, 9.5f);
    glFogfv(GL_FOG_COLOR, background);

    quadric = gluNewQuadric();
    gluQuadricTexture(quadric, GL_TRUE);
    gluQuadricNormals(quadric, GLU_SMOOTH);
}

static void sphere_at(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, -6.5f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f); /* the poles up and slightly towards us */
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    gluSphere(quadric, 0.85, 36, 24);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    sphere_at(-1.13f, 0.86f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    sphere_at(1.17f, 0.86f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);

    /* The tube: from (-1.75, -0.8, -5) going away and a little to the right. */
    glEnable(GL_FOG);
    glPushMatrix();
    glTranslatef(-1.75f, -0.8f, -5.0f);
    glRotatef(160.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-6.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(quadric, 0.42, 0.42, 3.6, 32, 8);
    glPopMatrix();
    glDisable(GL_FOG);

    glPushMatrix();
    glTranslatef(1.3f, -0.95f, -6.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    gluDisk(quadric, 0.3, 1.0, 32, 4);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    gluDeleteQuadric(quadric);
    glDeleteTextures(1, &checker_tex);
    offscreen_end();
    return 0;
}
