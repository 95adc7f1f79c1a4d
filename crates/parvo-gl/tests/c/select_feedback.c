/*
 * Selection, feedback and evaluators as text (GL 1.5 sections 5.1-5.3),
 * compared line for line with Mesa's by tests/mesa_diff.rs (a text program:
 * it writes text, not images, to its output file).
 *
 * A 100x100 viewport with identity matrices: window x = 50(x+1),
 * y = 50(y+1), z = (z+1)/2. Feedback values are printed to 2 decimals and
 * selection depths as their top 12 bits (Mesa scales in single precision),
 * so the text is exact where GL is.
 */
#include "harness.h"

static FILE *out;

static void print_feedback(const GLfloat *buf, GLint n, int per_vertex)
{
    fprintf(out, "feedback %d values\n", n);
    GLint k = 0;
    while (k < n) {
        int token = (int)buf[k++];
        int vertices = 0;
        switch (token) {
        case GL_POINT_TOKEN: fprintf(out, "POINT"); vertices = 1; break;
        case GL_LINE_TOKEN: fprintf(out, "LINE"); vertices = 2; break;
        /* GL_LINE_RESET_TOKEN marks a segment after a stipple reset; Mesa's
         * gallium feedback never emits it, so both print as LINE here
         * (tests/select_feedback.rs checks parvo's tokens exactly). */
        case GL_LINE_RESET_TOKEN: fprintf(out, "LINE"); vertices = 2; break;
        case GL_POLYGON_TOKEN: vertices = (int)buf[k++]; fprintf(out, "POLYGON %d", vertices); break;
        case GL_BITMAP_TOKEN: fprintf(out, "BITMAP"); vertices = 1; break;
        case GL_DRAW_PIXEL_TOKEN: fprintf(out, "DRAW_PIXEL"); vertices = 1; break;
        case GL_COPY_PIXEL_TOKEN: fprintf(out, "COPY_PIXEL"); vertices = 1; break;
        case GL_PASS_THROUGH_TOKEN: fprintf(out, "PASS_THROUGH %.2f\n", buf[k++]); continue;
        default: fprintf(out, "UNKNOWN %d\n", token); return;
        }
        for (int v = 0; v < vertices; v++) {
            fprintf(out, " (");
            for (int c = 0; c < per_vertex; c++)
                fprintf(out, c ? " %.2f" : "%.2f", buf[k++] + 0.0f);
            fprintf(out, ")");
        }
        fprintf(out, "\n");
    }
}

static void print_hits(const GLuint *buf, GLint hits)
{
    fprintf(out, "select %d hits\n", hits);
    GLint k = 0;
    for (GLint h = 0; h < hits; h++) {
        GLuint names = buf[k++];
        /* Rounded to 12 bits: Mesa scales by 2^32 - 1 in single precision. */
        unsigned zmin = (unsigned)(((unsigned long long)buf[k] + (1u << 19)) >> 20);
        unsigned zmax = (unsigned)(((unsigned long long)buf[k + 1] + (1u << 19)) >> 20);
        fprintf(out, "hit names=%u zmin=%u zmax=%u:", names, zmin, zmax);
        k += 2;
        for (GLuint i = 0; i < names; i++)
            fprintf(out, " %u", buf[k++]);
        fprintf(out, "\n");
    }
}

static void error(const char *what)
{
    fprintf(out, "%s: 0x%04x\n", what, (unsigned)glGetError());
}

static void vertex_list(GLenum mode, const GLfloat (*v)[3], int n)
{
    glBegin(mode);
    for (int i = 0; i < n; i++)
        glVertex3fv(v[i]);
    glEnd();
}

