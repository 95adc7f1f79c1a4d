/*
 * bump_vs_plain.c - bump mapping beside the plain texture, and beside
 * GL's own way (DOT3), on a brick wall under a point light in two places.
 *
 * What it shows
 *   Three columns, two rows (the light up and to the left of the wall,
 *   then down and to the right, close to it):
 *   - the bricks texture alone, lit: the light only moves a gradient
 *     over a flat wall;
 *   - the same wall with a height map of the bricks on texture unit 0
 *     (parvo's GL_BUMP_PARVO, GL_HEIGHT_MAP_PARVO: per pixel the normal is
 *     perturbed by Blinn's method from the height's derivatives along the
 *     tangent, glTangent3fPARVO(1, 0, 0), and the bitangent n x t) and the
 *     bricks on unit 1: the bevels light up on the light's side and fall
 *     dark on the other, and swap when the light moves;
 *   - DOT3 with GL_COMBINE (ARB_texture_env_dot3): unit 0 GL_DOT3_RGB of
 *     a normal map made from the same heights and the light vector, which
 *     this program computes per vertex in the wall's tangent space and
 *     gives as glColor (1/2 + 1/2 L); unit 1 GL_INTERPOLATE with the
 *     constant colour for 1/4 + 3/4 N.L; unit 2 GL_MODULATE by the bricks.
 *   The lit columns use GL lighting chosen to compute the same
 *   1/4 + 3/4 max(N.L, 0) (a white material, light diffuse 3/4, scene
 *   ambient 1/4, no specular), per pixel with parvo
 *   (GL_PER_PIXEL_LIGHTING_PARVO; the bump unit implies it), so the
 *   columns differ only in where the normal comes from and where L is
 *   computed.
 *
 *   Without parvo (Mesa), or with --gl-only, the lit columns are lit per
 *   vertex and the bump column is drawn as the plain one; the DOT3
 *   column is the same everywhere.
 *
 *   Textures (procedural, 128 x 128, mipmapped, repeated 2 x 2 over the
 *   wall): 4 courses of 2 bricks in running bond, 3 texels of mortar;
 *   the heights 1 on a brick's face (with a little roughness), bevelled
 *   over 4 texels down to the mortar at 0.15; the normal map from their
 *   central differences, RGB = 1/2 + 1/2 n.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.14 lighting (a positional light, glLightModel), §3.13 GL_MODULATE,
 *   §3.13.2 GL_COMBINE with GL_DOT3_RGB and GL_INTERPOLATE (tables
 *   3.24-3.26), §2.7 glMultiTexCoord, §3.8.15 multitexture, §3.8.8
 *   mipmaps; GLU 1.3 gluPerspective, gluBuild2DMipmaps; parvo's
 *   GL_PER_PIXEL_LIGHTING_PARVO and GL_BUMP_PARVO (README).
 *
 * Build
 *   cc bump_vs_plain.c -o bump_vs_plain -lOSMesa -lGLU -lm        (Mesa)
 *   cc bump_vs_plain.c -o bump_vs_plain -L../target/release -lparvo_gl -lm
 * Run
 *   ./bump_vs_plain out.ppm [WIDTH [HEIGHT]] [--gl-only]   (default 768x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "example.h"
#include "parvo_ext.h"

#define MAP 128

static double hash2(int x, int y)
{
    unsigned h = (unsigned)x * 374761393u + (unsigned)y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return (double)((h ^ (h >> 16)) & 0xffffu) / 65535.0;
}

static GLubyte to_byte(double v)
{
    return (GLubyte)(v <= 0.0 ? 0 : v >= 1.0 ? 255 : v * 255.0 + 0.5);
}

/* Texel (x, y)'s place in its brick: the distance into the brick from the
 * mortar around it (<= 0 in the mortar), and the brick's number. */
