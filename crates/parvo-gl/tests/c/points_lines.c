/*
 * Points and lines (GL 1.5 §2.6.1-2.6.2, §2.12, §3.3, §3.4, §3.5.4-3.5.5):
 *   0  a wire cube (GL_LINE_LOOP faces, GL_LINES edges) and a wire sphere
 *      (GL_LINE_STRIP parallels and meridians) in perspective, smooth colours
 *   1  glPolygonMode(GL_LINE) on a tessellated sphere with back faces culled,
 *      GL_POINT on another, front GL_FILL / back GL_LINE on a third
 *   2  wide lines (widths 1-6) at many angles, and line stipple: patterns,
 *      factors, the counter reset per GL_LINES segment and continued along a
 *      GL_LINE_STRIP / GL_LINE_LOOP
 *   3  aliased points of sizes 1-8 at fractional positions
 *   4  smooth points and smooth lines with blending (not compared: see the
 *      per-image rule in tests/mesa_diff.rs)
 *   5  a textured line strip and textured points (GL_NEAREST), flat-shaded
 *      lines (the provoking vertex is each segment's second)
 *   6  point size attenuation near the view axis (GL_POINT_DISTANCE_ATTENUATION,
 *      GL_POINT_SIZE_MIN/MAX)
 *   7  glPolygonStipple, and edge flags under GL_LINE and GL_POINT
 * Coordinates avoid exact ties of the diamond-exit rule, where
 * implementations may differ.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "harness.h"
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define W 192
#define H 192

static void perspective_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.1, 2.3, 4.2, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void window_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void wire_cube(float s)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    int i;
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 4; i++) {
        glColor3f(1.0f, 0.3f + 0.2f * i, 0.2f);
        glVertex3f(s * v[i][0], s * v[i][1], s * v[i][2]);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (i = 4; i < 8; i++) {
        glColor3f(0.2f, 0.3f + 0.2f * (i - 4), 1.0f);
        glVertex3f(s * v[i][0], s * v[i][1], s * v[i][2]);
    }
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 4; i++) {
        glColor3f(1.0f, 1.0f, 0.2f);
        glVertex3f(s * v[i][0], s * v[i][1], s * v[i][2]);
        glColor3f(0.2f, 1.0f, 0.2f);
        glVertex3f(s * v[i + 4][0], s * v[i + 4][1], s * v[i + 4][2]);
    }
    glEnd();
}

static void wire_sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 1; i < stacks; i++) {
        float phi = (float)M_PI * i / stacks - (float)M_PI / 2;
        glBegin(GL_LINE_LOOP);
        for (j = 0; j < slices; j++) {
            float th = 2.0f * (float)M_PI * j / slices;
            glColor3f(0.5f + 0.5f * cosf(th), 0.5f + 0.5f * sinf(phi), 0.8f);
            glVertex3f(r * cosf(phi) * cosf(th), r * sinf(phi), r * cosf(phi) * sinf(th));
        }
        glEnd();
    }
    for (j = 0; j < slices; j++) {
        float th = 2.0f * (float)M_PI * j / slices;
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= stacks; i++) {
            float phi = (float)M_PI * i / stacks - (float)M_PI / 2;
            glColor3f(0.9f, 0.5f + 0.5f * sinf(phi), 0.5f + 0.5f * cosf(th));
            glVertex3f(r * cosf(phi) * cosf(th), r * sinf(phi), r * cosf(phi) * sinf(th));
        }
        glEnd();
    }
}

static void solid_sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        float p0 = (float)M_PI * i / stacks - (float)M_PI / 2;
        float p1 = (float)M_PI * (i + 1) / stacks - (float)M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float th = 2.0f * (float)M_PI * j / slices;
            glColor3f(0.5f + 0.5f * cosf(th), 0.5f + 0.5f * sinf(p1), 0.6f);
            glVertex3f(r * cosf(p1) * cosf(th), r * sinf(p1), -r * cosf(p1) * sinf(th));
            glColor3f(0.5f + 0.5f * cosf(th), 0.5f + 0.5f * sinf(p0), 0.6f);
            glVertex3f(r * cosf(p0) * cosf(th), r * sinf(p0), -r * cosf(p0) * sinf(th));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Harness h;
    int i, k;
    harness_begin(&h, argc, argv, W, H);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);

    /* 0: wire shapes in perspective. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(0, 0, W / 2, H);
    perspective_view();
    wire_cube(0.9f);
    glViewport(W / 2, 0, W / 2, H);
    wire_sphere(1.2f, 14, 9);
    glViewport(0, 0, W, H);
    harness_check("wire shapes");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 1: polygon modes on a tessellated sphere. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    perspective_view();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glViewport(0, H / 2, W / 2, H / 2);
    solid_sphere(1.3f, 16, 10);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glViewport(W / 2, H / 2, W / 2, H / 2);
    solid_sphere(1.3f, 16, 10);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glViewport(0, 0, W / 2, H / 2);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, 0.3f);
    solid_sphere(1.3f, 12, 8);
    glDisable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(0, 0, W, H);
    harness_check("polygon modes");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 2: wide and stippled lines. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    window_ortho();
    for (k = 0; k < 6; k++) {
        float cx = 16.37f + 31.0f * k, cy = 150.21f;
        glLineWidth((float)(k + 1));
        glBegin(GL_LINES);
        for (i = 0; i < 8; i++) {
            float a = (float)M_PI * i / 8 + 0.13f;
            glColor3f(1.0f, 0.2f + 0.1f * i, 0.3f);
            glVertex2f(cx, cy);
            glColor3f(0.2f, 0.4f, 1.0f);
            glVertex2f(cx + 13.0f * cosf(a), cy + 35.0f * sinf(a));
        }
        glEnd();
    }
    glLineWidth(1.0f);
    glEnable(GL_LINE_STIPPLE);
    for (k = 0; k < 4; k++) {
        static const GLushort pat[4] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47};
        glLineStipple(k + 1, pat[k]);
        glColor3f(1.0f, 1.0f, 0.3f);
        glBegin(GL_LINES);
        glVertex2f(6.3f, 100.4f - 9.0f * k);
        glVertex2f(90.6f, 103.7f - 9.0f * k);
        glVertex2f(96.3f, 100.4f - 9.0f * k);
        glVertex2f(186.6f, 98.9f - 9.0f * k);
        glEnd();
    }
    glLineStipple(2, 0x3F07);
    glLineWidth(3.0f);
    glColor3f(0.3f, 1.0f, 0.6f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++)
        glVertex2f(8.4f + 28.3f * i, 40.3f + ((i & 1) ? 19.6f : 0.0f));
    glEnd();
    glLineWidth(2.0f);
    glColor3f(1.0f, 0.5f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(20.3f, 8.4f);
    glVertex2f(170.6f, 12.2f);
    glVertex2f(150.2f, 30.7f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    glLineWidth(1.0f);
    harness_check("wide and stippled lines");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 3: aliased points. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    window_ortho();
    for (k = 1; k <= 8; k++) {
        glPointSize((float)k);
        glBegin(GL_POINTS);
        for (i = 0; i < 8; i++) {
            glColor3f(0.3f + 0.09f * k, 1.0f - 0.1f * i, 0.5f);
            glVertex2f(12.0f + 22.0f * i + 0.11f * i + 0.03f, 10.0f + 22.0f * k + 0.07f * k + 0.13f * i);
        }
        glEnd();
    }
    glPointSize(1.0f);
    harness_check("aliased points");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* 4: smooth points and lines with blending. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    window_ortho();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_POINT_SMOOTH);
    for (k = 1; k <= 6; k++) {
        glPointSize(2.0f * k + 0.5f);
        glBegin(GL_POINTS);
        glColor3f(1.0f, 0.8f, 0.3f);
        glVertex2f(16.3f + 29.0f * (k - 1), 170.6f);
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    for (k = 0; k < 10; k++) {
        float a = (float)M_PI * k / 10 + 0.05f;
        glLineWidth(1.0f + 0.5f * (k % 4));
        glBegin(GL_LINES);
        glColor3f(0.4f, 1.0f, 0.8f);
        glVertex2f(96.0f, 80.0f);
        glVertex2f(96.0f + 80.0f * cosf(a), 80.0f + 70.0f * sinf(a));
        glEnd();
    }
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_BLEND);
    glLineWidth(1.0f);
    glPointSize(1.0f);
    harness_check("smooth points and lines");
    harness_write_framebuffer(&h, IMAGE_NOT_COMPARED);

    /* 5: textured lines and points, flat-shaded lines. */
    {
        GLubyte tex[16 * 16 * 4];
        GLuint name;
        harness_checker(tex, 16, 4);
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        harness_tex_params(GL_REPEAT, GL_NEAREST);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        window_ortho();
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glLineWidth(3.0f);
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < 5; i++) {
            glTexCoord2f(0.37f * i + 0.05f, 0.21f * i + 0.1f);
            glVertex2f(10.3f + 42.1f * i, 120.4f + ((i & 1) ? 30.3f : 0.0f));
        }
        glEnd();
        glLineWidth(1.0f);
        glPointSize(5.0f);
        glBegin(GL_POINTS);
        for (i = 0; i < 8; i++) {
            glTexCoord2f(0.125f * i + 0.06f, 0.3f + 0.07f * i);
            glVertex2f(14.2f + 22.3f * i, 90.4f);
        }
        glEnd();
        glPointSize(1.0f);
        glDisable(GL_TEXTURE_2D);
        glShadeModel(GL_FLAT);
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < 6; i++) {
            glColor3f((i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.3f, (i & 4) ? 1.0f : 0.4f);
            glVertex2f(12.2f + 33.3f * i, 40.3f + ((i & 1) ? 25.6f : 0.0f));
        }
        glEnd();
        glShadeModel(GL_SMOOTH);
        glDeleteTextures(1, &name);
        harness_check("textured lines and points");
        harness_write_framebuffer(&h, IMAGE_COMPARED);
    }

    /* 6: point size attenuation near the view axis. */
    {
        static const GLfloat att[3] = {0.0f, 0.0f, 1.0f};
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.02, 0.02, -0.02, 0.02, 0.5, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
        glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
        glPointParameterf(GL_POINT_SIZE_MAX, 30.0f);
        glPointSize(120.0f);
        glBegin(GL_POINTS);
        for (k = 0; k < 12; k++) {
            float z = -3.0f - 4.0f * k;
            float x = 0.015f * z * ((k % 4) - 1.5f) / 2.0f;
            float y = 0.012f * z * ((k / 4) - 1.0f);
            glColor3f(1.0f - 0.07f * k, 0.4f + 0.05f * k, 0.6f);
            glVertex3f(x, y, z);
        }
        glEnd();
        glPointSize(1.0f);
        {
            static const GLfloat one[3] = {1.0f, 0.0f, 0.0f};
            glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, one);
        }
        glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
        harness_check("point attenuation");
        harness_write_framebuffer(&h, IMAGE_COMPARED);
    }

    /* 7: polygon stipple, edge flags. */
    {
        GLubyte stipple[128];
        for (i = 0; i < 128; i++)
            stipple[i] = (GLubyte)((i / 4) % 3 == 0 ? 0xF0 : ((i / 4) % 3 == 1 ? 0x3C : 0x81));
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        window_ortho();
        glPolygonStipple(stipple);
        glEnable(GL_POLYGON_STIPPLE);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.6f, 0.2f);
        glVertex2f(5.0f, 100.0f);
        glVertex2f(90.0f, 110.0f);
        glVertex2f(40.0f, 185.0f);
        glEnd();
        glDisable(GL_POLYGON_STIPPLE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glColor3f(0.3f, 1.0f, 0.4f);
        glBegin(GL_POLYGON);
        glEdgeFlag(GL_TRUE);
        glVertex2f(110.3f, 110.4f);
        glEdgeFlag(GL_FALSE);
        glVertex2f(180.6f, 115.2f);
        glEdgeFlag(GL_TRUE);
        glVertex2f(170.2f, 180.7f);
        glEdgeFlag(GL_FALSE);
        glVertex2f(120.1f, 170.3f);
        glEnd();
        glEdgeFlag(GL_TRUE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(3.0f);
        glBegin(GL_QUADS);
        glEdgeFlag(GL_TRUE);
        glVertex2f(20.3f, 20.4f);
        glEdgeFlag(GL_FALSE);
        glVertex2f(80.6f, 22.2f);
        glEdgeFlag(GL_TRUE);
        glVertex2f(78.2f, 80.7f);
        glVertex2f(22.1f, 76.3f);
        glEnd();
        glEdgeFlag(GL_TRUE);
        glPointSize(1.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        harness_check("stipple and edge flags");
        harness_write_framebuffer(&h, IMAGE_COMPARED);
    }
    return harness_end(&h);
}
