/*
 * Fixed-function lighting on spheres (and bowls) tessellated by hand, four
 * images of 2x2 cells (cells left to right, bottom row first):
 *   image 0, the light kinds: a directional light on the initial material
 *     (diffuse and ambient); directional with a specular highlight
 *     (infinite viewer); a positional light with constant, linear and
 *     quadratic attenuation and the local viewer; a spot light with an
 *     exponent and a cutoff;
 *   image 1, faces and colours: a tilted bowl (the back half of a sphere,
 *     its inside seen) with GL_LIGHT_MODEL_TWO_SIDE and a back material,
 *     then the same without two-sided lighting; a textured sphere (checker,
 *     GL_MODULATE) with GL_SEPARATE_SPECULAR_COLOR, then with
 *     GL_SINGLE_COLOR;
 *   image 2, colour material: GL_AMBIENT_AND_DIFFUSE from per-vertex
 *     glColor, GL_DIFFUSE of both faces of a two-sided bowl, GL_EMISSION,
 *     GL_SPECULAR;
 *   image 3, the rest: eight coloured lights at once; GL_RESCALE_NORMAL
 *     under a uniformly scaled modelview and GL_NORMALIZE under a
 *     non-uniform one (left and right halves); glMaterial between glBegin
 *     and glEnd (each band of the sphere its own diffuse colour); flat
 *     shading (the provoking vertex's lit colour);
 *   image 4 (not compared, see main): GL_DIFFUSE of the back faces alone
 *     (GL_BACK) on the two-sided bowl.
 * GL 2.1 section 2.14.1 (the lighting equation; GL 1.5's too), 2.14.2
 * (glLight, glMaterial, glLightModel; positions and spot directions in eye
 * space), 2.14.3 (glColorMaterial), 2.14.6 (clamping), 2.14.7 (flat
 * shading), 2.11.3 (normal transformation, GL_NORMALIZE,
 * GL_RESCALE_NORMAL), 3.9 (colour sum), 2.14.1 / 3.5.1 (facing).
 */
#include "harness.h"
#include <math.h>

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A
#endif
#ifndef GL_LIGHT_MODEL_COLOR_CONTROL
#define GL_LIGHT_MODEL_COLOR_CONTROL 0x81F8
#define GL_SINGLE_COLOR 0x81F9
#define GL_SEPARATE_SPECULAR_COLOR 0x81FA
#endif

enum { CELL = 96, TEX = 64, SLICES = 24, STACKS = 16 };

static const float PI = 3.14159265358979f;

/* What a vertex of the tessellation gets besides its normal and position. */
enum { PLAIN = 0, TEXTURED = 1, COLORED = 2, BANDED = 4 };

/* The point at longitude phi (0 facing +z, increasing towards +x) and
 * latitude theta (up +y) of the unit sphere. */
static void sphere_point(float phi, float theta, float p[3])
{
    p[0] = cosf(theta) * sinf(phi);
    p[1] = sinf(theta);
    p[2] = cosf(theta) * cosf(phi);
}

static void sphere_vertex(float phi, float theta, float r, int flags, float u, float v)
{
    float p[3];
    sphere_point(phi, theta, p);
    if (flags & TEXTURED)
        glTexCoord2f(u, v);
    if (flags & COLORED)
        glColor4f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.6f - 0.4f * p[2], 1.0f);
    glNormal3f(p[0], p[1], p[2]);
    glVertex3f(r * p[0], r * p[1], r * p[2]);
}

/* Longitudes phi0..phi1 of a sphere of radius r as GL_TRIANGLES, counter-
 * clockwise seen from outside. With BANDED every stack gets its own front
 * diffuse colour by glMaterial between glBegin and glEnd. */
static void sphere_part(float r, float phi0, float phi1, int flags)
{
    int i, j;
    glBegin(GL_TRIANGLES);
    for (j = 0; j < STACKS; j++) {
        float t0 = PI * j / STACKS - PI / 2, t1 = PI * (j + 1) / STACKS - PI / 2;
        float v0 = (float)j / STACKS, v1 = (float)(j + 1) / STACKS;
        if (flags & BANDED) {
            GLfloat band[4] = {0.3f + 0.7f * (j % 3 == 0), 0.3f + 0.7f * (j % 3 == 1),
                               0.3f + 0.7f * (j % 3 == 2), 1.0f};
            glMaterialfv(GL_FRONT, GL_DIFFUSE, band);
        }
        for (i = 0; i < SLICES; i++) {
            float p0 = phi0 + (phi1 - phi0) * i / SLICES;
            float p1 = phi0 + (phi1 - phi0) * (i + 1) / SLICES;
            float u0 = (float)i / SLICES, u1 = (float)(i + 1) / SLICES;
            sphere_vertex(p0, t0, r, flags, u0, v0);
            sphere_vertex(p1, t0, r, flags, u1, v0);
            sphere_vertex(p1, t1, r, flags, u1, v1);
            sphere_vertex(p0, t0, r, flags, u0, v0);
            sphere_vertex(p1, t1, r, flags, u1, v1);
            sphere_vertex(p0, t1, r, flags, u0, v1);
        }
    }
    glEnd();
    harness_check("sphere");
}

