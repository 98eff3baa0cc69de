/*
 * A textured, lit teapot. glutSolidTeapot emits texture coordinates (freeglut
 * evaluates them over each Bezier patch, s and t from 0 to 1 across a patch), so a
 * texture bound and enabled before the call lands on its surface. The texture is
 * procedural: 64x64 RGB, blue and cream diagonal stripes with a red dot in each
 * tile, mipmapped with gluBuild2DMipmaps (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR,
 * GL_REPEAT). GL_MODULATE multiplies it by the lit colour of a white material,
 * so the shading and the highlight still show; GL_REPLACE shows it flat.
 *
 *   r         turn the teapot by 25 degrees about y
 *   t         texturing on / off
 *   m         GL_MODULATE / GL_REPLACE
 *
 * softgl-test: --keys "rrmm"
 */
#include <GL/glut.h>

#define TEX 64

static GLubyte stripes[TEX][TEX][3];
static GLuint stripes_tex;
static float angle = -20.0f;
static int texturing = 1;
static int modulate = 1;

static void make_stripes(void)
{
    for (int i = 0; i < TEX; i++) {
        for (int j = 0; j < TEX; j++) {
            int di = i % 16 - 8, dj = j % 16 - 8;
            GLubyte *p = stripes[i][j];
            if (di * di + dj * dj < 10) {
                p[0] = 210; p[1] = 30; p[2] = 40;       /* the dot */
            } else if (((i + j) / 8) & 1) {
                p[0] = 40; p[1] = 80; p[2] = 190;       /* blue */
            } else {
                p[0] = 245; p[1] = 235; p[2] = 205;     /* cream */
            }
        }
    }
}

static void init(void)
{
    GLfloat light_pos[] = {-2.0f, 3.0f, 4.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLfloat diffuse[] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1.0f};

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    make_stripes();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &stripes_tex);
    glBindTexture(GL_TEXTURE_2D, stripes_tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, TEX, TEX, GL_RGB, GL_UNSIGNED_BYTE, stripes);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (texturing) glEnable(GL_TEXTURE_2D); else glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modulate ? GL_MODULATE : GL_REPLACE);

    glPushMatrix();
    glTranslatef(0.0f, -0.15f, -5.0f);
    glRotatef(18.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(1.2);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)(h > 0 ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'r': angle += 25.0f; break;
    case 't': texturing = !texturing; break;
    case 'm': modulate = !modulate; break;
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("Textured teapot");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    glDeleteTextures(1, &stripes_tex);
    return 0;
}
