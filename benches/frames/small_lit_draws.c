/* 20 000 small lit draws a frame, each glPushMatrix / glTranslatef / glScalef / glMaterialfv /
 * glDrawArrays(GL_TRIANGLES, 36 vertices: a cube) / glPopMatrix, eight positional lights with
 * specular, 1024²: the per-draw overhead shape of issue 12 (a state change a draw). */
#include "cube_mesh.h"
#include "sphere_mesh.h"

#define DRAWS 20000
#define ROW 200 /* cubes a row: a 200 × 100 field */

static void frame(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < DRAWS; i++) {
        float x = -1.0f + 2.0f * (i % ROW + 0.5f) / ROW, y = -0.5f + (i / ROW + 0.5f) / ROW;
        float d[4] = {0.3f + 0.7f * (i % 7) / 6.0f, 0.3f + 0.7f * (i % 5) / 4.0f,
                      0.3f + 0.7f * (i % 3) / 2.0f, 1.0f};
        glPushMatrix();
        glTranslatef(x, y, 0.0f);
        glScalef(0.006f, 0.006f, 0.006f + 0.002f * (i % 4));
        glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
        glDrawArrays(GL_TRIANGLES, 0, 36);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    mesh_view();
    mesh_eight_lights();
    glEnable(GL_NORMALIZE);
    build_cube();
    bench_run(frame, argc, argv);
    return 0;
}