static void sphere(int flags)
{
    sphere_part(1.0f, -PI, PI, flags);
}

/* The back half of the sphere (z < 0), tilted towards the viewer so that
 * its inside (back faces) and part of its outside show. */
static void bowl(int flags)
{
    glPushMatrix();
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    sphere_part(1.0f, 0.5f * PI, 1.5f * PI, flags);
    glPopMatrix();
}

/* PROJECTION: a perspective frustum; MODELVIEW: the eye 4 units from the
 * sphere's centre. Lights given after this are in these coordinates. */
static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.34, 0.34, -0.34, 0.34, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
}

static void set4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glLightfv(light, pname, v);
}

static void material4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    v[3] = d;
    glMaterialfv(face, pname, v);
}

/* Back to GL's initial lighting state, with GL_LIGHTING on and no light. */
static void reset_lighting(void)
{
    static const GLfloat black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    static const GLfloat z[4] = {0, 0, 1, 0}, down[3] = {0, 0, -1};
    static const GLfloat model_ambient[4] = {0.2f, 0.2f, 0.2f, 1};
    int i;
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        glDisable(l);
        glLightfv(l, GL_AMBIENT, black);
        glLightfv(l, GL_DIFFUSE, i == 0 ? white : black);
        glLightfv(l, GL_SPECULAR, i == 0 ? white : black);
        glLightfv(l, GL_POSITION, z);
        glLightfv(l, GL_SPOT_DIRECTION, down);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
    }
    material4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    material4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_TEXTURE_2D);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    harness_check("reset");
}

