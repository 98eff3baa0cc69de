/* glut_system.c - a GLUT program for the system's freeglut (cc ... -lglut -lX11 -lGL -lm),
 * which reaches OpenGL through GLX: it opens a double-buffered window, draws scene.h in its
 * display callback, swaps, then reads the window back (the Display and window from
 * glXGetCurrentDisplay / glXGetCurrentDrawable) and writes a PPM.
 *
 * usage: glut_system OUT.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glx.h>
#include <X11/Xutil.h>
#include "scene.h"
#include "window_ppm.h"

static const char *out_path;

static void display(void)
{
    scene_draw(SCENE_W, SCENE_H);
    glutSwapBuffers();
    Display *dpy = glXGetCurrentDisplay();
    GLXDrawable win = glXGetCurrentDrawable();
    if (!dpy || !win) {
        fprintf(stderr, "glut_system: no current GLX display/drawable\n");
        exit(1);
    }
    XWindowAttributes attrs;
    XSync(dpy, False);
    if (!XGetWindowAttributes(dpy, win, &attrs) || attrs.map_state != IsViewable) {
        glutPostRedisplay(); /* not mapped yet: read it back at a later frame */
        return;
    }
    if (write_window_ppm(dpy, win, SCENE_W, SCENE_H, out_path)) {
        fprintf(stderr, "glut_system: cannot read the window back\n");
        exit(1);
    }
    printf("%s\n", (const char *)glGetString(GL_VENDOR));
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: glut_system OUT.ppm\n");
        return 1;
    }
    out_path = argv[1];
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowPosition(0, 0); /* wholly on screen: XGetImage reads only what is */
    glutInitWindowSize(SCENE_W, SCENE_H);
    glutCreateWindow("glut_system");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
