/*
 * dot3.c - DOT3 bump mapping with GL_COMBINE: the lecture's orange, dimples
 * and all, in front of a wall of bevelled tiles.
 *
 * What it shows
 *   A smooth sphere (the lecture's "orange-coloured sphere") and a flat wall
 *   that look dimpled and tiled because their per-pixel normals come from
 *   a normal map: a texture whose RGB is N * 0.5 + 0.5, N the unit normal
 *   of a procedural height field in tangent space (x along s, y along t,
 *   z out of the surface). Per pixel, texture unit 0 computes the diffuse
 *   term N.L with the texture environment alone:
 *
 *     unit 0: GL_COMBINE, GL_COMBINE_RGB = GL_DOT3_RGB,
 *             GL_SOURCE0_RGB = GL_TEXTURE        (the normal map, N),
 *             GL_SOURCE1_RGB = GL_PRIMARY_COLOR  (the light vector, L),
 *             result 4 * ((r0-.5)(r1-.5) + (g0-.5)(g1-.5) + (b0-.5)(b1-.5))
 *             = N.L in each of R, G, B, clamped to [0,1] (GL 1.5 table 3.24);
 *             GL_COMBINE_ALPHA = GL_REPLACE of the primary alpha (1);
 *     unit 1: the base colour (orange peel, glazed tiles), GL_MODULATE:
 *             colour = base * (N.L) - the previous unit's result.
 *
 *   The primary colour carries the light vector: for every vertex this
 *   program computes the unit vector L from the vertex to the point light,
 *   writes it in the vertex's tangent frame (T = dP/ds, B = dP/dt, N) and
 *   encodes it as glColor(0.5 + 0.5 * L). Interpolating it across a
 *   triangle shortens it slightly; the meshes are fine enough for that not
 *   to show. The light is up and to the left in front of the scene; there
 *   is no ambient term, so what faces away from the light is black.
 *
 *   Both normal maps are tileable (the height fields wrap), GL_REPEAT,
 *   GL_LINEAR; the dimples are randomly jittered on a grid and the tiles
 *   have a bevel and a grout groove.
 *
 * GL sections used (GL 1.5 numbering)
 *   §3.13.2 GL_COMBINE with GL_DOT3_RGB and GL_REPLACE (tables 3.24-3.26:
 *   sources GL_TEXTURE, GL_PRIMARY_COLOR, GL_PREVIOUS, operands
 *   GL_SRC_COLOR / GL_SRC_ALPHA), §3.13 GL_MODULATE, §2.7 glMultiTexCoord,
 *   §3.8.15 multitexture (glActiveTexture), §3.8.7 GL_REPEAT, §3.8.8
 *   GL_LINEAR, §4.1.5 depth test; GLU 1.3 gluPerspective, gluLookAt.
 *
 * Build
 *   cc dot3.c -o dot3 -lOSMesa -lGLU -lm          (Mesa)
 *   cc dot3.c -o dot3 -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./dot3 out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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

/* A wrapping height field -> a normal map, RGB = N * 0.5 + 0.5, N from
 * central differences: N ~ (-dh/dx, -dh/dy, 1). `bump` scales the slopes. */
static void normal_map_from_heights(const double *h, GLubyte *rgb, double bump)
{
    int x, y;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double dx = h[y * MAP + (x + 1) % MAP] - h[y * MAP + (x + MAP - 1) % MAP];
            double dy = h[((y + 1) % MAP) * MAP + x] - h[((y + MAP - 1) % MAP) * MAP + x];
            double nx = -bump * dx * 0.5, ny = -bump * dy * 0.5, nz = 1.0;
            double l = sqrt(nx * nx + ny * ny + nz * nz);
            GLubyte *p = rgb + 3 * (y * MAP + x);
            p[0] = to_byte(0.5 + 0.5 * nx / l);
            p[1] = to_byte(0.5 + 0.5 * ny / l);
            p[2] = to_byte(0.5 + 0.5 * nz / l);
        }
}

/* Orange peel: a 12x12 grid of cells, one dimple per cell at a jittered
 * place with a jittered size; depth profile (1 - (r/R)^2)^2. */