int main(int argc, char **argv)
{
    Harness h;
    harness_begin(&h, argc, argv, 100, 100);
    out = h.out;
    static GLfloat fb[4096];
    static GLuint sel[256];

    /* Feedback: points, a strip, a clipped GL_LINES segment, a triangle,
     * a pass-through and the pixel tokens (section 5.3). */
    glFeedbackBuffer(4096, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    glColor4f(1, 0, 0, 1);
    static const GLfloat pts[2][3] = {{0, 0, 0}, {2, 0, 0}};
    vertex_list(GL_POINTS, pts, 2);
    glColor4f(0, 1, 0, 0.5f);
    static const GLfloat strip[3][3] = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0.5f}, {0.5f, 0.5f, -0.5f}};
    vertex_list(GL_LINE_STRIP, strip, 3);
    static const GLfloat seg[2][3] = {{0, 0, 0}, {2, 0, 0}};
    vertex_list(GL_LINES, seg, 2);
    glColor4f(0, 0, 1, 1);
    static const GLfloat tri[3][3] = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0.5f}};
    vertex_list(GL_TRIANGLES, tri, 3);
    glPassThrough(7.5f);
    glRasterPos2f(0, 0);
    glBitmap(0, 0, 0, 0, 10, 5, NULL);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    print_feedback(fb, glRenderMode(GL_RENDER), 7);

    /* 4D_COLOR_TEXTURE: w is the clip w, texture unit 0 after its matrix. */
    glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    glTexCoord2f(0.5f, 0.25f);
    glBegin(GL_POINTS);
    glVertex4f(0, 1, 0, 2);
    glEnd();
    print_feedback(fb, glRenderMode(GL_RENDER), 12);

    /* Overflow: -1 (section 5.3). */
    glFeedbackBuffer(5, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    vertex_list(GL_POINTS, pts, 1);
    fprintf(out, "feedback overflow: %d\n", glRenderMode(GL_RENDER));

    /* Evaluators into feedback: a cubic over [2, 4] on a grid of 4
     * (section 5.1). */
    static const GLfloat ctrl[4][3] = {
        {-0.8f, -0.6f, 0}, {-0.2f, 0.9f, 0.5f}, {0.4f, -0.7f, -0.5f}, {0.9f, 0.3f, 0.25f}};
    glMap1f(GL_MAP1_VERTEX_3, 2, 4, 3, 4, &ctrl[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(4, 2, 4);
    glFeedbackBuffer(4096, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh1(GL_POINT, 0, 4);
    glBegin(GL_POINTS);
    glEvalCoord1f(3.3f);
    glEvalPoint1(1);
    glEnd();
    print_feedback(fb, glRenderMode(GL_RENDER), 3);
    GLint order = 0, max_order = 0;
    GLfloat domain[2];
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, domain);
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max_order);
    fprintf(out, "order %d domain %.2f %.2f max order %d\n", order, domain[0], domain[1], max_order);
    glDisable(GL_MAP1_VERTEX_3);

    /* Selection: a triangle through the near plane, a point, a culled
     * triangle, a line (section 5.2). */
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    static const GLfloat near_tri[3][3] = {{-0.5f, -0.5f, -2}, {0.5f, -0.5f, 0.5f}, {0, 0.5f, 0.5f}};
    vertex_list(GL_TRIANGLES, near_tri, 3);
    glLoadName(2);
    static const GLfloat sel_pts[2][3] = {{0, 0, 0.2f}, {0, 3, 0}};
    vertex_list(GL_POINTS, sel_pts, 2);
    glLoadName(3);
    glEnable(GL_CULL_FACE);
    static const GLfloat cw[3][3] = {{0, 0, 0}, {0, 0.5f, 0}, {0.5f, 0, 0}};
    vertex_list(GL_TRIANGLES, cw, 3);
    glDisable(GL_CULL_FACE);
    glPushName(4);
    static const GLfloat line[2][3] = {{0, 0, -0.5f}, {0.5f, 0, 0.5f}};
    vertex_list(GL_LINES, line, 2);
    GLint depth = -1;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    fprintf(out, "name stack depth %d\n", depth);
    print_hits(sel, glRenderMode(GL_RENDER));

    glSelectBuffer(3, sel);
    glRenderMode(GL_SELECT);
    glPushName(9);
    vertex_list(GL_POINTS, pts, 1);
    fprintf(out, "select overflow: %d\n", glRenderMode(GL_RENDER));

    /* Errors. */
    glRenderMode(GL_SELECT);
    glPopName();
    error("glPopName on an empty stack");
    glLoadName(1);
    error("glLoadName on an empty stack");
    glSelectBuffer(3, sel);
    error("glSelectBuffer in GL_SELECT");
    /* (glRenderMode inside glBegin: GL_INVALID_OPERATION in parvo, as
     * GL 1.5 section 2.6.3 says; Mesa accepts it. Checked in
     * tests/select_feedback.rs.) */
    glRenderMode(GL_RENDER);
    glRenderMode(0x1234);
    error("glRenderMode(bad)");
    glFeedbackBuffer(8, 0x1234, fb);
    error("glFeedbackBuffer(bad type)");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &ctrl[0][0]);
    error("glMap1f order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, max_order + 1, &ctrl[0][0]);
    error("glMap1f order past the maximum");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, &ctrl[0][0]);
    error("glMap1f stride 2");
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, &ctrl[0][0]);
    error("glMap1f u1 = u2");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &ctrl[0][0]);
    error("glMap2f with a MAP1 target");
    glMapGrid1f(0, 0, 1);
    error("glMapGrid1f n = 0");
    glEvalMesh1(GL_FILL, 0, 1);
    error("glEvalMesh1(GL_FILL)");
    glGetMapiv(GL_MAP2_VERTEX_3, 0x1234, &order);
    error("glGetMapiv(bad query)");
    return harness_end(&h);
}
