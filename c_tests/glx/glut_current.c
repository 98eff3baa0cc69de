/* glut_current.c - after glutCreateWindow, OSMesaGetCurrentContext() and
 * glXGetCurrentContext() name the window's context (PyOpenGL's GLUT path asks before every
 * call that keeps data per context). The handle is one OSMesa accepts: it can be made
 * current on a buffer of the program's own. System headers: cc ... -lglut -lOSMesa -lGL
 */
#include <stdio.h>
#include <string.h>
#include <GL/glut.h>
#include <GL/osmesa.h>
#include <GL/glx.h>

#define CHECK(cond)                                                          \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "glut_current: line %d: %s\n", __LINE__, #cond); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    CHECK(OSMesaGetCurrentContext() == NULL);
    glutInitWindowSize(32, 16);
    int first = glutCreateWindow("first");
    OSMesaContext a = OSMesaGetCurrentContext();
    CHECK(a != NULL);
    CHECK((void *)glXGetCurrentContext() == (void *)a);
    CHECK(OSMesaGetCurrentContext() == a); /* the same handle every time */
    GLint w = 0, h = 0, format = 0;
    void *pixels = NULL;
    CHECK(OSMesaGetColorBuffer(a, &w, &h, &format, &pixels) && w == 32 && h == 16 && pixels);

    int second = glutCreateWindow("second");
    OSMesaContext b = OSMesaGetCurrentContext();
    CHECK(b != NULL && b != a);
    glutSetWindow(first);
    CHECK(OSMesaGetCurrentContext() == a);

    /* OSMesa accepts the handle: the window's context draws into this buffer. */
    static unsigned char buf[4 * 4 * 4];
    CHECK(OSMesaMakeCurrent(a, buf, GL_UNSIGNED_BYTE, 4, 4));
    CHECK(OSMesaGetCurrentContext() == a);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buf[0] == 255 && buf[1] == 0 && buf[2] == 0 && buf[63] == 255);

    glutSetWindow(second);
    glutDestroyWindow(second);
    CHECK(OSMesaGetCurrentContext() == NULL);
    glutSetWindow(first);
    CHECK(OSMesaGetCurrentContext() == a);
    glutDestroyWindow(first);
    CHECK(OSMesaGetCurrentContext() == NULL);
    printf("ok\n");
    return 0;
}
