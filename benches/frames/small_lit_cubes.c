/* Issue 12's `small` shape as reported: 20 000 draws a frame, each glPushMatrix / glTranslatef
 * / glScalef(0.01) / glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE) / glDrawArrays(GL_TRIANGLES,
 * 36 vertices of an interleaved position + normal array) / glPopMatrix, eight positional lights
 * at their defaults but for the position (only light 0 is white), specular with shininess 32,
 * depth test, an orthographic 1024² view. Unlike small_lit_draws: no GL_NORMALIZE, no culling,
 * the material change touches ambient and diffuse both. */
#include "bench_common.h"
#include "cube_mesh.h"
#include <math.h>

#define DRAWS 20000

static void lights(void)
{
    static const float white[4] = {1, 1, 1, 1};
    int l;
    glEnable(GL_LIGHTING);
    for (l = 0; l < 8; l++) {
        float p[4] = {cosf((float)l), sinf((float)l), 2.0f, 1.0f};
        glEnable(GL_LIGHT0 + l);
        glLightfv(GL_LIGHT0 + l, GL_POSITION, p);
    }
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
}

static void frame(void)
{
    int q;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (q = 0; q < DRAWS; q++) {
        float d[4] = {(q % 7) / 7.0f, (q % 5) / 5.0f, 0.5f, 1.0f};
        glPushMatrix();
        glTranslatef((q % 100) / 50.0f - 1.0f, (q / 100 % 100) / 50.0f - 1.0f, 0.0f);
        glScalef(0.01f, 0.01f, 0.01f);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, d);
        glDrawArrays(GL_TRIANGLES, 0, 36);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    bench_begin(bench_size(1024), bench_size(1024));
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    lights();
    build_cube();
    bench_run(frame, argc, argv);
    return 0;
}
