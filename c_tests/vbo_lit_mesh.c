/* vbo_lit_mesh.c - a lit torus from buffer objects (OpenGL 1.5), as a course's "move your
 * vertex arrays into VBOs" exercise draws it: one GL_ARRAY_BUFFER holding interleaved
 * normal + position floats, one GL_ELEMENT_ARRAY_BUFFER of GL_UNSIGNED_SHORT triangle
 * indices. The left torus sets glNormalPointer / glVertexPointer with byte offsets and draws
 * all indices with glDrawElements; the right one uses glInterleavedArrays(GL_N3F_V3F) on the
 * same buffer and draws the two halves of the index buffer with glDrawRangeElements and
 * glMultiDrawElements (offsets into the element buffer), after the client-side data has been
 * overwritten (the buffers hold their own copy). */
#define GL_GLEXT_PROTOTYPES
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define RINGS 24
#define SIDES 12
#define VERTS ((RINGS + 1) * (SIDES + 1))
#define INDICES (RINGS * SIDES * 6)

static float data[VERTS * 6];
static unsigned short idx[INDICES];

static void build_torus(float R, float r)
{
    int i, j, k = 0;
    for (i = 0; i <= RINGS; i++) {
        float u = 2.0f * 3.14159265f * i / RINGS;
        for (j = 0; j <= SIDES; j++) {
            float v = 2.0f * 3.14159265f * j / SIDES;
            float nx = cosf(v) * cosf(u), ny = cosf(v) * sinf(u), nz = sinf(v);
            float *p = &data[6 * (i * (SIDES + 1) + j)];
            p[0] = nx; p[1] = ny; p[2] = nz;
            p[3] = (R + r * cosf(v)) * cosf(u);
            p[4] = (R + r * cosf(v)) * sinf(u);
            p[5] = r * sinf(v);
        }
    }
    for (i = 0; i < RINGS; i++) {
        for (j = 0; j < SIDES; j++) {
            unsigned short a = (unsigned short)(i * (SIDES + 1) + j);
            unsigned short b = (unsigned short)(a + SIDES + 1);
            idx[k++] = a; idx[k++] = b; idx[k++] = (unsigned short)(a + 1);
            idx[k++] = (unsigned short)(a + 1); idx[k++] = b; idx[k++] = (unsigned short)(b + 1);
        }
    }
}

int main(int argc, char **argv)
{
    GLuint bufs[2];
    float light[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    float diffuse[4] = {0.9f, 0.55f, 0.2f, 1.0f};
    float specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLsizei counts[2];
    const GLvoid *offsets[2];
    int half = INDICES / 2;

    offscreen_begin(200, 100);
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -0.5, 0.5, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);

    build_torus(0.9f, 0.35f);
    glGenBuffers(2, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);

    /* Left: offsets into the array buffer. */
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), (const GLvoid *)0);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), (const GLvoid *)(3 * sizeof(float)));
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glLoadIdentity();
    glTranslatef(-1.3f, 0.0f, -4.0f);
    glRotatef(60.0f, 1.0f, 0.2f, 0.0f);
    glDrawElements(GL_TRIANGLES, INDICES, GL_UNSIGNED_SHORT, (const GLvoid *)0);

    /* The buffers keep their own copy. */
    memset(data, 0, sizeof data);
    memset(idx, 0, sizeof idx);

    /* Right: interleaved from the buffer, indices in two halves. */
    glInterleavedArrays(GL_N3F_V3F, 0, (const GLvoid *)0);
    glLoadIdentity();
    glTranslatef(1.3f, 0.0f, -4.0f);
    glRotatef(-50.0f, 1.0f, 0.5f, 0.0f);
    glDrawRangeElements(GL_TRIANGLES, 0, VERTS - 1, half, GL_UNSIGNED_SHORT, (const GLvoid *)0);
    counts[0] = half / 2;
    counts[1] = half - half / 2;
    offsets[0] = (const GLvoid *)(half * sizeof(unsigned short));
    offsets[1] = (const GLvoid *)((half + counts[0]) * sizeof(unsigned short));
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, offsets, 2);

    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(2, bufs);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "vbo_lit_mesh: GL error\n");
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
