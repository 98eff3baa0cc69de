/* ~200k triangles: a sphere of 316 × 316 quads drawn as triangle strips, lit by eight
 * positional lights, at 1024 × 1024 — the heavy end of the benchmark family. */
#include "sphere_mesh.h" /* its eight lights */

#define SLICES 316
#define STACKS 316

static void vertex(int i, int j)
{
    double theta = M_PI * j / STACKS, phi = 2.0 * M_PI * i / SLICES;
    float x = (float)(sin(theta) * cos(phi)), y = (float)cos(theta), z = (float)(sin(theta) * sin(phi));
    glNormal3f(x, y, z);
    glVertex3f(x, y, z);
}

static void frame(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (j = 0; j < STACKS; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= SLICES; i++) {
            vertex(i, j);
            vertex(i, j + 1);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    bench_begin(1024, 1024);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -2.2f);
    mesh_eight_lights();
    bench_run(frame, argc, argv);
    return 0;
}
