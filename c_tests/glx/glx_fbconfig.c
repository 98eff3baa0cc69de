/* glx_fbconfig.c - the GLX 1.3 path GLFW and freeglut take: glXChooseFBConfig,
 * glXGetFBConfigAttrib, glXGetVisualFromFBConfig, glXCreateContextAttribsARB found through
 * glXGetProcAddressARB, glXCreateWindow and glXMakeContextCurrent; draws scene.h, swaps and
 * writes the window's contents as a PPM. Also checks that what softgl refuses is refused
 * (a core 3.3 context, an unknown attribute). System headers only: cc ... -lX11 -lGL -lm
 *
 * usage: glx_fbconfig OUT.ppm
 */
#include <stdio.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <GL/glx.h>
#include <GL/glxext.h>
#include "scene.h"
#include "window_ppm.h"

#define CHECK(cond)                                                          \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "glx_fbconfig: %s:%d: %s\n", __FILE__, __LINE__, #cond); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

int main(int argc, char **argv)
{
    Display *dpy = XOpenDisplay(NULL);
    CHECK(argc > 1 && dpy);
    const char *ext = glXQueryExtensionsString(dpy, DefaultScreen(dpy));
    CHECK(ext && strstr(ext, "GLX_ARB_create_context") && strstr(ext, "GLX_EXT_swap_control"));
    int attribs[] = {GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                     GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24,
                     GLX_STENCIL_SIZE, 8, GLX_DOUBLEBUFFER, True, None};
    int n = 0;
    GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
    CHECK(configs && n > 0);
    int value = 0;
    CHECK(glXGetFBConfigAttrib(dpy, configs[0], GLX_DOUBLEBUFFER, &value) == Success && value == True);
    CHECK(glXGetFBConfigAttrib(dpy, configs[0], GLX_STENCIL_SIZE, &value) == Success && value == 8);
    CHECK(glXGetFBConfigAttrib(dpy, configs[0], 0x7777, &value) == GLX_BAD_ATTRIBUTE);
    int bad[] = {0x7777, 1, None};
    CHECK(glXChooseFBConfig(dpy, DefaultScreen(dpy), bad, &n) == NULL && n == 0);
    GLXFBConfig config = configs[0];
    XFree(configs);

    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, config);
    CHECK(vi);
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask;
    swa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, SCENE_W, SCENE_H, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap | CWEventMask | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    for (XEvent ev;;) {
        XNextEvent(dpy, &ev);
        if (ev.type == MapNotify)
            break;
    }
    PFNGLXCREATECONTEXTATTRIBSARBPROC create =
        (PFNGLXCREATECONTEXTATTRIBSARBPROC)glXGetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
    CHECK(create);
    int core[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                  GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
    CHECK(create(dpy, config, NULL, True, core) == NULL);
    int compat[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
    GLXContext ctx = create(dpy, config, NULL, True, compat);
    CHECK(ctx);
    GLXWindow gwin = glXCreateWindow(dpy, config, win, NULL);
    CHECK(gwin);
    CHECK(glXMakeContextCurrent(dpy, gwin, gwin, ctx));
    CHECK(glXGetCurrentContext() == ctx && glXGetCurrentReadDrawable() == gwin);
    CHECK(glXIsDirect(dpy, ctx));
    CHECK(glXQueryContext(dpy, ctx, GLX_RENDER_TYPE, &value) == Success && value == GLX_RGBA_TYPE);
    unsigned int width = 0;
    glXQueryDrawable(dpy, gwin, GLX_WIDTH, &width);
    CHECK(width == SCENE_W);
    PFNGLXSWAPINTERVALEXTPROC interval =
        (PFNGLXSWAPINTERVALEXTPROC)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalEXT");
    CHECK(interval);
    interval(dpy, gwin, 0);
    glXQueryDrawable(dpy, gwin, GLX_SWAP_INTERVAL_EXT, &width);
    CHECK(width == 0);

    scene_draw(SCENE_W, SCENE_H);
    glXSwapBuffers(dpy, gwin);
    CHECK(write_window_ppm(dpy, win, SCENE_W, SCENE_H, argv[1]) == 0);
    CHECK(glXMakeContextCurrent(dpy, None, None, NULL));
    CHECK(glXGetCurrentContext() == NULL);
    glXDestroyWindow(dpy, gwin);
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