static void make_peel_heights(double *h)
{
    int x, y, cx, cy, ox, oy;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++)
            h[y * MAP + x] = 0.0;
    for (cy = 0; cy < 12; cy++)
        for (cx = 0; cx < 12; cx++) {
            double cell = MAP / 12.0;
            double px = (cx + 0.2 + 0.6 * hash2(cx, cy)) * cell;
            double py = (cy + 0.2 + 0.6 * hash2(cx + 31, cy + 17)) * cell;
            double radius = 3.5 + 2.5 * hash2(cx + 5, cy + 91);
            for (y = 0; y < MAP; y++)
                for (x = 0; x < MAP; x++)
                    for (oy = -1; oy <= 1; oy++) /* the nearest copy, across the wrap */
                        for (ox = -1; ox <= 1; ox++) {
                            double dx = x + 0.5 + ox * MAP - px, dy = y + 0.5 + oy * MAP - py;
                            double r2 = (dx * dx + dy * dy) / (radius * radius);
                            if (r2 < 1.0)
                                h[y * MAP + x] -= 2.2 * (1.0 - r2) * (1.0 - r2);
                        }
        }
}

/* Tiles: 2x2 tiles per map, flat tops, a 6-texel bevel down to a 2-texel
 * groove of grout. */
static void make_tile_heights(double *h)
{
    int x, y;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double gx = fmod(x + 0.5, 64.0), gy = fmod(y + 0.5, 64.0);
            double edge = gx < 64.0 - gx ? gx : 64.0 - gx;
            double edge_y = gy < 64.0 - gy ? gy : 64.0 - gy;
            if (edge_y < edge)
                edge = edge_y;
            /* edge: distance to the nearest grout line */
            h[y * MAP + x] = edge < 2.0 ? 0.0 : edge < 8.0 ? (edge - 2.0) * 1.0 : 6.0;
        }
}

/* Base colours. */
static void make_peel_colour(GLubyte *rgb)
{
    int x, y;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double n = 0.06 * (hash2(x / 4, y / 4) - 0.5) + 0.03 * (hash2(x, y) - 0.5);
            GLubyte *p = rgb + 3 * (y * MAP + x);
            p[0] = to_byte(1.00 + n);
            p[1] = to_byte(0.55 + n);
            p[2] = to_byte(0.08 + n * 0.5);
        }
}

static void make_tile_colour(GLubyte *rgb)
{
    int x, y;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double gx = fmod(x + 0.5, 64.0), gy = fmod(y + 0.5, 64.0);
            int grout = gx < 2.0 || gx > 62.0 || gy < 2.0 || gy > 62.0;
            int dark = ((x / 64) + (y / 64)) & 1;
            double n = 0.04 * (hash2(x + 300, y) - 0.5);
            GLubyte *p = rgb + 3 * (y * MAP + x);
            if (grout) {
                p[0] = p[1] = p[2] = to_byte(0.55 + n);
            } else if (dark) {
                p[0] = to_byte(0.20 + n);
                p[1] = to_byte(0.42 + n);
                p[2] = to_byte(0.78 + n);
            } else {
                p[0] = to_byte(0.93 + n);
                p[1] = to_byte(0.90 + n);
                p[2] = to_byte(0.80 + n);
            }
        }
}

static GLuint make_texture(const GLubyte *rgb)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, MAP, MAP, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return tex;
}

/* ------------------------------------------------------------------------
 * Vertices: position, the tangent frame, and texture coordinates.
 */
static const double light_pos[3] = {-3.0, 3.2, 4.0};

static void normalize3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0.0) {
        v[0] /= l;
        v[1] /= l;
        v[2] /= l;
    }
}

/* The light vector in the frame (t, b, n), encoded as the primary colour;
 * the texture coordinates for both units; the position. */
