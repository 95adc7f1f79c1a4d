/*
 * Blending beyond glBlendFunc, and the logical operation. Every cell
 * draws a smooth background square (colour and alpha varying across the
 * cell) and then a smooth translucent triangle over it.
 * Image 0, bottom row: glBlendEquation FUNC_ADD, FUNC_SUBTRACT,
 * FUNC_REVERSE_SUBTRACT, MIN, MAX with (SRC_ALPHA, ONE); then the
 * glBlendColor factors CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR,
 * CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA (as source, with
 * ONE_MINUS_SRC_COLOR / ONE_MINUS_CONSTANT_COLOR / SRC_COLOR / CONSTANT_ALPHA
 * as destination); top row: glBlendFuncSeparate with different RGB and
 * alpha factors (four combinations), reverse subtract with the constant
 * colour, the EXT entry points, and GL_COLOR_LOGIC_OP overriding an
 * enabled blend.
 * Image 1: the 16 glLogicOp operations, 8 x 2 cells, over the same
 * backgrounds, with a colour mask on the last cell.
 * GL 1.5 sections 4.1.7 (blending, tables 4.1, 4.2), 4.1.10 (logical
 * operation, table 4.5), 4.2.2 (colour mask).
 */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"

enum { CELL = 32, COLS = 10 };

static void background(void)
{
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    /* Two triangles, not a quad: the colours are not affine over the
     * square, so a quad's decomposition (which GL leaves open) would show. */
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.9f, 0.2f, 0.1f, 0.1f); glVertex2f(-1.0f, -1.0f);
    glColor4f(0.9f, 0.8f, 0.1f, 0.9f); glVertex2f(1.0f, -1.0f);
    glColor4f(0.1f, 0.8f, 0.9f, 0.6f); glVertex2f(1.0f, 1.0f);
    glColor4f(0.1f, 0.2f, 0.9f, 0.3f); glVertex2f(-1.0f, 1.0f);
    glEnd();
}

static void triangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 1.0f, 0.8f); glVertex2f(-0.8f, -0.8f);
    glColor4f(0.2f, 0.9f, 0.3f, 0.3f); glVertex2f(0.8f, -0.6f);
    glColor4f(0.8f, 0.1f, 0.7f, 0.55f); glVertex2f(0.0f, 0.9f);
    glEnd();
}

static void reset_blend(void)
{
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

int main(int argc, char **argv)
{
    static const GLenum equations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                        GL_MIN, GL_MAX};
    static const GLenum constants[4][2] = {
        {GL_CONSTANT_COLOR, GL_ONE_MINUS_SRC_COLOR},
        {GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_CONSTANT_ALPHA, GL_SRC_COLOR},
        {GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA},
    };
    static const GLenum separate[4][4] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO},
        {GL_ONE, GL_ONE, GL_ZERO, GL_ONE},
        {GL_DST_COLOR, GL_ZERO, GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA},
        {GL_SRC_ALPHA_SATURATE, GL_ONE, GL_CONSTANT_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
    };
    int i;
    Harness h;
    harness_begin(&h, argc, argv, COLS * CELL, 2 * CELL);
    glClearColor(0.15f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_unit_ortho();
    glShadeModel(GL_SMOOTH);
    harness_check("setup");

    for (i = 0; i < 5; i++) {
        harness_cell(i, 0, CELL, CELL);
        background();
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        glBlendEquation(equations[i]);
        triangle();
        reset_blend();
        harness_check("equation cell");
    }
    for (i = 0; i < 4; i++) {
        harness_cell(5 + i, 0, CELL, CELL);
        background();
        glEnable(GL_BLEND);
        glBlendColor(0.3f, 0.6f, 0.9f, 0.4f);
        glBlendFunc(constants[i][0], constants[i][1]);
        triangle();
        reset_blend();
        harness_check("constant cell");
    }
    harness_cell(9, 0, CELL, CELL);
    background();
    glEnable(GL_BLEND);
    glBlendColor(0.5f, 0.25f, 0.75f, 0.5f);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    triangle();
    reset_blend();
    for (i = 0; i < 4; i++) {
        harness_cell(i, 1, CELL, CELL);
        background();
        glEnable(GL_BLEND);
        glBlendColor(0.2f, 0.4f, 0.6f, 0.7f);
        glBlendFuncSeparate(separate[i][0], separate[i][1], separate[i][2], separate[i][3]);
        triangle();
        reset_blend();
        harness_check("separate cell");
    }
    harness_cell(4, 1, CELL, CELL);
    background();
    glEnable(GL_BLEND);
    glBlendColorEXT(0.9f, 0.1f, 0.5f, 0.25f);
    glBlendFuncSeparateEXT(GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA, GL_ONE, GL_ONE);
    glBlendEquationEXT(GL_FUNC_SUBTRACT);
    triangle();
    reset_blend();
    harness_cell(5, 1, CELL, CELL);
    background();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    triangle();
    reset_blend();
    harness_check("top row");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    glViewport(0, 0, COLS * CELL, 2 * CELL);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 16; i++) {
        harness_cell(i % 8, i / 8, CELL, CELL);
        background();
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_CLEAR + (GLenum)i);
        if (i == 15)
            glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        triangle();
        reset_blend();
        harness_check("logic op cell");
    }
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
