/*
 * Display lists and the GL 1.5 geometry helpers. Cells, bottom row then
 * top row, 64x64 each:
 *  0. nested lists: a list that pushes the matrix and calls a triangle
 *     list three times under rotations, itself called from a third list
 *     compiled with GL_COMPILE_AND_EXECUTE (drawn once while compiling,
 *     the cell cleared, then called);
 *  1. glCallLists with glListBase: ten square lists called through
 *     GL_UNSIGNED_BYTE, GL_BYTE (a negative offset), GL_SHORT, GL_INT,
 *     GL_FLOAT, GL_2_BYTES, GL_3_BYTES and GL_4_BYTES name arrays, one row
 *     per type;
 *  2. glRectf, glRecti, glRects, glRectdv, one compiled into a list;
 *  3. glInterleavedArrays: GL_C4UB_V2F, GL_C3F_V3F, GL_C4F_N3F_V3F and
 *     GL_T2F_C4UB_V3F (textured, GL_MODULATE), each glDrawArrays(GL_QUADS);
 *  4. glPushAttrib/glPopAttrib round trips: blending, the current colour,
 *     polygon mode and the enables changed between push and pop (some of
 *     it compiled into a list), the same square drawn before and after;
 *  5. arrays and indices from buffer objects: positions and colours in one
 *     GL_ARRAY_BUFFER at offsets, indices in a GL_ELEMENT_ARRAY_BUFFER,
 *     colours rewritten through glMapBuffer, glBufferSubData;
 *  6. glTexImage2D compiled into a list with unpack modes (row length,
 *     skips, alignment) that are reset and whose memory is overwritten
 *     before the list runs;
 *  7. glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements and
 *     glArrayElement compiled into a list, the arrays changed before it
 *     runs.
 * Colours are constant per quad, so how a quad is split cannot show.
 * GL 1.5 sections 5.4 (display lists), 2.8 (vertex arrays,
 * InterleavedArrays, DrawRangeElements, MultiDraw*), 2.9 (buffer objects),
 * 2.10 (Rect), 6.1.14 (attribute stacks).
 */
#define GL_GLEXT_PROTOTYPES
#include "harness.h"
#include <GL/glext.h>

enum { CELL = 64 };

/* A square of side s at (x, y), in colour (r, g, b). */
static void square(float x, float y, float s, float r, float g, float b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + s, y);
    glVertex2f(x + s, y + s);
    glVertex2f(x, y + s);
    glEnd();
}

static void nested_lists(void)
{
    GLuint tri = glGenLists(3);
    GLuint star = tri + 1, top = tri + 2;
    int k;
    glNewList(tri, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.1f);
    glVertex2f(0.0f, 0.0f);
    glColor3f(0.2f, 0.9f, 0.3f);
    glVertex2f(0.8f, 0.1f);
    glColor3f(0.1f, 0.2f, 1.0f);
    glVertex2f(0.3f, 0.7f);
    glEnd();
    glEndList();
    glNewList(star, GL_COMPILE);
    glPushMatrix();
    for (k = 0; k < 3; k++) {
        glRotatef(120.0f, 0.0f, 0.0f, 1.0f);
        glCallList(tri);
    }
    glPopMatrix();
    glEndList();
    glNewList(top, GL_COMPILE_AND_EXECUTE);
    glScalef(0.9f, 0.9f, 1.0f);
    glCallList(star);
    glEndList();
    harness_clear_cell(0, 0, CELL, CELL);
    glLoadIdentity();
    glCallList(top);
    glLoadIdentity();
    /* An undefined list and a deleted one draw nothing. */
    glCallList(top + 100);
    glDeleteLists(tri, 1);
    glCallList(tri);
}

static void call_lists_types(void)
{
    GLuint base = glGenLists(10);
    static const GLubyte ub[3] = {0, 4, 9};
    static const GLbyte b[3] = {-1, 1, 3};
    static const GLshort sh[3] = {2, 5, 7};
    static const GLint in[3] = {8, 6, 1};
    static const GLfloat fl[3] = {3.0f, 0.0f, 9.0f};
    static const GLubyte two[6] = {0, 5, 0, 2, 0, 8};
    static const GLubyte three[9] = {0, 0, 1, 0, 0, 4, 0, 0, 6};
    static const GLubyte four[12] = {0, 0, 0, 9, 0, 0, 0, 3, 0, 0, 0, 0};
    const void *names[8] = {ub, b, sh, in, fl, two, three, four};
    static const GLenum types[8] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_INT,
                                    GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
    int k;
    for (k = 0; k < 10; k++) {
        glNewList(base + (GLuint)k, GL_COMPILE);
        /* Each list draws a square and moves right. */
        square(-1.0f, 0.0f, 0.2f, 0.1f + 0.09f * k, 1.0f - 0.09f * k, (k & 1) ? 1.0f : 0.2f);
        glTranslatef(0.25f, 0.0f, 0.0f);
        glEndList();
    }
    for (k = 0; k < 8; k++) {
        glLoadIdentity();
        glTranslatef(0.05f, -1.0f + 0.25f * k, 0.0f);
        glListBase(types[k] == GL_BYTE ? base + 1 : base);
        glCallLists(3, types[k], names[k]);
    }
    glListBase(0);
    glLoadIdentity();
}

