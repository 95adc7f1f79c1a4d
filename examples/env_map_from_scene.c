/*
 * Environment maps made from a rendered scene, as the gallery's
 * `env_map_from_scene` picture makes them (960x960 by default):
 *
 *   1. a lit room (a lamp under the ceiling, GL_COLOR_MATERIAL, a mipmapped
 *      checkered floor, four coloured walls, a ceiling, objects along the
 *      walls) rendered six times from its centre, once per cube face: a 90
 *      degree gluPerspective looking down each axis with the face's "up"
 *      from table 3.19 of GL 1.5 (the face's -t axis, since window y grows
 *      with t), each view taken into its face with glCopyTexImage2D; the
 *      cube map mipmapped by GL_GENERATE_MIPMAP;
 *   2. a sphere map for the final camera resampled from that cube map: a
 *      64x64 grid over the map whose vertices carry, as (s, t, r), the world
 *      direction a mirror ball reflects the view into there (equation 2.20
 *      run backwards, taken to the world by the inverse of the view's
 *      rotation), drawn with the cube map and copied into a 2D texture;
 *   3. a mirror sphere and a ring in the room: top left with the cube map
 *      (GL_REFLECTION_MAP, the texture matrix taking eye-space directions
 *      back to the world the faces were captured in), top right with the
 *      sphere map (GL_SPHERE_MAP), which is right only for the view it was
 *      made for and smears where the map's rim (the direction straight away
 *      from the eye) is stretched around the silhouette; below, the
 *      captured faces unfolded and the sphere map.
 *
 * GL 1.5 §2.11.4 (GL_REFLECTION_MAP, GL_SPHERE_MAP), §2.14 (lighting),
 * §3.8.2 (glCopyTexImage2D), §3.8.6 (cube maps), §3.8.8 (GL_GENERATE_MIPMAP).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>

#include "example.h"
#include "shapes.h"

#ifndef GL_GENERATE_MIPMAP
#define GL_GENERATE_MIPMAP 0x8191
#endif

enum {
    FACE = 128,       /* side of each captured face */
    SPHERE_MAP = 256, /* side of the resampled sphere map */
    GRID = 64         /* the resampling grid's quads per side */
};

/* The final camera. */
static const float EYE[3] = {0.3f, 0.7f, 3.2f};

/* The final camera's view rotation: the rows s, u, -f of gluLookAt at the
 * room's centre. */
static void view_axes(float s[3], float u[3], float back[3])
{
    float f[3] = {-EYE[0], -EYE[1], -EYE[2]}, k;
    int i;
    k = 1.0f / sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++)
        f[i] *= k;
    /* s = f x (0, 1, 0), normalized; u = s x f. */
    s[0] = -f[2], s[1] = 0.0f, s[2] = f[0];
    k = 1.0f / sqrtf(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (i = 0; i < 3; i++)
        s[i] *= k;
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    for (i = 0; i < 3; i++)
        back[i] = -f[i];
}

/* A checkered 64x64 RGBA texture (8x8 checks), mipmapped, GL_REPEAT. */
static GLuint floor_texture(void)
{
    static GLubyte rgba[64 * 64 * 4];
    static const GLubyte light[4] = {235, 235, 230, 255}, dark[4] = {60, 60, 70, 255};
    GLuint name;
    int i, j;
    for (j = 0; j < 64; j++)
        for (i = 0; i < 64; i++)
            memcpy(rgba + 4 * (j * 64 + i), ((i / 8 + j / 8) % 2) ? dark : light, 4);
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return name;
}

/* The room around the origin, lit by a lamp under its ceiling; the
 * modelview holds the camera's view. */
