/*
 * offscreen.h - render into memory with OSMesa and save the result as a PPM.
 *
 * Header-only (static functions) so every test program is a single .c file:
 *
 *     offscreen_begin(128, 128);   // context + RGBA8 colour buffer + 24-bit depth
 *     ... draw ...
 *     offscreen_write_ppm(argv[1]);
 *     offscreen_end();
 *
 * The PPM is binary P6, 8 bits per channel, TOP row first (OpenGL's row 0 is the
 * bottom one, so the rows are flipped while writing).
 */
#ifndef OFFSCREEN_H
#define OFFSCREEN_H

#include <stdio.h>
#include <stdlib.h>
#include <GL/gl.h>
#include <GL/osmesa.h>

static OSMesaContext offscreen_ctx = NULL;
static unsigned char *offscreen_buf = NULL;
static int offscreen_w = 0;
static int offscreen_h = 0;

static void offscreen_begin(int w, int h)
{
    offscreen_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (offscreen_ctx == NULL) {
        fprintf(stderr, "offscreen: OSMesaCreateContextExt failed\n");
        exit(1);
    }
    offscreen_buf = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (offscreen_buf == NULL) {
        fprintf(stderr, "offscreen: out of memory for a %dx%d buffer\n", w, h);
        exit(1);
    }
    if (!OSMesaMakeCurrent(offscreen_ctx, offscreen_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "offscreen: OSMesaMakeCurrent failed\n");
        exit(1);
    }
    offscreen_w = w;
    offscreen_h = h;
    glViewport(0, 0, w, h);
}

/* offscreen_begin with the depth, stencil and accumulation bits of
 * OSMesaCreateContextExt (offscreen_begin is offscreen_begin_ext(w, h, 24, 0, 0)). */
static void offscreen_begin_ext(int w, int h, int depth, int stencil, int accum)
{
    offscreen_ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (offscreen_ctx == NULL) {
        fprintf(stderr, "offscreen: OSMesaCreateContextExt failed\n");
        exit(1);
    }
    offscreen_buf = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (offscreen_buf == NULL) {
        fprintf(stderr, "offscreen: out of memory for a %dx%d buffer\n", w, h);
        exit(1);
    }
    if (!OSMesaMakeCurrent(offscreen_ctx, offscreen_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "offscreen: OSMesaMakeCurrent failed\n");
        exit(1);
    }
    offscreen_w = w;
    offscreen_h = h;
    glViewport(0, 0, w, h);
}

static void offscreen_write_ppm(const char *path)
{
    unsigned char *rgb;
    FILE *f;
    int y;
    GLenum err;
    size_t row = (size_t)offscreen_w * 3;

    if (path == NULL) {
        fprintf(stderr, "offscreen: no output file given (usage: prog OUT.ppm)\n");
        exit(1);
    }
    glFinish();
    rgb = (unsigned char *)malloc(row * (size_t)offscreen_h);
    if (rgb == NULL) {
        fprintf(stderr, "offscreen: out of memory\n");
        exit(1);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, offscreen_w, offscreen_h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "offscreen: GL error 0x%04x is pending after drawing\n",
                (unsigned)err);
        exit(1);
    }

    f = fopen(path, "wb");
    if (f == NULL) {
        fprintf(stderr, "offscreen: cannot write %s\n", path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", offscreen_w, offscreen_h);
    for (y = offscreen_h - 1; y >= 0; y--) {
        if (fwrite(rgb + (size_t)y * row, 1, row, f) != row) {
            fprintf(stderr, "offscreen: short write to %s\n", path);
            exit(1);
        }
    }
    fclose(f);
    free(rgb);
}

static void offscreen_end(void)
{
    OSMesaDestroyContext(offscreen_ctx);
    offscreen_ctx = NULL;
    free(offscreen_buf);
    offscreen_buf = NULL;
}

#endif
