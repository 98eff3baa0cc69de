/* glx_window.c - a course-style GLX program: open a window with glXChooseVisual,
 * glXCreateContext and glXMakeCurrent, draw scene.h, glXSwapBuffers, then read the window
 * back with XGetImage and write it as a PPM. Built against the system's headers and
 * libraries only: cc glx_window.c -lX11 -lGL -lm
 *
 * usage: glx_window OUT.ppm [single]   ("single": a single-buffered visual, shown by glFlush)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <GL/glx.h>
#include "scene.h"
#include "window_ppm.h"

int main(int argc, char **argv)
{
    int single = argc > 2 && strcmp(argv[2], "single") == 0;
    int dbl[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, GLX_DOUBLEBUFFER, None};
    int sgl[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, None};
    Display *dpy = XOpenDisplay(NULL);
    if (argc < 2 || !dpy) {
        fprintf(stderr, "glx_window: usage: glx_window OUT.ppm [single] (needs DISPLAY)\n");
        return 1;
    }
    int major = 0, minor = 0;
    if (!glXQueryExtension(dpy, NULL, NULL) || !glXQueryVersion(dpy, &major, &minor)) {
        fprintf(stderr, "glx_window: no GLX\n");
        return 1;
    }
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), single ? sgl : dbl);
    if (!vi) {
        fprintf(stderr, "glx_window: glXChooseVisual found nothing\n");
        return 1;
    }
    int value = -1;
    glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &value);
    if (value != !single) {
        fprintf(stderr, "glx_window: GLX_DOUBLEBUFFER is %d\n", value);
        return 1;
    }
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = ExposureMask | StructureNotifyMask;
    swa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, SCENE_W, SCENE_H, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap | CWEventMask | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    for (XEvent ev;;) { /* wait until the window is mapped */
        XNextEvent(dpy, &ev);
        if (ev.type == MapNotify)
            break;
    }
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        fprintf(stderr, "glx_window: no context\n");
        return 1;
    }
    if (glXGetCurrentContext() != ctx || glXGetCurrentDrawable() != win || glXGetCurrentDisplay() != dpy) {
        fprintf(stderr, "glx_window: the current context/drawable/display are wrong\n");
        return 1;
    }
    printf("%s\n", (const char *)glGetString(GL_VENDOR)); /* which libGL drew it */
    scene_draw(SCENE_W, SCENE_H);
    if (single)
        glFlush();
    else
        glXSwapBuffers(dpy, win);
    if (write_window_ppm(dpy, win, SCENE_W, SCENE_H, argv[1])) {
        fprintf(stderr, "glx_window: cannot read the window back\n");
        return 1;
    }
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
