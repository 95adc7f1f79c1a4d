/*
 * Shared scaffolding for the Mesa-diff C programs (crates/parvo-gl/tests/c).
 *
 * Every program is a plain GL 1.x + OSMesa program: it renders into a
 * caller-owned RGBA / GL_UNSIGNED_BYTE buffer and writes one or more images
 * to the file named by argv[1]. The same source is linked once against Mesa
 * (-lOSMesa -lGLU) and once against parvo (-lparvo_gl); the Rust harness
 * (tests/mesa_diff.rs) compares the files.
 *
 * File format: a sequence of images, each
 *   "PVIM"  u32 width  u32 height  u32 channels  u32 stride  u32 flags
 * (all little-endian) followed by height rows of `stride` bytes, bottom row
 * first (as OSMesa and glReadPixels have it). Bytes of a row past
 * width*channels are padding and are compared exactly. flags bit 0 set means
 * "not compared" (the image is only written out for inspection).
 *
 * Exit status: 0 ok, 1 usage, 2 OSMesa/IO failure, 3 a GL error was raised.
 */
#ifndef PARVO_TESTS_HARNESS_H
#define PARVO_TESTS_HARNESS_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/** Image flag: compare this image with the other implementations. */
#define IMAGE_COMPARED 0u
/** Image flag: written for inspection only (e.g. an implementation-defined hint). */
#define IMAGE_NOT_COMPARED 1u

/** One rendering session: the context, its colour buffer and the output file. */
typedef struct {
    OSMesaContext ctx;
    GLubyte *pixels;
    int width;
    int height;
    FILE *out;
} Harness;

static inline void harness_die(int status, const char *what)
{
    fprintf(stderr, "%s\n", what);
    exit(status);
}

/** Exits with status 3 if the GL error flag is set; `where` names the step. */
static inline void harness_check(const char *where)
{
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x after %s\n", (unsigned)err, where);
        exit(3);
    }
}

static inline void harness_put_u32(FILE *f, unsigned v)
{
    unsigned char b[4];
    b[0] = (unsigned char)(v & 0xff);
    b[1] = (unsigned char)((v >> 8) & 0xff);
    b[2] = (unsigned char)((v >> 16) & 0xff);
    b[3] = (unsigned char)((v >> 24) & 0xff);
    if (fwrite(b, 1, 4, f) != 4)
        harness_die(2, "write failed");
}

/** Appends one image (see the file format above) to the output file. */
static inline void harness_write_image(Harness *h, unsigned width, unsigned height, unsigned channels,
                                unsigned stride, unsigned flags, const void *data)
{
    size_t size = (size_t)stride * height;
    if (fwrite("PVIM", 1, 4, h->out) != 4)
        harness_die(2, "write failed");
    harness_put_u32(h->out, width);
    harness_put_u32(h->out, height);
    harness_put_u32(h->out, channels);
    harness_put_u32(h->out, stride);
    harness_put_u32(h->out, flags);
    if (fwrite(data, 1, size, h->out) != size)
        harness_die(2, "write failed");
}

/** glFinish, then appends the whole RGBA colour buffer as one image. */
static inline void harness_write_framebuffer(Harness *h, unsigned flags)
{
    glFinish();
    harness_check("glFinish");
    harness_write_image(h, (unsigned)h->width, (unsigned)h->height, 4, (unsigned)h->width * 4,
                        flags, h->pixels);
}

/**
 * Creates an RGBA context with `depth`, `stencil` and `accum` bits asked of
 * OSMesaCreateContextExt, binds a zeroed width x height buffer, sets the
 * full viewport and opens argv[1] for writing.
 */
