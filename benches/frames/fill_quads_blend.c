/* Fill-bound, blended: the 48 lit full-viewport quads of fill_quads.c with alpha ½, blended
 * with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over what lies behind, depth test on. */
#include "fill_common.h"

int main(int argc, char **argv)
{
    fill_setup();
    fill_alpha = 0.5f;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    bench_run(fill_frame, argc, argv);
    return 0;
}
