/*
 * User clip planes (GL 1.5 section 2.11, 2.13):
 *  0. a smooth-shaded triangle clipped by one oblique plane, by two, and by all six
 *     planes enabled at once (a hexagon), each plane given under its own modelview;
 *  1. a perspective, depth-tested sphere of quads cut by a plane given under a rotated
 *     modelview (the plane stays put in eye space when the modelview changes after);
 *  2. lines, points and GL_LINE polygons clipped by a plane (a point is kept or dropped
 *     whole), and glRasterPos made invalid by a plane (the bitmap after it not drawn);
 *  3. glGetClipPlane after glClipPlane under a translation and a scale, GL_MAX_CLIP_PLANES
 *     and glIsEnabled, as integers of 1000x the plane (rounded in C).
 */
#include "harness.h"
#include <math.h>

#define PI 3.14159265358979323846

#define SIZE 96

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.8f);
    glColor3f(0, 1, 0);
    glVertex2f(0.9f, -0.7f);
    glColor3f(0, 0, 1);
    glVertex2f(0.1f, 0.9f);
    glEnd();
}

static void sphere(float r, int n)
{
    int i, j;
    for (i = 0; i < n; i++) {
        float t0 = (float)PI * ((float)i / n - 0.5f), t1 = (float)PI * ((float)(i + 1) / n - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            float p = 2.0f * (float)PI * j / n;
            glColor3f(0.5f + 0.5f * cosf(p), 0.5f + 0.5f * sinf(t0), 0.6f);
            glVertex3f(r * cosf(t0) * cosf(p), r * sinf(t0), r * cosf(t0) * sinf(p));
            glColor3f(0.5f + 0.5f * cosf(p), 0.5f + 0.5f * sinf(t1), 0.6f);
            glVertex3f(r * cosf(t1) * cosf(p), r * sinf(t1), r * cosf(t1) * sinf(p));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Harness h;
    int i;
    GLint state[16];
    GLdouble eq[4];
    const GLubyte bits[8] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
    harness_begin(&h, argc, argv, 3 * SIZE, SIZE);
    glClearColor(0.1f, 0.1f, 0.1f, 1);

    /* 0: one, two and six planes. */
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 3; i++) {
        harness_cell(i, 0, SIZE, SIZE);
        ortho();
        if (i == 0) {
            GLdouble p[4] = {1.0, 0.6, 0.0, 0.1};
            glClipPlane(GL_CLIP_PLANE0, p);
            glEnable(GL_CLIP_PLANE0);
        } else if (i == 1) {
            GLdouble p[4] = {-1.0, 0.3, 0.0, 0.35};
            glPushMatrix();
            glTranslatef(0.2f, 0.0f, 0.0f);
            glClipPlane(GL_CLIP_PLANE3, p);
            glPopMatrix();
            glEnable(GL_CLIP_PLANE3);
        } else {
            int k;
            glDisable(GL_CLIP_PLANE3);
            for (k = 0; k < 6; k++) {
                double a = 2.0 * PI * k / 6.0 + 0.3;
                GLdouble p[4];
                p[0] = -cos(a);
                p[1] = -sin(a);
                p[2] = 0.0;
                p[3] = 0.55;
                glClipPlane(GL_CLIP_PLANE0 + k, p);
                glEnable(GL_CLIP_PLANE0 + k);
            }
        }
        triangle();
        if (i == 0)
            glDisable(GL_CLIP_PLANE0);
    }
    for (i = 0; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + i);
    glViewport(0, 0, h.width, h.height);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 1: a sphere cut in eye space, three ways. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 3; i++) {
        GLdouble p[4] = {0.0, 1.0, 0.0, 0.2};
        harness_cell(i, 0, SIZE, SIZE);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(40.0, 1.0, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -4.0f);
        glRotatef(30.0f * (float)i, 1.0f, 0.0f, 1.0f);
        glClipPlane(GL_CLIP_PLANE1, p);
        glEnable(GL_CLIP_PLANE1);
        glRotatef(50.0f, 0.0f, 1.0f, 0.0f); /* after: moves the sphere, not the plane */
        sphere(1.0f, 16);
    }
    glDisable(GL_CLIP_PLANE1);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, h.width, h.height);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 2: lines, points, outlined polygons and the raster position. */
    glClear(GL_COLOR_BUFFER_BIT);
    harness_cell(0, 0, SIZE, SIZE);
    ortho();
    {
        GLdouble p[4] = {1.0, -1.0, 0.0, 0.03}; /* keeps x >= y - 0.03 */
        glClipPlane(GL_CLIP_PLANE2, p);
    }
    glEnable(GL_CLIP_PLANE2);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float y = -0.9f + 0.25f * i;
        glColor3f(1, 1, 0);
        glVertex2f(-0.95f, y);
        glColor3f(0, 1, 1);
        glVertex2f(0.95f, y + 0.1f);
    }
    glEnd();
    harness_cell(1, 0, SIZE, SIZE);
    /* Points at pixel centres (window 8.5 + 12k), size 3. */
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 64; i++) {
        glColor3f(1, (float)(i % 8) / 8.0f, 0.5f);
        glVertex2f((8.5f + 12.0f * (i % 8)) / 48.0f - 1.0f, (8.5f + 12.0f * (i / 8)) / 48.0f - 1.0f);
    }
    glEnd();
    glPointSize(1.0f);
    harness_cell(2, 0, SIZE, SIZE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 0.5f, 0);
    glBegin(GL_POLYGON);
    glVertex2f(-0.8f, -0.3f);
    glVertex2f(0.0f, -0.9f);
    glVertex2f(0.8f, -0.2f);
    glVertex2f(0.5f, 0.8f);
    glVertex2f(-0.6f, 0.7f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* The raster position at (-0.5, 0.5) is clipped (x < y): no bitmap; at (0.5, -0.5) not. */
    glColor3f(1, 1, 1);
    glRasterPos2f(-0.5f, 0.5f);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &state[0]);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glRasterPos2f(0.5f, -0.5f);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &state[1]);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glDisable(GL_CLIP_PLANE2);
    glViewport(0, 0, h.width, h.height);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 3: the state. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glScalef(2.0f, 4.0f, 0.5f);
    {
        GLdouble p[4] = {1.0, 1.0, 1.0, 1.0};
        glClipPlane(GL_CLIP_PLANE5, p);
    }
    glEnable(GL_CLIP_PLANE5);
    glGetClipPlane(GL_CLIP_PLANE5, eq);
    for (i = 0; i < 4; i++)
        state[2 + i] = (GLint)floor(eq[i] * 1000.0 + 0.5);
    glGetClipPlane(GL_CLIP_PLANE4, eq);
    state[6] = (GLint)floor(eq[0] * 1000.0 + 0.5);
    /* GL asks for at least six (parvo has six, Mesa eight). */
    glGetIntegerv(GL_MAX_CLIP_PLANES, &state[7]);
    state[7] = state[7] >= 6;
    state[8] = glIsEnabled(GL_CLIP_PLANE5);
    state[9] = glIsEnabled(GL_CLIP_PLANE0);
    glGetBooleanv(GL_CLIP_PLANE5, (GLboolean *)&state[10]);
    state[10] &= 0xff;
    glDisable(GL_CLIP_PLANE5);
    harness_check("state");
    harness_write_ints(&h, state, 11);
    return harness_end(&h);
}