static void begin_image(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void cell(int col, int row)
{
    harness_cell(col, row, CELL, CELL);
    view();
    reset_lighting();
}

/* A specular white material. */
static void shiny(float shininess)
{
    material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void light_kinds(void)
{
    /* A directional light from the upper left, initial material. */
    cell(0, 0);
    set4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    sphere(PLAIN);

    /* Directional, with a highlight (infinite viewer). */
    cell(1, 0);
    set4(GL_LIGHT0, GL_POSITION, 1.0f, 0.8f, 1.5f, 0.0f);
    set4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.6f, 0.3f, 1.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.7f, 0.9f, 1.0f);
    shiny(20.0f);
    glEnable(GL_LIGHT0);
    sphere(PLAIN);

    /* Positional, attenuated, local viewer. */
    cell(0, 1);
    set4(GL_LIGHT0, GL_POSITION, 1.3f, 1.0f, 1.6f, 1.0f);
    set4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.05f, 0.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.4f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.15f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    shiny(40.0f);
    glEnable(GL_LIGHT0);
    sphere(PLAIN);

    /* A spot from the front right, aimed at the sphere's lower left, with
     * a cutoff that crosses the sphere. */
    cell(1, 1);
    {
        static const GLfloat dir[3] = {-0.45f, -0.3f, -1.0f};
        set4(GL_LIGHT0, GL_POSITION, 1.0f, 0.5f, 2.5f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 24.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 12.0f);
        set4(GL_LIGHT1, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
        set4(GL_LIGHT1, GL_DIFFUSE, 0.15f, 0.15f, 0.3f, 1.0f);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        shiny(10.0f);
        sphere(PLAIN);
    }
}

static void two_sided_bowl(int two_side)
{
    set4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.2f, 1.0f);
    material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1.0f);
    material4(GL_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 15.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    bowl(PLAIN);
}

static void textured_sphere(GLint control)
{
    set4(GL_LIGHT0, GL_POSITION, 0.8f, 0.9f, 1.6f, 0.0f);
    glEnable(GL_LIGHT0);
    shiny(12.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control);
    glEnable(GL_TEXTURE_2D);
    sphere(TEXTURED);
    glDisable(GL_TEXTURE_2D);
}

static void faces_and_colors(void)
{
    cell(0, 0);
    two_sided_bowl(GL_TRUE);
    cell(1, 0);
    two_sided_bowl(GL_FALSE);
    cell(0, 1);
    textured_sphere(GL_SEPARATE_SPECULAR_COLOR);
    cell(1, 1);
    textured_sphere(GL_SINGLE_COLOR);
}

/* A two-sided bowl whose diffuse colour of `face` is glColor's at every
 * vertex. */
static void colored_bowl(GLenum face)
{
    set4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.2f, 1.0f);
    glColorMaterial(face, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    bowl(COLORED);
}

static void color_material(void)
{
    /* Ambient and diffuse from glColor at every vertex. */
    cell(0, 0);
    set4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    sphere(COLORED);

    /* The diffuse of both faces on a two-sided bowl. */
    cell(1, 0);
    colored_bowl(GL_FRONT_AND_BACK);

    /* Emission from glColor, dimmed so that the light still shows. */
    cell(0, 1);
    set4(GL_LIGHT0, GL_POSITION, 0.7f, 0.7f, 1.0f, 0.0f);
    set4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.3f, 0.0f, 0.2f, 1.0f);
    sphere(PLAIN);

    /* The specular colour from glColor at every vertex. */
    cell(1, 1);
    set4(GL_LIGHT0, GL_POSITION, 0.6f, 0.8f, 1.2f, 0.0f);
    glEnable(GL_LIGHT0);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
    glColorMaterial(GL_FRONT, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    sphere(COLORED);
}

static void the_rest(void)
{
    int i;
    /* Eight lights: directional and positional, each its own colour. */
    cell(0, 0);
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = 2.0f * PI * i / 8;
        set4(l, GL_POSITION, 2.0f * cosf(a), 2.0f * sinf(a), 1.2f, (float)(i % 2));
        set4(l, GL_DIFFUSE, 0.35f * (1 + cosf(a)), 0.35f * (1 + cosf(a + 2.1f)),
             0.35f * (1 + cosf(a + 4.2f)), 1.0f);
        set4(l, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
        if (i % 2)
            glLightf(l, GL_QUADRATIC_ATTENUATION, 0.1f);
        glEnable(l);
    }
    material4(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    shiny(30.0f);
    sphere(PLAIN);

    /* Scaled modelviews: left a uniform scale with GL_RESCALE_NORMAL,
     * right a non-uniform one with GL_NORMALIZE (the normals would
     * otherwise shrink and stretch). */
    cell(1, 0);
    set4(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    shiny(16.0f);
    glPushMatrix();
    glTranslatef(-0.55f, 0.0f, 0.0f);
    glScalef(0.45f, 0.45f, 0.45f);
    glEnable(GL_RESCALE_NORMAL);
    sphere(PLAIN);
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.55f, 0.0f, 0.0f);
    glScalef(0.35f, 0.9f, 0.5f);
    glEnable(GL_NORMALIZE);
    sphere(PLAIN);
    glDisable(GL_NORMALIZE);
    glPopMatrix();

    /* glMaterial between glBegin and glEnd: a diffuse colour per band. */
    cell(0, 1);
    set4(GL_LIGHT0, GL_POSITION, -0.3f, 0.4f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    sphere(BANDED);

    /* Flat shading: each triangle the lit colour of its last vertex. */
    cell(1, 1);
    set4(GL_LIGHT0, GL_POSITION, 0.6f, 0.7f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    shiny(10.0f);
    glShadeModel(GL_FLAT);
    sphere(PLAIN);
    glShadeModel(GL_SMOOTH);
}

int main(int argc, char **argv)
{
    static GLubyte checker[TEX * TEX * 4];
    GLuint tex;
    Harness h;
    harness_begin(&h, argc, argv, 2 * CELL, 2 * CELL);

    harness_checker(checker, TEX, 8);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    harness_tex_params(GL_REPEAT, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_DEPTH_TEST);
    harness_check("setup");

    begin_image();
    light_kinds();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    begin_image();
    faces_and_colors();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    begin_image();
    color_material();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    begin_image();
    the_rest();
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    /* Not compared: Mesa 22.3.6 lights the back faces wrongly when colour
     * material tracks GL_BACK alone with a colour per vertex (softpipe and
     * llvmpipe disagree with each other on 8% of the image, by up to 224
     * levels, and with the equation; GL_FRONT_AND_BACK, GL_FRONT, and
     * GL_BACK with one colour for all vertices agree to 1 level). parvo's
     * image is checked against the equation instead
     * (parvo-gl/tests/lighting.rs, back_color_material_bowl_against_the_equation). */
    begin_image();
    cell(0, 0);
    colored_bowl(GL_BACK);
    harness_write_framebuffer(&h, IMAGE_NOT_COMPARED);

    glDeleteTextures(1, &tex);
    return harness_end(&h);
}
