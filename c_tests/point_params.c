/* point_params.c - glPointParameterfv (1.4): points in perspective shrink with distance
 * (quadratic and linear attenuation), clamped by GL_POINT_SIZE_MIN / GL_POINT_SIZE_MAX,
 * next to a row with the default parameters. (softgl attenuates with the spec's eye
 * distance, Mesa with |z_eye|: they differ by up to 6 % at the corners here, a pixel of
 * size on the largest points.) */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glu.h>
#include "common/offscreen.h"

/* Eight points receding from depth 2 to 12.5, evenly spread across the picture at window
 * row y_ndc (tan 20° = 0.364, aspect 4/3). */
static void row(float y_ndc, const float *color)
{
    int i;
    glColor3fv(color);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        float z = 2.0f + 1.5f * i, x_ndc = -0.7f + 0.2f * i;
        glVertex3f(x_ndc * 0.364f * 4.0f / 3.0f * z, y_ndc * 0.364f * z, -z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const float quadratic[3] = {0.0f, 0.0f, 0.6f};
    static const float linear[3] = {0.5f, 0.3f, 0.0f};
    static const float none[3] = {1.0f, 0.0f, 0.0f};
    static const float red[3] = {1.0f, 0.3f, 0.2f};
    static const float green[3] = {0.3f, 1.0f, 0.3f};
    static const float blue[3] = {0.4f, 0.5f, 1.0f};
    static const float white[3] = {1.0f, 1.0f, 1.0f};

    offscreen_begin(320, 240);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(40.0, 320.0 / 240.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);

    glPointSize(24.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    row(0.45f, red);

    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear);
    glPointParameterf(GL_POINT_SIZE_MIN, 6.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 14.0f);
    row(0.15f, green);

    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, quadratic);
    glPointParameterfEXT(GL_POINT_SIZE_MIN_EXT, 0.0f);
    glPointParameterfEXT(GL_POINT_SIZE_MAX_EXT, 63.0f);
    glPointSize(36.0f);
    row(-0.15f, blue);

    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
    glPointSize(3.0f);
    row(-0.45f, white);

    offscreen_write_ppm(argv[1]);
    offscreen_end();
    return 0;
}
