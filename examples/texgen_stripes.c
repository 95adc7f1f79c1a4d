/*
 * texgen_stripes.c - contour stripes from glTexGen: GL_OBJECT_LINEAR sticks
 * to the object, GL_EYE_LINEAR sticks to the eye.
 *
 * What it shows
 *   A 2x2 grid of the same lit torus with a stripe texture whose s
 *   coordinate is generated from the vertex position, s = p . (x, y, z, w)
 *   with the plane p = (0, 4, 0, 0): s changes along the plane's normal
 *   and the stripes are its contour lines (4 per unit of height).
 *     left column:  GL_OBJECT_LINEAR, the plane applied to the OBJECT
 *                   coordinates: the stripes are painted on the torus;
 *     right column: GL_EYE_LINEAR, the plane applied to the EYE
 *                   coordinates: the stripes are fixed to the viewer.
 *     top row:      the torus tilted back by 35 degrees;
 *     bottom row:   the same torus turned further (60 degrees about the
 *                   vertical axis and 40 degrees in the picture plane).
 *   The eye plane is given while MODELVIEW holds the top row's matrix M1.
 *   GL stores an eye plane as p M1^-1 (GL 1.5 §2.11.4), so in the top row
 *   both columns are the same picture. In the bottom row the left stripes
 *   have turned with the torus; the right ones have stayed where they were
 *   in eye space - the torus turns under them. (Had the eye plane been
 *   given under an identity MODELVIEW, the right column would show
 *   horizontal stripes in both rows.)
 *
 *   The texture is a 2D texture only one texel high (16x1, GL_REPEAT,
 *   GL_LINEAR): t is not generated and stays 0; GL 1.x programs often use
 *   GL_TEXTURE_1D for this, a 16x1 2D texture behaves the same. The
 *   diffuse lighting is computed per vertex by this program (from the
 *   eye-space normal) and given as glColor; GL_MODULATE multiplies it in.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.11.4 texgen: GL_OBJECT_LINEAR and GL_EYE_LINEAR (the plane
 *   transformed by the inverse MODELVIEW when given),
 *   §3.8.7 GL_REPEAT, §3.8.8 GL_LINEAR, §3.13 GL_MODULATE, §4.1.5 depth
 *   test, §4.2.3 the scissored clear; GLU 1.3 gluPerspective.
 *
 * Build
 *   cc texgen_stripes.c -o texgen_stripes -lOSMesa -lGLU -lm          (Mesa)
 *   cc texgen_stripes.c -o texgen_stripes -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./texgen_stripes out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Column-major 4x4 matrices, as OpenGL stores them. */
/* Rotation by deg degrees about the x (axis 0), y (1) or z (2) axis. */
static Mat4 mat_rotate(int axis, float deg)
{
    Mat4 r = mat_identity();
    float c = cosf((float)(deg * M_PI / 180.0)), s = sinf((float)(deg * M_PI / 180.0));
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    r.m[a * 4 + a] = c;
    r.m[a * 4 + b] = s;
    r.m[b * 4 + a] = -s;
    r.m[b * 4 + b] = c;
    return r;
}

/* The torus: ring radius 1 around the y axis, tube radius 0.42. */
#define RING 96
#define TUBE 48
static float torus_p[(RING + 1) * (TUBE + 1)][3];
static float torus_n[(RING + 1) * (TUBE + 1)][3];

static void make_torus(void)
{
    int i, j;
    for (i = 0; i <= RING; i++)
        for (j = 0; j <= TUBE; j++) {
            double u = 2.0 * M_PI * i / RING, v = 2.0 * M_PI * j / TUBE;
            double nx = cos(v) * cos(u), ny = sin(v), nz = cos(v) * sin(u);
            float *p = torus_p[i * (TUBE + 1) + j], *n = torus_n[i * (TUBE + 1) + j];
            p[0] = (float)(cos(u) + 0.42 * nx);
            p[1] = (float)(0.42 * ny);
            p[2] = (float)(sin(u) + 0.42 * nz);
            n[0] = (float)nx;
            n[1] = (float)ny;
            n[2] = (float)nz;
        }
}

