/*
 * The slide projector (projective texturing: texgen + the TEXTURE matrix),
 * the way examples/projector.c uses it, cell by cell (96x96), bottom row
 * first:
 *   row 0: a floor and a cube under a projector, three ways that must
 *          give the same picture:
 *          - GL_EYE_LINEAR identity planes given under the camera matrix V
 *            (they then generate world coordinates), TEXTURE = bias * scale
 *            * gluPerspective * gluLookAt(projector) - the lecture's code;
 *          - the planes given under an identity MODELVIEW (eye
 *            coordinates) and V^-1 (read back with glGetDoublev and
 *            inverted here) at the right of the TEXTURE matrix;
 *          - GL_OBJECT_LINEAR identity planes and each object's model
 *            matrix at the right of the TEXTURE matrix;
 *   row 1: - a projector standing on the floor, tilted up: the floor
 *            behind it has q < 0 and receives the mirrored slide
 *            (back-projection), q crosses 0 inside floor triangles;
 *            GL_CLAMP_TO_BORDER with a purple border outside the frustum;
 *          - the same with the usual remedy on unit 1: s = 1/2 + the
 *            distance in front of the projector's plane (an eye-linear
 *            plane), a 2x1 black|white GL_NEAREST GL_CLAMP_TO_EDGE
 *            texture, GL_MODULATE: black behind the projector;
 *          - a spotlight: a radial falloff (GL_LUMINANCE, GL_CLAMP_TO_EDGE)
 *            projected through an off-axis glFrustum on the TEXTURE stack.
 * The slide is the harness checkerboard (64x64, 4x4 checks), GL_LINEAR,
 * GL_MODULATE over per-vertex colours. Geometry is drawn as triangles.
 * GL 1.5 sections 2.11.4 (eye-linear, object-linear),
 * 2.11.2 (TEXTURE matrix), 3.8.8 (s/q, t/q), 3.8.7 (CLAMP_TO_BORDER,
 * CLAMP_TO_EDGE); GLU 1.3 gluPerspective, gluLookAt.
 */
#include "harness.h"
#include <math.h>

enum { CELL = 96, COLS = 3, ROWS = 2, TEX = 64, SPOT = 32 };

typedef struct {
    double eye[3], at[3];
} View;

/* Row 0's camera and projector; row 1's camera and floor-standing projector. */
static const View camera0 = {{2.6, 2.4, 3.4}, {0.0, 0.2, 0.0}};
static const View projector0 = {{-1.8, 1.9, 1.6}, {0.2, 0.2, -0.3}};
static const View camera1 = {{3.6, 3.2, 1.2}, {0.0, 0.0, -0.3}};
static const View projector1 = {{0.05, 0.6, 0.02}, {0.0, 0.8, -2.0}};

static void look(const View *v)
{
    gluLookAt(v->eye[0], v->eye[1], v->eye[2], v->at[0], v->at[1], v->at[2], 0.0, 1.0, 0.0);
}

/* The floor y = 0 over [-2, 2]^2, 8x8 squares of two triangles, with a
 * colour gradient. */
static void draw_floor(void)
{
    int i, j, k;
    static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    glBegin(GL_TRIANGLES);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++)
            for (k = 0; k < 6; k++) {
                double x = -2.0 + 0.5 * (i + corner[k][0]);
                double z = 2.0 - 0.5 * (j + corner[k][1]);
                glColor3d(0.75 + 0.06 * x, 0.8, 0.75 - 0.06 * z);
                glVertex3d(x, 0.0, z);
            }
    glEnd();
    harness_check("floor");
}

/* A cube of half-size 0.35, each face in its own shade. */
static void draw_cube(void)
{
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    static const int tri[6] = {0, 1, 2, 0, 2, 3};
    int f, k;
    glBegin(GL_TRIANGLES);
    for (f = 0; f < 6; f++) {
        double shade = 0.6 + 0.07 * f;
        glColor3d(shade, shade, shade);
        for (k = 0; k < 6; k++) {
            int c = faces[f][tri[k]];
            glVertex3d((c & 1) ? 0.35 : -0.35, (c & 2) ? 0.35 : -0.35, (c & 4) ? 0.35 : -0.35);
        }
    }
    glEnd();
    harness_check("cube");
}

/* The cube's model matrix. */
static void cube_model(void)
{
    glTranslated(0.3, 0.35, -0.2);
    glRotated(20.0, 0.0, 1.0, 0.0);
}

static void gen_all(GLint mode)
{
    static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                   GL_TEXTURE_GEN_Q};
    int k;
    for (k = 0; k < 4; k++) {
        glTexGeni(coords[k], GL_TEXTURE_GEN_MODE, mode);
        glTexGenfv(coords[k], mode == GL_EYE_LINEAR ? GL_EYE_PLANE : GL_OBJECT_PLANE, planes[k]);
        glEnable(caps[k]);
    }
}

static void gen_off(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
}

/* TEXTURE = bias * scale * the projector's lens and position. */
static void projector_matrix(const View *p, double fov)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0.5);
    glScaled(0.5, 0.5, 0.5);
    gluPerspective(fov, 1.0, 0.5, 20.0);
    look(p);
    glMatrixMode(GL_MODELVIEW);
}

/* Sets PROJECTION and MODELVIEW = the camera for a 96x96 cell. */
static void camera(const View *c)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    look(c);
}

