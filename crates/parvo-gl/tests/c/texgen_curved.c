/*
 * Texture-coordinate generation on a curved, tessellated object: each mode
 * feeding a plain 2D texture through s, t, on a rotated sphere of 24x12
 * quads (so the generated coordinates are interpolated over many small
 * triangles of every orientation), with GL_LINEAR. texgen.c tests the same
 * modes exactly on two flat triangles with GL_NEAREST; this program tests
 * them where the examples use them. Cells (64x64), bottom row first:
 *   row 0: GL_OBJECT_LINEAR (s, t from two oblique planes); GL_EYE_LINEAR
 *          with the planes given under an identity MODELVIEW; GL_EYE_LINEAR
 *          with the planes given under another (rotated, translated)
 *          MODELVIEW, so that GL stores p M^-1;
 *   row 1: GL_SPHERE_MAP; GL_REFLECTION_MAP (s, t, r) and GL_NORMAL_MAP
 *          (s, t, r), both taken from [-1, 1] to [0, 1] by a texture
 *          matrix that also tilts r into t.
 * The texture is the harness checkerboard (64x64, 4x4 checks), GL_REPEAT,
 * GL_LINEAR, GL_MODULATE over a white primary colour.
 * GL 1.5 section 2.11.4 (every mode), 2.11.3 (normals), 2.11.2
 * (texture matrix), 3.8.8 (GL_LINEAR).
 */
#include "harness.h"
#include <math.h>

enum { CELL = 64, COLS = 3, ROWS = 2, TEX = 64 };

static const double PI = 3.14159265358979323846;

/* A unit sphere of 24 slices and 12 stacks, with normals. */
static void draw_sphere(void)
{
    int i, j, k;
    for (j = 0; j < 12; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= 24; i++)
            for (k = 1; k >= 0; k--) {
                double ph = 2.0 * PI * i / 24, th = PI * (j + k) / 12 - PI / 2;
                double x = cos(th) * sin(ph), y = sin(th), z = cos(th) * cos(ph);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        glEnd();
    }
    harness_check("sphere");
}

/* PROJECTION for a 64x64 cell; MODELVIEW: the sphere 3.2 units away,
 * turned so that no axis faces the viewer. */
static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
}

static void gen(GLenum coord, GLenum cap, GLint mode)
{
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode);
    glEnable(cap);
}

static void gen_off(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
}

/* TEXTURE = translate(1/2) scale(1/2) rotate 30 degrees about x: s, t from
 * [-1, 1] to [0, 1], with r tilted into t. */
static void texture_unit_square(void)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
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
    static const GLfloat plane_s[4] = {0.9f, 0.2f, 0.4f, 0.5f};
    static const GLfloat plane_t[4] = {-0.3f, 0.8f, 0.5f, 0.5f};
    Harness h;
    GLuint tex;
    GLubyte texels[TEX * TEX * 4];
    int cell;

    harness_begin(&h, argc, argv, CELL * COLS, CELL * ROWS);
    harness_checker(texels, TEX, 4);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    harness_tex_params(GL_REPEAT, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    harness_check("setup");

    for (cell = 0; cell < COLS * ROWS; cell++) {
        harness_cell(cell % COLS, cell / COLS, CELL, CELL);
        gen_off();
        texture_identity();
        switch (cell) {
        case 0: /* object linear */
            glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
            glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
            gen(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR);
            gen(GL_T, GL_TEXTURE_GEN_T, GL_OBJECT_LINEAR);
            view();
            break;
        case 1: /* eye linear, planes under the identity */
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTexGenfv(GL_S, GL_EYE_PLANE, plane_s);
            glTexGenfv(GL_T, GL_EYE_PLANE, plane_t);
            gen(GL_S, GL_TEXTURE_GEN_S, GL_EYE_LINEAR);
            gen(GL_T, GL_TEXTURE_GEN_T, GL_EYE_LINEAR);
            view();
            break;
        case 2: /* eye linear, planes under another modelview */
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslatef(0.3f, -0.2f, -2.0f);
            glRotatef(50.0f, 0.3f, 1.0f, 0.2f);
            glTexGenfv(GL_S, GL_EYE_PLANE, plane_s);
            glTexGenfv(GL_T, GL_EYE_PLANE, plane_t);
            gen(GL_S, GL_TEXTURE_GEN_S, GL_EYE_LINEAR);
            gen(GL_T, GL_TEXTURE_GEN_T, GL_EYE_LINEAR);
            view();
            break;
        case 3: /* sphere map */
            gen(GL_S, GL_TEXTURE_GEN_S, GL_SPHERE_MAP);
            gen(GL_T, GL_TEXTURE_GEN_T, GL_SPHERE_MAP);
            view();
            break;
        case 4: /* reflection map */
        case 5: /* normal map */
        {
            GLint mode = cell == 4 ? GL_REFLECTION_MAP : GL_NORMAL_MAP;
            gen(GL_S, GL_TEXTURE_GEN_S, mode);
            gen(GL_T, GL_TEXTURE_GEN_T, mode);
            gen(GL_R, GL_TEXTURE_GEN_R, mode);
            texture_unit_square();
            view();
            break;
        }
        }
        harness_check("cell state");
        draw_sphere();
    }
    gen_off();
    texture_identity();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