static inline void harness_begin_bits(Harness *h, int argc, char **argv, int width, int height,
                                      int depth, int stencil, int accum)
{
    if (argc != 2)
        harness_die(1, "usage: prog OUTPUT_FILE");
    h->width = width;
    h->height = height;
    h->out = fopen(argv[1], "wb");
    if (!h->out)
        harness_die(2, "cannot open output file");
    h->ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!h->ctx)
        harness_die(2, "OSMesaCreateContextExt failed");
    h->pixels = (GLubyte *)calloc((size_t)width * height, 4);
    if (!h->pixels)
        harness_die(2, "out of memory");
    if (!OSMesaMakeCurrent(h->ctx, h->pixels, GL_UNSIGNED_BYTE, width, height))
        harness_die(2, "OSMesaMakeCurrent failed");
    glViewport(0, 0, width, height);
    harness_check("context setup");
}

/**
 * Creates an RGBA context with a 24-bit depth buffer and no stencil/accum,
 * binds a zeroed width x height buffer, sets the full viewport and opens
 * argv[1] for writing.
 */
static inline void harness_begin(Harness *h, int argc, char **argv, int width, int height)
{
    harness_begin_bits(h, argc, argv, width, height, 24, 0, 0);
}

/**
 * Appends `count` glGet integers as one compared image (count x 1, four
 * channels: each value's four bytes, little-endian), so that state queries
 * are held against Mesa's answers exactly.
 */
static inline void harness_write_ints(Harness *h, const GLint *values, unsigned count)
{
    unsigned char *row = (unsigned char *)malloc(4 * (size_t)count);
    unsigned k;
    if (!row)
        harness_die(2, "out of memory");
    for (k = 0; k < count; k++) {
        unsigned v = (unsigned)values[k];
        row[4 * k] = (unsigned char)(v & 0xff);
        row[4 * k + 1] = (unsigned char)((v >> 8) & 0xff);
        row[4 * k + 2] = (unsigned char)((v >> 16) & 0xff);
        row[4 * k + 3] = (unsigned char)((v >> 24) & 0xff);
    }
    harness_write_image(h, count, 1, 4, 4 * count, IMAGE_COMPARED, row);
    free(row);
}

/** Checks the error flag one last time, closes the file, frees everything. */
static inline int harness_end(Harness *h)
{
    harness_check("end of program");
    if (fclose(h->out) != 0)
        harness_die(2, "close failed");
    OSMesaDestroyContext(h->ctx);
    free(h->pixels);
    return 0;
}

/** Sets the viewport to grid cell (col, row) of cw x ch pixels, row 0 at the bottom. */
static inline void harness_cell(int col, int row, int cw, int ch)
{
    glViewport(col * cw, row * ch, cw, ch);
}

/**
 * Clears colour and depth of one grid cell only (scissored clear), leaving
 * the scissor test disabled afterwards.
 */
static inline void harness_clear_cell(int col, int row, int cw, int ch)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(col * cw, row * ch, cw, ch);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

/** Sets PROJECTION to glOrtho(-1,1,-1,1,-1,1) and MODELVIEW to identity. */
static inline void harness_unit_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/**
 * Fills an RGBA8 size x size checkerboard of checks x checks squares. The
 * colour of a square depends on its column and row, so a flipped or rotated
 * mapping is visible, not only a shifted one.
 */
static inline void harness_checker(GLubyte *dst, int size, int checks)
{
    int x, y;
    int cell = size / checks;
    for (y = 0; y < size; y++) {
        for (x = 0; x < size; x++) {
            int cx = x / cell, cy = y / cell;
            GLubyte *p = dst + 4 * (y * size + x);
            if ((cx + cy) & 1) {
                p[0] = (GLubyte)(40 + 200 * cx / checks);
                p[1] = (GLubyte)(40 + 200 * cy / checks);
                p[2] = 230;
            } else {
                p[0] = 250;
                p[1] = 250;
                p[2] = (GLubyte)(30 + 150 * cx / checks);
            }
            p[3] = 255;
        }
    }
}

/** Sets wrap S/T and the min/mag filters of the bound 2D texture (no mipmaps). */
static inline void harness_tex_params(GLint wrap, GLint filter)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
}

#endif
