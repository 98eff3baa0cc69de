/*
 * Window labels as course programs draw them: bitmap text in three fonts at glRasterPos2f
 * positions over a coloured background (one label centred with glutBitmapLength, one in
 * two lines with glutBitmapString, one drawn from a display list), and stroke text under
 * glScalef/glRotatef (glutStrokeString with a newline, glutStrokeCharacter in a loop).
 *
 * softgl-test: --size 320x240
 */
#include <string.h>
#include <GL/freeglut.h>

static GLuint label_list;

static void bitmap_text(void *font, float x, float y, const char *s)
{
    glRasterPos2f(x, y);
    for (const char *c = s; *c; c++)
        glutBitmapCharacter(font, *c);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, 0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void display(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH);
    glClearColor(0.1f, 0.15f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* A band behind the title, then the title centred on it. */
    glColor3f(0.8f, 0.8f, 0.6f);
    glRecti(0, 200, w, 232);
    const char *title = "Lighting demo: press L";
    int len = glutBitmapLength(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char *)title);
    glColor3f(0.5f, 0.0f, 0.1f);
    bitmap_text(GLUT_BITMAP_TIMES_ROMAN_24, (w - len) / 2.0f, 208.0f, title);

    glColor3f(1.0f, 1.0f, 0.0f);
    bitmap_text(GLUT_BITMAP_9_BY_15, 8.0f, 180.0f, "fps: 59.9  [9x15]");
    glColor3f(0.6f, 1.0f, 0.6f);
    glRasterPos2f(8.0f, 160.0f);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12,
                     (const unsigned char *)"Helvetica 12, line one\nand line two (g, j, q, y)");
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2f(8.0f, 120.0f);
    glCallList(label_list);

    /* Stroke text: scaled, then rotated. */
    glColor3f(1.0f, 0.6f, 0.2f);
    glPushMatrix();
    glTranslatef(170.0f, 150.0f, 0.0f);
    glScalef(0.12f, 0.12f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Stroke\nRoman");
    glPopMatrix();

    glColor3f(0.4f, 0.8f, 1.0f);
    glPushMatrix();
    glTranslatef(20.0f, 20.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.15f, 0.15f, 1.0f);
    for (const char *c = "MONO 42"; *c; c++)
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, *c);
    glPopMatrix();

    glFinish();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(320, 240);
    glutCreateWindow("glut text");
    label_list = glGenLists(1);
    glNewList(label_list, GL_COMPILE);
    glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char *)"8x13 from a display list");
    glEndList();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
