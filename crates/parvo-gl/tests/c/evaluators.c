/*
 * Evaluators (GL 1.5 section 5.1):
 *   0  a bicubic Bezier patch (glMap2f GL_MAP2_VERTEX_3) lit with
 *      GL_AUTO_NORMAL and textured through GL_MAP2_TEXTURE_COORD_2, drawn
 *      by glEvalMesh2(GL_FILL) in perspective; beside it the same patch as
 *      a rational GL_MAP2_VERTEX_4 (w = 2 at the corners) with
 *      GL_MAP2_COLOR_4 and no lighting
 *   1  glEvalMesh2(GL_LINE) and (GL_POINT) of the patch, a cubic curve with
 *      GL_MAP1_COLOR_4 by glEvalMesh1(GL_LINE), and glEvalCoord1 /
 *      glEvalPoint1 points on it inside one glBegin
 * The spec's quad strips (along u, one per step of v) are Mesa's triangle
 * strips: the same triangles.
 */
#include "harness.h"

#define W 256
#define H 128

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 0.8f}, {-0.5f, -1.5f, -0.4f}, {0.5f, -1.5f, 0.6f}, {1.5f, -1.5f, -0.2f}},
    {{-1.5f, -0.5f, -0.3f}, {-0.5f, -0.5f, 1.4f}, {0.5f, -0.5f, -0.8f}, {1.5f, -0.5f, 0.5f}},
    {{-1.5f, 0.5f, 0.9f}, {-0.5f, 0.5f, -0.6f}, {0.5f, 0.5f, 1.2f}, {1.5f, 0.5f, -0.4f}},
    {{-1.5f, 1.5f, -0.5f}, {-0.5f, 1.5f, 0.3f}, {0.5f, 1.5f, -0.2f}, {1.5f, 1.5f, 0.7f}},
};

static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.5, -4.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
}

int main(int argc, char **argv)
{
    Harness h;
    harness_begin(&h, argc, argv, W, H);
    static GLubyte tex[64 * 64 * 4];
    harness_checker(tex, 64, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    harness_tex_params(GL_REPEAT, GL_LINEAR);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* 0, left: lit, auto normals, texture coordinates from a map. */
    harness_cell(0, 0, 128, 128);
    view();
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    static const GLfloat st[2][2][2] = {{{0, 0}, {0, 2}}, {{2, 0}, {2, 2}}};
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &st[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat light_pos[4] = {1.0f, -2.0f, 3.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMapGrid2f(20, 0, 1, 20, 0, 1);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);
    harness_check("lit textured patch");
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_VERTEX_3);

    /* 0, right: the rational patch with a colour map. */
    harness_cell(1, 0, 128, 128);
    view();
    static GLfloat rational[4][4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            float w = ((i == 0 || i == 3) && (j == 0 || j == 3)) ? 2.0f : 1.0f;
            for (int c = 0; c < 3; c++)
                rational[i][j][c] = patch[i][j][c] * w;
            rational[i][j][3] = w;
        }
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, 4, 0, 1, 16, 4, &rational[0][0][0]);
    static const GLfloat colors[2][2][4] = {
        {{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(16, 0, 1, 16, 0, 1);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_4);
    harness_check("rational patch");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 1: meshes as lines and points, a coloured curve, single points. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    harness_cell(0, 0, 128, 128);
    view();
    glEnable(GL_MAP2_VERTEX_3);
    glColor3f(0.9f, 0.9f, 0.3f);
    glMapGrid2f(8, 0, 1, 6, 0, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 6);
    glColor3f(1.0f, 0.3f, 0.3f);
    glPointSize(3.0f);
    glEvalMesh2(GL_POINT, 0, 8, 0, 6);
    glPointSize(1.0f);
    glDisable(GL_MAP2_VERTEX_3);
    harness_cell(1, 0, 128, 128);
    harness_unit_ortho();
    static const GLfloat curve[4][3] = {
        {-0.9f, -0.8f, 0}, {-0.3f, 0.95f, 0}, {0.35f, -0.9f, 0}, {0.9f, 0.7f, 0}};
    static const GLfloat curve_colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.4f, 1, 1}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &curve_colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(40, 0, 1);
    glLineWidth(2.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glLineWidth(1.0f);
    glDisable(GL_MAP1_COLOR_4);
    glColor3f(1, 1, 1);
    glPointSize(5.0f);
    glMapGrid1f(5, 0, 1);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 5; i++)
        glEvalPoint1(i);
    glEvalCoord1f(0.37f);
    glEnd();
    glPointSize(1.0f);
    glDisable(GL_MAP1_VERTEX_3);
    harness_check("lines and points");
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
