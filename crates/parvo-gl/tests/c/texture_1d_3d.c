/*
 * 1D and 3D textures (GL 1.2 core; GL 1.5 sections 3.8.1, 3.8.7-3.8.10,
 * 3.8.15; 2.11.4 for texgen R): one 128x128 image per case.
 *   0 a 1D rainbow of 16 texels on a perspective quad, GL_NEAREST,
 *     GL_REPEAT, s in [-0.5, 1.5] (t given and ignored)
 *   1 the same, GL_LINEAR, GL_CLAMP_TO_EDGE, on a triangle fan
 *   2 a 1D ramp with levels uploaded one by one (2x box reductions) on a
 *     receding plane, GL_LINEAR_MIPMAP_LINEAR
 *   3 a 16x16x16 procedural volume (smooth colours) sliced by four quads
 *     at r = 0.1, 0.37, 0.63, 0.9, GL_LINEAR (trilinear in the volume)
 *   4 the same slices, GL_NEAREST
 *   5 r swept from -0.6 to 1.6 across each quad: GL_REPEAT,
 *     GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER and GL_MIRRORED_REPEAT on R
 *     (GL_NEAREST on a 4x4x4 volume of distinct slices)
 *   6 a 32x32x32 mipmapped volume (box-reduced levels, uploaded one by
 *     one; the sizes shrink in all three dimensions) on a receding plane
 *     whose r runs along the depth, GL_LINEAR_MIPMAP_LINEAR
 *   7 target precedence: 1D + 2D enabled (2D wins), 2D + 3D (3D wins),
 *     1D + 2D + 3D + cube map (the cube map wins), 1D alone
 *   8 a tessellated sphere with GL_OBJECT_LINEAR texgen on s, t and r
 *     into the volume of 3 (a solid texture), GL_LINEAR, depth test
 *   9 the volume of 3 uploaded through GL_UNPACK_SKIP_IMAGES and
 *     GL_UNPACK_IMAGE_HEIGHT, sliced as in 3
 */
#include "harness.h"
#include <math.h>

enum { SIZE = 128, VOL = 16, BIG = 32 };
static const double PI = 3.14159265358979323846;

/* A smooth procedural colour at (x, y, z) in [0, 1]^3. */
static void smooth_colour(GLubyte *p, double x, double y, double z)
{
    p[0] = (GLubyte)(127.5 + 120.0 * sin(2.0 * PI * x + 1.3 * z));
    p[1] = (GLubyte)(127.5 + 120.0 * cos(2.0 * PI * y - 0.7 * x));
    p[2] = (GLubyte)(127.5 + 120.0 * sin(2.0 * PI * z + 2.0 * y));
    p[3] = 255;
}

static void volume(GLubyte *dst, int n)
{
    int i, j, k;
    for (k = 0; k < n; k++)
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++)
                smooth_colour(dst + 4 * ((k * n + j) * n + i), (i + 0.5) / n, (j + 0.5) / n,
                              (k + 0.5) / n);
}

/* The 2x2x2 box reduction of an n^3 RGBA volume, rounded. */
static void halve_volume(const GLubyte *src, GLubyte *dst, int n)
{
    int i, j, k, c, a, b, e, h = n / 2;
    for (k = 0; k < h; k++)
        for (j = 0; j < h; j++)
            for (i = 0; i < h; i++)
                for (c = 0; c < 4; c++) {
                    int s = 0;
                    for (e = 0; e < 2; e++)
                        for (b = 0; b < 2; b++)
                            for (a = 0; a < 2; a++)
                                s += src[4 * (((2 * k + e) * n + 2 * j + b) * n + 2 * i + a) + c];
                    dst[4 * ((k * h + j) * h + i) + c] = (GLubyte)((s + 4) / 8);
                }
}

static void filters(GLenum target, GLint min, GLint mag)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mag);
}

