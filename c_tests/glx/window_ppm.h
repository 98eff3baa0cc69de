/* window_ppm.h - reads an X window back with XGetImage and writes it as a binary PPM (top
 * row first), for the GLX tests. Returns 0 on success. */
#ifndef GLX_WINDOW_PPM_H
#define GLX_WINDOW_PPM_H

#include <stdio.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

static int write_window_ppm(Display *dpy, Window win, int w, int h, const char *path)
{
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, win, 0, 0, w, h, AllPlanes, ZPixmap);
    FILE *f = img ? fopen(path, "wb") : NULL;
    if (!f)
        return 1;
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char rgb[3] = {(unsigned char)(p >> 16), (unsigned char)(p >> 8), (unsigned char)p};
            fwrite(rgb, 1, 3, f);
        }
    fclose(f);
    XDestroyImage(img);
    return 0;
}

#endif
