/* glext.h - softgl declares every extension entry point and token it implements in
 * <GL/gl.h>; this header exists for programs written for Mesa that include it. */
#include <GL/gl.h>
