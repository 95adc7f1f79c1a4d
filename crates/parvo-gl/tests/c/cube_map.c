/*
 * Cube maps (ARB_texture_cube_map, GL 1.3 core; ARB_seamless_cube_map):
 * a reflective sphere (GL_REFLECTION_MAP on s, t, r) and a normal-mapped
 * torus (GL_NORMAL_MAP), hand-tessellated, under gluPerspective with the
 * depth test, textured by a cube map of six distinct procedural faces
 * (each its own colour, a checkerboard and gradients along s and t, so
 * that a wrong face, a flipped or rotated face shows), GL_REPLACE.
 * One 128x128 image per case:
 *   0 sphere, GL_NEAREST            1 torus, GL_NEAREST
 *   2 sphere, GL_LINEAR             3 torus, GL_LINEAR
 *   4 sphere, GL_LINEAR_MIPMAP_LINEAR (levels uploaded one by one)
 *   5 torus, GL_LINEAR_MIPMAP_LINEAR
 *   6 a quad with explicit (s, t, r) through all six faces' neighbourhood,
 *     GL_NEAREST_MIPMAP_NEAREST, glTexCoord3f
 *   7 sphere, an 8x8 cube map magnified with GL_LINEAR, GL_CLAMP_TO_EDGE
 *     (the face seams show)
 *   8 the same with GL_TEXTURE_CUBE_MAP_SEAMLESS (the seams gone)
 * The cube maps' wrap modes are GL_CLAMP_TO_EDGE. The texture matrix is
 * the identity, so the generated vectors are the directions.
 * GL 2.1 sections 2.11.4 (reflection and normal maps), 3.8.6 (cube map
 * texture selection, table 3.20 in GL 2.1's numbering, 3.19 in GL 1.5's),
 * 3.8.8 / 3.8.9 (filters, λ on the face coordinates), 3.8.10 (cube
 * completeness), 3.8.15 (GL_TEXTURE_CUBE_MAP takes precedence);
 * ARB_seamless_cube_map.
 */
#include "harness.h"
#include <math.h>

enum { SIZE = 128, FACE = 32, SMALL = 8 };
/* pi (PI is not in strict C). */
static const double PI = 3.14159265358979323846;

static const GLenum faces[6] = {
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
};

/* Face k's colour. */
static const int base[6][3] = {
    {190, 30, 30}, {30, 170, 170}, {40, 180, 40},
    {170, 40, 170}, {40, 60, 190}, {190, 170, 30},
};

/* Face k, texel (i, j) of an n x n face: checks of n/4 texels, the dark
 * ones at 55 %, plus a ramp along s in red and along t in green. */
static void face_image(GLubyte *dst, int k, int n)
{
    int i, j, c;
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++) {
            GLubyte *p = dst + 4 * (j * n + i);
            int dark = ((i / (n / 4)) + (j / (n / 4))) & 1;
            for (c = 0; c < 3; c++) {
                int v = base[k][c];
                if (dark)
                    v = v * 55 / 100;
                if (c == 0)
                    v += 60 * i / n;
                if (c == 1)
                    v += 60 * j / n;
                p[c] = (GLubyte)v;
            }
            p[3] = 255;
        }
    }
}

/* The 2x2 box reduction of an n x n RGBA image, rounded. */
static void halve(const GLubyte *src, GLubyte *dst, int n)
{
    int i, j, c, h = n / 2;
    for (j = 0; j < h; j++)
        for (i = 0; i < h; i++)
            for (c = 0; c < 4; c++) {
                int s = src[4 * ((2 * j) * n + 2 * i) + c] + src[4 * ((2 * j) * n + 2 * i + 1) + c] +
                        src[4 * ((2 * j + 1) * n + 2 * i) + c] +
                        src[4 * ((2 * j + 1) * n + 2 * i + 1) + c];
                dst[4 * (j * h + i) + c] = (GLubyte)((s + 2) / 4);
            }
}

/* Builds the bound cube map: n x n faces, every level down to 1x1. */
static void build_cube(int n)
{
    static GLubyte img[FACE * FACE * 4], next[FACE * FACE * 4];
    int k;
    for (k = 0; k < 6; k++) {
        int side = n, level = 0;
        face_image(img, k, n);
        for (;;) {
            glTexImage2D(faces[k], level, GL_RGBA, side, side, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            if (side == 1)
                break;
            halve(img, next, side);
            memcpy(img, next, (size_t)(side / 2) * (side / 2) * 4);
            side /= 2;
            level++;
        }
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    harness_check("build_cube");
}

static void filters(GLint min, GLint mag)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, mag);
}

