/* Shared by the whole-frame benchmark programs: an OSMesa context, a timer, and the report
 * line the bench scripts read. Each program renders FRAMES frames of one scene (after one
 * warm-up frame) and prints "ms_per_frame <value>"; with an output path it also writes the
 * last frame as a binary PPM so the trade table can measure its error. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static unsigned char *bench_buffer;
static int bench_w, bench_h;

static void bench_begin(int w, int h)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    bench_w = w;
    bench_h = h;
    bench_buffer = malloc((size_t)w * h * 4);
    if (!ctx || !bench_buffer || !OSMesaMakeCurrent(ctx, bench_buffer, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "bench: cannot create a %dx%d OSMesa context\n", w, h);
        exit(1);
    }
}

/* The window size: `fallback` (square), or BENCH_SIZE from the environment when set — how
 * scripts/bench_frames.py --sizes sweeps a program over resolutions. */
static int bench_size(int fallback)
{
    const char *s = getenv("BENCH_SIZE");
    int n = s ? atoi(s) : 0;
    return n > 0 ? n : fallback;
}

static double bench_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static void bench_write_ppm(const char *path)
{
    int x, y;
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(1);
    }
    fprintf(f, "P6\n%d %d\n255\n", bench_w, bench_h);
    for (y = bench_h - 1; y >= 0; y--)
        for (x = 0; x < bench_w; x++)
            fwrite(bench_buffer + ((size_t)y * bench_w + x) * 4, 1, 3, f);
    fclose(f);
}

/* Runs `frame` once to warm up, then `frames` times; reports the mean time per frame. */
static void bench_run(void (*frame)(void), int argc, char **argv)
{
    int frames = argc > 1 ? atoi(argv[1]) : 20;
    int i;
    double t0;
    frame();
    glFinish();
    t0 = bench_now_ms();
    for (i = 0; i < frames; i++) {
        frame();
        glFinish();
    }
    printf("ms_per_frame %.4f\n", (bench_now_ms() - t0) / frames);
    if (argc > 2)
        bench_write_ppm(argv[2]);
}
