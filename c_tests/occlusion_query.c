/* occlusion_query.c - occlusion queries (1.5) the way a visibility test uses them: a wall
 * is drawn, then boxes behind it, in front of it and half-hidden are drawn inside
 * glBeginQuery(GL_SAMPLES_PASSED) … glEndQuery with colour and depth writes off, and the
 * number of samples that passed the depth test is printed, with the query state. Through
 * the ARB names too. It draws nothing worth comparing; the test suite compares what it
 * prints with the same program built against Mesa. */
#define GL_GLEXT_PROTOTYPES
#include <stdio.h>
#include <GL/gl.h>
#include <GL/osmesa.h>

#define W 128
#define H 96

static void rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static GLuint samples(GLuint q)
{
    GLuint n = 0, available = 0;
    /* GL_QUERY_RESULT waits for the result; then it is available. */
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &available);
    return available ? n : 0xffffffffu;
}

int main(void)
{
    static unsigned char buffer[W * H * 4];
    GLuint q[4];
    GLint bits, current;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int i;

    if (ctx == NULL || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "occlusion_query: could not make an OSMesa context current\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glGenQueries(4, q);
    printf("IsQuery after glGenQueries: %d\n", glIsQuery(q[0]));

    /* The wall: x 40..88, in the middle depth. */
    rect(40, 0, 88, H, 0.0f);

    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);

    glBeginQuery(GL_SAMPLES_PASSED, q[0]); /* behind the wall: hidden */
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
    printf("current query is q[0]: %d\n", current == (GLint)q[0]);
    rect(50, 10, 70, 30, -0.5f);
    glEndQuery(GL_SAMPLES_PASSED);

    glBeginQuery(GL_SAMPLES_PASSED, q[1]); /* in front: 20 x 20 */
    rect(50, 40, 70, 60, 0.5f);
    glEndQuery(GL_SAMPLES_PASSED);

    glBeginQuery(GL_SAMPLES_PASSED, q[2]); /* behind, half outside the wall: 10 x 16 */
    rect(30, 70, 50, 86, -0.5f);
    glEndQuery(GL_SAMPLES_PASSED);

    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, q[3]); /* two triangles, one hidden */
    glBegin(GL_TRIANGLES);
    glVertex3f(4, 4, 0.5f);
    glVertex3f(36, 4, 0.5f);
    glVertex3f(4, 36, 0.5f);
    glVertex3f(60, 4, -0.5f);
    glVertex3f(80, 4, -0.5f);
    glVertex3f(60, 24, -0.5f);
    glEnd();
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);

    for (i = 0; i < 4; i++)
        printf("query %d: %u samples passed\n", i, samples(q[i]));

    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    printf("after: current query %d, counter bits >= 32: %d, IsQuery %d, IsQueryARB %d\n",
           current, bits >= 32, glIsQuery(q[0]), glIsQueryARB(q[3]));
    printf("glGetError %#x\n", glGetError());

    /* Errors: glEndQuery with none active, glBeginQuery(0), a wrong target. */
    glEndQuery(GL_SAMPLES_PASSED);
    printf("glEndQuery with none active: %#x\n", glGetError());
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    printf("glBeginQuery(0): %#x\n", glGetError());
    glBeginQuery(GL_TEXTURE_2D, q[0]);
    printf("glBeginQuery(GL_TEXTURE_2D): %#x\n", glGetError());

    glDeleteQueries(4, q);
    printf("IsQuery after glDeleteQueries: %d\n", glIsQuery(q[0]));
    OSMesaDestroyContext(ctx);
    return 0;
}