static void gen(GLint mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
}

static void gen_off(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
}

/* A unit sphere of 24 stacks and 32 slices, as quad strips. */
static void sphere(void)
{
    const int stacks = 24, slices = 32;
    int i, j;
    for (i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks, t1 = PI * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double p = 2.0 * PI * j / slices;
            double x0 = sin(t0) * cos(p), y0 = cos(t0), z0 = sin(t0) * sin(p);
            double x1 = sin(t1) * cos(p), y1 = cos(t1), z1 = sin(t1) * sin(p);
            glNormal3d(x0, y0, z0);
            glVertex3d(x0, y0, z0);
            glNormal3d(x1, y1, z1);
            glVertex3d(x1, y1, z1);
        }
        glEnd();
    }
}

/* A torus of major radius 0.75 and minor radius 0.35 in the xy plane. */
static void torus(void)
{
    const int rings = 32, sides = 16;
    const double big = 0.75, small = 0.35;
    int i, j, k;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            for (k = 1; k >= 0; k--) {
                double u = 2.0 * PI * (i + k) / rings, v = 2.0 * PI * j / sides;
                double nx = cos(v) * cos(u), ny = cos(v) * sin(u), nz = sin(v);
                glNormal3d(nx, ny, nz);
                glVertex3d((big + small * cos(v)) * cos(u), (big + small * cos(v)) * sin(u),
                           small * sin(v));
            }
        }
        glEnd();
    }
}

/* The view: gluPerspective(40), the object 4 in front, turned. */
static void view(double spin)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.0, 0.0, -4.0);
    glRotated(spin, 0.3, 1.0, 0.2);
    glRotated(25.0, 1.0, 0.0, 0.0);
}

static void frame(Harness *h, void (*object)(void), double spin, GLint mode)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    view(spin);
    gen(mode);
    object();
    gen_off();
    harness_check("frame");
    harness_write_framebuffer(h, IMAGE_COMPARED);
}

int main(int argc, char **argv)
{
    Harness h;
    GLuint tex[2];
    harness_begin(&h, argc, argv, SIZE, SIZE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    build_cube(FACE);
    glEnable(GL_TEXTURE_CUBE_MAP);

    /* 0-1: GL_NEAREST. */
    filters(GL_NEAREST, GL_NEAREST);
    frame(&h, sphere, 30.0, GL_REFLECTION_MAP);
    frame(&h, torus, 50.0, GL_NORMAL_MAP);
    /* 2-3: GL_LINEAR. */
    filters(GL_LINEAR, GL_LINEAR);
    frame(&h, sphere, 30.0, GL_REFLECTION_MAP);
    frame(&h, torus, 50.0, GL_NORMAL_MAP);
    /* 4-5: GL_LINEAR_MIPMAP_LINEAR. */
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    frame(&h, sphere, 30.0, GL_REFLECTION_MAP);
    frame(&h, torus, 50.0, GL_NORMAL_MAP);

    /* 6: explicit (s, t, r) on an orthographic quad, the direction
     * sweeping past +Z into its four neighbours, q = 1. */
    filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_unit_ortho();
    glBegin(GL_QUADS);
    glTexCoord3f(-2.0f, -1.7f, 1.0f); glVertex2f(-1.0f, -1.0f);
    glTexCoord3f(1.8f, -2.2f, 0.8f); glVertex2f(1.0f, -1.0f);
    glTexCoord3f(2.1f, 1.9f, 1.2f); glVertex2f(1.0f, 1.0f);
    glTexCoord3f(-1.6f, 2.0f, 0.9f); glVertex2f(-1.0f, 1.0f);
    glEnd();
    harness_check("quad");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 7-8: an 8x8 cube map, magnified, without and with seamless filtering. */
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    build_cube(SMALL);
    filters(GL_LINEAR, GL_LINEAR);
    frame(&h, sphere, 30.0, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    frame(&h, sphere, 30.0, GL_REFLECTION_MAP);
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    glDeleteTextures(2, tex);
    return harness_end(&h);
}
