/*
 * The colour sum without lighting, and the fog coordinate and secondary
 * colour arrays. A checkerboard texture under GL_MODULATE on each cell.
 * Cell 0: glSecondaryColor3f per vertex, GL_COLOR_SUM off (ignored).
 * Cell 1: the same with GL_COLOR_SUM on (added after texturing, clamped).
 * Cell 2: flat shading with GL_COLOR_SUM (the provoking vertex's).
 * Cell 3: glSecondaryColorPointer (GL_UNSIGNED_BYTE) and glFogCoordPointer
 * (GL_FLOAT) with glDrawArrays, linear fog over GL_FOG_COORDINATE.
 * Cell 4: the same through glArrayElement, GL_EXP2.
 * All as triangles (no quad decomposition enters the comparison). In the
 * fogged cells the sum stays below 1: GL 1.5 §3.9 clamps the sum before
 * fog, while Mesa 22.3.6 fogs the unclamped sum (parvo follows the spec;
 * tests/ffi_fragops.rs checks it).
 * GL 1.5 sections 2.7 (glSecondaryColor, glFogCoord), 2.8 (arrays),
 * 3.9 (colour sum), 3.10 (fog).
 */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"

enum { CELL = 48, COLS = 5 };

static const GLfloat pos[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
static const GLfloat tc[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
static const GLfloat sec[6][3] = {{0.6f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, {0.0f, 0.0f, 0.7f},
                                  {0.6f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.7f}, {0.4f, 0.4f, 0.0f}};
static const GLubyte sec_ub[6][3] = {{150, 0, 0}, {0, 120, 40}, {10, 0, 150},
                                     {150, 0, 0}, {10, 0, 150}, {90, 90, 0}};
static const GLfloat fogc[6] = {0.0f, 2.0f, 5.0f, 0.0f, 5.0f, 3.0f};

static void immediate(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        glColor4f(0.3f + 0.1f * i, 0.5f, 0.8f - 0.1f * i, 1.0f);
        glSecondaryColor3fv(sec[i]);
        glTexCoord2fv(tc[i]);
        glVertex2fv(pos[i]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.9f, 0.8f, 0.3f, 1.0f};
    GLubyte checker[16 * 16 * 4];
    GLuint tex;
    int i;
    Harness h;
    harness_begin(&h, argc, argv, COLS * CELL, CELL);
    harness_checker(checker, 16, 4);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    harness_unit_ortho();
    harness_check("setup");

    harness_cell(0, 0, CELL, CELL);
    immediate();
    glEnable(GL_COLOR_SUM);
    harness_cell(1, 0, CELL, CELL);
    immediate();
    harness_cell(2, 0, CELL, CELL);
    glShadeModel(GL_FLAT);
    immediate();
    glShadeModel(GL_SMOOTH);
    harness_check("immediate");

    glColor4f(0.3f, 0.35f, 0.3f, 1.0f);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glTexCoordPointer(2, GL_FLOAT, 0, tc);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec_ub);
    glFogCoordPointer(GL_FLOAT, 0, fogc);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 6.0f);
    harness_cell(3, 0, CELL, CELL);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.35f);
    harness_cell(4, 0, CELL, CELL);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++)
        glArrayElement(i);
    glEnd();
    harness_check("arrays");
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