static void room(GLuint floor_tex)
{
    static const GLfloat lamp[4] = {0.0f, 2.6f, 0.5f, 1.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.88f, 0.8f, 1.0f};
    static const GLfloat ambient[4] = {0.25f, 0.25f, 0.27f, 1.0f};
    static const float walls[4][4] = {
        {0.0f, 0.55f, 0.7f, 0.95f},
        {90.0f, 0.95f, 0.6f, 0.5f},
        {180.0f, 0.95f, 0.9f, 0.6f},
        {-90.0f, 0.6f, 0.9f, 0.6f},
    };
    /* Objects along the walls: position, colour, shape. */
    static const struct {
        float at[3], color[3];
        int shape;
    } objects[5] = {
        {{2.6f, -0.9f, -2.6f}, {0.9f, 0.2f, 0.15f}, 0},
        {{-2.6f, -0.7f, -2.3f}, {0.95f, 0.8f, 0.1f}, 1},
        {{2.4f, -1.1f, 2.4f}, {0.2f, 0.75f, 0.3f}, 2},
        {{-2.5f, -0.9f, 2.5f}, {0.2f, 0.35f, 0.9f}, 0},
        {{0.0f, -0.7f, -3.0f}, {0.8f, 0.3f, 0.8f}, 1},
    };
    int i;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glLightfv(GL_LIGHT0, GL_POSITION, lamp);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);

    /* The floor, checkered, its texture modulating the lit colour. */
    glBindTexture(GL_TEXTURE_2D, floor_tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPushMatrix();
    glTranslatef(0.0f, -1.5f, 0.0f);
    glColor3f(0.9f, 0.9f, 0.9f);
    shape_floor(4.0f, 16);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);

    /* Walls (each faces +z from z = 0: turned about y into place) and the
     * ceiling. */
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glRotatef(walls[i][0], 0.0f, 1.0f, 0.0f);
        glTranslatef(0.0f, -1.5f, -4.0f);
        glColor3f(walls[i][1], walls[i][2], walls[i][3]);
        shape_wall(4.0f, 5.0f, 12);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(0.0f, 3.5f, 0.0f);
    glRotatef(180.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.85f, 0.85f, 0.85f);
    shape_floor(4.0f, 8);
    glPopMatrix();

    for (i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(objects[i].at[0], objects[i].at[1], objects[i].at[2]);
        glColor3f(objects[i].color[0], objects[i].color[1], objects[i].color[2]);
        if (objects[i].shape == 0) {
            shape_cube(0.6f);
        } else if (objects[i].shape == 1) {
            shape_sphere(0.8f, 32, 16);
        } else {
            glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
            shape_torus(0.5f, 0.2f, 32, 16);
        }
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}

/* The room seen from its centre down each axis (+X, -X, +Y, -Y, +Z, -Z),
 * copied into the faces of a new cube map; returns its name. */
static GLuint capture_cube(GLuint floor_tex)
{
    /* The direction each view looks along and its up: the face's -t axis. */
    static const float camera[6][2][3] = {
        {{1, 0, 0}, {0, -1, 0}},  {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
        {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}},  {{0, 0, -1}, {0, -1, 0}},
    };
    GLuint name;
    int face;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glViewport(0, 0, FACE, FACE);
    glScissor(0, 0, FACE, FACE);
    for (face = 0; face < 6; face++) {
        const float *d = camera[face][0], *up = camera[face][1];
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(90.0, 1.0, 0.1, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.0, 0.0, 0.0, d[0], d[1], d[2], up[0], up[1], up[2]);
        room(floor_tex);
        glBindTexture(GL_TEXTURE_CUBE_MAP, name);
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB, 0, 0, FACE, FACE, 0);
    }
    return name;
}

/* The world direction the mirror ball of the sphere map reflects the view
 * into at map point (x, y) in [-1, 1]^2 (clamped to the disc). */
static void sphere_map_direction(float x, float y, float out[3])
{
    float s[3], u[3], b[3], n[3], r[3], d = sqrtf(x * x + y * y);
    int i;
    if (d > 0.999f)
        x = x * 0.999f / d, y = y * 0.999f / d;
    n[0] = x, n[1] = y, n[2] = 1.0f - x * x - y * y;
    n[2] = n[2] > 0.0f ? sqrtf(n[2]) : 0.0f;
    r[0] = 2.0f * n[0] * n[2], r[1] = 2.0f * n[1] * n[2], r[2] = 2.0f * n[2] * n[2] - 1.0f;
    view_axes(s, u, b);
    for (i = 0; i < 3; i++)
        out[i] = s[i] * r[0] + u[i] * r[1] + b[i] * r[2];
}

/* The sphere map for the final camera, resampled from cube map `cube` into
 * a new mipmapped 2D texture; returns its name. */
