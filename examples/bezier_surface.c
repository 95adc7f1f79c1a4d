/*
 * bezier_surface.c - a surface made of bicubic Bezier patches, evaluated by GL.
 *
 * What it shows
 *   A rolling piece of cloth over a table: a 3x3 array of bicubic Bezier
 *   patches (16 control points each, neighbours sharing their edge rows so
 *   that the surface is continuous), given to GL with glMap2f and drawn
 *   with glMapGrid2f + glEvalMesh2(GL_FILL). Nothing about the surface is
 *   computed here except the control points:
 *
 *     GL_MAP2_VERTEX_3         the positions (Bernstein polynomials in u, v);
 *     GL_AUTO_NORMAL           the normals, from GL's own partial
 *                              derivatives dp/du x dp/dv, for GL lighting
 *                              (two lights, a shiny material). With u along
 *                              x and v along y the normals point up, to the
 *                              viewer; glEvalMesh2's quad strips then wind
 *                              clockwise on the screen, so the cloth is lit
 *                              one-sided (two-sided lighting would light
 *                              those back faces with -n);
 *     GL_MAP2_TEXTURE_COORD_2  the texture coordinates: a bilinear map per
 *                              patch so that a tartan texture (made here,
 *                              GL_REPEAT, GL_LINEAR) runs across the whole
 *                              cloth, modulating the lit colour.
 *
 *   Above the cloth, the control net of the middle patch is drawn as lines
 *   and points, and a glMap1f curve (GL_MAP1_VERTEX_3 with GL_MAP1_COLOR_4)
 *   is drawn with glEvalMesh1(GL_LINE) through the air: a cubic whose
 *   colour runs from red to blue along it.
 *
 * GL sections used (GL 1.5 numbering)
 *   §5.1 evaluators (glMap1, glMap2, glMapGrid, glEvalMesh, GL_AUTO_NORMAL),
 *   §2.14 lighting, §3.8.8 GL_LINEAR, §3.13 GL_MODULATE; GLU 1.3
 *   gluPerspective, gluLookAt.
 *
 * Build
 *   cc bezier_surface.c -o bezier_surface -lOSMesa -lGLU -lm          (Mesa)
 *   cc bezier_surface.c -o bezier_surface -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./bezier_surface out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

/* The cloth's height over the table at (x, y): two slow waves and a fold. */
static float height(float x, float y)
{
    return 0.35f * sinf(1.7f * x + 0.4f) * cosf(1.3f * y) + 0.25f * expf(-3.0f * (x - 0.6f) * (x - 0.6f));
}

/* The control points of the 3x3 patches: a 10x10 grid of points over
 * [-1.5, 1.5]^2, patch (P, Q) taking rows and columns 3P .. 3P + 3. */
static GLfloat net[10][10][3];

static void make_net(void)
{
    for (int j = 0; j < 10; j++)
        for (int i = 0; i < 10; i++) {
            float x = -1.5f + i / 3.0f, y = -1.5f + j / 3.0f;
            net[j][i][0] = x;
            net[j][i][1] = y;
            net[j][i][2] = height(x, y);
        }
}

/* How much of a band of 10 texels in every 32 covers texel t, with soft
 * edges (a ramp of 4 texels), so that the texture has no one-texel detail
 * that filtering at a fraction of a texel would turn into noise. */
static float band(int t)
{
    float d = (float)((t + 16) % 32) - 16.0f; /* -16 .. 15, the band at 0 */
    float e = (d < 0 ? -d : d) - 3.0f;
    return e <= 0 ? 1.0f : e >= 4.0f ? 0.0f : 1.0f - e / 4.0f;
}

/* A tartan: crossing soft bands of two colours over green, 64x64. */
static void make_tartan(GLubyte *t)
{
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
            GLubyte *p = t + 4 * (y * 64 + x);
            float bx = band(x), by = band(y), cx = band(x + 16), cy = band(y + 16);
            p[0] = (GLubyte)(40 + 120 * bx + 60 * by + 30 * (cx * cy));
            p[1] = (GLubyte)(110 + 40 * bx * by + 50 * (cx * cy));
            p[2] = (GLubyte)(60 + 90 * by + 30 * bx);
            p[3] = 255;
        }
}

static void lights(void)
{
    static const GLfloat key[4] = {-1.0f, -1.5f, 2.0f, 0.0f};
    static const GLfloat fill[4] = {2.0f, 1.0f, 1.0f, 0.0f};
    static const GLfloat fill_colour[4] = {0.35f, 0.35f, 0.45f, 1.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat spec[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, fill_colour);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

static void cloth(void)
{
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
    for (int q = 0; q < 3; q++)
        for (int p = 0; p < 3; p++) {
            /* u along x (stride 3 floats), v along y (stride 30). */
            glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 30, 4, &net[3 * q][3 * p][0]);
            GLfloat st[2][2][2];
            for (int b = 0; b < 2; b++)
                for (int a = 0; a < 2; a++) {
                    st[b][a][0] = 0.4f * (p + a);
                    st[b][a][1] = 0.4f * (q + b);
                }
            glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &st[0][0][0]);
            glEvalMesh2(GL_FILL, 0, 12, 0, 12);
        }
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_VERTEX_3);
}

/* The middle patch's control net, lifted above the cloth. */
static void control_net(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.9f);
    glColor3f(1.0f, 0.85f, 0.3f);
    for (int j = 3; j <= 6; j++) {
        glBegin(GL_LINE_STRIP);
        for (int i = 3; i <= 6; i++)
            glVertex3fv(net[j][i]);
        glEnd();
    }
    for (int i = 3; i <= 6; i++) {
        glBegin(GL_LINE_STRIP);
        for (int j = 3; j <= 6; j++)
            glVertex3fv(net[j][i]);
        glEnd();
    }
    glPointSize(5.0f);
    glColor3f(1.0f, 0.3f, 0.2f);
    glBegin(GL_POINTS);
    for (int j = 3; j <= 6; j++)
        for (int i = 3; i <= 6; i++)
            glVertex3fv(net[j][i]);
    glEnd();
    glPointSize(1.0f);
    glPopMatrix();
}

/* A cubic through the air, its colour from a second map. */
static void curve(void)
{
    static const GLfloat points[4][3] = {
        {-1.6f, 1.4f, 0.6f}, {-0.6f, -1.8f, 2.2f}, {0.8f, 1.9f, 1.6f}, {1.7f, -1.2f, 0.7f}};
    static const GLfloat colours[2][4] = {{1.0f, 0.2f, 0.1f, 1.0f}, {0.2f, 0.4f, 1.0f, 1.0f}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &points[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &colours[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(60, 0.0f, 1.0f);
    glLineWidth(3.0f);
    glEvalMesh1(GL_LINE, 0, 60);
    glLineWidth(1.0f);
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_3);
}

int main(int argc, char **argv)
{
    Example ex;
    example_begin(&ex, argc, argv, NULL, NULL);
    make_net();
    static GLubyte tartan[64 * 64 * 4];
    make_tartan(tartan);
    /* GL_LINEAR both ways: the tartan is seen at about its own size, and
     * a mipmap's level of detail would be where implementations differ
     * (parvo's exact one, Mesa's approximation) rather than evaluators. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, tartan);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glViewport(0, 0, ex.width, ex.height);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)ex.width / ex.height, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.2, -5.2, 3.6, 0.0, 0.0, 0.35, 0.0, 0.0, 1.0);
    lights();
    cloth();
    control_net();
    curve();
    example_end(&ex);
    return 0;
}