static void rects(void)
{
    static const GLdouble a[2] = {0.1, 0.1}, c[2] = {0.9, 0.9};
    GLuint l = glGenLists(1);
    glColor3f(0.9f, 0.2f, 0.2f);
    glRectf(-0.9f, -0.9f, -0.1f, -0.1f);
    glColor3f(0.2f, 0.9f, 0.2f);
    glPushMatrix();
    glScalef(0.1f, 0.1f, 1.0f);
    glRecti(1, -9, 9, -1);
    glPopMatrix();
    glColor3f(0.2f, 0.2f, 0.9f);
    glRectdv(a, c);
    glNewList(l, GL_COMPILE);
    glColor3f(0.9f, 0.9f, 0.2f);
    glPushMatrix();
    glScalef(0.1f, 0.1f, 1.0f);
    glRects(-9, 9, -1, 1); /* reversed corners */
    glPopMatrix();
    glEndList();
    glCallList(l);
}

static void interleaved(GLuint tex)
{
    struct { GLubyte c[4]; GLfloat v[2]; } c4ub_v2f[4] = {
        {{255, 60, 60, 255}, {-0.9f, -0.9f}}, {{255, 60, 60, 255}, {-0.1f, -0.9f}},
        {{255, 60, 60, 255}, {-0.1f, -0.1f}}, {{255, 60, 60, 255}, {-0.9f, -0.1f}}};
    static const GLfloat c3f_v3f[4 * 6] = {
        0.2f, 0.8f, 0.3f, 0.1f, -0.9f, 0.0f,  0.2f, 0.8f, 0.3f, 0.9f, -0.9f, 0.0f,
        0.2f, 0.8f, 0.3f, 0.9f, -0.1f, 0.0f,  0.2f, 0.8f, 0.3f, 0.1f, -0.1f, 0.0f};
    static const GLfloat c4f_n3f_v3f[4 * 10] = {
        0.3f, 0.3f, 1.0f, 1.0f, 0, 0, 1, -0.9f, 0.1f, 0.0f,
        0.3f, 0.3f, 1.0f, 1.0f, 0, 0, 1, -0.1f, 0.1f, 0.0f,
        0.3f, 0.3f, 1.0f, 1.0f, 0, 0, 1, -0.1f, 0.9f, 0.0f,
        0.3f, 0.3f, 1.0f, 1.0f, 0, 0, 1, -0.9f, 0.9f, 0.0f};
    struct { GLfloat t[2]; GLubyte c[4]; GLfloat v[3]; } t2f_c4ub_v3f[4] = {
        {{0, 0}, {255, 255, 200, 255}, {0.1f, 0.1f, 0}}, {{2, 0}, {255, 255, 200, 255}, {0.9f, 0.1f, 0}},
        {{2, 2}, {255, 255, 200, 255}, {0.9f, 0.9f, 0}}, {{0, 2}, {255, 255, 200, 255}, {0.1f, 0.9f, 0}}};
    glInterleavedArrays(GL_C4UB_V2F, sizeof c4ub_v2f[0], c4ub_v2f);
    glDrawArrays(GL_QUADS, 0, 4);
    glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, c4f_n3f_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glInterleavedArrays(GL_T2F_C4UB_V3F, sizeof t2f_c4ub_v3f[0], t2f_c4ub_v3f);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisable(GL_TEXTURE_2D);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

static void push_attrib(void)
{
    GLuint l = glGenLists(1);
    glColor3f(0.8f, 0.4f, 0.1f);
    square(-0.9f, -0.9f, 0.8f, 0.8f, 0.4f, 0.1f);
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT | GL_CURRENT_BIT | GL_POLYGON_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0.1f, 0.1f, 0.5f);
    glPopAttrib();
    /* Blending, the line mode and the colour are gone: an opaque square in
     * the colour current before the push. */
    glBegin(GL_QUADS);
    glVertex2f(0.1f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.9f, -0.1f);
    glVertex2f(0.1f, -0.1f);
    glEnd();
    /* Compiled: the list blends one square, then its pop ends the blending. */
    glNewList(l, GL_COMPILE);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    square(-0.9f, 0.1f, 0.8f, 0.3f, 0.3f, 0.6f);
    glPopAttrib();
    glEndList();
    square(-0.9f, 0.1f, 0.8f, 0.4f, 0.2f, 0.1f);
    glCallList(l);
    square(0.1f, 0.1f, 0.8f, 0.4f, 0.2f, 0.1f);
    square(0.3f, 0.3f, 0.4f, 0.1f, 0.3f, 0.6f);
}

