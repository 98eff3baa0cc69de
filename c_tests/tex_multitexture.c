/* tex_multitexture.c - two texture units: a base texture times a light map, and
 * the GL_COMBINE environment (OpenGL 1.3 / ARB_multitexture, ARB_texture_env_combine).
 *
 * Unit 0 holds a procedural brick wall (64x64 RGB), unit 1 a light map (32x32
 * GL_LUMINANCE, a bright round spot fading to 0.15) or a stripe texture (16x16 RGB,
 * diagonal red, green, blue and white bands).
 * Each quad gives each unit its own coordinates with glMultiTexCoord2f.
 *
 *   top left:     the OpenGL 1.3 names (glActiveTexture, glMultiTexCoord2f,
 *                 GL_TEXTUREi): bricks GL_MODULATE white on unit 0, the light map
 *                 GL_MODULATE on unit 1: the wall lit by a spot in the middle
 *   top right:    the same with the ARB names (glActiveTextureARB,
 *                 glMultiTexCoord2fARB, GL_TEXTUREi_ARB), a pale yellow glColor (which
 *                 unit 0 modulates in) and the light-map coordinates shifted so the
 *                 spot is near the upper left; the light map is GL_CLAMP_TO_EDGE, so
 *                 the dim edge continues beyond it
 *   bottom left:  unit 0 GL_REPLACE (bricks), unit 1 GL_COMBINE with
 *                 COMBINE_RGB = GL_INTERPOLATE: arg0 = TEXTURE (stripes), arg1 =
 *                 PREVIOUS (bricks), arg2 = PRIMARY_COLOR with GL_SRC_ALPHA; the
 *                 primary alpha runs from 0 on the left to 1 on the right, so the
 *                 bricks cross-fade into the stripes; COMBINE_ALPHA = REPLACE PREVIOUS
 *   bottom right: the same interpolation with arg0's operand GL_ONE_MINUS_SRC_COLOR
 *                 (the stripes inverted) and arg2 = CONSTANT (GL_TEXTURE_ENV_COLOR
 *                 0.2, 0.5, 0.85) with GL_SRC_COLOR: a different mix per channel
 *
 * Spec rules exercised: each unit has its own enable, binding, environment and
 * current texture coordinates; the units run in order, unit 1's PREVIOUS being unit
 * 0's result; INTERPOLATE is arg0 * arg2 + arg1 * (1 - arg2) per component with the
 * operands applied first; glActiveTexture selects the unit whose state
 * glBindTexture, glEnable(GL_TEXTURE_2D) and glTexEnv change.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include "common/offscreen.h"

#define WIDTH 256
#define HEIGHT 256
#define CELL 128

static GLubyte bricks[64][64][3];
static GLubyte light_map[32][32];
static GLubyte stripes[16][16][3];
static GLuint bricks_tex, light_tex, stripes_tex;

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 64; i++) {
        for (j = 0; j < 64; j++) {
            /* bricks 16 texels wide, 8 high, every other row shifted by 8 */
            int row = i / 8, shifted = (j + (row & 1) * 8) % 16;
            int mortar = (i % 8) < 2 || shifted < 2;
            int shade = ((row * 7 + (j + (row & 1) * 8) / 16 * 3) % 5) * 9;
            bricks[i][j][0] = (GLubyte)(mortar ? 190 : 150 + shade);
            bricks[i][j][1] = (GLubyte)(mortar ? 185 : 60 + shade / 2);
            bricks[i][j][2] = (GLubyte)(mortar ? 170 : 40);
        }
    }
    for (i = 0; i < 32; i++) {
        for (j = 0; j < 32; j++) {
            float dx = i - 15.5f, dy = j - 15.5f;
            float fall = 1.0f - (dx * dx + dy * dy) / (14.0f * 14.0f);
            light_map[i][j] = (GLubyte)(255.0f * (fall < 0.15f ? 0.15f : fall));
        }
    }
    for (i = 0; i < 16; i++) {
        for (j = 0; j < 16; j++) {
            /* diagonal bands red, green, blue, white; period 16 so it tiles */
            int band = ((i + j) / 4) % 4;
            stripes[i][j][0] = band == 0 || band == 3 ? 240 : 30;
            stripes[i][j][1] = band == 1 || band == 3 ? 220 : 40;
            stripes[i][j][2] = band == 2 || band == 3 ? 250 : 60;
        }
    }
}

