/*
 * light_map.c - a base texture times a light map, on two texture units.
 *
 * What it shows
 *   A corner of a cellar: a brick wall and a stone-tiled floor, lit by
 *   three small lamps in front of the wall (a warm lantern on the floor, a
 *   white and a cool lamp hanging). No
 *   lighting is computed while drawing: each surface carries a light map,
 *   a small texture holding the light that falls on it (computed once, here,
 *   from the lamps: ambient + sum of colour * cos(angle) / distance^2),
 *   and texture unit 1 multiplies it into the base texture of unit 0:
 *
 *     unit 0: bricks or tiles, GL_REPEAT, mipmapped (gluBuild2DMipmaps,
 *             GL_LINEAR_MIPMAP_LINEAR), GL_REPLACE;
 *             coordinates from glMultiTexCoord2f(GL_TEXTURE0, ...), the
 *             pattern repeated across the surface;
 *     unit 1: the surface's light map (64x32 or 64x64 RGB, GL_CLAMP_TO_EDGE,
 *             GL_LINEAR - light varies slowly, so a coarse map magnified
 *             smoothly is enough), GL_MODULATE: colour = base * light;
 *             coordinates from glMultiTexCoord2f(GL_TEXTURE1, ...), the
 *             unit square stretched once over the surface.
 *
 *   The soft pools of light on the floor and the spots on the wall are
 *   entirely the light map's; the lamps themselves are small untextured
 *   boxes. The same base texture is used under each light level, which is
 *   the point of light maps (Quake's, for instance): the light has a much
 *   lower resolution than the detail and is shared by nothing else.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.7 glMultiTexCoord, §3.8.15/§3.13 multitexture: units applied in
 *   order, each one's result the next one's "previous" (glActiveTexture),
 *   §3.13 GL_REPLACE and GL_MODULATE, §3.8.7 GL_REPEAT / GL_CLAMP_TO_EDGE,
 *   §3.8.8-3.8.9 mipmapping, §4.1.5 depth test; GLU 1.3 gluBuild2DMipmaps,
 *   gluPerspective, gluLookAt.
 *
 * Build
 *   cc light_map.c -o light_map -lOSMesa -lGLU -lm          (Mesa)
 *   cc light_map.c -o light_map -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./light_map out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

/* A small deterministic hash, for per-brick colour variation and grain. */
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

/* 128x128 bricks: four courses of 64x32 bricks in running bond, 4-texel
 * mortar joints, each brick its own shade of red-brown, a little grain. */
#define BASE 128
static void make_bricks(GLubyte *rgb)
{
    int x, y;
    for (y = 0; y < BASE; y++)
        for (x = 0; x < BASE; x++) {
            int course = y / 32, shifted = (x + (course & 1) * 32) % BASE;
            int brick = shifted / 64, bx = shifted % 64, by = y % 32;
            double grain = 0.08 * (hash2(x, y) - 0.5);
            double shade = 0.8 + 0.35 * hash2(brick + 7 * course, course);
            GLubyte *p = rgb + 3 * (y * BASE + x);
            if (bx < 4 || by < 4) { /* mortar */
                p[0] = to_byte(0.72 + grain);
                p[1] = to_byte(0.69 + grain);
                p[2] = to_byte(0.62 + grain);
            } else {
                p[0] = to_byte(0.66 * shade + grain);
                p[1] = to_byte(0.30 * shade + grain);
                p[2] = to_byte(0.20 * shade + grain);
            }
        }
}

/* 128x128 floor tiles: 2x2 grey-green stone slabs with dark grout. */
static void make_tiles(GLubyte *rgb)
{
    int x, y;
    for (y = 0; y < BASE; y++)
        for (x = 0; x < BASE; x++) {
            int tx = x / 64, ty = y / 64, gx = x % 64, gy = y % 64;
            double grain = 0.10 * (hash2(x + 1000, y) - 0.5);
            double shade = ((tx + ty) & 1) ? 0.78 : 0.92;
            GLubyte *p = rgb + 3 * (y * BASE + x);
            if (gx < 3 || gy < 3) {
                p[0] = p[1] = p[2] = to_byte(0.25 + grain);
            } else {
                p[0] = to_byte(0.70 * shade + grain);
                p[1] = to_byte(0.72 * shade + grain);
                p[2] = to_byte(0.66 * shade + grain);
            }
        }
}

/* ------------------------------------------------------------------------
 * The room and its lamps (world units; y up). The wall is the plane z = 0
 * facing +z, x in [-4, 4], y in [0, 5]; the floor is y = 0 for z in
 * [0, 6].
 */
typedef struct {
    double pos[3];
    double colour[3];
} Lamp;

static const Lamp lamps[3] = {
    {{-2.3, 0.45, 1.0}, {1.00, 0.60, 0.28}},
    {{0.2, 2.6, 0.9}, {0.95, 0.95, 0.90}},
    {{2.6, 1.4, 1.4}, {0.35, 0.60, 1.00}},
};

/* The light reaching a point p of normal n: ambient + each lamp's colour
 * times cos(angle) / (1 + d^2) (a softened inverse square). */
