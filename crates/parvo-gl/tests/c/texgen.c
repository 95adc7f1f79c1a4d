/*
 * Texture-coordinate generation, one cell per case (columns left to right,
 * bottom row first):
 *   row 0: GL_OBJECT_LINEAR under a rotated modelview; GL_EYE_LINEAR with
 *          the planes given under one modelview and drawn under another;
 *          projective GL_OBJECT_LINEAR on s, t and q; GL_SPHERE_MAP;
 *   row 1: GL_REFLECTION_MAP (s, t) and GL_NORMAL_MAP (r shown as t), each
 *          mapped from [-1, 1] to [0, 1] by the texture matrix, on unit 1
 *          (unit 0 off); GL_SPHERE_MAP under a modelview scaled by 1/2 with
 *          GL_NORMALIZE off, then on.
 * Every cell draws two triangles (not a quad: the split of a quad is not
 * specified, and sphere, reflection and normal maps are not affine) with
 * tilted normals, textured by a 64x64 checkerboard of 16x16 checks with
 * GL_NEAREST, GL_REPEAT and GL_REPLACE (repeated 4 times over [0, 1] by
 * the texture matrix in the sphere, reflection and normal map cells).
 * GL 2.1 section 2.11.4 (texture coordinate generation, equations 2.18-2.20
 * in GL 1.5's numbering), 2.11.3 (normal transformation, GL_NORMALIZE),
 * 2.11.2 (texture matrix), 3.8.8 (s/q, t/q); ARB_multitexture.
 */
#include "harness.h"
#include <math.h>

enum { CELL = 64, COLS = 4, ROWS = 2, TEX = 64, CHECKS = 16 };

/* The sphere, reflection and normal maps span a small part of [0, 1]: their
 * cells repeat the texture this many times over it, so that a wrong
 * coordinate crosses many checks. */
#define REPEATS 4.0f

/* The texture matrix of the active unit: REPEATS times s and t. */
static void texture_repeat(void)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(REPEATS, REPEATS, 1.0f);
    glMatrixMode(GL_MODELVIEW);
}

/* A unit normal tilted from +z by (x, y). */
static void normal(float x, float y)
{
    float len = sqrtf(x * x + y * y + 1.0f);
    glNormal3f(x / len, y / len, 1.0f / len);
}

/* Two triangles over [-s, s]^2 with a different normal at each corner. */
static void draw_square(float s)
{
    glBegin(GL_TRIANGLES);
    normal(0.35f, 0.15f); glVertex3f(-s, -s, 0.0f);
    normal(-0.3f, 0.25f); glVertex3f(s, -s, 0.1f);
    normal(0.1f, -0.35f); glVertex3f(s, s, 0.0f);
    normal(0.35f, 0.15f); glVertex3f(-s, -s, 0.0f);
    normal(0.1f, -0.35f); glVertex3f(s, s, 0.0f);
    normal(-0.25f, -0.2f); glVertex3f(-s, s, -0.1f);
    glEnd();
    harness_check("square");
}

/* Sets the generation function of `coord` and enables it. */
static void gen(GLenum coord, GLint mode)
{
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode);
    glEnable(coord == GL_S ? GL_TEXTURE_GEN_S
             : coord == GL_T ? GL_TEXTURE_GEN_T
             : coord == GL_R ? GL_TEXTURE_GEN_R
                             : GL_TEXTURE_GEN_Q);
}

static void all_gen_off(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
}

/* PROJECTION: x, y in [-2, 2], eye z in [-20, -1]; MODELVIEW: z moved -5. */
static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

/* The texture matrix of the active unit: REPEATS (a + 1) / 2 for s from s
 * and for t from component `t_from` (0 = s, 1 = t, 2 = r). */
static void texture_matrix(int t_from)
{
    GLfloat m[16] = {0};
    m[0] = 0.5f * REPEATS;
    m[4 * t_from + 1] = 0.5f * REPEATS;
    m[12] = 0.5f * REPEATS;
    m[13] = 0.5f * REPEATS;
    m[15] = 1.0f;
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
}

