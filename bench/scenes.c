/* The rows of the side-by-side benchmark against Mesa (bench/vs-mesa.sh):
 * one program, one scene per row, built once against Mesa (-lOSMesa -lGLU)
 * and once against parvo (-lparvo_gl, which also exports the GLU calls):
 *
 *   cc -O2 scenes.c -o scenes_mesa  -lOSMesa -lGLU -lm
 *   cc -O2 scenes.c -o scenes_parvo -L../target/release -lparvo_gl -Wl,-rpath,$PWD/../target/release -lm
 *   GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 ./scenes_mesa plane-trilinear
 *   RAYON_NUM_THREADS=2 ./scenes_parvo plane-trilinear
 *
 * Usage: scenes ROW [--frames N] [--budget SECONDS] [--grid N] [--ppm FILE] [--info]
 *        scenes --list
 *
 * A frame is glClear + the draw + glFinish, on a 1024x1024 RGBA8 OSMesa
 * buffer with a 24-bit depth buffer. One untimed warm-up frame (texture
 * upload, llvmpipe's shader compilation), then timed frames until FRAMES
 * frames (default 60) or, after at least 3, until BUDGET seconds (default
 * 1.5) of timed frames have passed. Prints a human line and one
 * machine-readable line:
 *
 *   RESULT <row> <median ms/frame> <value> <unit> <frames>
 *
 * where the value is Mpix/s of covered pixels (fill rows) or Mtri/s (mesh).
 * --ppm writes the last frame (top row first) as a binary PPM; --info
 * prints GL_RENDERER and GL_VERSION first. --list prints the rows, one a
 * line, "parvo-only" after the rows that use a parvo extension. */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "timing.h"

#define SIZE 1024
#define TEX 256

/* parvo's area filter extension (crates/parvo/src/texture/object.rs). */
#define GL_TEXTURE_AREA_FILTER_PARVO 0x6A00
#define GL_EWA_PARVO 0x6A01

/* The mesh row: a GRID x GRID grid of quads, two triangles each (360 by
 * default; --grid N for the triangle-count scaling runs). */
static int GRID = 360;

enum scene { QUAD1, QUAD3, PLANE, MESH };
enum filter { NEAREST, LINEAR, TRILINEAR, ANISO16, EWA };

struct row {
    const char *name;
    enum scene scene;
    enum filter filter;
    const char *what;
};

static const struct row ROWS[] = {
    {"quad1-nearest", QUAD1, NEAREST, "full-screen quad, 1 texel/pixel, GL_NEAREST"},
    {"quad1-linear", QUAD1, LINEAR, "full-screen quad, 1 texel/pixel, GL_LINEAR"},
    {"quad1-trilinear", QUAD1, TRILINEAR, "full-screen quad, 1 texel/pixel, GL_LINEAR_MIPMAP_LINEAR"},
    {"quad1-aniso16", QUAD1, ANISO16, "full-screen quad, 1 texel/pixel, trilinear + 16x anisotropy"},
    {"quad3-nearest", QUAD3, NEAREST, "full-screen quad, 3 texels/pixel, GL_NEAREST"},
    {"quad3-linear", QUAD3, LINEAR, "full-screen quad, 3 texels/pixel, GL_LINEAR"},
    {"quad3-trilinear", QUAD3, TRILINEAR, "full-screen quad, 3 texels/pixel, GL_LINEAR_MIPMAP_LINEAR"},
    {"quad3-aniso16", QUAD3, ANISO16, "full-screen quad, 3 texels/pixel, trilinear + 16x anisotropy"},
    {"plane-nearest", PLANE, NEAREST, "receding plane, GL_NEAREST"},
    {"plane-linear", PLANE, LINEAR, "receding plane, GL_LINEAR"},
    {"plane-trilinear", PLANE, TRILINEAR, "receding plane, GL_LINEAR_MIPMAP_LINEAR"},
    {"plane-aniso16", PLANE, ANISO16, "receding plane, trilinear + 16x anisotropy"},
    {"plane-ewa", PLANE, EWA, "receding plane, parvo's EWA (GL_EWA_PARVO)"},
    {"mesh", MESH, LINEAR, "259 200-triangle grid, glDrawElements, GL_LINEAR, depth test"},
};
#define NROWS (int)(sizeof ROWS / sizeof ROWS[0])

