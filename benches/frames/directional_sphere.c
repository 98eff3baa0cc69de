/* The array_sphere triangle list (one glDrawArrays of 240 000 vertices) under one
 * directional light and a material without specular, 1024²: what the lighting costs when
 * the state asks for little (compare with array_sphere). */
#include "sphere_mesh.h"

static void frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, mesh_count);
}

int main(int argc, char **argv)
{
    float dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    mesh_view();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_LIGHT0);
    mesh_build(0);
    bench_run(frame, argc, argv);
    return 0;
}
