/*
 * stencil_reflection.c - a lit object reflected in a polished floor, the
 * reflection confined to the floor by the stencil buffer and cut at the
 * floor's plane by a user clip plane.
 *
 * What it shows
 *   A lit torus and a sphere hover above a square marble-checkered floor that
 *   floats in a dark room. Under the floor the scene is drawn again,
 *   mirrored through the floor's plane y = 0, and seen through the floor,
 *   which is drawn over it half transparent. Two things keep the mirror
 *   image honest:
 *   - the stencil buffer: the floor is first drawn into the stencil only
 *     (GL_REPLACE with 1, colour and depth writes off); the mirrored scene
 *     is then drawn where the stencil equals 1, so no reflection shows
 *     beyond the floor's edge, where there is no mirror;
 *   - a user clip plane, y <= 0 in the mirrored world's coordinates (given
 *     under the mirroring modelview, where it is y >= 0, and stored in eye
 *     space): the sphere
 *     dips through the floor, and its part below the floor would otherwise
 *     appear in the mirror above it.
 *   Mirroring turns the winding of every polygon, so the mirrored pass
 *   flips glFrontFace; the light is mirrored with the scene (its position
 *   is given under the mirroring modelview). Last, the real objects are
 *   drawn over everything, and a stencilled shadow darkens the floor where
 *   the objects' projection onto it falls (GL_INCR, drawn once per pixel).
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.11 user clip planes (glClipPlane, GL_CLIP_PLANE0), §2.14 lighting,
 *   §4.1.4 the stencil test (glStencilFunc, glStencilOp), §4.1.5 the depth
 *   test, §4.1.7 blending, §4.2.2 glColorMask, glDepthMask, glStencilMask,
 *   §4.2.3 glClear of the stencil buffer; GLU 1.3 gluPerspective,
 *   gluLookAt.
 *
 * Build
 *   cc stencil_reflection.c -o stencil_reflection -lOSMesa -lGLU -lm        (Mesa)
 *   cc stencil_reflection.c -o stencil_reflection -L../target/release -lparvo_gl -lm
 * Run
 *   ./stencil_reflection out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>

#include "example.h"

#define PI 3.14159265358979323846

/* The floor's half side. */
#define FLOOR 2.2f

/* A torus of radii R, r around the y axis, n x m quads, with normals. */
static void torus(float R, float r, int n, int m)
{
    int i, j;
    for (i = 0; i < n; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= m; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                float u = 2.0f * (float)PI * (float)(i + k) / (float)n;
                float v = 2.0f * (float)PI * (float)j / (float)m;
                float cx = cosf(u), cz = sinf(u);
                glNormal3f(cosf(v) * cx, sinf(v), cosf(v) * cz);
                glVertex3f((R + r * cosf(v)) * cx, r * sinf(v), (R + r * cosf(v)) * cz);
            }
        }
        glEnd();
    }
}

/* A sphere of radius r, n x n quads, with normals. */
static void sphere(float r, int n)
{
    int i, j;
    for (i = 0; i < n; i++) {
        float a0 = (float)PI * ((float)i / n - 0.5f), a1 = (float)PI * ((float)(i + 1) / n - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= n; j++) {
            float b = 2.0f * (float)PI * (float)j / n;
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
        }
        glEnd();
    }
}

/* The objects, lit, in world coordinates: a tilted torus and a sphere that
 * dips through the floor. */
static void objects(void)
{
    static const GLfloat gold[4] = {0.85f, 0.6f, 0.2f, 1.0f};
    static const GLfloat teal[4] = {0.2f, 0.65f, 0.7f, 1.0f};
    static const GLfloat white[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glPushMatrix();
    glTranslatef(-0.45f, 1.1f, 0.1f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.3f);
    torus(0.62f, 0.22f, 40, 20);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, teal);
    glPushMatrix();
    glTranslatef(0.95f, 0.3f, 0.55f);
    sphere(0.5f, 28);
    glPopMatrix();
}

/* The floor, y = 0, a checkerboard of two marbles with alpha `alpha`. */
static void floor_quads(float alpha)
{
    int i, j;
    const int n = 8;
    float s = 2.0f * FLOOR / n;
    glBegin(GL_QUADS);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            float x = -FLOOR + i * s, z = -FLOOR + j * s;
            if ((i + j) & 1)
                glColor4f(0.85f, 0.82f, 0.78f, alpha);
            else
                glColor4f(0.25f, 0.22f, 0.3f, alpha);
            glVertex3f(x, 0.0f, z + s);
            glVertex3f(x + s, 0.0f, z + s);
            glVertex3f(x + s, 0.0f, z);
            glVertex3f(x, 0.0f, z);
        }
    glEnd();
}

/* The light, placed under the current modelview. */
static void place_light(void)
{
    static const GLfloat pos[4] = {-1.5f, 4.0f, 4.0f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

/* Flattens the scene onto y = 0 from the light at (-1.5, 4, 4): the planar
 * projection for the floor's shadow. */
static void shadow_matrix(void)
{
    const float lx = -1.5f, ly = 4.0f, lz = 4.0f;
    /* M = ly·I − l nᵀ with n = (0, 1, 0, 0), column-major. */
    GLfloat m[16] = {ly, 0, 0, 0, -lx, 0, -lz, -1, 0, 0, ly, 0, 0, 0, 0, ly};
    glMultMatrixf(m);
}

int main(int argc, char **argv)
{
    Example ex;
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat ambient[4] = {0.18f, 0.18f, 0.2f, 1.0f};
    /* Under the mirroring modelview, object y >= 0 is world y <= 0. */
    static const GLdouble below_floor[4] = {0.0, 1.0, 0.0, 0.0};
    example_begin_stencil(&ex, argc, argv, NULL, NULL, 512, 512, 8);

    glViewport(0, 0, ex.width, ex.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, (double)ex.width / ex.height, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 2.9, 6.2, 0.0, 0.35, 0.0, 0.0, 1.0, 0.0);

    glClearColor(0.06f, 0.07f, 0.1f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);

    /* 1. The floor into the stencil only: 1 where the mirror is. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    floor_quads(1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* 2. The mirrored scene where the stencil is 1, cut at the floor. */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glScalef(1.0f, -1.0f, 1.0f);
    glClipPlane(GL_CLIP_PLANE0, below_floor);
    glEnable(GL_CLIP_PLANE0);
    glFrontFace(GL_CW);
    glEnable(GL_CULL_FACE);
    place_light();
    glEnable(GL_LIGHTING);
    objects();
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();

    /* 3. The floor over its reflection, half transparent. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    floor_quads(0.72f);

    /* 4. The shadow: the objects flattened onto the floor, darkening each
     * floor pixel once (the stencil goes from 1 to 2 on the first hit). */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDisable(GL_DEPTH_TEST);
    glColor4f(0.0f, 0.0f, 0.0f, 0.45f);
    glPushMatrix();
    glTranslatef(0.0f, 0.002f, 0.0f);
    shadow_matrix();
    objects();
    glPopMatrix();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);

    /* 5. The objects themselves. */
    place_light();
    glEnable(GL_LIGHTING);
    glEnable(GL_CULL_FACE);
    objects();

    example_end(&ex);
    return 0;
}
