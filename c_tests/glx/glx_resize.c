/* glx_resize.c - a GLX animation loop whose window is resized between swaps: the first frame
 * is drawn at 100x70, the window then grows to the scene's size and two more frames are
 * drawn and swapped (the first at the new size only follows the window), then the window is
 * read back with XGetImage and written as a PPM. It also reports the System V shared memory
 * segments this process created (/proc/sysvipc/shm): how many there are after the swaps and
 * how many of them are already marked for removal, and how many are left once the context is
 * destroyed. Its own X error handler must see exactly the one error it provokes at the end
 * (softgl traps a refused MIT-SHM attach and puts the program's handler back). Built against
 * the system's headers and libraries only:
 * cc glx_resize.c -lX11 -lGL -lm
 *
 * usage: glx_resize OUT.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <GL/glx.h>
#include "scene.h"
#include "window_ppm.h"

/* Counts this process's segments; *marked gets how many are marked for removal (SHM_DEST). */
static int own_segments(int *marked)
{
    FILE *f = fopen("/proc/sysvipc/shm", "r");
    char line[512];
    int n = 0;
    *marked = 0;
    if (!f)
        return -1;
    if (!fgets(line, sizeof line, f)) { /* the header */
        fclose(f);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        int key, id, cpid, lpid;
        unsigned int perms;
        unsigned long size;
        if (sscanf(line, "%d %d %o %lu %d %d", &key, &id, &perms, &size, &cpid, &lpid) == 6 &&
            cpid == (int)getpid()) {
            n++;
            *marked += (perms & 01000) != 0;
        }
    }
    fclose(f);
    return n;
}

static int errors_seen;

static int count_error(Display *dpy, XErrorEvent *e)
{
    (void)dpy;
    (void)e;
    errors_seen++;
    return 0;
}

static void wait_for(Display *dpy, int type, int w, int h)
{
    for (XEvent ev;;) {
        XNextEvent(dpy, &ev);
        if (ev.type == type && (type != ConfigureNotify ||
                                (ev.xconfigure.width == w && ev.xconfigure.height == h)))
            return;
    }
}

int main(int argc, char **argv)
{
    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 8, GLX_DOUBLEBUFFER, None};
    Display *dpy = XOpenDisplay(NULL);
    if (argc < 2 || !dpy) {
        fprintf(stderr, "glx_resize: usage: glx_resize OUT.ppm (needs DISPLAY)\n");
        return 1;
    }
    XSetErrorHandler(count_error);
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        fprintf(stderr, "glx_resize: glXChooseVisual found nothing\n");
        return 1;
    }
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask;
    swa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, 100, 70, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWEventMask | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    wait_for(dpy, MapNotify, 0, 0);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        fprintf(stderr, "glx_resize: no context\n");
        return 1;
    }
    printf("%s\n", (const char *)glGetString(GL_VENDOR));
    scene_draw(100, 70);
    glXSwapBuffers(dpy, win);
    XResizeWindow(dpy, win, SCENE_W, SCENE_H);
    wait_for(dpy, ConfigureNotify, SCENE_W, SCENE_H);
    for (int frame = 0; frame < 2; frame++) {
        scene_draw(SCENE_W, SCENE_H);
        glXSwapBuffers(dpy, win);
    }
    if (write_window_ppm(dpy, win, SCENE_W, SCENE_H, argv[1])) {
        fprintf(stderr, "glx_resize: cannot read the window back\n");
        return 1;
    }
    int marked = 0;
    int during = own_segments(&marked);
    printf("segments after the swaps: %d, marked for removal: %d\n", during, marked);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XSync(dpy, False);
    printf("segments after glXDestroyContext: %d\n", own_segments(&marked));
    XMapWindow(dpy, (Window)0x7ffffff0); /* no such window: one BadWindow */
    XSync(dpy, False);
    printf("errors the program's handler saw: %d\n", errors_seen);
    XFree(vi);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
