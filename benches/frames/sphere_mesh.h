/* The vertex-bound benchmark shapes' shared mesh and lights: a unit sphere as a GRID × GRID
 * grid of quads, each quad two triangles, as an interleaved float array of position and
 * normal (x, y, z, nx, ny, nz), either unrolled into a triangle list (6 GRID² vertices, for
 * glDrawArrays) or as (GRID + 1)² shared vertices and 6 GRID² GL_UNSIGNED_INT indices (for
 * glDrawElements). GRID comes from the SPHERE_GRID environment variable (default 200:
 * 240 000 vertices, 80 000 triangles), so one program sweeps the triangle count. */
#include "bench_common.h"
#include <math.h>

static float *mesh_vertices; /* 6 floats a vertex */
static int mesh_count;       /* vertices in mesh_vertices */
static unsigned *mesh_indices;
static int mesh_index_count;

static int mesh_grid(void)
{
    const char *g = getenv("SPHERE_GRID");
    int n = g ? atoi(g) : 200;
    return n > 0 ? n : 200;
}

static void mesh_corner(float *out, int i, int j, int grid)
{
    double theta = M_PI * j / grid, phi = 2.0 * M_PI * i / grid;
    float x = (float)(sin(theta) * cos(phi)), y = (float)cos(theta), z = (float)(sin(theta) * sin(phi));
    out[0] = x;
    out[1] = y;
    out[2] = z;
    out[3] = x;
    out[4] = y;
    out[5] = z;
}

/* The six corners (as (i, j) offsets) of quad (i, j)'s two counter-clockwise triangles. */
static const int mesh_quad[6][2] = {{0, 0}, {0, 1}, {1, 1}, {0, 0}, {1, 1}, {1, 0}};

/* indexed = 0: the unrolled triangle list; 1: shared vertices and indices. */
static void mesh_build(int indexed)
{
    int grid = mesh_grid(), i, j, k, n = 0;
    if (indexed) {
        mesh_count = (grid + 1) * (grid + 1);
        mesh_vertices = malloc(sizeof(float) * 6 * mesh_count);
        for (j = 0; j <= grid; j++)
            for (i = 0; i <= grid; i++)
                mesh_corner(mesh_vertices + 6 * (j * (grid + 1) + i), i, j, grid);
        mesh_index_count = 6 * grid * grid;
        mesh_indices = malloc(sizeof(unsigned) * mesh_index_count);
        for (j = 0; j < grid; j++)
            for (i = 0; i < grid; i++)
                for (k = 0; k < 6; k++)
                    mesh_indices[n++] = (unsigned)((j + mesh_quad[k][1]) * (grid + 1) + i + mesh_quad[k][0]);
    } else {
        mesh_count = 6 * grid * grid;
        mesh_vertices = malloc(sizeof(float) * 6 * mesh_count);
        for (j = 0; j < grid; j++)
            for (i = 0; i < grid; i++)
                for (k = 0; k < 6; k++)
                    mesh_corner(mesh_vertices + 6 * n++, i + mesh_quad[k][0], j + mesh_quad[k][1], grid);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), mesh_vertices);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), mesh_vertices + 3);
}

/* A 1024² depth-tested view of the sphere (lights are each program's). */
static void mesh_view(void)
{
    bench_begin(1024, 1024);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -2.2f);
}

/* Eight positional, attenuated lights with specular, and a shiny material. */
static void mesh_eight_lights(void)
{
    static const float colours[8][4] = {
        {1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}, {0.2f, 0.2f, 1, 1}, {1, 1, 0.2f, 1},
        {1, 0.2f, 1, 1}, {0.2f, 1, 1, 1}, {0.6f, 0.6f, 0.6f, 1}, {1, 0.6f, 0.2f, 1},
    };
    float white[4] = {1, 1, 1, 1};
    int l;
    for (l = 0; l < 8; l++) {
        float pos[4];
        double a = l * M_PI / 4.0;
        pos[0] = (float)(3 * cos(a));
        pos[1] = (float)(3 * sin(a));
        pos[2] = 2.0f;
        pos[3] = 1.0f;
        glLightfv(GL_LIGHT0 + l, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + l, GL_DIFFUSE, colours[l]);
        glLightfv(GL_LIGHT0 + l, GL_SPECULAR, white);
        glLightf(GL_LIGHT0 + l, GL_LINEAR_ATTENUATION, 0.1f);
        glEnable(GL_LIGHT0 + l);
    }
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}