static GLuint texture(GLenum format, int size, const void *pixels, GLenum wrap)
{
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, format, size, size, 0, format, GL_UNSIGNED_BYTE, pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    return name;
}

static void init(void)
{
    make_images();
    glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    bricks_tex = texture(GL_RGB, 64, bricks, GL_REPEAT);
    light_tex = texture(GL_LUMINANCE, 32, light_map, GL_CLAMP_TO_EDGE);
    stripes_tex = texture(GL_RGB, 16, stripes, GL_REPEAT);
}

/* Corners of the quad in cell (col, row), row 0 at the top. */
static float cell_x(int col, int corner) { return col * CELL + (corner ? 121.7f : 6.3f); }
static float cell_y(int row, int corner)
{
    return HEIGHT - (row + 1) * CELL + (corner ? 121.4f : 6.6f);
}

static const float corner_s[4] = {0.0f, 1.0f, 1.0f, 0.0f};
static const float corner_t[4] = {0.0f, 0.0f, 1.0f, 1.0f};

static void base_times_light_map(void)
{
    int k;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, bricks_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, light_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        glMultiTexCoord2f(GL_TEXTURE0, 1.5f * corner_s[k], 1.5f * corner_t[k]);
        glMultiTexCoord2f(GL_TEXTURE1, corner_s[k], corner_t[k]);
        glVertex2f(cell_x(0, k == 1 || k == 2), cell_y(0, k >= 2));
    }
    glEnd();
}

static void base_times_light_map_arb(void)
{
    int k;
    glActiveTextureARB(GL_TEXTURE1_ARB);
    glBindTexture(GL_TEXTURE_2D, light_tex); /* unchanged; bound again as course code does */
    glActiveTextureARB(GL_TEXTURE0_ARB);

    glColor3f(1.0f, 0.95f, 0.6f);
    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 1.5f * corner_s[k], 1.5f * corner_t[k]);
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, corner_s[k] + 0.3f, corner_t[k] - 0.3f);
        glVertex2f(cell_x(1, k == 1 || k == 2), cell_y(0, k >= 2));
    }
    glEnd();
}

static void combine_interpolate(int col, GLenum arg0_operand, GLenum arg2_source)
{
    GLfloat constant[4] = {0.2f, 0.5f, 0.85f, 1.0f};
    int k;

    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, stripes_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, arg0_operand);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, arg2_source);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB,
              arg2_source == GL_CONSTANT ? GL_SRC_COLOR : GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);

    glBegin(GL_QUADS);
    for (k = 0; k < 4; k++) {
        glColor4f(1.0f, 1.0f, 1.0f, corner_s[k]); /* alpha 0 left, 1 right */
        glMultiTexCoord2f(GL_TEXTURE0, 1.5f * corner_s[k], 1.5f * corner_t[k]);
        glMultiTexCoord2f(GL_TEXTURE1, 2.0f * corner_s[k], 2.0f * corner_t[k]);
        glVertex2f(cell_x(col, k == 1 || k == 2), cell_y(1, k >= 2));
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    base_times_light_map();
    base_times_light_map_arb();
    combine_interpolate(0, GL_SRC_COLOR, GL_PRIMARY_COLOR);
    combine_interpolate(1, GL_ONE_MINUS_SRC_COLOR, GL_CONSTANT);

    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    offscreen_begin(WIDTH, HEIGHT);
    init();
    display();
    offscreen_write_ppm(argc > 1 ? argv[1] : NULL);
    glDeleteTextures(1, &bricks_tex);
    glDeleteTextures(1, &light_tex);
    glDeleteTextures(1, &stripes_tex);
    offscreen_end();
    return 0;
}
