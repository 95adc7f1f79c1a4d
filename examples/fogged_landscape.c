/*
 * fogged_landscape.c - a height-field terrain under the three fog modes.
 *
 * What it shows
 *   The same valley three times side by side (768x256 by default), seen
 *   from a low camera looking over rolling hills towards a mountain range,
 *   under GL_LINEAR (left, start 2, end 14), GL_EXP (middle, density 0.16)
 *   and GL_EXP2 (right, density 0.12) fog, all with the same blue-grey fog
 *   colour, which is also the sky. The terrain is a 96x96 grid whose
 *   height is a sum of a few sine waves, coloured by height (water-blue
 *   lake below 0, grass, rock, snow) and lit per vertex by GL lighting
 *   (GL_COLOR_MATERIAL on the ambient and diffuse colour) from the normals
 *   of the height field's central differences; GL_FRAGMENT_DEPTH fog, so
 *   the fog coordinate is the eye depth |z_e| of each fragment:
 *     LINEAR  f = (end - z) / (end - start)
 *     EXP     f = exp(-density z)
 *     EXP2    f = exp(-(density z)^2)
 *   clamped to [0, 1], C = f C_fragment + (1 - f) C_fog   (GL 1.5 §3.10).
 *   LINEAR hides the range past `end` completely; EXP dims from the first
 *   metre; EXP2 keeps the near hills clear and closes in faster.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.14 lighting, §2.14.3 glColorMaterial, §3.10 fog (glFog,
 *   GL_FOG_MODE, GL_FOG_START/END/DENSITY/COLOR), §4.1.5 the depth test;
 *   GLU 1.3 gluPerspective, gluLookAt.
 *
 * Build
 *   cc fogged_landscape.c -o fogged_landscape -lOSMesa -lGLU -lm        (Mesa)
 *   cc fogged_landscape.c -o fogged_landscape -L../target/release -lparvo_gl -lm
 * Run
 *   ./fogged_landscape out.ppm [WIDTH [HEIGHT]]          (default 768x256)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>

#include "example.h"

/* Grid cells per side, and the terrain's half extent in x and z. */
#define N 96
#define EXTENT 12.0f

/* The height at (x, z). */
static float height(float x, float z)
{
    float h = 0.55f * sinf(0.45f * x + 0.3f) * cosf(0.38f * z - 0.2f) +
              0.25f * sinf(1.1f * x - 0.7f * z) + 0.12f * cosf(1.9f * z + 1.3f * x);
    /* A mountain range far away (negative z), a lake in front. */
    float ridge = z < -3.0f ? 0.28f * (-3.0f - z) : 0.0f;
    float lake = expf(-((x + 1.5f) * (x + 1.5f) + (z - 3.0f) * (z - 3.0f)) / 4.0f);
    return h + ridge * (1.0f + 0.5f * sinf(0.9f * x)) - 1.1f * lake;
}

/* The colour of a height. */
static void height_colour(float y)
{
    if (y < -0.35f)
        glColor3f(0.18f, 0.35f, 0.6f);
    else if (y < 0.5f)
        glColor3f(0.25f + 0.1f * y, 0.55f - 0.1f * y, 0.2f);
    else if (y < 1.9f)
        glColor3f(0.45f, 0.4f, 0.35f);
    else
        glColor3f(0.95f, 0.95f, 0.97f);
}

/* One vertex of the grid: normal, colour, position. */
static void terrain_vertex(int i, int j)
{
    const float step = 2.0f * EXTENT / N, e = 0.05f;
    float x = -EXTENT + i * step, z = -EXTENT + j * step;
    float y = height(x, z);
    float dx = (height(x + e, z) - height(x - e, z)) / (2.0f * e);
    float dz = (height(x, z + e) - height(x, z - e)) / (2.0f * e);
    if (y < -0.35f) {
        /* The lake is flat water. */
        y = -0.35f;
        dx = dz = 0.0f;
    }
    glNormal3f(-dx, 1.0f, -dz);
    height_colour(y);
    glVertex3f(x, y, z);
}

static void terrain(void)
{
    int i, j;
    for (j = 0; j < N; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= N; i++) {
            terrain_vertex(i, j);
            terrain_vertex(i, j + 1);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Example ex;
    int k, cell;
    static const GLfloat fog[4] = {0.62f, 0.68f, 0.76f, 1.0f};
    static const GLfloat sun[4] = {-0.4f, 0.8f, 0.45f, 0.0f};
    static const GLfloat warm[4] = {1.0f, 0.95f, 0.85f, 1.0f};
    static const GLfloat ambient[4] = {0.3f, 0.32f, 0.36f, 1.0f};
    static const GLint modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    example_begin_sized(&ex, argc, argv, NULL, NULL, 768, 256);
    cell = ex.width / 3;

    glClearColor(fog[0], fog[1], fog[2], fog[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glFogfv(GL_FOG_COLOR, fog);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    glEnable(GL_FOG);

    for (k = 0; k < 3; k++) {
        glViewport(k * cell, 0, cell, ex.height);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(50.0, (double)cell / ex.height, 0.3, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.5, 2.8, 9.5, 0.0, -0.2, 0.0, 0.0, 1.0, 0.0);
        glLightfv(GL_LIGHT0, GL_POSITION, sun);
        glFogi(GL_FOG_MODE, modes[k]);
        glFogf(GL_FOG_DENSITY, k == 1 ? 0.16f : 0.12f);
        terrain();
    }

    example_end(&ex);
    return 0;
}
