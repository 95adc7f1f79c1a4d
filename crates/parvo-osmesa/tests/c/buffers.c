/*
 * Every OSMesa buffer format and type, and the depth buffer, as bytes.
 *
 * For each (OSMESA_FORMAT, type) pair this program creates a context,
 * binds a 48x32 buffer (filled with 0xA5 first, with a guard after it),
 * draws one small scene (a cleared background, a smooth-shaded triangle
 * with depth, a blended, modulated 4x4 texture) and writes the
 * OSMesaMakeCurrent result, GL_RED/GREEN/BLUE/ALPHA_BITS and the buffer's
 * raw bytes; then OSMesaGetDepthBuffer's size, bytes per value and
 * values. Two more cases lay the buffer out with OSMESA_ROW_LENGTH and
 * OSMESA_Y_UP 0. Pairs OSMesaMakeCurrent refuses are recorded as refused.
 *
 * Built against Mesa's libOSMesa; run under Mesa and, with parvo's
 * library first on LD_LIBRARY_PATH, under parvo. It prints GL_RENDERER.
 * crates/parvo-osmesa/tests/dropin.rs compares the bytes.
 *
 * Output: records, native byte order.
 *   "PVBF" format type made width height row_length y_up bits[4] guard_ok
 *          nbytes bytes
 *   "PVDP" ok width height bytes_per_value nbytes bytes
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 48
#define H 32
#define GUARD 64

static FILE *out;

static void put(const void *p, size_t n)
{
    if (fwrite(p, 1, n, out) != n) {
        fprintf(stderr, "write failed\n");
        exit(2);
    }
}

static void put_u32(unsigned v) { put(&v, 4); }

static void check(const char *where)
{
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x after %s\n", e, where);
        exit(3);
    }
}

static void scene(void)
{
    static const GLubyte texels[4 * 4 * 4] = {
        255, 255, 255, 255, 200, 40, 40, 128, 40, 200, 40, 255, 40, 40, 200, 64,
        0, 0, 0, 255, 128, 128, 128, 0, 255, 128, 0, 200, 0, 128, 255, 255,
        90, 10, 200, 255, 10, 200, 90, 32, 200, 90, 10, 255, 60, 60, 60, 160,
        250, 250, 0, 255, 0, 250, 250, 96, 250, 0, 250, 255, 128, 64, 32, 16,
    };
    GLuint tex;
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.3f, 0.5f, 0.7f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    /* A triangle with depth sloping from z_ndc -0.5 to 0.5 (its vertices
       off the pixel grid, so that no pixel centre lies on an edge, where
       fill conventions may differ). */
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex3f(2.2f, 2.1f, 0.5f);
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glVertex3f(44.3f, 6.2f, -0.5f);
    glColor4f(0.0f, 0.0f, 1.0f, 0.0f);
    glVertex3f(20.1f, 29.7f, 0.0f);
    glEnd();
    /* A quad at constant depth (z_eye -0.25: z_ndc 0.25, window z 0.625), textured
       and blended over the triangle where it is nearer. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.9f, 0.8f, 0.9f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(24, 8, -0.25f);
    glTexCoord2f(1, 0); glVertex3f(40, 8, -0.25f);
    glTexCoord2f(1, 1); glVertex3f(40, 24, -0.25f);
    glTexCoord2f(0, 1); glVertex3f(24, 24, -0.25f);
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
    glFinish();
    check("scene");
}

static size_t component_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_SHORT:
    case GL_UNSIGNED_SHORT_5_6_5:
        return 2;
    case GL_FLOAT:
        return 4;
    default:
        return 1;
    }
}

static size_t components(GLenum format, GLenum type)
{
    if (type == GL_UNSIGNED_SHORT_5_6_5)
        return 1;
    switch (format) {
    case OSMESA_RGB:
    case OSMESA_BGR:
        return 3;
    default:
        return 4;
    }
}

static void run_case(GLenum format, GLenum type, int row_length, int y_up, int depth_bits)
{
    size_t bpp = components(format, type) * component_size(type);
    size_t stride = bpp * (size_t)(row_length ? row_length : W);
    size_t size = stride * H;
    unsigned char *buf = malloc(size + GUARD);
    OSMesaContext ctx = OSMesaCreateContextExt(format, depth_bits, 0, 0, NULL);
    GLint bits[4] = {-1, -1, -1, -1};
    GLboolean made;
    unsigned guard_ok = 1;
    size_t i;
    if (!buf || !ctx) {
        fprintf(stderr, "setup failed for 0x%x/0x%x\n", format, type);
        exit(2);
    }
    memset(buf, 0xA5, size + GUARD);
    made = OSMesaMakeCurrent(ctx, buf, type, W, H);
    if (made) {
        OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        if (type == GL_FLOAT)
            OSMesaColorClamp(GL_TRUE);
        glGetIntegerv(GL_RED_BITS, &bits[0]);
        glGetIntegerv(GL_GREEN_BITS, &bits[1]);
        glGetIntegerv(GL_BLUE_BITS, &bits[2]);
        glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
        scene();
        for (i = size; i < size + GUARD; i++)
            guard_ok &= buf[i] == 0xA5;
    }
    put("PVBF", 4);
    put_u32(format);
    put_u32(type);
    put_u32(made);
    put_u32(W);
    put_u32(H);
    put_u32((unsigned)row_length);
    put_u32((unsigned)y_up);
    put(bits, sizeof bits);
    put_u32(guard_ok);
    put_u32(made ? (unsigned)size : 0);
    if (made)
        put(buf, size);
    if (made) {
        GLint w = -1, h = -1, bpv = -1;
        void *depth = NULL;
        GLboolean ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth);
        size_t n = ok ? (size_t)w * h * bpv : 0;
        put("PVDP", 4);
        put_u32(ok);
        put_u32((unsigned)w);
        put_u32((unsigned)h);
        put_u32((unsigned)bpv);
        put_u32((unsigned)n);
        if (n)
            put(depth, n);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(int argc, char **argv)
{
    static const GLenum formats[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB,
                                     OSMESA_BGR, OSMESA_RGB_565, OSMESA_COLOR_INDEX};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT,
                                   GL_UNSIGNED_SHORT_5_6_5, GL_BYTE};
    size_t f, t;
    if (argc != 2) {
        fprintf(stderr, "usage: buffers OUTPUT\n");
        return 1;
    }
    out = fopen(argv[1], "wb");
    if (!out)
        return 2;
    for (f = 0; f < sizeof formats / sizeof *formats; f++)
        for (t = 0; t < sizeof types / sizeof *types; t++)
            run_case(formats[f], types[t], 0, 1, 24);
    /* The row length and the row order, for bytes and floats, and a
       16-bit depth buffer. */
    run_case(OSMESA_RGBA, GL_UNSIGNED_BYTE, 56, 0, 16);
    run_case(OSMESA_RGB, GL_FLOAT, 50, 0, 24);
    {
        OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
        static unsigned char px[4];
        OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 1, 1);
        printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }
    return fclose(out) == 0 ? 0 : 2;
}