static void perspective_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A floor from z = -1 to z = -far, s across it, t and r along it. */
static void receding_plane(double reps, double far)
{
    glBegin(GL_QUADS);
    glTexCoord3d(0.0, 0.0, 0.0); glVertex3d(-2.0, -1.0, -1.0);
    glTexCoord3d(reps * 0.25, 0.0, 0.0); glVertex3d(2.0, -1.0, -1.0);
    glTexCoord3d(reps * 0.25, reps, reps); glVertex3d(2.0, -1.0, -far);
    glTexCoord3d(0.0, reps, reps); glVertex3d(-2.0, -1.0, -far);
    glEnd();
}

/* Four quads in a 2x2 grid, quad q at constant r = rs[q]. */
static void slices(const float *rs)
{
    int q;
    harness_unit_ortho();
    for (q = 0; q < 4; q++) {
        float x0 = (q % 2) ? 0.02f : -0.98f, y0 = (q / 2) ? 0.02f : -0.98f;
        glBegin(GL_QUADS);
        glTexCoord3f(0.0f, 0.0f, rs[q]); glVertex2f(x0, y0);
        glTexCoord3f(1.0f, 0.0f, rs[q]); glVertex2f(x0 + 0.96f, y0);
        glTexCoord3f(1.0f, 1.0f, rs[q]); glVertex2f(x0 + 0.96f, y0 + 0.96f);
        glTexCoord3f(0.0f, 1.0f, rs[q]); glVertex2f(x0, y0 + 0.96f);
        glEnd();
    }
}

static void write(Harness *h, const char *what)
{
    harness_check(what);
    harness_write_framebuffer(h, IMAGE_COMPARED);
}

