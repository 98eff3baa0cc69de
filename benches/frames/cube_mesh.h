/* A unit cube as 12 triangles (36 vertices), position and normal interleaved, counter-
 * clockwise seen from outside, set up as the vertex and normal arrays: the model of the
 * small-draw benchmark shapes (small_lit_draws, small_lit_cubes). */
#include <GL/gl.h>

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
