/*
 * The stencil buffer (GL 1.5 sections 4.1.4, 4.1.5, 4.2.2, 4.2.3; EXT_stencil_wrap):
 *  0. every stencil function against stored values 0..3 with reference 1, with the value
 *     mask 0xFF and 0x01;
 *  1. every stencil operation (rows: fail, zfail, zpass) on stored 0 and 255, reference 0x5A;
 *  2. the write mask (0x0F, 0xF0) on the operations, and a scissored, masked glClear;
 *  3. overdraw counting with GL_INCR under the depth test (three overlapping triangles);
 *  4. the stencil state glGet reports (GL_STENCIL_BITS, func, ref clamped, masks, ops, clear);
 *  5. glReadPixels(GL_STENCIL_INDEX) of image 3's stencil as GL_UNSIGNED_BYTE (one channel);
 *  6. the same of a 5x3 rectangle as GL_FLOAT, GL_UNSIGNED_SHORT and GL_INT (as integers);
 *  7. glDrawPixels(GL_STENCIL_INDEX) of bytes, shorts and floats, zoomed by 2 and 3, through
 *     the write mask and a scissor box, and glCopyPixels(GL_STENCIL) of a part of it.
 * Each image but 4 shows the stencil values themselves: the red channel is the stored value
 * (bit b drawn with GL_EQUAL on mask 1<<b and added with GL_ONE, GL_ONE).
 */
#include "harness.h"

#define CELL 16

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                              GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

