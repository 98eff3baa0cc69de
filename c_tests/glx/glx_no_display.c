/* glx_no_display.c - GLX with no X server: every call that needs a Display fails cleanly
 * (NULL / False) instead of crashing, and glXGetProcAddressARB still answers. Run with
 * DISPLAY unset. System headers only: cc ... -lX11 -lGL -ldl
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <X11/Xlib.h>
#include <GL/glx.h>

#define CHECK(cond)                                                          \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "glx_no_display: line %d: %s\n", __LINE__, #cond); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

int main(void)
{
    Display *dpy = XOpenDisplay(NULL);
    CHECK(dpy == NULL);
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 24, None};
    int major = -1, minor = -1, n = -1, value = -1;
    CHECK(glXChooseVisual(dpy, 0, attribs) == NULL);
    CHECK(!glXQueryVersion(dpy, &major, &minor));
    CHECK(!glXQueryExtension(dpy, NULL, NULL));
    CHECK(glXChooseFBConfig(dpy, 0, attribs, &n) == NULL && n == 0);
    CHECK(glXGetFBConfigs(dpy, 0, &n) == NULL && n == 0);
    CHECK(glXCreateContext(dpy, NULL, NULL, True) == NULL);
    CHECK(glXCreateNewContext(dpy, NULL, GLX_RGBA_TYPE, NULL, True) == NULL);
    CHECK(glXGetConfig(dpy, NULL, GLX_RGBA, &value) != Success);
    CHECK(glXQueryExtensionsString(dpy, 0) == NULL);
    CHECK(!glXMakeCurrent(dpy, 42, (GLXContext)&value));
    CHECK(glXMakeCurrent(dpy, None, NULL)); /* releasing nothing is fine */
    CHECK(glXGetCurrentContext() == NULL && glXGetCurrentDrawable() == None);
    CHECK(glXGetCurrentDisplay() == NULL);
    glXSwapBuffers(dpy, 42);
    glXDestroyContext(dpy, (GLXContext)&value); /* not a context: ignored */

    void (*create)(void) = glXGetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
    CHECK(create != NULL && create == dlsym(RTLD_DEFAULT, "glXCreateContextAttribsARB"));
    CHECK(glXGetProcAddress((const GLubyte *)"glXSwapIntervalMESA") != NULL);
    CHECK(glXGetProcAddressARB((const GLubyte *)"glEnable") == dlsym(RTLD_DEFAULT, "glEnable"));
    CHECK(glXGetProcAddressARB((const GLubyte *)"glNoSuchFunction") == NULL);
    CHECK(glXGetProcAddressARB(NULL) == NULL);
    printf("ok\n");
    return 0;
}
