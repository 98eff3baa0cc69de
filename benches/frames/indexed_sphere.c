/* The array_sphere mesh as 40 401 shared vertices and one glDrawElements(GL_TRIANGLES,
 * GL_UNSIGNED_INT) of 240 000 indices, eight positional lights with specular, 1024²: each
 * vertex is used by six triangles. */
#include "sphere_mesh.h"

static void frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, mesh_index_count, GL_UNSIGNED_INT, mesh_indices);
}

int main(int argc, char **argv)
{
    mesh_view();
    mesh_eight_lights();
    mesh_build(1);
    bench_run(frame, argc, argv);
    return 0;
}