/* fill_quad.c's texture: red and green ramps, blue 16-texel checks. */
static void ramp_texture(unsigned char *tex) {
    for (int y = 0; y < TEX; y++)
        for (int x = 0; x < TEX; x++) {
            unsigned char *p = tex + 4 * (y * TEX + x);
            p[0] = x * 255 / TEX;
            p[1] = y * 255 / TEX;
            p[2] = ((x / 16 + y / 16) % 2) * 255;
            p[3] = 255;
        }
}

/* plane.c's texture: a 16-texel checkerboard with tinted dark squares. */
static void checker_texture(unsigned char *tex) {
    for (int y = 0; y < TEX; y++)
        for (int x = 0; x < TEX; x++) {
            unsigned char *p = tex + 4 * (y * TEX + x);
            int odd = ((x / 16) + (y / 16)) & 1;
            p[0] = odd ? 230 : 30;
            p[1] = odd ? 230 : 60 + x / 2;
            p[2] = odd ? 230 : 120 + y / 3;
            p[3] = 255;
        }
}

/* Uploads `tex` to a new bound texture and sets the row's filter:
 * GL_NEAREST and GL_LINEAR use level 0 only (glTexImage2D, min = mag
 * filter); the mipmapped filters build the chain with gluBuild2DMipmaps. */
static void setup_texture(const unsigned char *tex, enum filter f) {
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    if (f == NEAREST || f == LINEAR) {
        GLenum gf = f == NEAREST ? GL_NEAREST : GL_LINEAR;
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gf);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gf);
    } else {
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, TEX, TEX, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        if (f == ANISO16)
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 16.0f);
        if (f == EWA)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_AREA_FILTER_PARVO, GL_EWA_PARVO);
    }
    glEnable(GL_TEXTURE_2D);
}

static float *mesh_vertices, *mesh_texcoords;
static GLuint *mesh_indices;

/* A (GRID+1)^2-vertex height field over 95 % of the window (orthographic),
 * z a few sine waves so the depth test has work; texture coordinates 0..1
 * (the texture magnified about 3.8x). */
static void build_mesh(void) {
    int n = GRID + 1;
    mesh_vertices = malloc(sizeof(float) * 3 * n * n);
    mesh_texcoords = malloc(sizeof(float) * 2 * n * n);
    mesh_indices = malloc(sizeof(GLuint) * 6 * GRID * GRID);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float u = (float)i / GRID, v = (float)j / GRID;
            float *p = mesh_vertices + 3 * (j * n + i);
            p[0] = -0.95f + 1.9f * u;
            p[1] = -0.95f + 1.9f * v;
            p[2] = 0.5f * sinf(u * 12.0f) * cosf(v * 9.0f);
            mesh_texcoords[2 * (j * n + i)] = u;
            mesh_texcoords[2 * (j * n + i) + 1] = v;
        }
    GLuint *q = mesh_indices;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++) {
            GLuint a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            *q++ = a; *q++ = b; *q++ = d;
            *q++ = a; *q++ = d; *q++ = c;
        }
}

static void draw(const struct row *r) {
    switch (r->scene) {
    case QUAD1:
    case QUAD3: {
        /* 256 texels repeated 4 times over 1024 pixels: 1 texel/pixel;
         * 12 times: 3 texels/pixel. */
        float rep = r->scene == QUAD1 ? 4.0f : 12.0f;
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(-1, -1);
        glTexCoord2f(rep, 0); glVertex2f(1, -1);
        glTexCoord2f(rep, rep); glVertex2f(1, 1);
        glTexCoord2f(0, rep); glVertex2f(-1, 1);
        glEnd();
        break;
    }
    case PLANE: /* plane.c's scene */
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex3f(-200, 0, 0);
        glTexCoord2f(64, 0); glVertex3f(200, 0, 0);
        glTexCoord2f(64, 64); glVertex3f(200, 0, -400);
        glTexCoord2f(0, 64); glVertex3f(-200, 0, -400);
        glEnd();
        break;
    case MESH:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, 6 * GRID * GRID, GL_UNSIGNED_INT, mesh_indices);
        break;
    }
    glFinish();
}

static int write_ppm(const char *path, const unsigned char *buf) {
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", SIZE, SIZE);
    /* OSMesa's buffer has its bottom row first (OSMESA_Y_UP). */
    for (int y = SIZE - 1; y >= 0; y--)
        for (int x = 0; x < SIZE; x++)
            fwrite(buf + 4 * ((long)y * SIZE + x), 1, 3, f);
    return fclose(f) != 0;
}

