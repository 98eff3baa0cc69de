/* select_pick.c - picking the way course code does it: a scene of named objects drawn in
 * GL_SELECT mode through gluPickMatrix around a few "mouse clicks", and the hit records
 * printed (names and depths). It draws nothing; the test suite compares what it prints
 * with the same program built against Mesa.
 *
 * The scene: three overlapping squares at different depths (names 1, 2, 3), a square
 * inside a pushed name (10 then 11 under it), a line and a point, a back-facing square
 * culled away (name 99), and an object partly behind the near plane. The glLoadName /
 * glPushName calls write a record whenever something hit since the last one. */
#include <stdio.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#define W 200
#define H 150
#define BUFSIZE 512

static void square(float x, float y, float z, float s)
{
    glBegin(GL_QUADS);
    glVertex3f(x - s, y - s, z);
    glVertex3f(x + s, y - s, z);
    glVertex3f(x + s, y + s, z);
    glVertex3f(x - s, y + s, z);
    glEnd();
}

static void scene(void)
{
    glLoadName(1);
    square(-1.0f, 0.0f, -6.0f, 1.0f);
    glLoadName(2);
    square(-0.5f, 0.3f, -5.0f, 0.8f);
    glLoadName(3);
    glPushMatrix();
    glTranslatef(0.2f, 0.0f, -7.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    square(0.0f, 0.0f, 0.0f, 1.2f);
    glPopMatrix();

    glLoadName(10);
    glPushName(11);
    square(1.8f, 1.2f, -4.5f, 0.4f);
    glPopName();

    glLoadName(20);
    glBegin(GL_LINES);
    glVertex3f(-2.5f, -1.5f, -4.0f);
    glVertex3f(2.5f, -1.0f, -8.0f);
    glEnd();

    glLoadName(30);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex3f(1.5f, -0.3f, -3.0f);
    glEnd();

    glEnable(GL_CULL_FACE);
    glLoadName(99);
    glBegin(GL_QUADS); /* clockwise: back-facing, culled */
    glVertex3f(-2.0f, -1.0f, -3.5f);
    glVertex3f(-2.0f, -0.2f, -3.5f);
    glVertex3f(-1.2f, -0.2f, -3.5f);
    glVertex3f(-1.2f, -1.0f, -3.5f);
    glEnd();
    glDisable(GL_CULL_FACE);

    glLoadName(40); /* from behind the eye to far away: cut by the near plane */
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.4f, -1.4f, 2.0f);
    glVertex3f(0.4f, -1.4f, 2.0f);
    glVertex3f(0.0f, -0.6f, -9.0f);
    glEnd();
}

static void pick(int x, int y, double size)
{
    GLuint buf[BUFSIZE];
    GLint viewport[4];
    GLint hits, i, j, k = 0;

    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), size, size, viewport);
    gluPerspective(45.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    scene();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glFlush();

    hits = glRenderMode(GL_RENDER);
    printf("click (%d, %d) size %.0f: %d hits\n", x, y, size, hits);
    for (i = 0; i < hits; i++) {
        GLuint names = buf[k++];
        double z1 = buf[k++] / 4294967295.0, z2 = buf[k++] / 4294967295.0;
        printf("  names %u  z %.3f .. %.3f :", names, z1, z2);
        for (j = 0; j < (int)names; j++)
            printf(" %u", buf[k++]);
        printf("\n");
    }
}

int main(void)
{
    static unsigned char buffer[W * H * 4];
    GLuint small[6];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);

    if (ctx == NULL || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "select_pick: could not make an OSMesa context current\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    pick(70, 70, 5.0);   /* the three squares overlap here */
    pick(100, 75, 3.0);  /* the centre */
    pick(165, 28, 4.0);  /* the small square under two names */
    pick(20, 120, 4.0);  /* where the culled square is */
    pick(100, 130, 6.0); /* the triangle through the near plane */
    pick(190, 93, 6.0);  /* the point */
    pick(100, 110, 6.0); /* the line, the tilted square, the triangle */
    pick(100, 75, 400.0); /* everything */
    pick(5, 5, 2.0);     /* nothing */

    /* A buffer too small for the records: glRenderMode returns -1. */
    glSelectBuffer(6, small);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    scene();
    printf("overflow: glRenderMode returns %d\n", glRenderMode(GL_RENDER));
    {
        GLint mode, depth, maxdepth;
        glGetIntegerv(GL_RENDER_MODE, &mode);
        glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
        glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &maxdepth);
        printf("mode GL_RENDER %d, name stack depth %d, max >= 64: %d\n",
               mode == GL_RENDER, depth, maxdepth >= 64);
        printf("glGetError %#x\n", glGetError());
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
