/*
 * scene.h - the lit scene the GLX tests draw: a sphere and a cube under two lights, drawn
 * the same way into an X window (glx_window.c) and into an OSMesa buffer (scene_osmesa.c)
 * so that the two pictures can be compared pixel for pixel.
 */
#ifndef GLX_SCENE_H
#define GLX_SCENE_H

#include <math.h>
#include <GL/gl.h>

#define SCENE_W 160
#define SCENE_H 120

static void scene_sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        float a0 = (float)M_PI * ((float)i / stacks - 0.5f);
        float a1 = (float)M_PI * ((float)(i + 1) / stacks - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float b = 2.0f * (float)M_PI * (float)j / slices;
            float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
            float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static void scene_cube(float s)
{
    static const float n[6][3] = {{1,0,0},{-1,0,0},{0,1,0},{0,-1,0},{0,0,1},{0,0,-1}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        float u[3] = {n[f][1], n[f][2], n[f][0]};
        float v[3] = {n[f][1] * u[2] - n[f][2] * u[1], n[f][2] * u[0] - n[f][0] * u[2],
                      n[f][0] * u[1] - n[f][1] * u[0]};
        glNormal3fv(n[f]);
        for (int k = 0; k < 4; k++) {
            float su = (k == 0 || k == 3) ? -1.0f : 1.0f, sv = (k < 2) ? -1.0f : 1.0f;
            glVertex3f(s * (n[f][0] + su * u[0] + sv * v[0]), s * (n[f][1] + su * u[1] + sv * v[1]),
                       s * (n[f][2] + su * u[2] + sv * v[2]));
        }
    }
    glEnd();
}

static void scene_draw(int w, int h)
{
    static const float light0[] = {2.0f, 3.0f, 4.0f, 1.0f};
    static const float light1[] = {-3.0f, -1.0f, 2.0f, 0.0f};
    static const float blue[] = {0.2f, 0.4f, 1.0f, 1.0f};
    static const float orange[] = {1.0f, 0.5f, 0.1f, 1.0f};
    static const float white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const float dim[] = {0.3f, 0.3f, 0.25f, 1.0f};

    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8 * w / h, 0.8 * w / h, -0.8, 0.8, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light0);
    glLightfv(GL_LIGHT1, GL_POSITION, light1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    scene_sphere(1.0f, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2f, 0.0f, -0.5f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    scene_cube(0.7f);
    glPopMatrix();
}

#endif
