/*
 * GL_COMBINE (ARB_texture_env_combine, _crossbar, _dot3; core in GL 1.3/1.4):
 * one 32x32 cell per case, 8 columns, bottom row first (the list below in
 * order). Every cell draws one square as two triangles; texture 0 is an
 * RGBA gradient (R along s, G along t, B = 1 - s, A = t), texture 1 an RGBA
 * checker-like pattern, both 16x16, GL_LINEAR, magnified; the primary
 * colour is a per-vertex gradient with alpha. The framebuffer's alpha is
 * compared too, so the alpha functions show.
 *
 *  0 REPLACE(Tex)              1 MODULATE(Tex, Prim)      2 ADD(Tex, Prim)
 *  3 ADD_SIGNED(Tex, Prim)     4 INTERPOLATE(Tex, Prim, Tex alpha)
 *  5 SUBTRACT(Tex, Prim)       6 DOT3_RGB(Tex, Prim)      7 DOT3_RGBA(Tex, Prim)
 *  8 MODULATE(1 - Tex, Prim)   9 MODULATE(Tex, Prim alpha)
 * 10 ADD(Tex, 1 - Prim alpha) 11 MODULATE x RGB_SCALE 2  12 ADD_SIGNED x RGB_SCALE 4
 * 13 DOT3_RGB x RGB_SCALE 2   14 RGB REPLACE(Prim), ALPHA ADD(Tex, Prim) x ALPHA_SCALE 2
 * 15 ALPHA SUBTRACT(Prim, Tex) 16 ALPHA INTERPOLATE(Tex, Prim, Constant)
 * 17 INTERPOLATE(Tex, Constant, Prim alpha), GL_TEXTURE_ENV_COLOR
 * 18 unit 0 MODULATE, unit 1 INTERPOLATE(Tex, Previous, Tex alpha)
 * 19 crossbar: unit 0 REPLACE(GL_TEXTURE1) with unit 1 enabled ADD(Prev, Prim)
 * 20 unit 0 REPLACE(Prim), unit 1 SUBTRACT(Previous, GL_TEXTURE0) (crossbar back)
 * 21 a GL_LUMINANCE_ALPHA texture: MODULATE(Tex, Prim), alpha REPLACE(Tex)
 * 22 a GL_ALPHA texture: ADD(Tex colour = 0, Prim), alpha MODULATE
 * 23 a GL_INTENSITY texture through INTERPOLATE(Prim, Constant, Tex)
 *
 * GL 1.5 section 3.13.2 (tables 3.24 functions, 3.25 sources and operands,
 * 3.26 alpha), 3.8.15 (crossbar: a disabled unit's texture), table 3.21
 * (texture colour per base format).
 */
#include "harness.h"

enum { CELL = 32, COLS = 8, ROWS = 3, TEX = 16 };

static GLuint tex_rgba, tex_pattern, tex_la, tex_alpha, tex_intensity;

static GLuint upload(GLenum internal, GLenum format, const GLubyte *data)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, TEX, TEX, 0, format, GL_UNSIGNED_BYTE, data);
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_LINEAR);
    return t;
}

static void make_textures(void)
{
    static GLubyte rgba[TEX * TEX * 4], pattern[TEX * TEX * 4], la[TEX * TEX * 2], a[TEX * TEX],
        in[TEX * TEX];
    int x, y;
    for (y = 0; y < TEX; y++)
        for (x = 0; x < TEX; x++) {
            int i = y * TEX + x;
            rgba[4 * i + 0] = (GLubyte)(x * 17);
            rgba[4 * i + 1] = (GLubyte)(y * 17);
            rgba[4 * i + 2] = (GLubyte)(255 - x * 17);
            rgba[4 * i + 3] = (GLubyte)(y * 17);
            pattern[4 * i + 0] = (GLubyte)(((x / 4 + y / 4) & 1) ? 230 : 40);
            pattern[4 * i + 1] = (GLubyte)(120 + 8 * x);
            pattern[4 * i + 2] = (GLubyte)(((x / 2) & 1) ? 200 : 60);
            pattern[4 * i + 3] = (GLubyte)(255 - 12 * y);
            la[2 * i + 0] = (GLubyte)(x * 17);
            la[2 * i + 1] = (GLubyte)(255 - y * 17);
            a[i] = (GLubyte)((x + y) * 8);
            in[i] = (GLubyte)(y * 17);
        }
    tex_rgba = upload(GL_RGBA, GL_RGBA, rgba);
    tex_pattern = upload(GL_RGBA, GL_RGBA, pattern);
    tex_la = upload(GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, la);
    tex_alpha = upload(GL_ALPHA, GL_ALPHA, a);
    tex_intensity = upload(GL_INTENSITY, GL_LUMINANCE, in);
}

/* The square as two triangles, both units' coordinates over [0, 1]. */
static void draw_square(void)
{
    static const int order[6] = {0, 1, 2, 0, 2, 3};
    static const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const float colour[4][4] = {{0.9f, 0.2f, 0.5f, 1.0f},
                                       {0.3f, 0.8f, 0.1f, 0.6f},
                                       {0.1f, 0.4f, 0.9f, 0.2f},
                                       {0.7f, 0.7f, 0.7f, 0.8f}};
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        const float *c = corner[order[i]];
        glColor4fv(colour[order[i]]);
        glMultiTexCoord2f(GL_TEXTURE0, c[0], c[1]);
        glMultiTexCoord2f(GL_TEXTURE1, c[0], c[1]);
        glVertex2f(-1.0f + 2.0f * c[0], -1.0f + 2.0f * c[1]);
    }
    glEnd();
    harness_check("square");
}