/* The inverse of a rigid column-major matrix (rotation and translation). */
static void invert_rigid(const GLdouble m[16], GLdouble out[16])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            out[j * 4 + i] = m[i * 4 + j];
    for (i = 0; i < 3; i++)
        out[12 + i] = -(out[i] * m[12] + out[4 + i] * m[13] + out[8 + i] * m[14]);
    out[3] = out[7] = out[11] = 0.0;
    out[15] = 1.0;
}

/* Row 0: the scene, the texture matrix and texgen set up by `way`. */
static void row0(int way)
{
    camera(&camera0);
    if (way == 0) {
        /* The lecture's: planes under the camera matrix. */
        gen_all(GL_EYE_LINEAR);
        projector_matrix(&projector0, 45.0);
        draw_floor();
        glPushMatrix();
        cube_model();
        draw_cube();
        glPopMatrix();
    } else if (way == 1) {
        /* Planes under the identity, and V^-1 on the TEXTURE stack. */
        GLdouble v[16], inverse[16];
        glGetDoublev(GL_MODELVIEW_MATRIX, v);
        invert_rigid(v, inverse);
        glPushMatrix();
        glLoadIdentity();
        gen_all(GL_EYE_LINEAR);
        glPopMatrix();
        projector_matrix(&projector0, 45.0);
        glMatrixMode(GL_TEXTURE);
        glMultMatrixd(inverse);
        glMatrixMode(GL_MODELVIEW);
        draw_floor();
        glPushMatrix();
        cube_model();
        draw_cube();
        glPopMatrix();
    } else {
        /* Object-linear planes; each object's model matrix on the TEXTURE stack. */
        gen_all(GL_OBJECT_LINEAR);
        projector_matrix(&projector0, 45.0);
        draw_floor();
        glMatrixMode(GL_TEXTURE);
        cube_model();
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        cube_model();
        draw_cube();
        glPopMatrix();
    }
    gen_off();
}

int main(int argc, char **argv)
{
    static const GLfloat border[4] = {0.5f, 0.2f, 0.7f, 1.0f};
    static const GLubyte cutoff_texels[2] = {0, 255};
    Harness h;
    GLuint slide, cutoff, spot;
    GLubyte texels[TEX * TEX * 4], falloff[SPOT * SPOT];
    int x, y;

    harness_begin(&h, argc, argv, CELL * COLS, CELL * ROWS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    harness_checker(texels, TEX, 4);
    glGenTextures(1, &slide);
    glBindTexture(GL_TEXTURE_2D, slide);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    harness_tex_params(GL_CLAMP_TO_BORDER, GL_LINEAR);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);

    glGenTextures(1, &cutoff);
    glBindTexture(GL_TEXTURE_2D, cutoff);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 cutoff_texels);
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_NEAREST);

    for (y = 0; y < SPOT; y++)
        for (x = 0; x < SPOT; x++) {
            double dx = (x + 0.5) / SPOT * 2.0 - 1.0, dy = (y + 0.5) / SPOT * 2.0 - 1.0;
            double r2 = dx * dx + dy * dy;
            falloff[y * SPOT + x] = (GLubyte)(r2 < 0.81 ? 255.0 * (1.0 - r2 / 0.81) + 0.5 : 0.0);
        }
    glGenTextures(1, &spot);
    glBindTexture(GL_TEXTURE_2D, spot);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, SPOT, SPOT, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 falloff);
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_LINEAR);

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    harness_check("setup");

    /* Row 0: three ways to the same projection. */
    glBindTexture(GL_TEXTURE_2D, slide);
    for (x = 0; x < 3; x++) {
        harness_cell(x, 0, CELL, CELL);
        row0(x);
    }

    /* Row 1, cells 0 and 1: the projector on the floor, without and with
     * the back-projection cutoff on unit 1. */
    for (x = 0; x < 2; x++) {
        harness_cell(x, 1, CELL, CELL);
        camera(&camera1);
        gen_all(GL_EYE_LINEAR);
        projector_matrix(&projector1, 100.0);
        if (x == 1) {
            double f[3], len;
            GLfloat plane[4];
            int k;
            for (k = 0; k < 3; k++)
                f[k] = projector1.at[k] - projector1.eye[k];
            len = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
            for (k = 0; k < 3; k++)
                plane[k] = (GLfloat)(f[k] / len);
            plane[3] = (GLfloat)(0.5 - (plane[0] * projector1.eye[0] + plane[1] * projector1.eye[1] +
                                        plane[2] * projector1.eye[2]));
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, cutoff);
            glEnable(GL_TEXTURE_2D);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
            glTexGenfv(GL_S, GL_EYE_PLANE, plane);
            glEnable(GL_TEXTURE_GEN_S);
        }
        draw_floor();
        glPushMatrix();
        glTranslated(-0.9, 0.0, -1.0);
        cube_model();
        draw_cube();
        glPopMatrix();
        if (x == 1) {
            glDisable(GL_TEXTURE_GEN_S);
            glDisable(GL_TEXTURE_2D);
            glActiveTexture(GL_TEXTURE0);
        }
        gen_off();
    }

    /* Row 1, cell 2: a spotlight through an off-axis frustum. */
    harness_cell(2, 1, CELL, CELL);
    camera(&camera0);
    glBindTexture(GL_TEXTURE_2D, spot);
    gen_all(GL_EYE_LINEAR);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0.5);
    glScaled(0.5, 0.5, 0.5);
    glFrustum(-0.5, 0.9, -0.7, 0.6, 1.0, 20.0);
    gluLookAt(0.4, 3.0, 0.6, 0.1, 0.0, -0.4, 0.0, 0.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    draw_floor();
    glPushMatrix();
    cube_model();
    draw_cube();
    glPopMatrix();
    gen_off();

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