int main(int argc, char **argv) {
    const char *row_name = NULL, *ppm = NULL;
    int frames = 60, info = 0;
    double budget = 1.5;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--list") == 0) {
            for (int k = 0; k < NROWS; k++)
                printf("%s%s\n", ROWS[k].name, ROWS[k].filter == EWA ? " parvo-only" : "");
            return 0;
        } else if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
            frames = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--grid") == 0 && i + 1 < argc) {
            GRID = atoi(argv[++i]);
            if (GRID < 1 || GRID > 2048) {
                fprintf(stderr, "--grid must be 1..2048\n");
                return 1;
            }
        } else if (strcmp(argv[i], "--budget") == 0 && i + 1 < argc) {
            budget = atof(argv[++i]);
        } else if (strcmp(argv[i], "--ppm") == 0 && i + 1 < argc) {
            ppm = argv[++i];
        } else if (strcmp(argv[i], "--info") == 0) {
            info = 1;
        } else if (argv[i][0] != '-' && !row_name) {
            row_name = argv[i];
        } else {
            fprintf(stderr, "%s: bad argument %s\n", argv[0], argv[i]);
            return 2;
        }
    }
    if (frames < 1) frames = 1;
    const struct row *r = NULL;
    for (int k = 0; k < NROWS; k++)
        if (row_name && strcmp(row_name, ROWS[k].name) == 0) r = &ROWS[k];
    if (!r) {
        fprintf(stderr, "usage: %s ROW [--frames N] [--budget SECONDS] [--grid N] [--ppm FILE] [--info]\n"
                        "       %s --list\n",
                argv[0], argv[0]);
        return 2;
    }

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = malloc(SIZE * SIZE * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    if (info)
        printf("INFO renderer=%s | version=%s\n", (const char *)glGetString(GL_RENDERER),
               (const char *)glGetString(GL_VERSION));

    static unsigned char tex[TEX * TEX * 4];
    if (r->scene == PLANE) checker_texture(tex);
    else ramp_texture(tex);
    setup_texture(tex, r->filter);
    if (r->scene == PLANE) {
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        gluPerspective(60.0, 1.0, 0.1, 1000.0);
        glMatrixMode(GL_MODELVIEW);
        gluLookAt(0.0, 1.0, 0.0, 0.0, 0.6, -10.0, 0.0, 1.0, 0.0);
    } else if (r->scene == MESH) {
        build_mesh();
        glEnable(GL_DEPTH_TEST);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, mesh_vertices);
        glTexCoordPointer(2, GL_FLOAT, 0, mesh_texcoords);
    }
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "%s %s: GL error 0x%04x in the set-up\n", argv[0], r->name, err);
        return 1;
    }

    draw(r); /* warm-up */
    double *t = malloc(sizeof(double) * frames);
    double spent = 0;
    int n = 0;
    while (n < frames && (n < 3 || spent < budget)) {
        double t0 = now();
        draw(r);
        t[n] = now() - t0;
        spent += t[n++];
    }
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "%s %s: GL error 0x%04x while drawing\n", argv[0], r->name, err);
        return 1;
    }

    long covered = 0;
    for (long i = 0; i < (long)SIZE * SIZE; i++)
        covered += buf[4 * i + 3] != 0;
    double med = median(t, n);
    if (r->scene == MESH) {
        double tris = 2.0 * GRID * GRID;
        printf("%s %s: median %.3f ms/frame, %.2f Mtri/s (%.0f triangles, %ld covered pixels, "
               "%d frames)\n",
               argv[0], r->name, med * 1e3, tris / med / 1e6, tris, covered, n);
        printf("RESULT %s %.4f %.4f Mtri/s %d\n", r->name, med * 1e3, tris / med / 1e6, n);
    } else {
        printf("%s %s: median %.3f ms/frame, %.1f Mpix/s over %ld covered pixels (%d frames)\n",
               argv[0], r->name, med * 1e3, covered / med / 1e6, covered, n);
        printf("RESULT %s %.4f %.4f Mpix/s %d\n", r->name, med * 1e3, covered / med / 1e6, n);
    }
    if (ppm && write_ppm(ppm, buf)) return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