/* Unit `unit` on with texture `t` in GL_COMBINE mode, reset to GL's initial
 * combine state (MODULATE(Tex, Prev), alpha the same; Arg2 = Constant; no
 * scale) so that each cell sets only what it tests. */
static void combine_unit(int unit, GLuint t)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
}

static void env(GLenum pname, GLint value)
{
    glTexEnvi(GL_TEXTURE_ENV, pname, value);
}

/* RGB function f of Arg0 = Tex and Arg1 = Prim (the commonest cell). */
static void rgb_tex_prim(GLint f)
{
    env(GL_COMBINE_RGB, f);
    env(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
}

static void units_off(void)
{
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.2f, 0.6f, 0.9f, 0.35f};
    Harness h;
    int cell;

    harness_begin(&h, argc, argv, CELL * COLS, CELL * ROWS);
    make_textures();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_unit_ortho();
    harness_check("setup");

    for (cell = 0; cell < COLS * ROWS; cell++) {
        harness_cell(cell % COLS, cell / COLS, CELL, CELL);
        units_off();
        combine_unit(0, tex_rgba);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
        switch (cell) {
        case 0:
            env(GL_COMBINE_RGB, GL_REPLACE);
            env(GL_COMBINE_ALPHA, GL_REPLACE);
            break;
        case 1:
            rgb_tex_prim(GL_MODULATE);
            break;
        case 2:
            rgb_tex_prim(GL_ADD);
            break;
        case 3:
            rgb_tex_prim(GL_ADD_SIGNED);
            break;
        case 4:
            rgb_tex_prim(GL_INTERPOLATE);
            env(GL_SOURCE2_RGB, GL_TEXTURE);
            break;
        case 5:
            rgb_tex_prim(GL_SUBTRACT);
            break;
        case 6:
            rgb_tex_prim(GL_DOT3_RGB);
            break;
        case 7:
            rgb_tex_prim(GL_DOT3_RGBA);
            break;
        case 8:
            rgb_tex_prim(GL_MODULATE);
            env(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
            break;
        case 9:
            rgb_tex_prim(GL_MODULATE);
            env(GL_OPERAND1_RGB, GL_SRC_ALPHA);
            break;
        case 10:
            rgb_tex_prim(GL_ADD);
            env(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
            break;
        case 11:
            rgb_tex_prim(GL_MODULATE);
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
            break;
        case 12:
            rgb_tex_prim(GL_ADD_SIGNED);
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
            break;
        case 13:
            rgb_tex_prim(GL_DOT3_RGB);
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
            break;
        case 14:
            env(GL_COMBINE_RGB, GL_REPLACE);
            env(GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
            env(GL_COMBINE_ALPHA, GL_ADD);
            env(GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
            break;
        case 15:
            env(GL_COMBINE_ALPHA, GL_SUBTRACT);
            env(GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
            env(GL_SOURCE1_ALPHA, GL_TEXTURE);
            break;
        case 16:
            env(GL_COMBINE_ALPHA, GL_INTERPOLATE);
            env(GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
            env(GL_SOURCE2_ALPHA, GL_CONSTANT);
            break;
        case 17:
            env(GL_COMBINE_RGB, GL_INTERPOLATE);
            env(GL_SOURCE1_RGB, GL_CONSTANT);
            env(GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
            env(GL_OPERAND2_RGB, GL_SRC_ALPHA);
            break;
        case 18:
            env(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
            combine_unit(1, tex_pattern);
            env(GL_COMBINE_RGB, GL_INTERPOLATE);
            env(GL_SOURCE2_RGB, GL_TEXTURE);
            env(GL_COMBINE_ALPHA, GL_REPLACE);
            env(GL_SOURCE0_ALPHA, GL_PREVIOUS);
            break;
        case 19:
            env(GL_COMBINE_RGB, GL_REPLACE);
            env(GL_SOURCE0_RGB, GL_TEXTURE1);
            env(GL_COMBINE_ALPHA, GL_REPLACE);
            env(GL_SOURCE0_ALPHA, GL_TEXTURE1);
            combine_unit(1, tex_pattern);
            env(GL_COMBINE_RGB, GL_ADD);
            env(GL_SOURCE0_RGB, GL_PREVIOUS);
            env(GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
            env(GL_COMBINE_ALPHA, GL_REPLACE);
            env(GL_SOURCE0_ALPHA, GL_PREVIOUS);
            break;
        case 20:
            env(GL_COMBINE_RGB, GL_REPLACE);
            env(GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
            combine_unit(1, tex_pattern);
            env(GL_COMBINE_RGB, GL_SUBTRACT);
            env(GL_SOURCE0_RGB, GL_PREVIOUS);
            env(GL_SOURCE1_RGB, GL_TEXTURE0);
            break;
        case 21:
            glBindTexture(GL_TEXTURE_2D, tex_la);
            rgb_tex_prim(GL_MODULATE);
            env(GL_COMBINE_ALPHA, GL_REPLACE);
            break;
        case 22:
            glBindTexture(GL_TEXTURE_2D, tex_alpha);
            rgb_tex_prim(GL_ADD);
            break;
        case 23:
            glBindTexture(GL_TEXTURE_2D, tex_intensity);
            env(GL_COMBINE_RGB, GL_INTERPOLATE);
            env(GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
            env(GL_SOURCE1_RGB, GL_CONSTANT);
            env(GL_SOURCE2_RGB, GL_TEXTURE);
            env(GL_OPERAND2_RGB, GL_SRC_COLOR);
            break;
        }
        harness_check("cell state");
        draw_square();
    }
    units_off();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
