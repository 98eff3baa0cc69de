/* Fill-bound, opaque: 48 lit full-viewport quads back to front with the depth test (GL_LESS),
 * 1024² (BENCH_SIZE to sweep the resolution). */
#include "fill_common.h"

int main(int argc, char **argv)
{
    fill_setup();
    bench_run(fill_frame, argc, argv);
    return 0;
}