static GLuint resample_sphere_map(GLuint cube)
{
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    GLuint name;
    int i, j, k;
    glViewport(0, 0, SPHERE_MAP, SPHERE_MAP);
    glScissor(0, 0, SPHERE_MAP, SPHERE_MAP);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    for (j = 0; j < GRID; j++)
        for (i = 0; i < GRID; i++)
            for (k = 0; k < 4; k++) {
                float x = 2.0f * (float)(i + corner[k][0]) / GRID - 1.0f;
                float y = 2.0f * (float)(j + corner[k][1]) / GRID - 1.0f;
                float d[3];
                sphere_map_direction(x, y, d);
                glTexCoord3f(d[0], d[1], d[2]);
                glVertex2f(x, y);
            }
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, SPHERE_MAP, SPHERE_MAP, 0);
    return name;
}

/* The final camera on the projection and modelview stacks. */
static void camera(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, 1.0, 0.1, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(EYE[0], EYE[1], EYE[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* The mirror objects at the room's centre: a sphere and a tilted ring. */
static void mirrors(void)
{
    shape_sphere(0.55f, 64, 32);
    glPushMatrix();
    glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    shape_torus(1.0f, 0.16f, 96, 24);
    glPopMatrix();
}

/* Texgen `mode` on the first `count` of s, t, r, or off (mode 0). */
static void texgen(GLenum mode, int count)
{
    static const GLenum coords[3] = {GL_S, GL_T, GL_R};
    static const GLenum gens[3] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R};
    int i;
    for (i = 0; i < count; i++) {
        if (mode) {
            glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, (GLint)mode);
            glEnable(gens[i]);
        } else {
            glDisable(gens[i]);
        }
    }
}

int main(int argc, char **argv)
{
    Example ex;
    GLuint floor_tex, cube_map, sphere_map;
    int col;
    example_begin_sized(&ex, argc, argv, NULL, NULL, 960, 960);
    glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_SCISSOR_TEST);
    floor_tex = floor_texture();
    cube_map = capture_cube(floor_tex);
    sphere_map = resample_sphere_map(cube_map);

    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, ex.width, ex.height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (col = 0; col < 2; col++) {
        example_cell(&ex, 2, 2, col, 0, 4);
        glClear(GL_DEPTH_BUFFER_BIT);
        camera();
        room(floor_tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        if (col == 0) {
            /* Eye-space reflections back to the world: the inverse (the
             * transpose) of the view's rotation, its rows as columns. */
            GLfloat m[16];
            float s[3], u[3], b[3];
            int i;
            view_axes(s, u, b);
            memset(m, 0, sizeof m);
            for (i = 0; i < 3; i++)
                m[i] = s[i], m[4 + i] = u[i], m[8 + i] = b[i];
            m[15] = 1.0f;
            glMatrixMode(GL_TEXTURE);
            glLoadMatrixf(m);
            glMatrixMode(GL_MODELVIEW);
            glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map);
            glEnable(GL_TEXTURE_CUBE_MAP);
            texgen(GL_REFLECTION_MAP, 3);
            mirrors();
            texgen(0, 3);
            glDisable(GL_TEXTURE_CUBE_MAP);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glMatrixMode(GL_MODELVIEW);
        } else {
            glBindTexture(GL_TEXTURE_2D, sphere_map);
            glEnable(GL_TEXTURE_2D);
            texgen(GL_SPHERE_MAP, 2);
            mirrors();
            texgen(0, 2);
            glDisable(GL_TEXTURE_2D);
        }
    }

    example_cell(&ex, 2, 2, 0, 1, 4);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube_map);
    glEnable(GL_TEXTURE_CUBE_MAP);
    shape_unfolded_cube_map();
    glDisable(GL_TEXTURE_CUBE_MAP);

    example_cell(&ex, 2, 2, 1, 1, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_2D, sphere_map);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-1.0f, -1.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(1.0f, -1.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(-1.0f, 1.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_SCISSOR_TEST);
    glDeleteTextures(1, &floor_tex);
    glDeleteTextures(1, &cube_map);
    glDeleteTextures(1, &sphere_map);
    example_end(&ex);
    return 0;
}
