/*
 * lecture_orange.c - the lecture's orange in three steps, side by side.
 *
 * What it shows
 *   "Modeling an Orange": (1) an orange-coloured sphere - too simple;
 *   (2) the sphere with a picture of orange peel pasted on - texture
 *   mapping, still smooth; (3) the peel's dimples from a bump map -
 *   "altering normal vectors during the rendering process". GL lighting
 *   throughout: one directional light up and to the left, a waxy
 *   specular highlight added after texturing
 *   (GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR), and with
 *   parvo every pixel lit (GL_PER_PIXEL_LIGHTING_PARVO), so that the three
 *   steps differ only in what the lecture adds.
 *
 *   Step 3 uses parvo's bump-mapping extension: texture unit 0 holds a
 *   height map of the dimples with GL_TEXTURE_ENV_MODE = GL_BUMP_PARVO
 *   (GL_BUMP_MAP_PARVO = GL_HEIGHT_MAP_PARVO): per pixel the normal is
 *   perturbed by Blinn's method from the height's derivatives along the
 *   surface's tangent (glTangent3fPARVO, the direction of increasing s)
 *   and bitangent (n x t), scaled by GL_BUMP_SCALE_PARVO; the unit adds
 *   no colour, and unit 1 modulates the lit colour by the peel.
 *
 *   Without parvo (Mesa) the extension's entry points are not found and
 *   step 3 is drawn as step 2, all lit per vertex (GL's Gouraud shading);
 *   --gl-only does the same under parvo. (The sphere is fine enough for
 *   Gouraud's highlight to look right.)
 *
 *   The textures are procedural and tile 8 x 4 times over the sphere: a
 *   jittered 12 x 12 grid of round pits per tile, depth (1 - (r/R)^2)^2,
 *   wrapping; the peel's colour is a deep orange with a little mottle and
 *   grain, the oil glands at the pits a little darker. Both are mipmapped
 *   (gluBuild2DMipmaps, GL_LINEAR_MIPMAP_LINEAR).
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.14 lighting (glLight, glMaterial, glLightModel with
 *   GL_SEPARATE_SPECULAR_COLOR), §3.9 the colour sum, §2.7
 *   glMultiTexCoord, §3.8.15 multitexture, §3.13 GL_MODULATE, §3.8.8
 *   mipmaps; GLU 1.3 gluPerspective, gluBuild2DMipmaps; parvo's
 *   GL_PER_PIXEL_LIGHTING_PARVO and GL_BUMP_PARVO (README).
 *
 * Build
 *   cc lecture_orange.c -o lecture_orange -lOSMesa -lGLU -lm        (Mesa)
 *   cc lecture_orange.c -o lecture_orange -L../target/release -lparvo_gl -lm
 * Run
 *   ./lecture_orange out.ppm [WIDTH [HEIGHT]] [--gl-only]   (default 768x256)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "example.h"
#include "parvo_ext.h"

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

/* The pits: 0 on the peel, about -1 at a pit's centre. */
static void make_pits(double *h)
{
    int x, y, cx, cy, ox, oy;
    for (y = 0; y < MAP * MAP; y++)
        h[y] = 0.0;
    for (cy = 0; cy < 12; cy++)
        for (cx = 0; cx < 12; cx++) {
            double cell = MAP / 12.0;
            double px = (cx + 0.25 + 0.5 * hash2(cx, cy)) * cell;
            double py = (cy + 0.25 + 0.5 * hash2(cx + 31, cy + 17)) * cell;
            double radius = cell * (0.22 + 0.12 * hash2(cx + 5, cy + 91));
            for (y = 0; y < MAP; y++)
                for (x = 0; x < MAP; x++)
                    for (oy = -1; oy <= 1; oy++) /* the nearest copy, across the wrap */
                        for (ox = -1; ox <= 1; ox++) {
                            double dx = x + ox * MAP - px, dy = y + oy * MAP - py;
                            double q = (dx * dx + dy * dy) / (radius * radius);
                            if (q < 1.0)
                                h[y * MAP + x] -= (1.0 - q) * (1.0 - q);
                        }
        }
}

/* A mipmapped, repeating RGB texture. */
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

/* The sphere: radius 1.2, s = 8 repeats around, t = 4 from pole to pole,
 * on units 0 and 1; the normal, and the tangent dP/ds normalized
 * (-sin u, cos u, 0): n x t points along dP/dt, so w = +1. */