static void emit_vertex(const double p[3], const double t[3], const double b[3], const double n[3],
                        double s, double tc)
{
    double l[3];
    int c;
    for (c = 0; c < 3; c++)
        l[c] = light_pos[c] - p[c];
    normalize3(l);
    glColor4d(0.5 + 0.5 * (l[0] * t[0] + l[1] * t[1] + l[2] * t[2]),
              0.5 + 0.5 * (l[0] * b[0] + l[1] * b[1] + l[2] * b[2]),
              0.5 + 0.5 * (l[0] * n[0] + l[1] * n[1] + l[2] * n[2]), 1.0);
    glMultiTexCoord2d(GL_TEXTURE0, s, tc);
    glMultiTexCoord2d(GL_TEXTURE1, s, tc);
    glVertex3dv(p);
}

/* The orange: a sphere of radius r at c, s = 8 repeats around, t = 4 from
 * pole to pole (square texels at the equator). With P = c + r (cos(th)
 * sin(ph), sin(th), cos(th) cos(ph)), T = dP/dph, B = dP/dth, N = outward
 * (a right-handed frame, so the map's x, y, z are s, t and out). */
static void draw_orange(const double c[3], double r)
{
    enum { SLICES = 120, STACKS = 60 };
    int i, j, k;
    for (j = 0; j < STACKS; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= SLICES; i++)
            for (k = 1; k >= 0; k--) {
                double ph = 2.0 * M_PI * i / SLICES;
                double th = M_PI * (j + k) / STACKS - M_PI / 2.0;
                double n[3], t[3], b[3], p[3];
                int m;
                n[0] = cos(th) * sin(ph);
                n[1] = sin(th);
                n[2] = cos(th) * cos(ph);
                t[0] = cos(ph);
                t[1] = 0.0;
                t[2] = -sin(ph);
                b[0] = -sin(th) * sin(ph);
                b[1] = cos(th);
                b[2] = -sin(th) * cos(ph);
                for (m = 0; m < 3; m++)
                    p[m] = c[m] + r * n[m];
                emit_vertex(p, t, b, n, 8.0 * i / SLICES, 4.0 * (j + k) / STACKS);
            }
        glEnd();
    }
}

/* The wall: the plane z = z0, x, y in [-w, w], 4 tile pairs per unit... a
 * fine grid so that the per-vertex light vector is well sampled. */
static void draw_wall(double z0, double w, double reps)
{
    static const double t[3] = {1.0, 0.0, 0.0}, b[3] = {0.0, 1.0, 0.0}, n[3] = {0.0, 0.0, 1.0};
    enum { STEPS = 48 };
    int i, j, k;
    for (j = 0; j < STEPS; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= STEPS; i++)
            for (k = 1; k >= 0; k--) {
                double u = (double)i / STEPS, v = (double)(j + k) / STEPS;
                double p[3];
                p[0] = -w + 2.0 * w * u;
                p[1] = -w + 2.0 * w * v;
                p[2] = z0;
                emit_vertex(p, t, b, n, reps * u, reps * v);
            }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const double orange_centre[3] = {0.15, -0.1, 0.0};
    Example ex;
    int width, height;
    GLubyte rgb[3 * MAP * MAP];
    double *heights;
    GLuint peel_normals, peel_colour, tile_normals, tile_colour;

    example_begin(&ex, argc, argv, NULL, NULL);
    width = ex.width;
    height = ex.height;
    heights = (double *)malloc(sizeof(double) * MAP * MAP);
    if (!heights) {
        fprintf(stderr, "out of memory\n");
        return 2;
    }

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_peel_heights(heights);
    normal_map_from_heights(heights, rgb, 0.35);
    peel_normals = make_texture(rgb);
    make_tile_heights(heights);
    normal_map_from_heights(heights, rgb, 1.0);
    tile_normals = make_texture(rgb);
    make_peel_colour(rgb);
    peel_colour = make_texture(rgb);
    make_tile_colour(rgb);
    tile_colour = make_texture(rgb);
    free(heights);

    /* Unit 0: N.L from the normal map and the primary colour. */
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    /* Unit 1: the base colour times unit 0's result. */
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / height, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.4, 5.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tile_normals);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tile_colour);
    draw_wall(-1.6, 3.2, 3.0);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, peel_normals);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, peel_colour);
    draw_orange(orange_centre, 1.15);

    example_end(&ex);
    return 0;
}
