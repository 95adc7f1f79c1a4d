/* The gallery's shapes in immediate mode, with normals and texture
 * coordinates, the same tessellations and vertex orders as the Rust
 * gallery's (crates/parvo-cli/src/gallery/shapes.rs), so a C example and
 * its gallery picture draw the same triangles. Colours are the caller's
 * (glColor, or glMaterial). Plain C99 + GL 1.1; everything static inline. */
#ifndef PARVO_SHAPES_H
#define PARVO_SHAPES_H

#include <GL/gl.h>
#include <math.h>

#define SHAPES_PI 3.14159265358979323846f

/* One vertex: its normal, (s, t) and position. */
static inline void shape_vertex(const float p[3], const float n[3], float s, float t)
{
    glNormal3f(n[0], n[1], n[2]);
    glTexCoord2f(s, t);
    glVertex3f(p[0], p[1], p[2]);
}

/* A torus around the z axis: tube centre radius `major`, tube radius
 * `minor`, `rings` x `sides` quads; s runs around the ring, t around the
 * tube. */
static inline void shape_torus(float major, float minor, int rings, int sides)
{
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int i, j, k;
    glBegin(GL_QUADS);
    for (i = 0; i < rings; i++)
        for (j = 0; j < sides; j++)
            for (k = 0; k < 4; k++) {
                int a = i + corner[k][0], b = j + corner[k][1];
                float u = 2.0f * SHAPES_PI * (float)a / (float)rings;
                float v = 2.0f * SHAPES_PI * (float)b / (float)sides;
                float n[3], p[3], c = major + minor * cosf(v);
                n[0] = cosf(v) * cosf(u), n[1] = cosf(v) * sinf(u), n[2] = sinf(v);
                p[0] = c * cosf(u), p[1] = c * sinf(u), p[2] = minor * sinf(v);
                shape_vertex(p, n, (float)a / (float)rings, (float)b / (float)sides);
            }
    glEnd();
}

/* A sphere of `radius` at the origin, `slices` around z and `stacks` from
 * pole to pole; s runs around, t from the south pole up. */
static inline void shape_sphere(float radius, int slices, int stacks)
{
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    int i, j, k;
    glBegin(GL_QUADS);
    for (i = 0; i < slices; i++)
        for (j = 0; j < stacks; j++)
            for (k = 0; k < 4; k++) {
                int a = i + corner[k][0], b = j + corner[k][1];
                float u = 2.0f * SHAPES_PI * (float)a / (float)slices;
                float v = SHAPES_PI * (float)b / (float)stacks - SHAPES_PI / 2.0f;
                float n[3], p[3];
                n[0] = cosf(v) * cosf(u), n[1] = cosf(v) * sinf(u), n[2] = sinf(v);
                p[0] = radius * n[0], p[1] = radius * n[1], p[2] = radius * n[2];
                shape_vertex(p, n, (float)a / (float)slices, (float)b / (float)stacks);
            }
    glEnd();
}

/* The cube (-h, -h, -h)-(h, h, h), each face with (s, t) over [0, 1]^2. */
static inline void shape_cube(float h)
{
    /* Per face: the normal and two in-face axes s, t with s x t = n. */
    static const float face[6][3][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int f, k, c;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++)
        for (k = 0; k < 4; k++) {
            float a = corner[k][0], b = corner[k][1], p[3];
            for (c = 0; c < 3; c++)
                p[c] = h * (face[f][0][c] + a * face[f][1][c] + b * face[f][2][c]);
            shape_vertex(p, face[f][0], (a + 1.0f) / 2.0f, (b + 1.0f) / 2.0f);
        }
    glEnd();
}

/* The square y = 0, |x|, |z| <= h, facing +y, in n x n quads, with
 * (s, t) = (x / 2h + 1/2, 1/2 - z / 2h). */
static inline void shape_floor(float h, int n)
{
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const float up[3] = {0.0f, 1.0f, 0.0f};
    int i, j, k;
    glBegin(GL_QUADS);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            for (k = 0; k < 4; k++) {
                float u = (float)(i + corner[k][0]) / (float)n;
                float v = (float)(j + corner[k][1]) / (float)n;
                float p[3];
                p[0] = h * (2.0f * u - 1.0f), p[1] = 0.0f, p[2] = h * (1.0f - 2.0f * v);
                shape_vertex(p, up, u, v);
            }
    glEnd();
}

/* The wall z = 0, |x| <= half_width, 0 <= y <= height, facing +z, in
 * n x n quads, with (s, t) over [0, 1]^2. */
static inline void shape_wall(float half_width, float height, int n)
{
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const float out[3] = {0.0f, 0.0f, 1.0f};
    int i, j, k;
    glBegin(GL_QUADS);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            for (k = 0; k < 4; k++) {
                float u = (float)(i + corner[k][0]) / (float)n;
                float v = (float)(j + corner[k][1]) / (float)n;
                float p[3];
                p[0] = half_width * (2.0f * u - 1.0f), p[1] = height * v, p[2] = 0.0f;
                shape_vertex(p, out, u, v);
            }
    glEnd();
}

/* The six faces of a cube map unfolded as seen from inside, around the
 * view towards -z: -X, -Z, +X, +Z in a row, +Y above -Z, -Y below, in the
 * square (0, -0.5)-(4, 3.5) with (s, t, r) at each panel's corners the
 * directions of its face's corners. Sets its own orthographic projection
 * and an identity modelview. */
static inline void shape_unfolded_cube_map(void)
{
    /* Per panel: its lower-left corner, and the direction at panel point
     * (u, v) in [-1, 1]^2 as d = c + u du + v dv. */
    static const float place[6][2] = {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {1, 2}, {1, 0}};
    static const float dir[6][3][3] = {
        {{-1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, /* -X */
        {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}},  /* -Z */
        {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   /* +X */
        {{0, 0, 1}, {-1, 0, 0}, {0, 1, 0}},  /* +Z */
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   /* +Y */
        {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}}, /* -Y */
    };
    static const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    int p, k, c;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 4.0, -0.5, 3.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    for (p = 0; p < 6; p++)
        for (k = 0; k < 4; k++) {
            float u = corner[k][0], v = corner[k][1], d[3];
            for (c = 0; c < 3; c++)
                d[c] = dir[p][0][c] + u * dir[p][1][c] + v * dir[p][2][c];
            glTexCoord3f(d[0], d[1], d[2]);
            glVertex2f(place[p][0] + (u + 1.0f) / 2.0f, place[p][1] + (v + 1.0f) / 2.0f);
        }
    glEnd();
}

#endif
