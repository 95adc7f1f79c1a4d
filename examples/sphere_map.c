/*
 * sphere_map.c - a chrome torus reflecting a sphere-mapped environment
 * (glTexGen GL_SPHERE_MAP).
 *
 * What it shows
 *   A tilted chrome torus in front of a dark backdrop. Its s, t are
 *   generated per vertex with GL_SPHERE_MAP from the eye-space position and
 *   normal: the eye vector u is reflected about the normal, r = u - 2n(n.u),
 *   and with m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2),
 *     s = rx / m + 1/2,   t = ry / m + 1/2          (GL 1.5 §2.11.4)
 *   - the lecture's formulas. The texture is the environment as a mirror
 *   ball shows it to a viewer looking down -z: a blue sky with a sun, a
 *   red and white checkered ground, green hills and a hazy horizon. It is
 *   computed here:
 *   for every texel (s, t) inside the unit disk, the ball's normal is
 *   n = (2s - 1, 2t - 1, sqrt(1 - x^2 - y^2)), the reflected eye ray is
 *   r = (2 nz nx, 2 nz ny, 2 nz^2 - 1) and the environment is looked up in
 *   direction r (4x4 samples per texel). Outside the disk the texel takes the
 *   colour of the nearest rim point, so that GL_LINEAR near the rim does
 *   not pull in black. The inset in the lower left corner is the sphere map
 *   itself, drawn flat.
 *
 *   The reflection follows the viewer, not the world: a sphere map is made
 *   for one view direction and is only right for that one (the lecture's
 *   caveat that all reflected rays are taken to start from one point).
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.11.3 normal transformation, §2.11.4 texgen GL_SPHERE_MAP, §3.8.7
 *   GL_CLAMP_TO_EDGE, §3.8.8 GL_LINEAR, §3.13 GL_MODULATE / GL_REPLACE,
 *   §4.1.5 depth test; GLU 1.3 gluPerspective.
 *
 * Build
 *   cc sphere_map.c -o sphere_map -lOSMesa -lGLU -lm          (Mesa)
 *   cc sphere_map.c -o sphere_map -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./sphere_map out.ppm [WIDTH [HEIGHT]]          (default 512x512)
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

/* ------------------------------------------------------------------------
 * The environment, as a function of an eye-space direction (x right,
 * y up, z towards the viewer).
 */
static void environment(double x, double y, double z, double rgb[3])
{
    static const double sun[3] = {0.48, 0.56, 0.675}; /* unit: up, right, behind the viewer */
    double horizon[3] = {0.92, 0.88, 0.80};
    double sd = x * sun[0] + y * sun[1] + z * sun[2];
    int c;
    if (y >= 0.0) {
        /* sky: hazy at the horizon, deep blue at the zenith, and a range
         * of blue-green hills along the horizon */
        double k = pow(y, 0.6);
        double azimuth = atan2(x, -z);
        double hills = 0.10 + 0.07 * sin(3.0 * azimuth + 0.5) + 0.04 * sin(7.0 * azimuth + 2.0);
        static const double zenith[3] = {0.12, 0.30, 0.72};
        static const double hill[3] = {0.20, 0.42, 0.38};
        double elevation = y / sqrt(x * x + z * z + 1e-12);
        for (c = 0; c < 3; c++)
            rgb[c] = horizon[c] + (zenith[c] - horizon[c]) * k;
        if (elevation < hills)
            for (c = 0; c < 3; c++)
                rgb[c] = hill[c] + (horizon[c] - hill[c]) * 0.6 * (1.0 - elevation / hills);
    } else {
        /* ground: a checkerboard on the plane 1 unit below the eye,
         * fading into the horizon haze with distance */
        double d = -1.0 / y;
        double gx = x * d, gz = z * d;
        int check = ((int)floor(gx * 1.5) + (int)floor(gz * 1.5)) & 1;
        double ground[3];
        double haze = 1.0 - exp(-0.06 * sqrt(gx * gx + gz * gz));
        ground[0] = check ? 0.80 : 0.95;
        ground[1] = check ? 0.10 : 0.93;
        ground[2] = check ? 0.08 : 0.88;
        for (c = 0; c < 3; c++)
            rgb[c] = ground[c] + (horizon[c] - ground[c]) * haze;
    }
    /* the sun: a white-hot disk with a yellow glow */
    if (sd > 0.0) {
        double glow = 0.6 * pow(sd, 24.0) + (sd > 0.996 ? 1.0 : 0.0);
        rgb[0] += glow;
        rgb[1] += 0.9 * glow;
        rgb[2] += 0.6 * glow;
    }
    for (c = 0; c < 3; c++)
        rgb[c] = rgb[c] > 1.0 ? 1.0 : rgb[c];
}

