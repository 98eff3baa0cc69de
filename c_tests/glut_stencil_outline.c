/*
 * Outlined objects with the stencil buffer, in a GLUT_STENCIL window: each object is drawn
 * lit while it writes stencil 1, then drawn again as thick wire lines where the stencil is
 * not 1, so only the lines outside its silhouette remain: an outline. The stencil is
 * cleared before each object, so the torus (drawn second, in front of the teapot) gets its
 * outline over the teapot too.
 * A red square in the corner says the window has fewer than 8 stencil bits.
 *
 *   space     turn the objects by 30 degrees
 *
 * softgl-test: --keys "<SPACE>"
 */
#include <GL/glut.h>

static float angle = 20.0f;

static void init(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClearStencil(0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
}

static void material(float r, float g, float b)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

/* One object: lit, marking its pixels; then its outline around the mark. */
static void outlined(void (*shape)(void), float r, float g, float b)
{
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_LIGHTING);
    material(r, g, b);
    shape();

    glDisable(GL_LIGHTING);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(4.0f);
    glColor3f(1.0f, 0.85f, 0.2f);
    shape();
    glLineWidth(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_STENCIL_TEST);
}

static void teapot(void)
{
    glPushMatrix();
    glTranslatef(-0.5f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.8);
    glPopMatrix();
}

static void torus(void)
{
    glPushMatrix();
    glTranslatef(0.9f, -0.3f, 0.8f);
    glRotatef(angle + 60.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.2, 0.55, 16, 32);
    glPopMatrix();
}

static void display(void)
{
    GLfloat sun[] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLint bits = 0;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);

    outlined(teapot, 0.3f, 0.5f, 0.9f);
    outlined(torus, 0.8f, 0.3f, 0.3f);

    glGetIntegerv(GL_STENCIL_BITS, &bits);
    if (bits < 8 || glutGet(GLUT_WINDOW_STENCIL_SIZE) < 8) {
        glMatrixMode(GL_PROJECTION);
        glPushMatrix();
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glDisable(GL_DEPTH_TEST);
        glColor3f(1.0f, 0.0f, 0.0f);
        glRectf(-1.0f, -1.0f, -0.8f, -0.8f);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glPopMatrix();
        glMatrixMode(GL_MODELVIEW);
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == ' ') {
        angle += 30.0f;
        glutPostRedisplay();
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(300, 300);
    glutCreateWindow("stencil outline");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
