/*
 * Cube maps (ARB_texture_cube_map, GL 1.3; ARB_seamless_cube_map), as the
 * gallery's `cube_map_reflection` picture draws them (1280x320 by default,
 * four panels):
 *   1. an environment (a sky darkening towards the zenith with a sun, a
 *      checkered ground fading into haze) computed into the six 128x128
 *      faces, mipmapped by GL_GENERATE_MIPMAP, shown unfolded as seen from
 *      inside the cube (-X, -Z, +X, +Z in a row, +Y above -Z, -Y below):
 *      each panel's corners carry the directions of its face's corners as
 *      (s, t, r);
 *   2. a sphere and a torus reflecting it, GL_REFLECTION_MAP texgen on s,
 *      t and r, GL_LINEAR_MIPMAP_LINEAR;
 *   3. the same environment at 8x8 texels per face on a magnified sphere,
 *      GL_LINEAR with GL_CLAMP_TO_EDGE: each face is filtered on its own, so
 *      the face edges show as seams;
 *   4. the same with GL_TEXTURE_CUBE_MAP_SEAMLESS: the filter reaches across
 *      the edges and the seams are gone.
 * The faces' texels are the environment in the direction of each texel's
 * centre, the directions from table 3.19 of GL 1.5 inverted.
 *
 * GL 1.5 §2.11.4 (GL_REFLECTION_MAP), §3.8.6 (cube map texture selection),
 * §3.8.8 (filtering); ARB_seamless_cube_map.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>

#include "example.h"
#include "shapes.h"

#ifndef GL_TEXTURE_CUBE_MAP_SEAMLESS
#define GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F
#endif
#ifndef GL_GENERATE_MIPMAP
#define GL_GENERATE_MIPMAP 0x8191
#endif

/* 3-vectors as the environment needs them. */
typedef struct {
    float x, y, z;
} Vec3;

static Vec3 vec3(float x, float y, float z)
{
    Vec3 v;
    v.x = x, v.y = y, v.z = z;
    return v;
}

static float dot(Vec3 a, Vec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static Vec3 normalize(Vec3 v)
{
    float k = 1.0f / sqrtf(dot(v, v));
    return vec3(v.x * k, v.y * k, v.z * k);
}

static Vec3 lerp(Vec3 a, Vec3 b, float s)
{
    return vec3(a.x * (1.0f - s) + b.x * s, a.y * (1.0f - s) + b.y * s,
                a.z * (1.0f - s) + b.z * s);
}

static GLubyte channel(float v)
{
    v = v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
    return (GLubyte)roundf(v * 255.0f);
}

/* The environment's colour in direction d (y up). */
static void environment(Vec3 d, GLubyte *rgb)
{
    Vec3 haze = vec3(0.86f, 0.88f, 0.9f), c;
    d = normalize(d);
    if (d.y >= 0.0f) {
        Vec3 zenith = vec3(0.12f, 0.3f, 0.75f);
        Vec3 sky = lerp(haze, zenith, powf(d.y, 0.6f));
        Vec3 sun = normalize(vec3(0.5f, 0.45f, -0.74f));
        float facing = dot(d, sun) > 0.0f ? dot(d, sun) : 0.0f;
        float glow = powf(facing, 400.0f) * 4.0f + powf(facing, 12.0f) * 0.25f;
        c = vec3(sky.x + 1.0f * glow, sky.y + 0.85f * glow, sky.z + 0.5f * glow);
    } else {
        /* The ground plane one unit below, in unit checks. */
        float k = -1.0f / d.y;
        long check = (long)(floorf(d.x * k) + floorf(d.z * k));
        Vec3 ground = check % 2 == 0 ? vec3(0.55f, 0.42f, 0.25f) : vec3(0.2f, 0.45f, 0.22f);
        c = lerp(ground, haze, powf(1.0f + d.y, 6.0f));
    }
    rgb[0] = channel(c.x), rgb[1] = channel(c.y), rgb[2] = channel(c.z);
}

/* The direction through point (sc, tc) of a face's plane: table 3.19 of
 * GL 1.5 inverted. Faces in the order +X, -X, +Y, -Y, +Z, -Z. */
static Vec3 face_direction(int face, float sc, float tc)
{
    switch (face) {
    case 0: return vec3(1.0f, -tc, -sc);
    case 1: return vec3(-1.0f, -tc, sc);
    case 2: return vec3(sc, 1.0f, tc);
    case 3: return vec3(sc, -1.0f, -tc);
    case 4: return vec3(sc, -tc, 1.0f);
    default: return vec3(-sc, -tc, -1.0f);
    }
}

/* A new cube map of the environment, n x n texels per face, magnified
 * GL_LINEAR, minified by `min` (mipmapped by GL_GENERATE_MIPMAP when it
 * uses mipmaps), GL_CLAMP_TO_EDGE; left bound. */
static GLuint environment_cube(int n, GLint min)
{
    GLubyte *rgb = (GLubyte *)malloc((size_t)n * n * 3);
    GLuint name;
    int face, i, j;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    if (min != GL_LINEAR && min != GL_NEAREST)
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (face = 0; face < 6; face++) {
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) {
                float sc = (float)(2 * i + 1) / (float)n - 1.0f;
                float tc = (float)(2 * j + 1) / (float)n - 1.0f;
                environment(face_direction(face, sc, tc), rgb + 3 * ((size_t)j * n + i));
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, n, n, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, rgb);
    }
    free(rgb);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return name;
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(38.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void reflection_map(int on)
{
    static const GLenum coords[3] = {GL_S, GL_T, GL_R};
    static const GLenum gens[3] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R};
    int i;
    for (i = 0; i < 3; i++) {
        if (on) {
            glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
            glEnable(gens[i]);
        } else {
            glDisable(gens[i]);
        }
    }
}

int main(int argc, char **argv)
{
    Example ex;
    GLuint tex[2];
    int col;
    example_begin_sized(&ex, argc, argv, NULL, NULL, 1280, 320);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    tex[0] = environment_cube(128, GL_LINEAR_MIPMAP_LINEAR);

    example_cell(&ex, 4, 1, 0, 0, 4);
    shape_unfolded_cube_map();

    /* A sphere and a torus reflecting it, the eye looking slightly down. */
    example_cell(&ex, 4, 1, 1, 0, 4);
    perspective();
    reflection_map(1);
    glTranslatef(-0.55f, 0.55f, -5.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    shape_sphere(0.75f, 64, 32);
    perspective();
    glTranslatef(0.45f, -0.6f, -5.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    shape_torus(0.7f, 0.3f, 96, 48);

    /* 8x8 faces, magnified: the seams of per-face filtering, then none. */
    tex[1] = environment_cube(8, GL_LINEAR);
    for (col = 2; col < 4; col++) {
        example_cell(&ex, 4, 1, col, 0, 4);
        if (col == 3)
            glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        perspective();
        glTranslatef(0.0f, 0.0f, -4.4f);
        glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
        shape_sphere(1.2f, 96, 48);
    }
    glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    reflection_map(0);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_SCISSOR_TEST);
    glDeleteTextures(2, tex);
    example_end(&ex);
    return 0;
}
