/* Fill-bound, textured: 30 full-viewport quads, each a 64² RGBA texture (GL_LINEAR, repeated
 * three times across and twice up, scrolled a little per quad) modulated by its glColor and
 * blended over the last with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA; no lighting, no depth test.
 * About 31 M textured, blended fragments a frame at 1024² — a textured background, a HUD or
 * a particle-heavy frame's cost is of this shape. */
#include "bench_common.h"

#define TEXTURED_QUADS 30

static void textured_frame(void)
{
    int q;
    glClear(GL_COLOR_BUFFER_BIT);
    for (q = 0; q < TEXTURED_QUADS; q++) {
        float o = q * 0.01f;
        glColor4f(1, 1 - o, 0.5f + o, 1);
        glBegin(GL_QUADS);
        glTexCoord2f(o, 0);
        glVertex2f(-1, -1);
        glTexCoord2f(3 + o, 0);
        glVertex2f(1, -1);
        glTexCoord2f(3 + o, 2);
        glVertex2f(1, 1);
        glTexCoord2f(o, 2);
        glVertex2f(-1, 1);
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static unsigned char texels[64][64][4];
    GLuint tex;
    int i, j, n = bench_size(1024);
    bench_begin(n, n);
    for (i = 0; i < 64; i++)
        for (j = 0; j < 64; j++) {
            texels[i][j][0] = (unsigned char)(i * 4);
            texels[i][j][1] = (unsigned char)(j * 4);
            texels[i][j][2] = ((i ^ j) & 8) ? 255 : 0;
            texels[i][j][3] = 160;
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    bench_run(textured_frame, argc, argv);
    return 0;
}
