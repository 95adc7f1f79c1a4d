/*
 * Multitexture (ARB_multitexture, GL 1.3): units applied in order, each
 * one's result the next one's incoming colour. One 64x64 cell per case,
 * columns left to right, bottom row first:
 *   row 0: unit 0 MODULATE a checkerboard, unit 1 MODULATE a light map
 *          (the light_map example); unit 1 ADD; unit 1 DECAL with an RGBA
 *          texture whose alpha ramps; unit 1 BLEND with GL_TEXTURE_ENV_COLOR;
 *   row 1: unit 0 disabled, unit 1 enabled (unit 1 gets the primary colour);
 *          four units in a chain (MODULATE, ADD, MODULATE, REPLACE of an
 *          ALPHA texture); the coordinates from client arrays per unit
 *          (glClientActiveTexture, glTexCoordPointer, glDrawArrays); each
 *          unit's own TEXTURE matrix (unit 1 rotated and scaled).
 * Every unit has its own coordinates (glMultiTexCoord2f), the quads are
 * drawn as two triangles, textures are magnified with GL_LINEAR, the
 * primary colour is a gradient with alpha.
 * GL 1.5 sections 2.7 (glMultiTexCoord), 2.8 (glClientActiveTexture),
 * 2.11.2 (TEXTURE matrix per unit), 3.8.15 (texture application per unit),
 * 3.13 (GL_MODULATE, GL_ADD, GL_DECAL, GL_BLEND, GL_REPLACE; tables
 * 3.22-3.23).
 */
#include "harness.h"
#include <math.h>

enum { CELL = 64, COLS = 4, ROWS = 2 };

static GLuint tex_checker, tex_light, tex_decal, tex_stripes, tex_alpha;

static GLuint upload(GLenum format, int w, int h, const GLubyte *data, GLint wrap)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, w, h, 0, format, GL_UNSIGNED_BYTE, data);
    harness_tex_params(wrap, GL_LINEAR);
    return t;
}

static void make_textures(void)
{
    static GLubyte checker[16 * 16 * 4], light[8 * 8 * 3], decal[16 * 16 * 4], stripes[8 * 1 * 3],
        alpha[8 * 8];
    int x, y;
    harness_checker(checker, 16, 4);
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++) {
            double dx = x - 3.5, dy = y - 2.5, g = exp(-(dx * dx + dy * dy) / 6.0);
            GLubyte *p = light + 3 * (y * 8 + x);
            p[0] = (GLubyte)(60 + 195 * g);
            p[1] = (GLubyte)(50 + 170 * g);
            p[2] = (GLubyte)(80 + 100 * g);
            alpha[y * 8 + x] = (GLubyte)(255 * g);
        }
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            GLubyte *p = decal + 4 * (y * 16 + x);
            p[0] = (GLubyte)(x * 16);
            p[1] = (GLubyte)(255 - y * 12);
            p[2] = (GLubyte)((x ^ y) * 16);
            p[3] = (GLubyte)(x * 17);
        }
    for (x = 0; x < 8; x++) {
        stripes[3 * x + 0] = (GLubyte)(x & 1 ? 40 : 200);
        stripes[3 * x + 1] = (GLubyte)(x & 2 ? 60 : 180);
        stripes[3 * x + 2] = (GLubyte)(x * 30);
    }
    tex_checker = upload(GL_RGBA, 16, 16, checker, GL_REPEAT);
    tex_light = upload(GL_RGB, 8, 8, light, GL_CLAMP_TO_EDGE);
    tex_decal = upload(GL_RGBA, 16, 16, decal, GL_REPEAT);
    tex_stripes = upload(GL_RGB, 8, 1, stripes, GL_REPEAT);
    tex_alpha = upload(GL_ALPHA, 8, 8, alpha, GL_CLAMP_TO_EDGE);
}

/* Unit `unit`: texture `t` (0 = disabled) with environment `mode`. */
static void unit(int unit, GLuint t, GLint mode)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    if (t) {
        glBindTexture(GL_TEXTURE_2D, t);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
}