static double brick(int x, int y, int *id)
{
    int course = MAP / 4, width = MAP / 2;
    int row = y / course, offset = row % 2 ? width / 2 : 0;
    int bx = (x + offset) % MAP;
    double fx = bx % width, fy = y % course;
    double dx = fmin(fx - 2.5, width - 0.5 - fx), dy = fmin(fy - 2.5, course - 0.5 - fy);
    *id = (bx / width + 2 * row) % 5;
    return fmin(dx, dy);
}

static void make_heights(double *h)
{
    int x, y, id;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double d = brick(x, y, &id);
            double b = d / 4.0 < 0.0 ? 0.0 : d / 4.0 > 1.0 ? 1.0 : d / 4.0;
            double smooth = b * b * (3.0 - 2.0 * b);
            double rough = 0.05 * (hash2(x / 4 + 50, y / 4) - 0.5) + 0.02 * (hash2(x, y) - 0.5);
            h[y * MAP + x] = d <= 0.0 ? 0.15 : 0.15 + 0.8 * smooth + rough * smooth;
        }
}

static void make_colour(GLubyte *rgb)
{
    static const int shade[5] = {0, 14, -10, 22, -18};
    int x, y, id;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            GLubyte *p = rgb + 3 * (y * MAP + x);
            if (brick(x, y, &id) <= 0.0) {
                p[0] = 200;
                p[1] = 195;
                p[2] = 185;
            } else {
                p[0] = (GLubyte)(165 + shade[id]);
                p[1] = (GLubyte)(70 + shade[id] / 2);
                p[2] = (GLubyte)(50 + shade[id] / 3);
            }
        }
}

/* n ~ (-k dh/dx, -k dh/dy, 1) from differences one texel either side. */
static void make_normals(const double *h, GLubyte *rgb, double k)
{
    int x, y;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double dx = h[y * MAP + (x + 1) % MAP] - h[y * MAP + (x + MAP - 1) % MAP];
            double dy = h[((y + 1) % MAP) * MAP + x] - h[((y + MAP - 1) % MAP) * MAP + x];
            double n[3] = {-k * dx, -k * dy, 1.0};
            double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            GLubyte *p = rgb + 3 * (y * MAP + x);
            p[0] = to_byte(0.5 + 0.5 * n[0] / l);
            p[1] = to_byte(0.5 + 0.5 * n[1] / l);
            p[2] = to_byte(0.5 + 0.5 * n[2] / l);
        }
}

static GLuint make_texture(const GLubyte *rgb)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, MAP, MAP, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

/* The wall (-1, -1)-(1, 1) at z = 0 as 16 x 16 quads, (s, t) = 2 repeats
 * on units 0 .. units-1; with `dot3_light`, each vertex's colour is the
 * unit vector to it in the wall's tangent space (its object space). */
static void draw_wall(const ParvoExt *ext, int units, const GLfloat *dot3_light)
{
    enum { GRID = 16 };
    int i, j, k, u;
    glNormal3f(0.0f, 0.0f, 1.0f);
    if (ext->on)
        ext->tangent3f(1.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (j = 0; j < GRID; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= GRID; i++)
            for (k = 1; k >= 0; k--) {
                double s = (double)i / GRID, t = (double)(j + k) / GRID;
                double p[3] = {2.0 * s - 1.0, 2.0 * t - 1.0, 0.0};
                if (dot3_light) {
                    double l[3] = {dot3_light[0] - p[0], dot3_light[1] - p[1], dot3_light[2]};
                    double len = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
                    glColor3d(0.5 + 0.5 * l[0] / len, 0.5 + 0.5 * l[1] / len,
                              0.5 + 0.5 * l[2] / len);
                }
                for (u = 0; u < units; u++)
                    glMultiTexCoord2d(GL_TEXTURE0 + u, 2.0 * s, 2.0 * t);
                glVertex3dv(p);
            }
        glEnd();
    }
}

