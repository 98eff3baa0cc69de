#!/usr/bin/env python3
"""Generates a class of submissions for measuring `softgl grade`: variants of one course
program (a lit sphere and cube under GLUT), one folder per student.

    python3 scripts/make_submissions.py OUT_DIR [--count 300] [--seed 1]

OUT_DIR/reference.c is the reference program; OUT_DIR/class/sNNN/ holds the submissions.
Of every 20 submissions (the mix repeats in a seeded order): 12 are correct (the same
scene, written in a different order or with extra harmless code), 3 draw something else
(another colour, a moved light, a missing object), 2 do not compile, 1 crashes
(SIGSEGV), 1 loops forever (it must hit the time limit), 1 splits the program into a C
and a C++ file.
"""
import argparse
import os
import random

SCENE = r"""
#include <GL/glut.h>
#include <stdlib.h>

static void material(float r, float g, float b)
{
    GLfloat c[] = {r, g, b, 1.0f};
    GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
}

DISPLAY_LINKAGE void display(void)
{
    GLfloat light[] = {LIGHT_X, 3.0f, 2.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    EXTRA
    glPushMatrix();
    glTranslatef(-0.8f, 0.0f, 0.0f);
    material(SPHERE_COLOUR);
    glutSolidSphere(0.6, 32, 24);
    glPopMatrix();
    CUBE
    glutSwapBuffers();
}
"""

CUBE = r"""glPushMatrix();
    glTranslatef(0.9f, 0.0f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    material(0.2f, 0.4f, 0.9f);
    glutSolidCube(0.8);
    glPopMatrix();"""

MAIN = r"""
static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("assignment 3");
    BEFORE_LOOP
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
"""


def program(sphere="0.9f, 0.3f, 0.2f", light_x="2.0f", extra="", cube=CUBE, before="",
            linkage="static"):
    scene = (SCENE.replace("SPHERE_COLOUR", sphere).replace("LIGHT_X", light_x)
             .replace("EXTRA", extra).replace("CUBE", cube)
             .replace("DISPLAY_LINKAGE", linkage))
    return scene + MAIN.replace("BEFORE_LOOP", before)


KINDS = (["correct"] * 12 + ["wrong"] * 3 + ["no_compile"] * 2 + ["crash", "loop", "mixed"])


def submission(kind, rng):
    """The files of one submission: {name: text}."""
    if kind == "correct":
        extra = rng.choice(["", "/* my scene */", "glColor3f(1.0f, 1.0f, 1.0f);",
                            "glShadeModel(GL_SMOOTH);"])
        return {"scene.c": program(extra=extra)}
    if kind == "wrong":
        return {"scene.c": rng.choice([
            program(sphere="0.2f, 0.9f, 0.3f"),
            program(light_x="-2.0f"),
            program(cube=""),
        ])}
    if kind == "no_compile":
        return {"scene.c": rng.choice([
            program().replace("glutSwapBuffers();", "glutSwapBuffers()"),
            program(extra="glBegin(GL_TRIANGLES;"),
        ])}
    if kind == "crash":
        return {"scene.c": program(before="{ volatile int *p = NULL; *p = 42; }")}
    if kind == "loop":
        return {"scene.c": program(before="for (;;) { }")}
    # mixed: display in C++, the rest in C.
    full = program(linkage='extern "C"')
    scene_part, main_part = full.split("static void reshape", 1)
    c_part = ("#include <GL/glut.h>\nvoid display(void);\nstatic void reshape" + main_part)
    return {"display.cpp": scene_part, "main.c": c_part}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--count", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.out, "class"), exist_ok=True)
    with open(os.path.join(args.out, "reference.c"), "w") as f:
        f.write(program())
    counts = {}
    for i in range(args.count):
        if i % len(KINDS) == 0:
            order = KINDS[:]
            rng.shuffle(order)
        kind = order[i % len(KINDS)]
        counts[kind] = counts.get(kind, 0) + 1
        d = os.path.join(args.out, "class", f"s{i:03d}")
        os.makedirs(d, exist_ok=True)
        for name, text in submission(kind, rng).items():
            with open(os.path.join(d, name), "w") as f:
                f.write(text)
    print(f"{args.count} submissions in {args.out}/class: "
          + ", ".join(f"{n} {k}" for k, n in sorted(counts.items())))


if __name__ == "__main__":
    main()