static void draw_sphere(const ParvoExt *ext)
{
    enum { SLICES = 96, STACKS = 48 };
    int i, j, k;
    for (j = 0; j < STACKS; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= SLICES; i++)
            for (k = 1; k >= 0; k--) {
                double u = 2.0 * M_PI * i / SLICES;
                double v = M_PI * (j + k) / STACKS - M_PI / 2.0;
                double n[3];
                n[0] = cos(v) * cos(u);
                n[1] = cos(v) * sin(u);
                n[2] = sin(v);
                glNormal3dv(n);
                if (ext->on)
                    ext->tangent3f((GLfloat)-sin(u), (GLfloat)cos(u), 0.0f);
                glMultiTexCoord2d(GL_TEXTURE0, 8.0 * i / SLICES, 4.0 * (j + k) / STACKS);
                glMultiTexCoord2d(GL_TEXTURE1, 8.0 * i / SLICES, 4.0 * (j + k) / STACKS);
                glVertex3d(1.2 * n[0], 1.2 * n[1], 1.2 * n[2]);
            }
        glEnd();
    }
}

/* The peel's material: `colour` (white under a texture), a waxy
 * highlight. */
static void material(GLfloat r, GLfloat g, GLfloat b)
{
    const GLfloat colour[4] = {r, g, b, 1.0f};
    const GLfloat specular[4] = {0.4f, 0.4f, 0.38f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 28.0f);
}

/* Cell `col` of three across, square, centred; the camera on the orange
 * (its pole just behind the top of the silhouette). */
static void cell(const Example *ex, int col)
{
    int side = ex->width / 3 < ex->height ? ex->width / 3 : ex->height;
    int x = (ex->width - 3 * side) / 2 + col * side, y = (ex->height - side) / 2;
    glViewport(x + 2, y + 2, side - 4, side - 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(36.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(0.0, 0.0, -4.3);
    glRotated(-100.0, 1.0, 0.0, 0.0);
    glRotated(20.0, 0.0, 0.0, 1.0);
}

int main(int argc, char **argv)
{
    Example ex;
    ParvoExt ext;
    int gl_only, i, x, y;
    static double pits[MAP * MAP];
    static GLubyte rgb[3 * MAP * MAP];
    GLuint heights = 0, peel;
    const GLfloat light[4] = {-0.5f, 0.55f, 0.7f, 0.0f};
    const GLfloat white[4] = {1.0f, 0.97f, 0.92f, 1.0f};
    const GLfloat shine[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    const GLfloat ambient[4] = {0.14f, 0.14f, 0.17f, 1.0f};

    /* Three square cells: 768x256 by default. */
    example_begin_sized(&ex, argc, argv, "--gl-only", &gl_only, 768, 256);
    parvo_ext_load(&ext, gl_only);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_pits(pits);
    /* The height map: 1 on the peel, 0 at -1.2 (deeper overlaps clamp). */
    for (i = 0; i < MAP * MAP; i++)
        rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = to_byte(1.0 + pits[i] / 1.2);
    if (ext.on)
        heights = make_texture(rgb);
    /* The peel's colour. */
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double pit = -pits[y * MAP + x] > 1.0 ? 1.0 : -pits[y * MAP + x];
            double m = 0.03 * (hash2(x / 8 + 200, y / 8) - 0.5) + 0.02 * (hash2(x, y + 400) - 0.5);
            GLubyte *p = rgb + 3 * (y * MAP + x);
            p[0] = to_byte(1.0 - 0.05 * pit + m);
            p[1] = to_byte(0.52 - 0.10 * pit + m);
            p[2] = to_byte(0.07 - 0.03 * pit + 0.5 * m);
        }
    peel = make_texture(rgb);

    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);

    /* The light, in eye space. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, shine);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    if (ext.on)
        glEnable(GL_PER_PIXEL_LIGHTING_PARVO);

    /* 1. An orange-coloured sphere. */
    cell(&ex, 0);
    material(1.0f, 0.5f, 0.06f);
    draw_sphere(&ext);

    /* 2. The peel pasted on: unit 0 modulates the lit white. */
    cell(&ex, 1);
    material(1.0f, 1.0f, 1.0f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, peel);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    draw_sphere(&ext);

    /* 3. The dimples: unit 0 bumps the normal, unit 1 modulates by the
     *    peel (without the extension: step 2 again). */
    cell(&ex, 2);
    if (ext.on) {
        glBindTexture(GL_TEXTURE_2D, heights);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BUMP_PARVO);
        glTexEnvi(GL_TEXTURE_ENV, GL_BUMP_MAP_PARVO, GL_HEIGHT_MAP_PARVO);
        /* Heights span 1.2 of the pits' depth; a pit's side rises about
         * 0.4 of that in 2.5 texels: tilts of 10-20 degrees. */
        glTexEnvf(GL_TEXTURE_ENV, GL_BUMP_SCALE_PARVO, 0.012f);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, peel);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        glActiveTexture(GL_TEXTURE0);
    }
    draw_sphere(&ext);

    example_end(&ex);
    return 0;
}
