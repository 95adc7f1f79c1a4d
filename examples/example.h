/* What every example shares: the command line (OUTPUT.ppm [WIDTH [HEIGHT]]
 * and the example's own flags), an OSMesa context over a buffer of that
 * size, and the end of a run (the GL error check, the PPM, the clean-up).
 * Plain C99 + GL 1.3 + OSMesa; everything static inline, one program per
 * file. */
#ifndef PARVO_EXAMPLE_H
#define PARVO_EXAMPLE_H

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An example's run: where it writes, the buffer it renders into. */
typedef struct {
    const char *out;
    int width, height;
    OSMesaContext ctx;
    GLubyte *pixels;
} Example;

/* Parses OUTPUT.ppm [WIDTH [HEIGHT]] (`width` x `height` by default; one
 * size makes a square) with an optional `flag` anywhere (NULL for none;
 * *flag_set tells whether it was given), then makes an RGBA context with a
 * 24-bit depth buffer and `stencil` stencil bits current on a fresh
 * buffer. Exits with 1 on a bad command line and 2 when the context cannot
 * be made. */
static inline void example_begin_stencil(Example *ex, int argc, char **argv, const char *flag,
                                         int *flag_set, int width, int height, int stencil)
{
    int sizes = 0, i;
    ex->out = NULL;
    ex->width = width;
    ex->height = height;
    if (flag_set)
        *flag_set = 0;
    for (i = 1; i < argc; i++) {
        if (flag && strcmp(argv[i], flag) == 0)
            *flag_set = 1;
        else if (!ex->out)
            ex->out = argv[i];
        else if (sizes == 0)
            ex->width = ex->height = atoi(argv[i]), sizes++;
        else if (sizes == 1)
            ex->height = atoi(argv[i]), sizes++;
        else
            ex->out = NULL, i = argc;
    }
    if (!ex->out || ex->width < 2 || ex->height < 2) {
        fprintf(stderr, "usage: %s OUTPUT.ppm [WIDTH [HEIGHT]]%s%s\n", argv[0],
                flag ? " " : "", flag ? flag : "");
        exit(1);
    }
    ex->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, stencil, 0, NULL);
    ex->pixels = (GLubyte *)calloc((size_t)ex->width * ex->height, 4);
    if (!ex->ctx || !ex->pixels ||
        !OSMesaMakeCurrent(ex->ctx, ex->pixels, GL_UNSIGNED_BYTE, ex->width, ex->height)) {
        fprintf(stderr, "OSMesa context setup failed\n");
        exit(2);
    }
}

/* example_begin_stencil without a stencil buffer. */
static inline void example_begin_sized(Example *ex, int argc, char **argv, const char *flag,
                                       int *flag_set, int width, int height)
{
    example_begin_stencil(ex, argc, argv, flag, flag_set, width, height, 0);
}

/* example_begin_sized with 512x512 by default. */
static inline void example_begin(Example *ex, int argc, char **argv, const char *flag, int *flag_set)
{
    example_begin_sized(ex, argc, argv, flag, flag_set, 512, 512);
}

/* Finishes the rendering, refuses any pending GL error (exit 3), writes the
 * buffer as a binary PPM, top row first (OSMesa's first row is the bottom
 * one; exit 2 if the file cannot be written), and frees the context. */
static inline void example_end(Example *ex)
{
    GLenum err;
    FILE *f;
    int x, y;
    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x\n", (unsigned)err);
        exit(3);
    }
    f = fopen(ex->out, "wb");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", ex->out);
        exit(2);
    }
    fprintf(f, "P6\n%d %d\n255\n", ex->width, ex->height);
    for (y = ex->height - 1; y >= 0; y--)
        for (x = 0; x < ex->width; x++)
            fwrite(ex->pixels + 4 * ((size_t)y * ex->width + x), 1, 3, f);
    if (fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", ex->out);
        exit(2);
    }
    OSMesaDestroyContext(ex->ctx);
    free(ex->pixels);
}

/* Sets the viewport and the scissor box to cell (col, row) of a grid of
 * cols x rows equal cells over the buffer (row 0 at the top), leaving a
 * gap-pixel margin, and enables the scissor test. */
static inline void example_cell(const Example *ex, int cols, int rows, int col, int row, int gap)
{
    int cw = ex->width / cols, ch = ex->height / rows;
    int x = col * cw + gap, y = ex->height - (row + 1) * ch + gap;
    glViewport(x, y, cw - 2 * gap, ch - 2 * gap);
    glScissor(x, y, cw - 2 * gap, ch - 2 * gap);
    glEnable(GL_SCISSOR_TEST);
}

/* A 4x4 matrix in GL's order (column-major, m[col * 4 + row]), for the
 * examples that build their own transforms. */
typedef struct {
    float m[16];
} Mat4;

static inline Mat4 mat_identity(void)
{
    Mat4 r;
    memset(&r, 0, sizeof r);
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0f;
    return r;
}

static inline Mat4 mat_mul(Mat4 a, Mat4 b)
{
    Mat4 r;
    int i, j, k;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            float s = 0.0f;
            for (k = 0; k < 4; k++)
                s += a.m[k * 4 + i] * b.m[j * 4 + k];
            r.m[j * 4 + i] = s;
        }
    return r;
}

static inline Mat4 mat_translate(float x, float y, float z)
{
    Mat4 r = mat_identity();
    r.m[12] = x;
    r.m[13] = y;
    r.m[14] = z;
    return r;
}

#endif
