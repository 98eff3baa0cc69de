/* Memory probe for tests/memory_bounds.rs (issue 17, item 6): one large piece of work, then
 * the process's own figures from /proc/self/status, printed as `key value` lines.
 *
 *   memory_probe arrays N [P]     glDrawArrays(P, 0, N) from a client array of N xyz floats
 *   memory_probe immediate N [P]  N glVertex3f in one glBegin(P)/glEnd
 *     (P: points, line_strip, line_loop, triangle_strip, triangle_fan or polygon; the default
 *     is points for arrays, triangle_strip for immediate)
 *   memory_probe lists N       a display list of N glTranslatef
 *   memory_probe contexts N    N contexts created, drawn with and destroyed, one after the other
 *
 * Printed: peak_kb (VmHWM at the end), start_kb (VmRSS before the work), rss_kb (VmRSS after
 * it, the context destroyed), and per mode: array_kb (the application's own array), list_kb
 * (VmRSS growth while the list was compiled), warm_kb (VmRSS after the first 10 contexts).
 * Builds against softgl's headers or Mesa's (-lOSMesa) alike. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long status_kb(const char *key) {
  FILE *f = fopen("/proc/self/status", "r");
  char line[256];
  long v = -1;
  size_t n = strlen(key);
  while (f && fgets(line, sizeof line, f))
    if (!strncmp(line, key, n)) v = atol(line + n);
  if (f) fclose(f);
  return v;
}

enum { W = 64, H = 64 };
static unsigned char pixels[W * H * 4];

static OSMesaContext make_context(void) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!c || !OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "memory_probe: no context\n");
    exit(2);
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  return c;
}

/* Vertex i of a 1000 x 1000 grid over the viewport (the grid repeats after 10^6). */
static float gx(long i) { return (i % 1000) / 500.0f - 0.999f; }
static float gy(long i) { return ((i / 1000) % 1000) / 500.0f - 0.999f; }

/* The primitive named `name`, or `fallback` when there is no name. */
static GLenum primitive(const char *name, GLenum fallback) {
  static const struct { const char *name; GLenum mode; } modes[] = {
      {"points", GL_POINTS},         {"line_strip", GL_LINE_STRIP},
      {"line_loop", GL_LINE_LOOP},   {"triangle_strip", GL_TRIANGLE_STRIP},
      {"triangle_fan", GL_TRIANGLE_FAN}, {"polygon", GL_POLYGON},
  };
  if (!name) return fallback;
  for (size_t i = 0; i < sizeof modes / sizeof modes[0]; i++)
    if (!strcmp(name, modes[i].name)) return modes[i].mode;
  fprintf(stderr, "memory_probe: unknown primitive %s\n", name);
  exit(2);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: memory_probe arrays|immediate|lists|contexts N [primitive]\n");
    return 2;
  }
  const char *mode = argv[1];
  long n = atol(argv[2]);
  const char *prim = argc > 3 ? argv[3] : NULL;
  long start = status_kb("VmRSS:");
  printf("start_kb %ld\n", start);
  if (!strcmp(mode, "contexts")) {
    for (long k = 0; k < n; k++) {
      OSMesaContext c = make_context();
      glBegin(GL_TRIANGLES);
      glColor3f(1, 0, 0);
      glVertex2f(-1, -1);
      glVertex2f(1, -1);
      glVertex2f(0, 1);
      glEnd();
      glFinish();
      OSMesaDestroyContext(c);
      if (k == 9) printf("warm_kb %ld\n", status_kb("VmRSS:"));
    }
  } else {
    OSMesaContext c = make_context();
    if (!strcmp(mode, "arrays")) {
      float *v = malloc(sizeof(float) * 3 * (size_t)n);
      if (!v) return 2;
      for (long i = 0; i < n; i++) {
        v[3 * i] = gx(i);
        v[3 * i + 1] = gy(i);
        v[3 * i + 2] = 0;
      }
      printf("array_kb %ld\n", (long)(sizeof(float) * 3 * (size_t)n / 1024));
      glEnableClientState(GL_VERTEX_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, v);
      glDrawArrays(primitive(prim, GL_POINTS), 0, (GLsizei)n);
      glFinish();
      glDisableClientState(GL_VERTEX_ARRAY);
      free(v);
    } else if (!strcmp(mode, "immediate")) {
      glBegin(primitive(prim, GL_TRIANGLE_STRIP));
      for (long i = 0; i < n; i++) glVertex3f(gx(i), gy(i), 0);
      glEnd();
      glFinish();
    } else if (!strcmp(mode, "lists")) {
      long before = status_kb("VmRSS:");
      GLuint list = glGenLists(1);
      glNewList(list, GL_COMPILE);
      for (long i = 0; i < n; i++) glTranslatef(0.001f, 0, 0);
      glEndList();
      printf("list_kb %ld\n", status_kb("VmRSS:") - before);
    } else {
      fprintf(stderr, "memory_probe: unknown mode %s\n", mode);
      return 2;
    }
    printf("error %#x\n", (unsigned)glGetError());
    OSMesaDestroyContext(c);
  }
  printf("rss_kb %ld\n", status_kb("VmRSS:"));
  printf("peak_kb %ld\n", status_kb("VmHWM:"));
  return 0;
}
