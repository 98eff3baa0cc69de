/* glx_swap_time.c - how long glXSwapBuffers takes to present a 1024x1024 frame (the frame is
 * drawn once; each swap presents it again), for comparing MIT-SHM with XPutImage
 * (SOFTGL_NO_SHM=1). Not a test: scripts/glx_present_time.sh runs it.
 * cc glx_swap_time.c -lX11 -lGL -lm
 *
 * usage: glx_swap_time [FRAMES]   (default 30); prints milliseconds per swap, wall-clock and
 * this process's CPU time (the server's share is not counted)
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <GL/glx.h>
#include "scene.h"

#define SIDE 1024

static double seconds(clockid_t clock)
{
    struct timespec t;
    clock_gettime(clock, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    int frames = argc > 1 ? atoi(argv[1]) : 30;
    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, None};
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi = dpy ? glXChooseVisual(dpy, DefaultScreen(dpy), attrs) : NULL;
    if (!vi || frames < 1) {
        fprintf(stderr, "glx_swap_time: no display or visual (usage: glx_swap_time [FRAMES])\n");
        return 1;
    }
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask;
    swa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, SIDE, SIDE, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWEventMask | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    for (XEvent ev;;) {
        XNextEvent(dpy, &ev);
        if (ev.type == MapNotify)
            break;
    }
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx))
        return 1;
    scene_draw(SIDE, SIDE);
    glXSwapBuffers(dpy, win); /* the first swap makes the segment */
    XSync(dpy, False);
    double t0 = seconds(CLOCK_MONOTONIC), c0 = seconds(CLOCK_PROCESS_CPUTIME_ID);
    for (int i = 0; i < frames; i++)
        glXSwapBuffers(dpy, win);
    XSync(dpy, False); /* the last frame has reached the server */
    double wall = seconds(CLOCK_MONOTONIC) - t0, cpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - c0;
    printf("%.2f ms per swap wall-clock, %.2f ms CPU in the program (%d swaps of %dx%d)\n",
           wall * 1e3 / frames, cpu * 1e3 / frames, frames, SIDE, SIDE);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    return 0;
}