/* Window-pixel orthographic projection over w x h. */
static void pixel_ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Writes `value` into the stencil of a rectangle (colour and depth untouched). */
static void put_stencil(float x0, float y0, float x1, float y1, int value)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, value, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    rect(x0, y0, x1, y1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* Replaces the colour buffer by the stencil values (red = value). */
static void show_stencil(Harness *h)
{
    int b;
    pixel_ortho(h->width, h->height);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (b = 0; b < 8; b++) {
        glStencilFunc(GL_EQUAL, 1 << b, 1u << b);
        glColor4f((float)(1 << b) / 255.0f, 0.0f, 0.0f, 0.0f);
        rect(0, 0, (float)h->width, (float)h->height);
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    harness_write_framebuffer(h, IMAGE_COMPARED);
}

int main(int argc, char **argv)
{
    Harness h;
    int i, k, v;
    GLint state[12];
    harness_begin_bits(&h, argc, argv, 8 * CELL * 2, 3 * CELL * 2, 24, 8, 0);

    /* 0: functions. Cell (f, m): four bands of stored 0..3; a green quad drawn with
     * func f, ref 1, mask 0xFF (row 0) or 0x01 (row 1). */
    pixel_ortho(h.width, h.height);
    glClearStencil(0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    for (k = 0; k < 2; k++) {
        for (i = 0; i < 8; i++) {
            float x = (float)(i * 2 * CELL), y = (float)(k * 2 * CELL);
            for (v = 0; v < 4; v++)
                put_stencil(x + v * CELL / 2, y, x + (v + 1) * CELL / 2, y + 2 * CELL, v);
            glStencilFunc(funcs[i], 1, k ? 0x01 : 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
            glColor3f(0.0f, 1.0f, 0.0f);
            rect(x, y, x + 2 * CELL, y + 2 * CELL);
        }
    }
    glDisable(GL_STENCIL_TEST);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 1: operations. Column i: op i; rows: as the fail, zfail and zpass operation. Left
     * half stored 0, right half 255. */
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_ALWAYS);
    for (k = 0; k < 3; k++) {
        for (i = 0; i < 8; i++) {
            float x = (float)(i * 2 * CELL), y = (float)(k * 2 * CELL);
            put_stencil(x, y, x + CELL, y + 2 * CELL, 0);
            put_stencil(x + CELL, y, x + 2 * CELL, y + 2 * CELL, 255);
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(k == 1 ? GL_NEVER : GL_ALWAYS);
            glStencilFunc(k == 0 ? GL_NEVER : GL_ALWAYS, 0x5A, 0xFF);
            if (k == 0)
                glStencilOp(ops[i], GL_KEEP, GL_KEEP);
            else if (k == 1)
                glStencilOp(GL_KEEP, ops[i], GL_KEEP);
            else
                glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            rect(x, y, x + 2 * CELL, y + 2 * CELL);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glDisable(GL_DEPTH_TEST);
        }
    }
    harness_check("operations");
    show_stencil(&h);

    /* 2: write masks. Row 0: mask 0x0F, row 1: mask 0xF0, each op on stored 0x3C and 0xC3;
     * row 2: glClear to 0xA5 through mask 0x3C in a scissor box over stored 0x0F / 0xF0. */
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    for (k = 0; k < 2; k++) {
        for (i = 0; i < 8; i++) {
            float x = (float)(i * 2 * CELL), y = (float)(k * 2 * CELL);
            put_stencil(x, y, x + CELL, y + 2 * CELL, 0x3C);
            put_stencil(x + CELL, y, x + 2 * CELL, y + 2 * CELL, 0xC3);
            glStencilFunc(GL_ALWAYS, 0x5A, 0xFF);
            glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
            glStencilMask(k ? 0xF0 : 0x0F);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            rect(x, y, x + 2 * CELL, y + 2 * CELL);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glStencilMask(0xFF);
        }
    }
    put_stencil(0, 4 * CELL, (float)h.width / 2, 6 * CELL, 0x0F);
    put_stencil((float)h.width / 2, 4 * CELL, (float)h.width, 6 * CELL, 0xF0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(CELL, 4 * CELL + 4, h.width - 2 * CELL, CELL);
    glStencilMask(0x3C);
    glClearStencil(0x1A5); /* the low 8 bits, 0xA5, are written */
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    harness_check("write masks");
    show_stencil(&h);

    /* 3: overdraw counting: three overlapping perspective triangles with GL_INCR on every
     * depth-passing fragment, GL_DECR_WRAP where depth fails. */
    glClearStencil(8);
    glClearDepth(1.0);
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, h.width, h.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.5, 1.5, -0.75, 0.75, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_DECR_WRAP, GL_INCR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (i = 0; i < 3; i++) {
        float z = -2.0f - (float)i;
        float dx = (float)(i - 1) * 0.9f;
        glBegin(GL_TRIANGLES);
        glVertex3f(-2.0f + dx, -1.2f, z + 1.0f);
        glVertex3f(2.0f + dx, -1.0f, z - 1.0f);
        glVertex3f(0.3f + dx, 1.5f, z);
        glEnd();
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    harness_check("overdraw");
    show_stencil(&h);

    /* 4: the state. */
    glStencilFunc(GL_GEQUAL, 300, 0x0F);
    glStencilOp(GL_INCR_WRAP, GL_INVERT, GL_DECR);
    glStencilMask(0x77);
    glClearStencil(5);
    glEnable(GL_STENCIL_TEST);
    glGetIntegerv(GL_STENCIL_BITS, &state[0]);
    glGetIntegerv(GL_STENCIL_FUNC, &state[1]);
    glGetIntegerv(GL_STENCIL_REF, &state[2]);
    glGetIntegerv(GL_STENCIL_VALUE_MASK, &state[3]);
    glGetIntegerv(GL_STENCIL_FAIL, &state[4]);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &state[5]);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &state[6]);
    glGetIntegerv(GL_STENCIL_WRITEMASK, &state[7]);
    glGetIntegerv(GL_STENCIL_CLEAR_VALUE, &state[8]);
    state[9] = glIsEnabled(GL_STENCIL_TEST);
    glStencilFunc(GL_LESS, -4, ~0u);
    glGetIntegerv(GL_STENCIL_REF, &state[10]);
    glGetIntegerv(GL_STENCIL_VALUE_MASK, &state[11]);
    harness_check("state");
    harness_write_ints(&h, state, 12);

    /* 5, 6: the stencil read back. */
    {
        GLubyte *s = (GLubyte *)malloc((size_t)h.width * h.height);
        GLfloat f[15];
        GLushort us[15];
        GLint si[15], all[45];
        if (!s)
            harness_die(2, "out of memory");
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, h.width, h.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        harness_write_image(&h, (unsigned)h.width, (unsigned)h.height, 1, (unsigned)h.width,
                            IMAGE_COMPARED, s);
        free(s);
        glReadPixels(120, 40, 5, 3, GL_STENCIL_INDEX, GL_FLOAT, f);
        glReadPixels(120, 40, 5, 3, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, us);
        glReadPixels(120, 40, 5, 3, GL_STENCIL_INDEX, GL_INT, si);
        for (i = 0; i < 15; i++) {
            all[i] = (GLint)f[i];
            all[15 + i] = us[i];
            all[30 + i] = si[i];
        }
        harness_check("read stencil");
        harness_write_ints(&h, all, 45);
    }

    /* 7: stencil indices drawn and copied. */
    {
        GLubyte b[16 * 8];
        GLushort us[8 * 8];
        GLfloat f[6 * 4];
        for (i = 0; i < 16 * 8; i++)
            b[i] = (GLubyte)(i * 7 + 3);
        for (i = 0; i < 8 * 8; i++)
            us[i] = (GLushort)(0x100 + i * 13); /* the low 8 bits are kept */
        for (i = 0; i < 6 * 4; i++)
            f[i] = (GLfloat)(i * 10);
        glClearStencil(0);
        glStencilMask(0xFF);
        glClear(GL_STENCIL_BUFFER_BIT);
        pixel_ortho(h.width, h.height);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glRasterPos2i(4, 4);
        glDrawPixels(16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, b);
        glRasterPos2i(40, 4);
        glPixelZoom(2.0f, 3.0f);
        glDrawPixels(8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, us);
        glPixelZoom(1.0f, 1.0f);
        glRasterPos2i(80, 4);
        glStencilMask(0xF0);
        glDrawPixels(6, 4, GL_STENCIL_INDEX, GL_FLOAT, f);
        glStencilMask(0xFF);
        glEnable(GL_SCISSOR_TEST);
        glScissor(120, 0, 20, 40);
        glRasterPos2i(110, 4);
        glDrawPixels(16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, b);
        glDisable(GL_SCISSOR_TEST);
        glRasterPos2i(150, 50);
        glPixelZoom(3.0f, 2.0f);
        glCopyPixels(40, 4, 16, 24, GL_STENCIL);
        glPixelZoom(1.0f, 1.0f);
        harness_check("draw stencil");
        show_stencil(&h);
    }
    return harness_end(&h);
}
