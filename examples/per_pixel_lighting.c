/*
 * per_pixel_lighting.c - GL lighting per vertex beside per pixel on a
 * coarse sphere: the specular highlight Gouraud shading misses.
 *
 * What it shows
 *   A sphere of 12 x 8 quads, one directional light, a blue material with
 *   a tight white highlight (shininess 60). Left: GL's lighting, evaluated
 *   at the vertices and interpolated across each polygon (Gouraud
 *   shading, GL 1.5 §2.14 and §3.5.1). Right: the same lights and
 *   material with parvo's GL_PER_PIXEL_LIGHTING_PARVO, the equation
 *   evaluated at every pixel from the interpolated eye-space normal and
 *   position. The light is placed so that the highlight's peak falls in
 *   the middle of a facet: the infinite viewer's half vector (L + (0, 0,
 *   1)) / |...| is that point's normal, L being the view direction
 *   mirrored about it. Per vertex, the highlight is all but lost (the
 *   facet's corners are 15-20 degrees off its peak, where (n.h)^60 is
 *   small) and the diffuse shading shows the facets; per pixel it is
 *   round, where it belongs.
 *
 *   Without parvo (Mesa), or with --gl-only, the right half is lit per
 *   vertex too, and the two halves are the same.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.14 lighting (glLight, glMaterial, glLightModel), §2.11.3 normals,
 *   §3.5.1 interpolation, §4.1.5 depth test, culling; GLU 1.3
 *   gluPerspective; parvo's GL_PER_PIXEL_LIGHTING_PARVO (README).
 *
 * Build
 *   cc per_pixel_lighting.c -o per_pixel_lighting -lOSMesa -lGLU -lm        (Mesa)
 *   cc per_pixel_lighting.c -o per_pixel_lighting -L../target/release -lparvo_gl -lm
 * Run
 *   ./per_pixel_lighting out.ppm [WIDTH [HEIGHT]] [--gl-only]   (default 768x384)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>

#include "example.h"
#include "parvo_ext.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { SLICES = 12, STACKS = 8 };

/* The sphere's turn, as the modelview applies it: -60 degrees about x,
 * then 10 about z (z first on the vector). */
static void turn(const double v[3], double out[3])
{
    double a = -60.0 * M_PI / 180.0, b = 10.0 * M_PI / 180.0;
    double x = cos(b) * v[0] - sin(b) * v[1], y = sin(b) * v[0] + cos(b) * v[1], z = v[2];
    out[0] = x;
    out[1] = cos(a) * y - sin(a) * z;
    out[2] = sin(a) * y + cos(a) * z;
}

/* The direction to the light that puts the highlight on the middle of
 * facet (i, j): the view direction (0, 0, 1) mirrored about the eye-space
 * normal there. */
static void light_for_facet(int i, int j, GLfloat out[4])
{
    double u = 2.0 * M_PI * (i + 0.5) / SLICES, v = M_PI * (j + 0.5) / STACKS - M_PI / 2.0;
    double n[3] = {cos(v) * cos(u), cos(v) * sin(u), sin(v)}, e[3];
    double l[3], len;
    int c;
    turn(n, e);
    for (c = 0; c < 3; c++)
        l[c] = 2.0 * e[2] * e[c] - (c == 2 ? 1.0 : 0.0);
    len = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    for (c = 0; c < 3; c++)
        out[c] = (GLfloat)(l[c] / len);
    out[3] = 0.0f;
}

static void draw_sphere(void)
{
    int i, j, k;
    for (j = 0; j < STACKS; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= SLICES; i++)
            for (k = 1; k >= 0; k--) {
                double u = 2.0 * M_PI * i / SLICES, v = M_PI * (j + k) / STACKS - M_PI / 2.0;
                double n[3] = {cos(v) * cos(u), cos(v) * sin(u), sin(v)};
                glNormal3dv(n);
                glVertex3dv(n);
            }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const GLfloat diffuse[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const GLfloat ambient[4] = {0.15f, 0.15f, 0.18f, 1.0f};
    const GLfloat blue[4] = {0.15f, 0.35f, 0.85f, 1.0f};
    const GLfloat shine[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat light[4];
    Example ex;
    ParvoExt ext;
    int gl_only, col, side;

    example_begin_sized(&ex, argc, argv, "--gl-only", &gl_only, 768, 384);
    parvo_ext_load(&ext, gl_only);

    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_for_facet(7, 6, light);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glMaterialfv(GL_FRONT, GL_SPECULAR, shine);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);

    side = ex.width / 2 < ex.height ? ex.width / 2 : ex.height;
    for (col = 0; col < 2; col++) {
        if (col == 1 && ext.on)
            glEnable(GL_PER_PIXEL_LIGHTING_PARVO);
        glViewport((ex.width - 2 * side) / 2 + col * side + 2, (ex.height - side) / 2 + 2,
                   side - 4, side - 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(30.0, 1.0, 1.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslated(0.0, 0.0, -4.6);
        glRotated(-60.0, 1.0, 0.0, 0.0);
        glRotated(10.0, 0.0, 0.0, 1.0);
        draw_sphere();
    }
    example_end(&ex);
    return 0;
}
