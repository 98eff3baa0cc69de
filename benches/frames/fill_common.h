/* Shared by the fill-bound programs: 48 lit quads covering the whole viewport, drawn back to
 * front (orthographic, each nearer than the last, so every fragment passes GL_LESS), under
 * eight positional lights with specular — about 50 M fragments a frame at 1024². The lighting
 * is per vertex; the cost is in the per-fragment work (interpolation, depth test, blending). */
#include "bench_common.h"
#include <math.h>

#define FILL_QUADS 48

static float fill_alpha = 1.0f;

static void fill_frame(void)
{
    int q;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glNormal3f(0, 0, 1);
    for (q = 0; q < FILL_QUADS; q++) {
        float z = -0.95f + 1.9f * q / (FILL_QUADS - 1);
        float diffuse[4];
        diffuse[0] = 0.3f + 0.7f * (q % 5) / 4.0f;
        diffuse[1] = 0.3f + 0.7f * (q % 7) / 6.0f;
        diffuse[2] = 0.3f + 0.7f * (q % 3) / 2.0f;
        diffuse[3] = fill_alpha;
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
        glBegin(GL_QUADS);
        glVertex3f(-1, -1, z);
        glVertex3f(1, -1, z);
        glVertex3f(1, 1, z);
        glVertex3f(-1, 1, z);
        glEnd();
    }
}

/* The context (BENCH_SIZE², 1024² by default), depth test, projection and lights. */
static void fill_setup(void)
{
    float grey[4] = {0.3f, 0.3f, 0.3f, 1}, white[4] = {1, 1, 1, 1};
    int l, n = bench_size(1024);
    bench_begin(n, n);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (l = 0; l < 8; l++) {
        double a = l * M_PI / 4.0;
        float pos[4], colour[4];
        pos[0] = (float)(0.8 * cos(a));
        pos[1] = (float)(0.8 * sin(a));
        pos[2] = 1.5f;
        pos[3] = 1.0f;
        colour[0] = 0.1f + 0.05f * (l % 3);
        colour[1] = 0.1f + 0.05f * ((l + 1) % 3);
        colour[2] = 0.1f + 0.05f * ((l + 2) % 3);
        colour[3] = 1;
        glLightfv(GL_LIGHT0 + l, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + l, GL_DIFFUSE, colour);
        glLightfv(GL_LIGHT0 + l, GL_SPECULAR, grey);
        glLightf(GL_LIGHT0 + l, GL_LINEAR_ATTENUATION, 0.2f);
        glEnable(GL_LIGHT0 + l);
    }
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
}
