#include <stdio.h>
#include <GL/freeglut.h>
int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutCreateWindow("m");
  void *bf[] = {GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13, GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
                GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18};
  const char *bn[] = {"9x15","8x13","tr10","tr24","hv10","hv12","hv18"};
  for (int f = 0; f < 7; f++) {
    printf("bitmap %s height %d widths", bn[f], glutBitmapHeight(bf[f]));
    for (int c = 0; c < 256; c++) printf(" %d", glutBitmapWidth(bf[f], c));
    printf("\n");
  }
  void *sf[] = {GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN};
  const char *sn[] = {"roman","mono"};
  for (int f = 0; f < 2; f++) {
    printf("stroke %s height %.4f widths", sn[f], glutStrokeHeight(sf[f]));
    for (int c = 0; c < 256; c++) printf(" %.4f", glutStrokeWidthf(sf[f], c));
    printf("\nstroke %s intwidths", sn[f]);
    for (int c = 0; c < 256; c++) printf(" %d", glutStrokeWidth(sf[f], c));
    printf("\n");
  }
  printf("len 9x15 'Hello' %d, tr24 'Hello, world' %d, strokelen 'Hi\\nthere' %d %.4f\n",
    glutBitmapLength(GLUT_BITMAP_9_BY_15, (const unsigned char*)"Hello"),
    glutBitmapLength(GLUT_BITMAP_TIMES_ROMAN_24, (const unsigned char*)"Hello, world"),
    glutStrokeLength(GLUT_STROKE_ROMAN, (const unsigned char*)"Hi\nthere"),
    glutStrokeLengthf(GLUT_STROKE_ROMAN, (const unsigned char*)"Hi\nthere"));
  printf("bitmaplen multi 'ab\\ncde' %d\n", glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char*)"ab\ncde"));
  return 0;
}