/* A unit sphere of 20 stacks and 28 slices. */
static void sphere(void)
{
    const int stacks = 20, slices_n = 28;
    int i, j;
    for (i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks, t1 = PI * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices_n; j++) {
            double p = 2.0 * PI * j / slices_n;
            glVertex3d(sin(t0) * cos(p), cos(t0), sin(t0) * sin(p));
            glVertex3d(sin(t1) * cos(p), cos(t1), sin(t1) * sin(p));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static GLubyte vol[VOL * VOL * VOL * 4], big[BIG * BIG * BIG * 4], half[BIG * BIG * BIG * 4 / 8];
    static GLubyte mem[3 * (VOL + 2) * VOL * VOL * 4];
    static const float rs[4] = {0.1f, 0.37f, 0.63f, 0.9f};
    GLubyte rainbow[16 * 4], ramp[64 * 4], next[64 * 4], cols[4 * 4 * 4 * 4], c1[4], c2[4], c3[4];
    GLuint tex[8];
    Harness h;
    int i, k, n, level, w;
    harness_begin(&h, argc, argv, SIZE, SIZE);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(8, tex);

    /* 0-1: the 1D rainbow. */
    for (i = 0; i < 16; i++)
        smooth_colour(rainbow + 4 * i, (i + 0.5) / 16.0, 0.3, 0.6);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, rainbow);
    filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glEnable(GL_TEXTURE_1D);
    glClear(GL_COLOR_BUFFER_BIT);
    perspective_view();
    glBegin(GL_QUADS);
    glTexCoord2f(-0.5f, 0.0f); glVertex3f(-1.5f, -1.0f, -2.5f);
    glTexCoord2f(1.5f, 0.0f); glVertex3f(1.5f, -1.0f, -4.5f);
    glTexCoord2f(1.5f, 9.0f); glVertex3f(1.5f, 1.0f, -4.5f);
    glTexCoord2f(-0.5f, -7.0f); glVertex3f(-1.5f, 1.0f, -2.5f);
    glEnd();
    write(&h, "1d nearest");
    filters(GL_TEXTURE_1D, GL_LINEAR, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_unit_ortho();
    glBegin(GL_TRIANGLE_FAN);
    glTexCoord1f(0.5f); glVertex2f(0.0f, 0.0f);
    for (i = 0; i <= 12; i++) {
        double a = 2.0 * PI * i / 12;
        glTexCoord1f((float)(-0.2 + 1.4 * i / 12.0));
        glVertex2d(0.95 * cos(a), 0.95 * sin(a));
    }
    glEnd();
    write(&h, "1d linear");

    /* 2: a mipmapped 1D ramp on a receding plane. */
    for (i = 0; i < 64; i++)
        smooth_colour(ramp + 4 * i, (i + 0.5) / 64.0, 0.5 + 0.4 * sin(i * 0.3), 0.2);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    for (w = 64, level = 0;; level++) {
        glTexImage1D(GL_TEXTURE_1D, level, GL_RGBA, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
        if (w == 1)
            break;
        for (i = 0; i < w / 2; i++)
            for (k = 0; k < 4; k++)
                next[4 * i + k] = (GLubyte)((ramp[8 * i + k] + ramp[8 * i + 4 + k] + 1) / 2);
        memcpy(ramp, next, (size_t)w * 2);
        w /= 2;
    }
    filters(GL_TEXTURE_1D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT);
    perspective_view();
    receding_plane(6.0, 30.0);
    write(&h, "1d mipmaps");
    glDisable(GL_TEXTURE_1D);

    /* 3-4: the smooth volume sliced. */
    volume(vol, VOL);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, VOL, VOL, VOL, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    filters(GL_TEXTURE_3D, GL_LINEAR, GL_LINEAR);
    glEnable(GL_TEXTURE_3D);
    glClear(GL_COLOR_BUFFER_BIT);
    slices(rs);
    write(&h, "3d linear slices");
    filters(GL_TEXTURE_3D, GL_NEAREST, GL_NEAREST);
    glClear(GL_COLOR_BUFFER_BIT);
    slices(rs);
    write(&h, "3d nearest slices");

    /* 5: wrap R on a 4x4x4 volume whose slices differ. */
    for (i = 0; i < 64; i++) {
        int kk = i / 16;
        cols[4 * i + 0] = (GLubyte)(40 + 60 * kk);
        cols[4 * i + 1] = (GLubyte)(200 - 50 * kk);
        cols[4 * i + 2] = (GLubyte)(((i % 4) + (i / 4 % 4)) % 2 ? 220 : 60);
        cols[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_3D, tex[3]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, cols);
    filters(GL_TEXTURE_3D, GL_NEAREST, GL_NEAREST);
    {
        static const GLint wraps[4] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                       GL_MIRRORED_REPEAT};
        static const GLfloat border[4] = {1.0f, 1.0f, 0.0f, 1.0f};
        glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
        glClear(GL_COLOR_BUFFER_BIT);
        harness_unit_ortho();
        for (k = 0; k < 4; k++) {
            float y0 = -0.98f + 0.49f * k;
            glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, wraps[k]);
            glBegin(GL_QUADS);
            glTexCoord3f(0.1f, 0.1f, -0.6f); glVertex2f(-0.98f, y0);
            glTexCoord3f(0.9f, 0.1f, 1.6f); glVertex2f(0.98f, y0);
            glTexCoord3f(0.9f, 0.9f, 1.6f); glVertex2f(0.98f, y0 + 0.45f);
            glTexCoord3f(0.1f, 0.9f, -0.6f); glVertex2f(-0.98f, y0 + 0.45f);
            glEnd();
            glFlush();
        }
    }
    write(&h, "wrap r");

    /* 6: a mipmapped 32^3 volume on a receding plane. */
    volume(big, BIG);
    glBindTexture(GL_TEXTURE_3D, tex[4]);
    for (n = BIG, level = 0;; level++) {
        glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
        if (n == 1)
            break;
        halve_volume(big, half, n);
        memcpy(big, half, (size_t)(n / 2) * (n / 2) * (n / 2) * 4);
        n /= 2;
    }
    filters(GL_TEXTURE_3D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT);
    perspective_view();
    receding_plane(3.0, 10.0);
    write(&h, "3d mipmaps");

    /* 7: target precedence, four quadrants. */
    c1[0] = 220; c1[1] = 40; c1[2] = 40; c1[3] = 255;
    c2[0] = 40; c2[1] = 200; c2[2] = 40; c2[3] = 255;
    c3[0] = 40; c3[1] = 60; c3[2] = 220; c3[3] = 255;
    glBindTexture(GL_TEXTURE_1D, tex[5]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, c1);
    filters(GL_TEXTURE_1D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[6]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, c2);
    filters(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    filters(GL_TEXTURE_3D, GL_NEAREST, GL_NEAREST);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[7]);
    for (k = 0; k < 6; k++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL_RGBA, 1, 1, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, c3);
    filters(GL_TEXTURE_CUBE_MAP, GL_NEAREST, GL_NEAREST);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_unit_ortho();
    for (k = 0; k < 4; k++) {
        float x0 = (k % 2) ? 0.02f : -0.98f, y0 = (k / 2) ? 0.02f : -0.98f;
        glDisable(GL_TEXTURE_1D);
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_3D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        if (k == 0) {
            glEnable(GL_TEXTURE_1D);
            glEnable(GL_TEXTURE_2D);
        } else if (k == 1) {
            glEnable(GL_TEXTURE_2D);
            glEnable(GL_TEXTURE_3D);
        } else if (k == 2) {
            glEnable(GL_TEXTURE_1D);
            glEnable(GL_TEXTURE_2D);
            glEnable(GL_TEXTURE_3D);
            glEnable(GL_TEXTURE_CUBE_MAP);
        } else {
            glEnable(GL_TEXTURE_1D);
        }
        glBegin(GL_QUADS);
        glTexCoord3f(0.2f, 0.3f, 0.8f); glVertex2f(x0, y0);
        glTexCoord3f(0.8f, 0.3f, 0.8f); glVertex2f(x0 + 0.96f, y0);
        glTexCoord3f(0.8f, 0.7f, 0.2f); glVertex2f(x0 + 0.96f, y0 + 0.96f);
        glTexCoord3f(0.2f, 0.7f, 0.2f); glVertex2f(x0, y0 + 0.96f);
        glEnd();
    }
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_CUBE_MAP);
    write(&h, "precedence");

    /* 8: a solid-textured sphere, object-linear s, t, r. */
    glEnable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    filters(GL_TEXTURE_3D, GL_LINEAR, GL_LINEAR);
    {
        static const GLfloat sp[4] = {0.5f, 0.0f, 0.0f, 0.5f};
        static const GLfloat tp[4] = {0.0f, 0.5f, 0.0f, 0.5f};
        static const GLfloat rp[4] = {0.0f, 0.0f, 0.5f, 0.5f};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, sp);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, tp);
        glTexGenfv(GL_R, GL_OBJECT_PLANE, rp);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_GEN_R);
    }
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    perspective_view();
    glTranslated(0.0, 0.0, -3.2);
    glRotated(35.0, 0.4, 1.0, 0.1);
    sphere();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_DEPTH_TEST);
    write(&h, "solid sphere");

    /* 9: the volume through SKIP_IMAGES and IMAGE_HEIGHT: memory holds
     * one skipped image, then VOL images of VOL + 2 rows. */
    memset(mem, 7, sizeof mem);
    for (k = 0; k < VOL; k++)
        for (i = 0; i < VOL; i++)
            memcpy(mem + 4 * (((size_t)(k + 1) * (VOL + 2) + i) * VOL),
                   vol + 4 * (((size_t)k * VOL + i) * VOL), VOL * 4);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, VOL + 2);
    glBindTexture(GL_TEXTURE_3D, tex[3]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, VOL, VOL, VOL, 0, GL_RGBA, GL_UNSIGNED_BYTE, mem);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    filters(GL_TEXTURE_3D, GL_LINEAR, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT);
    slices(rs);
    write(&h, "skip images");

    glDeleteTextures(8, tex);
    return harness_end(&h);
}