/* Cell (col, row) of 3 x 2, square, centred, row 0 on top; the camera on
 * the wall, turned 20 degrees. */
static void cell(const Example *ex, int col, int row)
{
    int side = ex->width / 3 < ex->height / 2 ? ex->width / 3 : ex->height / 2;
    int x = (ex->width - 3 * side) / 2 + col * side;
    int y = (ex->height - 2 * side) / 2 + (1 - row) * side;
    glViewport(x + 2, y + 2, side - 4, side - 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.0, 0.0, -3.3);
    glRotated(-20.0, 0.0, 1.0, 0.0);
}

/* All units off, back to unit 0. */
static void reset(void)
{
    int u;
    for (u = 2; u >= 0; u--) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glDisable(GL_LIGHTING);
}

/* 1/4 + 3/4 max(N.L, 0) for white, light 0 at `light` (given under the
 * wall's modelview, so in its coordinates). */
static void light_the_wall(const ParvoExt *ext, const GLfloat *light)
{
    const GLfloat position[4] = {light[0], light[1], light[2], 1.0f};
    const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1.0f};
    const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat quarter[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, quarter);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    if (ext->on)
        glEnable(GL_PER_PIXEL_LIGHTING_PARVO);
}

int main(int argc, char **argv)
{
    static const GLfloat lights[2][3] = {{-0.85f, 0.75f, 0.55f}, {0.8f, -0.65f, 0.5f}};
    const GLfloat three_quarters[4] = {1.0f, 1.0f, 1.0f, 0.75f};
    Example ex;
    ParvoExt ext;
    int gl_only, row;
    static double h[MAP * MAP];
    static GLubyte rgb[3 * MAP * MAP];
    GLuint colour, heights = 0, normals, white;
    int i;

    example_begin_sized(&ex, argc, argv, "--gl-only", &gl_only, 768, 512);
    parvo_ext_load(&ext, gl_only);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_heights(h);
    for (i = 0; i < MAP * MAP; i++)
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = to_byte(h[i]);
    if (ext.on)
        heights = make_texture(rgb);
    make_normals(h, rgb, 1.5);
    normals = make_texture(rgb);
    make_colour(rgb);
    colour = make_texture(rgb);
    rgb[0] = rgb[1] = rgb[2] = 255;
    glGenTextures(1, &white);
    glBindTexture(GL_TEXTURE_2D, white);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);

    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    for (row = 0; row < 2; row++) {
        /* The plain texture, lit. */
        reset();
        cell(&ex, 0, row);
        light_the_wall(&ext, lights[row]);
        glBindTexture(GL_TEXTURE_2D, colour);
        glEnable(GL_TEXTURE_2D);
        draw_wall(&ext, 1, NULL);

        /* Bump mapped: the heights on unit 0 (the same scale as the
         * normal map's 1.5: 2 * 1.5 / 128 for heights in [0, 1] and a
         * unit tangent), the bricks on unit 1. */
        reset();
        cell(&ex, 1, row);
        light_the_wall(&ext, lights[row]);
        if (ext.on) {
            glBindTexture(GL_TEXTURE_2D, heights);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BUMP_PARVO);
            glTexEnvi(GL_TEXTURE_ENV, GL_BUMP_MAP_PARVO, GL_HEIGHT_MAP_PARVO);
            glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, 2.0f * 1.5f / MAP);
            glEnable(GL_TEXTURE_2D);
            glActiveTexture(GL_TEXTURE1);
        }
        glBindTexture(GL_TEXTURE_2D, colour);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
        draw_wall(&ext, 2, NULL);

        /* DOT3: N.L on unit 0, 1/4 + 3/4 of it on unit 1, the bricks on
         * unit 2. */
        reset();
        cell(&ex, 2, row);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, normals);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, white);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, three_quarters);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, colour);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
        draw_wall(&ext, 3, lights[row]);
    }
    reset();
    example_end(&ex);
    return 0;
}
