/*
 * Fog. Columns: GL_LINEAR (start 1, end 6), GL_EXP (density 0.35),
 * GL_EXP2 (density 0.3), each over a smooth-coloured plane.
 * Bottom row: GL_FRAGMENT_DEPTH on a plane receding from z_e = -1 to
 * z_e = -7 under gluPerspective (c = |z_e|, the approximation of the
 * eye distance that GL 1.5 allows and Mesa uses), with a translucent
 * triangle blended over it (fog before blending). Top row:
 * GL_FOG_COORDINATE with glFogCoordf per vertex (0 to 6) on a frontal
 * square (two triangles throughout, so that no quad decomposition
 * enters the comparison).
 * GL 1.5 sections 3.10 (fog, equations 3.24-3.26), 2.7 (glFogCoord).
 */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"

enum { CELL = 64, COLS = 3 };

static void set_mode(int i)
{
    static const GLfloat color[4] = {0.6f, 0.65f, 0.7f, 1.0f};
    glFogfv(GL_FOG_COLOR, color);
    if (i == 0) {
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 1.0f);
        glFogf(GL_FOG_END, 6.0f);
    } else if (i == 1) {
        glFogi(GL_FOG_MODE, GL_EXP);
        glFogf(GL_FOG_DENSITY, 0.35f);
    } else {
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.3f);
    }
}

int main(int argc, char **argv)
{
    int i;
    Harness h;
    harness_begin(&h, argc, argv, COLS * CELL, 2 * CELL);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_FOG);
    harness_check("setup");

    for (i = 0; i < COLS; i++) {
        harness_cell(i, 0, CELL, CELL);
        set_mode(i);
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(60.0, 1.0, 0.5, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.2f, 0.1f); glVertex3f(-1.0f, -1.0f, -1.0f);
        glColor3f(0.1f, 1.0f, 0.2f); glVertex3f(1.0f, -1.0f, -1.0f);
        glColor3f(0.2f, 0.1f, 1.0f); glVertex3f(3.0f, 2.0f, -7.0f);
        glColor3f(1.0f, 0.2f, 0.1f); glVertex3f(-1.0f, -1.0f, -1.0f);
        glColor3f(0.2f, 0.1f, 1.0f); glVertex3f(3.0f, 2.0f, -7.0f);
        glColor3f(1.0f, 1.0f, 0.2f); glVertex3f(-3.0f, 2.0f, -7.0f);
        glEnd();
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glBegin(GL_TRIANGLES);
        glColor4f(1.0f, 1.0f, 1.0f, 0.6f); glVertex3f(-0.6f, -0.4f, -1.5f);
        glColor4f(0.0f, 0.0f, 0.0f, 0.6f); glVertex3f(0.6f, -0.4f, -1.5f);
        glColor4f(1.0f, 0.0f, 1.0f, 0.6f); glVertex3f(0.0f, 1.5f, -5.0f);
        glEnd();
        glDisable(GL_BLEND);
        harness_check("depth cell");
    }
    harness_unit_ortho();
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    for (i = 0; i < COLS; i++) {
        harness_cell(i, 1, CELL, CELL);
        set_mode(i);
        glBegin(GL_TRIANGLES);
        glFogCoordf(0.0f); glColor3f(1.0f, 0.2f, 0.1f); glVertex2f(-1.0f, -1.0f);
        glFogCoordf(2.0f); glColor3f(0.1f, 1.0f, 0.2f); glVertex2f(1.0f, -1.0f);
        glFogCoordf(6.0f); glColor3f(0.2f, 0.1f, 1.0f); glVertex2f(1.0f, 1.0f);
        glFogCoordf(0.0f); glColor3f(1.0f, 0.2f, 0.1f); glVertex2f(-1.0f, -1.0f);
        glFogCoordf(6.0f); glColor3f(0.2f, 0.1f, 1.0f); glVertex2f(1.0f, 1.0f);
        glFogCoordf(4.0f); glColor3f(1.0f, 1.0f, 0.2f); glVertex2f(-1.0f, 1.0f);
        glEnd();
        harness_check("coordinate cell");
    }
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