static void texture_identity(void)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    static const GLfloat ps[4] = {0.3f, 0.1f, 0.05f, 0.5f};
    static const GLfloat pt[4] = {-0.1f, 0.3f, 0.2f, 0.5f};
    static const GLfloat pq[4] = {0.05f, 0.2f, 0.0f, 1.0f};
    static GLubyte checker[TEX * TEX * 4];
    GLuint tex[2];
    int unit;
    Harness h;
    harness_begin(&h, argc, argv, COLS * CELL, ROWS * CELL);

    harness_checker(checker, TEX, CHECKS);
    glGenTextures(2, tex);
    for (unit = 0; unit < 2; unit++) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, tex[unit]);
        harness_tex_params(GL_REPEAT, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    }
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_check("setup");

    /* Object linear: the planes follow the object, not the modelview. */
    harness_cell(0, 0, CELL, CELL);
    view();
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    gen(GL_S, GL_OBJECT_LINEAR);
    gen(GL_T, GL_OBJECT_LINEAR);
    draw_square(1.3f);
    all_gen_off();

    /* Eye linear: planes fixed in eye space by the modelview at glTexGen. */
    harness_cell(1, 0, CELL, CELL);
    view();
    glTranslatef(0.4f, -0.3f, 1.0f);
    glRotatef(30.0f, 0.3f, 1.0f, 0.2f);
    glTexGenfv(GL_S, GL_EYE_PLANE, ps);
    glTexGenfv(GL_T, GL_EYE_PLANE, pt);
    view();
    glRotatef(-20.0f, 0.0f, 0.0f, 1.0f);
    gen(GL_S, GL_EYE_LINEAR);
    gen(GL_T, GL_EYE_LINEAR);
    draw_square(1.3f);
    all_gen_off();

    /* Projective: s, t and q generated, the texel at (s/q, t/q). */
    harness_cell(2, 0, CELL, CELL);
    view();
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, pq);
    gen(GL_S, GL_OBJECT_LINEAR);
    gen(GL_T, GL_OBJECT_LINEAR);
    gen(GL_Q, GL_OBJECT_LINEAR);
    draw_square(1.5f);
    all_gen_off();

    /* Sphere map. */
    harness_cell(3, 0, CELL, CELL);
    view();
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
    texture_repeat();
    gen(GL_S, GL_SPHERE_MAP);
    gen(GL_T, GL_SPHERE_MAP);
    draw_square(1.4f);
    all_gen_off();
    texture_identity();

    /* Reflection and normal maps on unit 1, unit 0 off. */
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    harness_cell(0, 1, CELL, CELL);
    view();
    glRotatef(-8.0f, 1.0f, 0.0f, 0.0f);
    texture_matrix(1);
    gen(GL_S, GL_REFLECTION_MAP);
    gen(GL_T, GL_REFLECTION_MAP);
    gen(GL_R, GL_REFLECTION_MAP);
    draw_square(1.4f);
    all_gen_off();

    harness_cell(1, 1, CELL, CELL);
    view();
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    texture_matrix(2);
    gen(GL_S, GL_NORMAL_MAP);
    gen(GL_T, GL_NORMAL_MAP);
    gen(GL_R, GL_NORMAL_MAP);
    draw_square(1.4f);
    all_gen_off();
    texture_identity();
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);

    /* Sphere map under a scaled modelview: the normals shrink by 1/2's
     * inverse (grow by 2) unless GL_NORMALIZE is on. */
    for (unit = 0; unit < 2; unit++) {
        harness_cell(2 + unit, 1, CELL, CELL);
        view();
        glScalef(0.5f, 0.5f, 0.5f);
        if (unit)
            glEnable(GL_NORMALIZE);
        texture_repeat();
        gen(GL_S, GL_SPHERE_MAP);
        gen(GL_T, GL_SPHERE_MAP);
        draw_square(2.8f);
        all_gen_off();
        texture_identity();
        glDisable(GL_NORMALIZE);
    }

    glDeleteTextures(2, tex);
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