/* Sends the torus under MODELVIEW = mv, each vertex coloured by a
 * directional light in eye space (ambient + diffuse). */
static void draw_torus(const Mat4 *mv)
{
    static const float light[3] = {-0.40f, 0.55f, 0.73f}; /* unit, towards the light */
    int i, j, k;
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(mv->m);
    for (i = 0; i < RING; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= TUBE; j++)
            for (k = 1; k >= 0; k--) {
                const float *p = torus_p[(i + k) * (TUBE + 1) + j];
                const float *n = torus_n[(i + k) * (TUBE + 1) + j];
                /* the eye-space normal (mv is a rotation and a translation) */
                float ex = mv->m[0] * n[0] + mv->m[4] * n[1] + mv->m[8] * n[2];
                float ey = mv->m[1] * n[0] + mv->m[5] * n[1] + mv->m[9] * n[2];
                float ez = mv->m[2] * n[0] + mv->m[6] * n[1] + mv->m[10] * n[2];
                float d = ex * light[0] + ey * light[1] + ez * light[2];
                float c = 0.22f + 0.78f * (d > 0.0f ? d : 0.0f);
                glColor3f(c, c, c);
                glNormal3fv(n);
                glVertex3fv(p);
            }
        glEnd();
    }
}

/* 16x1 stripes: a 4-texel deep blue band in a cream field. */
static void make_stripes(GLubyte *rgb)
{
    int i;
    for (i = 0; i < 16; i++) {
        int band = i < 4;
        rgb[3 * i + 0] = band ? 30 : 250;
        rgb[3 * i + 1] = band ? 60 : 226;
        rgb[3 * i + 2] = band ? 170 : 150;
    }
}

int main(int argc, char **argv)
{
    static const GLfloat plane[4] = {0.0f, 4.0f, 0.0f, 0.0f};
    Example ex;
    int width, height, row, col, cw, ch;
    GLubyte stripes[16 * 3];
    GLuint tex;
    Mat4 tilt, turned, mv[2];

    example_begin(&ex, argc, argv, NULL, NULL);
    width = ex.width;
    height = ex.height;
    make_torus();
    make_stripes(stripes);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* Row 0 (top): tilted back. Row 1 (bottom): turned further. */
    tilt = mat_rotate(0, 35.0f);
    turned = mat_mul(mat_rotate(2, 40.0f), mat_mul(mat_rotate(1, 60.0f), tilt));
    mv[0] = mat_mul(mat_translate(0.0f, 0.0f, -4.4f), tilt);
    mv[1] = mat_mul(mat_translate(0.0f, 0.0f, -4.4f), turned);

    /* The planes. GL_OBJECT_PLANE is used as given; GL_EYE_PLANE is given
     * under the top row's MODELVIEW, which GL folds into it. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(mv[0].m);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);

    cw = width / 2;
    ch = height / 2;
    glClearColor(0.10f, 0.11f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    for (row = 0; row < 2; row++)
        for (col = 0; col < 2; col++) {
            int x0 = col * cw, y0 = (1 - row) * ch; /* row 0 is the top */
            /* a slightly lighter panel per cell, 2 pixels in from its edge */
            glScissor(x0 + 2, y0 + 2, cw - 4, ch - 4);
            glClearColor(0.20f, 0.22f, 0.26f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glViewport(x0, y0, cw, ch);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(40.0, (double)cw / ch, 1.0, 20.0);
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, col == 0 ? GL_OBJECT_LINEAR : GL_EYE_LINEAR);
            glEnable(GL_TEXTURE_2D);
            draw_torus(&mv[row]);
            glDisable(GL_TEXTURE_2D);
        }
    glDisable(GL_SCISSOR_TEST);

    example_end(&ex);
    return 0;
}
