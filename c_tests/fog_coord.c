/* fog_coord.c - fog from fog coordinates (OpenGL 1.4): glFog(GL_FOG_COORDINATE_SOURCE,
 * GL_FOG_COORDINATE) makes each vertex's fog coordinate, not its distance, the c of the fog
 * equation. Left: a flat quad facing the eye whose corners carry glFogCoordf 0, 2, 6, 9
 * (GL_LINEAR from 1 to 8: a diagonal fade), then a strip of quads with coordinates from a
 * glFogCoordPointer array (GL_EXP). Right: the same quads with the source set back to
 * GL_FRAGMENT_DEPTH (evenly fogged: the quad is at one depth), and a line whose fog
 * coordinates are in a display list. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

static const float strip_pos[] = {
    -0.9f, -0.9f, -0.9f, -0.5f, -0.5f, -0.9f, -0.5f, -0.5f, -0.1f, -0.9f, -0.1f, -0.5f,
    0.3f, -0.9f, 0.3f, -0.5f, 0.7f, -0.9f, 0.7f, -0.5f,
};
static const float strip_fog[] = {0.0f, 0.0f, 0.5f, 0.5f, 1.0f, 1.0f, 2.0f, 2.0f, 4.0f, 4.0f};

static void scene(void)
{
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 8.0f);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.8f, 0.1f);
    glFogCoordf(0.0f);
    glVertex3f(-0.9f, -0.3f, -2.0f);
    glFogCoordf(2.0f);
    glVertex3f(0.9f, -0.3f, -2.0f);
    glFogCoordf(6.0f);
    glVertex3f(0.9f, 0.9f, -2.0f);
    glFogCoordf(9.0f);
    glVertex3f(-0.9f, 0.9f, -2.0f);
    glEnd();

    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.6f);
    glColor3f(0.9f, 0.2f, 0.3f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -2.0f);
    glVertexPointer(2, GL_FLOAT, 0, strip_pos);
    glFogCoordPointer(GL_FLOAT, 0, strip_fog);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 10);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    float fog_colour[4] = {0.3f, 0.4f, 0.8f, 1.0f};
    GLuint list;

    offscreen_begin(200, 100);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_colour);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glFogCoordf(0.0f);
    glVertex3f(-0.9f, -0.4f, -2.0f);
    glFogCoordf(7.0f);
    glVertex3f(0.9f, -0.4f, -2.0f);
    glEnd();
    glEndList();

    glViewport(0, 0, 100, 100);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    scene();
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glCallList(list);

    glViewport(100, 0, 100, 100);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    scene();
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glCallList(list);

    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    offscreen_end();
    return 0;
}
