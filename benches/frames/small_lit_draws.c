/* 20 000 small lit draws a frame, each glPushMatrix / glTranslatef / glScalef / glMaterialfv /
 * glDrawArrays(GL_TRIANGLES, 36 vertices: a cube) / glPopMatrix, eight positional lights with
 * specular, 1024²: the per-draw overhead shape of issue 12 (a state change a draw). */
#include "sphere_mesh.h"

#define DRAWS 20000
#define ROW 200 /* cubes a row: a 200 × 100 field */

static float cube[36 * 6];

static void build_cube(void)
{
    /* Per face: normal axis, sign; corners by the two other axes. */
    static const int quad[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    int f, k, n = 0;
    for (f = 0; f < 6; f++) {
        int axis = f / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
        float s = (f % 2) ? -1.0f : 1.0f;
        for (k = 0; k < 6; k++) {
            float *o = cube + 6 * n++;
            int a = quad[k][0], b = quad[k][1];
            if (s < 0) { /* keep counter-clockwise seen from outside */
                int t = a;
                a = b;
                b = t;
            }
            o[axis] = 0.5f * s;
            o[u] = a ? 0.5f : -0.5f;
            o[v] = b ? 0.5f : -0.5f;
            o[3] = o[4] = o[5] = 0.0f;
            o[3 + axis] = s;
        }
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), cube);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), cube + 3);
}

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