static void irradiance(const double p[3], const double n[3], double out[3])
{
    int k, c;
    for (c = 0; c < 3; c++)
        out[c] = 0.10;
    for (k = 0; k < 3; k++) {
        double d[3], d2 = 0.0, cosine = 0.0;
        for (c = 0; c < 3; c++) {
            d[c] = lamps[k].pos[c] - p[c];
            d2 += d[c] * d[c];
        }
        for (c = 0; c < 3; c++)
            cosine += n[c] * d[c] / sqrt(d2);
        if (cosine > 0.0)
            for (c = 0; c < 3; c++)
                out[c] += 1.6 * lamps[k].colour[c] * cosine / (0.15 + d2);
    }
}

/* The light map of the rectangle origin + u*a + v*b (u, v in [0,1]),
 * sampled at its texel centres. */
static void make_light_map(GLubyte *rgb, int w, int h, const double origin[3], const double a[3],
                           const double b[3], const double n[3])
{
    int x, y, c;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            double u = (x + 0.5) / w, v = (y + 0.5) / h, p[3], e[3];
            for (c = 0; c < 3; c++)
                p[c] = origin[c] + u * a[c] + v * b[c];
            irradiance(p, n, e);
            for (c = 0; c < 3; c++)
                rgb[3 * (y * w + x) + c] = to_byte(e[c]);
        }
}

static GLuint make_base_texture(const GLubyte *rgb)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, BASE, BASE, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

static GLuint make_light_texture(const GLubyte *rgb, int w, int h)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

/* Draws the rectangle origin + u*a + v*b as an nu x nv grid of quads (a
 * grid only so that the perspective is well sampled; one quad would do),
 * base coordinates repeating `reps_u` x `reps_v` times, light-map
 * coordinates covering [0,1]^2 once. */
static void draw_surface(GLuint base, GLuint light, const double origin[3], const double a[3],
                         const double b[3], double reps_u, double reps_v, int nu, int nv)
{
    int i, j, k;
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, base);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, light);
    for (j = 0; j < nv; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= nu; i++)
            for (k = 1; k >= 0; k--) {
                double u = (double)i / nu, v = (double)(j + k) / nv;
                glMultiTexCoord2f(GL_TEXTURE0, (GLfloat)(u * reps_u), (GLfloat)(v * reps_v));
                glMultiTexCoord2f(GL_TEXTURE1, (GLfloat)u, (GLfloat)v);
                glVertex3d(origin[0] + u * a[0] + v * b[0], origin[1] + u * a[1] + v * b[1],
                           origin[2] + u * a[2] + v * b[2]);
            }
        glEnd();
    }
}

/* A lamp: a small box in its own colour, brightened, untextured. */
static void draw_lamp(const Lamp *l)
{
    static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    double s = 0.12;
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        double shade = 0.75 + 0.05 * f;
        glColor3d(shade * (0.5 + 0.5 * l->colour[0]), shade * (0.5 + 0.5 * l->colour[1]),
                  shade * (0.5 + 0.5 * l->colour[2]));
        for (k = 0; k < 4; k++) {
            int c = faces[f][k];
            glVertex3d(l->pos[0] + ((c & 1) ? s : -s), l->pos[1] + ((c & 2) ? s : -s),
                       l->pos[2] + ((c & 4) ? s : -s));
        }
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const double wall_origin[3] = {-4.0, 0.0, 0.0}, wall_a[3] = {8.0, 0.0, 0.0},
                        wall_b[3] = {0.0, 5.0, 0.0}, wall_n[3] = {0.0, 0.0, 1.0};
    static const double floor_origin[3] = {-4.0, 0.0, 6.0}, floor_a[3] = {8.0, 0.0, 0.0},
                        floor_b[3] = {0.0, 0.0, -6.0}, floor_n[3] = {0.0, 1.0, 0.0};
    Example ex;
    int width, height, k;
    GLubyte texels[3 * BASE * BASE], wall_light[3 * 64 * 32], floor_light[3 * 64 * 64];
    GLuint bricks, tiles, wall_map, floor_map;

    example_begin(&ex, argc, argv, NULL, NULL);
    width = ex.width;
    height = ex.height;

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_bricks(texels);
    bricks = make_base_texture(texels);
    make_tiles(texels);
    tiles = make_base_texture(texels);
    make_light_map(wall_light, 64, 32, wall_origin, wall_a, wall_b, wall_n);
    wall_map = make_light_texture(wall_light, 64, 32);
    make_light_map(floor_light, 64, 64, floor_origin, floor_a, floor_b, floor_n);
    floor_map = make_light_texture(floor_light, 64, 64);

    /* Unit 0: the base texture, replacing the (unused) vertex colour. */
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    /* Unit 1: the light map, multiplying unit 0's result. */
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(52.0, (double)width / height, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.4, 2.7, 7.4, 0.0, 1.05, 0.0, 0.0, 1.0, 0.0);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 1.0f, 1.0f);
    /* bricks 0.5 x 0.25 units: the 128-texel tile is 1 x 1 unit */
    draw_surface(bricks, wall_map, wall_origin, wall_a, wall_b, 8.0, 5.0, 16, 10);
    /* slabs 0.75 units: the tile (two slabs) is 1.5 units */
    draw_surface(tiles, floor_map, floor_origin, floor_a, floor_b, 8.0 / 1.5, 6.0 / 1.5, 16, 12);

    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    for (k = 0; k < 3; k++)
        draw_lamp(&lamps[k]);

    example_end(&ex);
    return 0;
}
