/* scene_osmesa.c - scene.h rendered headless through OSMesa; writes a PPM (top row first).
 * Built against the system's headers: cc scene_osmesa.c -lOSMesa -lm */
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "scene.h"

int main(int argc, char **argv)
{
    static unsigned char buf[SCENE_W * SCENE_H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (argc < 2 || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SCENE_W, SCENE_H)) {
        fprintf(stderr, "usage: scene_osmesa OUT.ppm (or no OSMesa context)\n");
        return 1;
    }
    scene_draw(SCENE_W, SCENE_H);
    glFinish();
    FILE *f = fopen(argv[1], "wb");
    if (!f)
        return 1;
    fprintf(f, "P6\n%d %d\n255\n", SCENE_W, SCENE_H);
    for (int y = SCENE_H - 1; y >= 0; y--)
        for (int x = 0; x < SCENE_W; x++)
            fwrite(buf + (y * SCENE_W + x) * 4, 1, 3, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    return 0;
}