/* The sphere map: what a mirror ball of radius 1 shows a viewer on the +z
 * axis looking down -z (an orthographic view, as GL_SPHERE_MAP assumes). */
#define MAP 256
static void make_sphere_map(GLubyte *rgb)
{
    int x, y, i, j, c;
    for (y = 0; y < MAP; y++)
        for (x = 0; x < MAP; x++) {
            double sum[3] = {0.0, 0.0, 0.0};
            for (j = 0; j < 4; j++)
                for (i = 0; i < 4; i++) {
                    double nx = ((x + (i + 0.5) / 4.0) / MAP) * 2.0 - 1.0;
                    double ny = ((y + (j + 0.5) / 4.0) / MAP) * 2.0 - 1.0;
                    double r2 = nx * nx + ny * ny, nz, col[3];
                    if (r2 > 0.9999) { /* outside the disk: the nearest rim point */
                        double k = sqrt(0.9999 / r2);
                        nx *= k;
                        ny *= k;
                        r2 = 0.9999;
                    }
                    nz = sqrt(1.0 - r2);
                    environment(2.0 * nz * nx, 2.0 * nz * ny, 2.0 * nz * nz - 1.0, col);
                    for (c = 0; c < 3; c++)
                        sum[c] += col[c];
                }
            for (c = 0; c < 3; c++)
                rgb[3 * (y * MAP + x) + c] = (GLubyte)(sum[c] / 16.0 * 255.0 + 0.5);
        }
}

/* ------------------------------------------------------------------------
 * The torus: ring radius 1 around the y axis, tube radius 0.45.
 */
#define RING 128
#define TUBE 64
static void draw_torus(void)
{
    int i, j, k;
    for (i = 0; i < RING; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= TUBE; j++)
            for (k = 1; k >= 0; k--) {
                double u = 2.0 * M_PI * (i + k) / RING, v = 2.0 * M_PI * j / TUBE;
                double nx = cos(v) * cos(u), ny = sin(v), nz = cos(v) * sin(u);
                glNormal3d(nx, ny, nz);
                glVertex3d(cos(u) + 0.45 * nx, 0.45 * ny, sin(u) + 0.45 * nz);
            }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Example ex;
    int width, height, inset;
    GLubyte *map;
    GLuint tex;

    example_begin(&ex, argc, argv, NULL, NULL);
    width = ex.width;
    height = ex.height;
    map = (GLubyte *)malloc(3 * MAP * MAP);
    if (!map) {
        fprintf(stderr, "out of memory\n");
        return 2;
    }

    make_sphere_map(map);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, MAP, MAP, 0, GL_RGB, GL_UNSIGNED_BYTE, map);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    free(map);

    glViewport(0, 0, width, height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* The backdrop: a vertical gradient, untextured, no depth. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.05f, 0.05f, 0.07f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(1.0f, 0.0f);
    glColor3f(0.22f, 0.24f, 0.30f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(0.0f, 1.0f);
    glEnd();

    /* The torus, sphere-mapped. GL_MODULATE with white: the texture alone. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(36.0, (double)width / height, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.25f, 0.25f, -6.6f);
    glRotatef(52.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-18.0f, 0.0f, 0.0f, 1.0f);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glColor3f(1.0f, 1.0f, 1.0f);
    draw_torus();
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);

    /* The inset: the sphere map itself, texel for pixel where the size
     * allows, in a thin frame in the lower left corner. */
    inset = width / 4;
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, width, 0.0, height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_TEXTURE_2D);
    glColor3f(0.75f, 0.75f, 0.78f);
    glBegin(GL_QUADS);
    glVertex2f(6.0f, 6.0f);
    glVertex2f(10.0f + inset, 6.0f);
    glVertex2f(10.0f + inset, 10.0f + inset);
    glVertex2f(6.0f, 10.0f + inset);
    glEnd();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(8.0f, 8.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(8.0f + inset, 8.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(8.0f + inset, 8.0f + inset);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(8.0f, 8.0f + inset);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    example_end(&ex);
    return 0;
}
