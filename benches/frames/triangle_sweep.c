/* The array_sphere draw at the triangle count SPHERE_GRID sets (2 GRID² triangles; default
 * 200), one directional light with specular, 1024²: scripts/bench_vertex.py runs it at
 * several sizes to show how the cost grows with the vertex count. */
#include "sphere_mesh.h"

static void frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, mesh_count);
}

int main(int argc, char **argv)
{
    float dir[4] = {0.3f, 0.5f, 1.0f, 0.0f}, white[4] = {1, 1, 1, 1};
    mesh_view();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    mesh_build(0);
    bench_run(frame, argc, argv);
    return 0;
}
