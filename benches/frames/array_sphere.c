/* One glDrawArrays(GL_TRIANGLES) of an interleaved position + normal array: a sphere of
 * 80 000 triangles (240 000 vertices; SPHERE_GRID sets the size) under eight positional
 * lights with specular, 1024². The vertex-bound big-draw shape of issue 12. */
#include "sphere_mesh.h"

static void frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, mesh_count);
}

int main(int argc, char **argv)
{
    mesh_view();
    mesh_eight_lights();
    mesh_build(0);
    bench_run(frame, argc, argv);
    return 0;
}
