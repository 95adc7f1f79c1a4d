/*
 * The accumulation buffer (GL 1.5 sections 4.2.3, 4.2.4):
 *  0. GL_LOAD, GL_ACCUM, GL_MULT, GL_ADD and GL_RETURN on flat colours, one cell each step,
 *     with results below 0 and above 1 returned clamped;
 *  1. motion blur: eight frames of a moving smooth-shaded triangle averaged with
 *     GL_ACCUM 1/8, returned;
 *  2. GL_RETURN through the colour mask (green off) and in a scissor box, and a scissored
 *     glClear of the accumulation buffer with glClearAccum's negative and >1 values;
 *  3. the state: GL_ACCUM_RED_BITS..ALPHA_BITS and GL_ACCUM_CLEAR_VALUE (x 1000).
 * Values are chosen away from the rounding halves of the 8-bit results, so that 16-bit
 * accumulation rounding (parvo) and truncation (Mesa) give the same bytes.
 */
#include "harness.h"

#define CELL 32

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void pixel_ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    Harness h;
    int i;
    GLint state[8];
    GLfloat clear[4];
    harness_begin_bits(&h, argc, argv, 6 * CELL, 2 * CELL, 24, 0, 16);
    pixel_ortho(h.width, h.height);

    /* 0: the operations, a scissor box per cell. Row 0 starts from colour (0.2, 0.4, 0.6, 0.8),
     * row 1 from (1, 0.5, 0.1, 0.62). */
    glClearAccum(0, 0, 0, 0);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (i = 0; i < 12; i++) {
        int col = i % 6, row = i / 6;
        glScissor(col * CELL, row * CELL, CELL, CELL);
        if (row == 0)
            glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
        else
            glColor4f(1.0f, 0.5f, 0.1f, 0.62f);
        rect(0, 0, (float)h.width, (float)h.height);
        switch (col) {
        case 0: /* load, return */
            glAccum(GL_LOAD, 0.45f);
            glAccum(GL_RETURN, 1.0f);
            break;
        case 1: /* load + accum = 0.9 C */
            glAccum(GL_LOAD, 0.5f);
            glAccum(GL_ACCUM, 0.4f);
            glAccum(GL_RETURN, 1.0f);
            break;
        case 2: /* mult by -1 then return: clamped to 0; return x2 of the mult by 0.5 */
            glAccum(GL_LOAD, 1.0f);
            glAccum(GL_MULT, 0.7f);
            glAccum(GL_RETURN, 1.2f);
            break;
        case 3: /* add a constant, negative results clamp to 0 on return */
            glAccum(GL_LOAD, 0.5f);
            glAccum(GL_ADD, -0.22f);
            glAccum(GL_RETURN, 1.0f);
            break;
        case 4: /* return scaled past 1: clamped */
            glAccum(GL_LOAD, 0.8f);
            glAccum(GL_RETURN, 3.0f);
            break;
        default: /* three sums, scaled back (the buffer's values stay in [-1, 1], outside
                  * which GL leaves them undefined) */
            glAccum(GL_LOAD, 0.3f);
            glAccum(GL_ACCUM, 0.3f);
            glAccum(GL_ACCUM, 0.3f);
            glAccum(GL_RETURN, 1.1f);
            break;
        }
    }
    glDisable(GL_SCISSOR_TEST);
    harness_check("operations");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 1: motion blur. */
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        float dx = 12.0f * i;
        glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0.2f, 0.2f);
        glVertex2f(10 + dx, 8);
        glColor3f(0.2f, 1, 0.2f);
        glVertex2f(70 + dx, 20);
        glColor3f(0.2f, 0.2f, 1);
        glVertex2f(30 + dx, 58);
        glEnd();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    harness_check("motion blur");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 2: the colour mask and scissor on GL_RETURN, a scissored accumulation clear. */
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearAccum(-0.5f, 0.2f, 2.0f, 0.6f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(CELL, 8, 3 * CELL, CELL);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(16, 4, 4 * CELL, CELL + 8);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    harness_check("masks");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 3: the state. */
    glGetIntegerv(GL_ACCUM_RED_BITS, &state[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &state[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &state[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &state[3]);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, clear);
    for (i = 0; i < 4; i++)
        state[4 + i] = (GLint)(clear[i] * 1000.0f + (clear[i] < 0 ? -0.5f : 0.5f));
    harness_check("state");
    harness_write_ints(&h, state, 8);
    return harness_end(&h);
}
