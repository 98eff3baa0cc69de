/* vbo_map_write.c - filling buffer objects through glMapBuffer (OpenGL 1.5): a grid of
 * colour-interpolated triangle strips whose vertices (x, y, r, g, b as floats) are written
 * through the pointer glMapBuffer(GL_WRITE_ONLY) returns into a store glBufferData(NULL)
 * made, then drawn with glDrawArrays from the buffer. glBufferSubData then recolours one
 * row; a display list compiled before that keeps the data it dereferenced (section 5.4:
 * the list draws the old colours, the direct draw the new ones). glGetBufferSubData reads
 * one value back and a failed check shows as a red square. */
#define GL_GLEXT_PROTOTYPES
#include <stdio.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define COLS 9
#define ROWS 4
#define PER_ROW (2 * COLS)
#define FLOATS 5

static void draw_rows(void)
{
    int row;
    for (row = 0; row < ROWS; row++)
        glDrawArrays(GL_TRIANGLE_STRIP, row * PER_ROW, PER_ROW);
}

int main(int argc, char **argv)
{
    GLuint buf, list;
    float *p;
    float probe[FLOATS];
    float green[3 * PER_ROW];
    int row, col, k, ok = 1;
    GLint size = 0, mapped = 1;

    offscreen_begin(160, 120);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, 2.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_SMOOTH);

    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, ROWS * PER_ROW * FLOATS * sizeof(float), NULL, GL_DYNAMIC_DRAW);
    p = (float *)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (p == NULL) {
        ok = 0;
    } else {
        for (row = 0; row < ROWS; row++) {
            for (col = 0; col < COLS; col++) {
                for (k = 0; k < 2; k++) {
                    float *v = p + FLOATS * (row * PER_ROW + 2 * col + k);
                    v[0] = 0.05f + 0.11f * col + 0.03f * row;
                    v[1] = 0.05f + 0.22f * row + 0.18f * k;
                    v[2] = (float)col / (COLS - 1);
                    v[3] = (float)row / (ROWS - 1);
                    v[4] = 1.0f - 0.5f * k;
                }
            }
        }
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
        ok = ok && mapped == GL_TRUE;
        ok = ok && glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE;
    }
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    ok = ok && size == (GLint)(ROWS * PER_ROW * FLOATS * sizeof(float));
    glGetBufferSubData(GL_ARRAY_BUFFER, FLOATS * sizeof(float), sizeof probe, probe);
    ok = ok && probe[1] > 0.22f && probe[1] < 0.24f && probe[4] == 0.5f;

    glVertexPointer(2, GL_FLOAT, FLOATS * sizeof(float), (const GLvoid *)0);
    glColorPointer(3, GL_FLOAT, FLOATS * sizeof(float), (const GLvoid *)(2 * sizeof(float)));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_rows();
    glEndList();

    /* Row 1 turns green in the buffer (colours only: 3 floats every FLOATS). */
    for (k = 0; k < PER_ROW; k++) {
        green[3 * k] = 0.1f;
        green[3 * k + 1] = 0.9f;
        green[3 * k + 2] = 0.2f;
        glBufferSubData(GL_ARRAY_BUFFER, (PER_ROW + k) * FLOATS * sizeof(float) + 2 * sizeof(float),
                        3 * sizeof(float), &green[3 * k]);
    }

    /* Left: the list (old colours); right: the buffer as it is now. */
    glCallList(list);
    glTranslatef(1.0f, 0.0f, 0.0f);
    draw_rows();

    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buf);
    ok = ok && glGetError() == GL_NO_ERROR;
    if (!ok) {
        glLoadIdentity();
        glColor3f(1.0f, 0.0f, 0.0f);
        glRectf(0.9f, 0.85f, 1.1f, 1.0f);
        fprintf(stderr, "vbo_map_write: a check failed\n");
    }
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