static void units_off(void)
{
    int k;
    for (k = 3; k >= 0; k--)
        unit(k, 0, 0);
}

/* The square [-0.9, 0.9]^2 as two triangles; unit k's coordinates are the
 * corner's (u, v) scaled by 1 + k/2 and shifted by k/8, the primary colour
 * a gradient with alpha. */
static void draw_square(int units)
{
    static const int order[6] = {0, 1, 2, 0, 2, 3};
    static const float corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int i, k;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        float u = corner[order[i]][0], v = corner[order[i]][1];
        glColor4f(0.4f + 0.6f * u, 0.9f - 0.5f * v, 0.3f + 0.5f * u * v, 0.3f + 0.7f * v);
        for (k = 0; k < units; k++)
            glMultiTexCoord2f(GL_TEXTURE0 + k, u * (1.0f + 0.5f * k) + 0.125f * k,
                              v * (1.0f + 0.5f * k) - 0.125f * k);
        glVertex2f(-0.9f + 1.8f * u, -0.9f + 1.8f * v);
    }
    glEnd();
    harness_check("square");
}

int main(int argc, char **argv)
{
    static const GLfloat env_colour[4] = {0.1f, 0.8f, 0.3f, 0.5f};
    static const GLfloat positions[6][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f},
                                            {-0.9f, -0.9f}, {0.9f, 0.9f},  {-0.9f, 0.9f}};
    static const GLfloat coords0[6][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 0}, {2, 2}, {0, 2}};
    static const GLfloat coords1[6][2] = {{0, 1}, {0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}};
    static const GLubyte colours[6][4] = {{255, 200, 100, 255}, {120, 255, 200, 255},
                                          {200, 120, 255, 255}, {255, 200, 100, 255},
                                          {200, 120, 255, 255}, {255, 255, 255, 255}};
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
        switch (cell) {
        case 0:
            unit(0, tex_checker, GL_MODULATE);
            unit(1, tex_light, GL_MODULATE);
            draw_square(2);
            break;
        case 1:
            unit(0, tex_checker, GL_MODULATE);
            unit(1, tex_light, GL_ADD);
            draw_square(2);
            break;
        case 2:
            unit(0, tex_light, GL_REPLACE);
            unit(1, tex_decal, GL_DECAL);
            draw_square(2);
            break;
        case 3:
            unit(0, tex_checker, GL_REPLACE);
            unit(1, tex_light, GL_BLEND);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
            draw_square(2);
            break;
        case 4: /* unit 0 off: unit 1 modulates the primary colour */
            unit(1, tex_checker, GL_MODULATE);
            draw_square(2);
            break;
        case 5: /* four units in a chain */
            unit(0, tex_checker, GL_MODULATE);
            unit(1, tex_stripes, GL_ADD);
            unit(2, tex_light, GL_MODULATE);
            unit(3, tex_alpha, GL_REPLACE);
            draw_square(4);
            break;
        case 6: /* client arrays, one coordinate array per unit */
            unit(0, tex_checker, GL_MODULATE);
            unit(1, tex_decal, GL_MODULATE);
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(2, GL_FLOAT, 0, positions);
            glEnableClientState(GL_COLOR_ARRAY);
            glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours);
            glClientActiveTexture(GL_TEXTURE0);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, coords0);
            glClientActiveTexture(GL_TEXTURE1);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, coords1);
            glDrawArrays(GL_TRIANGLES, 0, 6);
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
            glClientActiveTexture(GL_TEXTURE0);
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
            glDisableClientState(GL_VERTEX_ARRAY);
            harness_check("arrays");
            break;
        case 7: /* each unit's own texture matrix */
            unit(0, tex_checker, GL_MODULATE);
            unit(1, tex_decal, GL_MODULATE);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glTranslatef(0.5f, 0.5f, 0.0f);
            glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
            glScalef(1.5f, 0.75f, 1.0f);
            glTranslatef(-0.5f, -0.5f, 0.0f);
            glMatrixMode(GL_MODELVIEW);
            draw_square(2);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glMatrixMode(GL_MODELVIEW);
            break;
        }
    }
    units_off();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
