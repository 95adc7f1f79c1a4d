/*
 * glReadPixels in every format and type, glGetTexImage and the proxy
 * texture. Image 1: the 32x16 picture (a smooth quad, a depth ramp).
 * Images 2-9: glReadPixels(2, 3, 9, 5) as GL_RED, GREEN, BLUE, ALPHA,
 * LUMINANCE (R + G + B clamped), LUMINANCE_ALPHA, BGR and BGRA with
 * unsigned bytes, pack alignment 1 and 8, skip pixels and rows and a row
 * length (padding and skipped bytes pre-filled and compared exactly).
 * Images 10-15: GL_RGBA as GL_BYTE, the high bytes of GL_UNSIGNED_SHORT,
 * GL_SHORT, GL_UNSIGNED_INT and GL_INT, and GL_FLOAT times 255; image 16:
 * GL_UNSIGNED_SHORT with GL_PACK_SWAP_BYTES (the low bytes then lead);
 * image 17: red scale and alpha bias on the read; images 18-19:
 * GL_DEPTH_COMPONENT as the high byte of GL_UNSIGNED_SHORT and as float
 * times 255. Images 20-22: glGetTexImage of an RGBA texture, and of a
 * LUMINANCE texture as GL_RGBA and GL_LUMINANCE. Image 23: the proxy
 * texture's GL_TEXTURE_WIDTH/HEIGHT/INTERNAL_FORMAT/RED_SIZE answers for a
 * texture that fits and one that does not (low bytes). GL 1.5 §4.3.2,
 * tables 4.5-4.7, §6.1.4, table 6.1, §3.8.1.
 */
#include "harness.h"

enum { W = 32, H = 16, RX = 2, RY = 3, RW = 9, RH = 5 };

static GLubyte buf[4096];

static void put(Harness *h, unsigned w, unsigned hh, unsigned ch, unsigned stride, const GLubyte *d)
{
    harness_write_image(h, w, hh, ch, stride, IMAGE_COMPARED, d);
}

static void read_ub(Harness *h, GLenum format, unsigned ch, int align)
{
    unsigned stride = (RW * ch + align - 1) / align * align;
    memset(buf, 0xCD, sizeof buf);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glReadPixels(RX, RY, RW, RH, format, GL_UNSIGNED_BYTE, buf);
    harness_check("glReadPixels");
    put(h, RW, RH, ch, stride, buf);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

/* Reads RGBA as `ty` (component size `size`) and keeps byte `which` of each
   component (0 = the most significant, native order assumed little-endian
   for the others). */
static void read_wide(Harness *h, GLenum format, unsigned ch, GLenum ty, unsigned size, int msb)
{
    static GLubyte wide[RW * RH * 4 * 4];
    GLubyte out[RW * RH * 4];
    unsigned i, n = RW * RH * ch;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(RX, RY, RW, RH, format, ty, wide);
    harness_check("glReadPixels wide");
    for (i = 0; i < n; i++) {
        unsigned k = msb ? size - 1 : 0;
        out[i] = wide[i * size + k];
    }
    put(h, RW, RH, ch, RW * ch, out);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

static void read_float(Harness *h, GLenum format, unsigned ch)
{
    static GLfloat f[RW * RH * 4];
    GLubyte out[RW * RH * 4];
    unsigned i, n = RW * RH * ch;
    glReadPixels(RX, RY, RW, RH, format, GL_FLOAT, f);
    harness_check("glReadPixels float");
    for (i = 0; i < n; i++)
        out[i] = (GLubyte)(f[i] * 255.0f + 0.5f);
    put(h, RW, RH, ch, RW * ch, out);
}

int main(int argc, char **argv)
{
    Harness h;
    harness_begin(&h, argc, argv, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_unit_ortho();
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f); glVertex3f(-1.0f, -1.0f, -0.8f);
    glColor4f(0.2f, 0.9f, 0.1f, 0.6f); glVertex3f(0.8f, -1.0f, 0.0f);
    glColor4f(0.0f, 1.0f, 0.9f, 0.0f); glVertex3f(0.8f, 0.8f, 0.8f);
    glColor4f(0.8f, 0.1f, 0.8f, 0.4f); glVertex3f(-1.0f, 0.8f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    harness_check("drawing");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    read_ub(&h, GL_RED, 1, 1);
    read_ub(&h, GL_GREEN, 1, 8);
    read_ub(&h, GL_BLUE, 1, 1);
    read_ub(&h, GL_ALPHA, 1, 2);
    read_ub(&h, GL_LUMINANCE, 1, 1);
    read_ub(&h, GL_LUMINANCE_ALPHA, 2, 8);
    {
        /* BGR with skips and a row length of 12 pixels. */
        memset(buf, 0xCD, sizeof buf);
        glPixelStorei(GL_PACK_ROW_LENGTH, 12);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
        glPixelStorei(GL_PACK_SKIP_ROWS, 1);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(RX, RY, RW, RH, GL_BGR, GL_UNSIGNED_BYTE, buf);
        put(&h, 12, RH + 1, 3, 36, buf);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    read_ub(&h, GL_BGRA, 4, 4);

    {
        /* GL_BYTE: ((2^8 - 1) c - 1) / 2. */
        memset(buf, 0, sizeof buf);
        glReadPixels(RX, RY, RW, RH, GL_RGBA, GL_BYTE, buf);
        put(&h, RW, RH, 4, RW * 4, buf);
    }
    read_wide(&h, GL_RGBA, 4, GL_UNSIGNED_SHORT, 2, 1);
    read_wide(&h, GL_RGBA, 4, GL_SHORT, 2, 1);
    read_wide(&h, GL_RGBA, 4, GL_UNSIGNED_INT, 4, 1);
    read_wide(&h, GL_RGBA, 4, GL_INT, 4, 1);
    read_float(&h, GL_RGBA, 4);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    read_wide(&h, GL_RGBA, 4, GL_UNSIGNED_SHORT, 2, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.25f);
    read_ub(&h, GL_RGBA, 4, 4);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    read_wide(&h, GL_DEPTH_COMPONENT, 1, GL_UNSIGNED_SHORT, 2, 1);
    read_float(&h, GL_DEPTH_COMPONENT, 1);

    {
        GLubyte tex[4 * 3 * 4], lum[5 * 2];
        GLuint names[2];
        int i;
        for (i = 0; i < 48; i++)
            tex[i] = (GLubyte)(i * 5);
        for (i = 0; i < 10; i++)
            lum[i] = (GLubyte)(20 + i * 23);
        glGenTextures(2, names);
        glBindTexture(GL_TEXTURE_2D, names[0]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        memset(buf, 0xCD, sizeof buf);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        put(&h, 4, 3, 4, 16, buf);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glBindTexture(GL_TEXTURE_2D, names[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 5, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        memset(buf, 0xCD, sizeof buf);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
        put(&h, 5, 2, 4, 20, buf);
        memset(buf, 0xCD, sizeof buf);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, buf);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        put(&h, 5, 2, 1, 5, buf);
        harness_check("glGetTexImage");
    }
    {
        GLint v[8];
        GLubyte out[8];
        int i;
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v[1]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[2]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[3]);
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[4]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v[5]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[6]);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[7]);
        harness_check("proxy");
        for (i = 0; i < 8; i++)
            out[i] = (GLubyte)(v[i] & 0xff);
        put(&h, 8, 1, 1, 8, out);
    }
    return harness_end(&h);
}