static void buffer_objects(void)
{
    GLuint bufs[2];
    static const GLfloat pos[8 * 2] = {-0.9f, -0.9f, 0.9f, -0.9f, 0.9f, -0.1f, -0.9f, -0.1f,
                                       -0.9f, 0.1f,  0.9f, 0.1f,  0.9f, 0.9f,  -0.9f, 0.9f};
    static const GLubyte col[8 * 4] = {200, 50, 50, 255, 200, 50, 50, 255, 200, 50, 50, 255,
                                       200, 50, 50, 255, 0, 0, 0, 255, 0, 0, 0, 255,
                                       0, 0, 0, 255, 0, 0, 0, 255};
    static const GLushort idx[12] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
    static const GLubyte blue[4] = {40, 90, 230, 255};
    GLubyte *mapped;
    int k;
    glGenBuffers(2, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, 64 + sizeof pos + sizeof col, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 64, sizeof pos, pos);
    glBufferSubData(GL_ARRAY_BUFFER, 64 + sizeof pos, sizeof col, col);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)64);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)(64 + sizeof pos));
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    /* The upper quad's colours through a mapping. */
    mapped = (GLubyte *)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (mapped)
        for (k = 4; k < 8; k++)
            memcpy(mapped + 64 + sizeof pos + 4 * k, blue, 4);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, (const GLvoid *)0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDeleteBuffers(2, bufs);
}

static void compiled_tex_image(void)
{
    /* A 4x4 RGB image inside rows of 6 pixels, 1 row and 1 pixel skipped. */
    static GLubyte img[7 * 6 * 3];
    GLuint l = glGenLists(1), tex;
    int k;
    for (k = 0; k < (int)sizeof img; k++)
        img[k] = (GLubyte)(k * 37 % 251);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glNewList(l, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    glEndList();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    memset(img, 255, sizeof img);
    glCallList(l);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(1, 0);
    glVertex2f(0.8f, -0.8f);
    glTexCoord2f(1, 1);
    glVertex2f(0.8f, 0.8f);
    glTexCoord2f(0, 1);
    glVertex2f(-0.8f, 0.8f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDeleteTextures(1, &tex);
}

static void range_and_multi(void)
{
    static GLfloat pos[16 * 2];
    static GLubyte col[16 * 4];
    static const GLubyte idx[4] = {0, 1, 2, 3};
    static const GLushort idx2[4] = {8, 9, 10, 11};
    const GLvoid *ptrs[2];
    GLint first[2] = {4, 12};
    GLsizei count[2] = {4, 4}, ecount[2] = {4, 4};
    GLuint l = glGenLists(1);
    int q, k;
    for (q = 0; q < 4; q++) {
        float x = -0.9f + 0.9f * (q & 1), y = -0.9f + 0.9f * (q >> 1);
        for (k = 0; k < 4; k++) {
            int v = 4 * q + k;
            pos[2 * v] = x + ((k == 1 || k == 2) ? 0.8f : 0.0f);
            pos[2 * v + 1] = y + (k >= 2 ? 0.8f : 0.0f);
            col[4 * v] = (GLubyte)(60 * q + 40);
            col[4 * v + 1] = (GLubyte)(220 - 50 * q);
            col[4 * v + 2] = (GLubyte)(q & 1 ? 230 : 60);
            col[4 * v + 3] = 255;
        }
    }
    ptrs[0] = idx;
    ptrs[1] = idx2;
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawRangeElements(GL_QUADS, 0, 3, 4, GL_UNSIGNED_BYTE, idx);
    glMultiDrawArrays(GL_QUADS, first, count, 2);
    /* The same compiled (shifted a little), then the arrays trashed. */
    glNewList(l, GL_COMPILE);
    glTranslatef(0.05f, 0.05f, 0.0f);
    glMultiDrawElements(GL_QUADS, ecount, GL_UNSIGNED_SHORT, ptrs + 1, 1);
    glScalef(0.5f, 0.5f, 1.0f);
    glBegin(GL_QUADS);
    for (k = 4; k < 8; k++)
        glArrayElement(k);
    glEnd();
    glEndList();
    memset(pos, 0, sizeof pos);
    memset(col, 0, sizeof col);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    (void)ecount;
    (void)ptrs;
    glCallList(l);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static GLubyte texels[8 * 8 * 4];
    GLuint tex;
    Harness h;
    harness_begin(&h, argc, argv, 4 * CELL, 2 * CELL);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_unit_ortho();
    harness_checker(texels, 8, 2);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    harness_tex_params(GL_REPEAT, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    harness_check("setup");

    harness_cell(0, 0, CELL, CELL);
    nested_lists();
    harness_check("nested lists");
    harness_cell(1, 0, CELL, CELL);
    call_lists_types();
    harness_check("glCallLists");
    harness_cell(2, 0, CELL, CELL);
    rects();
    harness_check("glRect");
    harness_cell(3, 0, CELL, CELL);
    interleaved(tex);
    harness_check("glInterleavedArrays");
    harness_cell(0, 1, CELL, CELL);
    push_attrib();
    harness_check("glPushAttrib");
    harness_cell(1, 1, CELL, CELL);
    buffer_objects();
    harness_check("buffer objects");
    harness_cell(2, 1, CELL, CELL);
    compiled_tex_image();
    harness_check("compiled glTexImage2D");
    harness_cell(3, 1, CELL, CELL);
    range_and_multi();
    harness_check("range and multi draws");

    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
