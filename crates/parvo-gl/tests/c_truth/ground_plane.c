/*
 * A ground plane y = 0 receding to the horizon, textured with a texture
 * whose texels encode their own indices (red = i, green = j, blue = 255),
 * GL_NEAREST, GL_REPEAT; used by tests/horizon.rs, which counts the pixels
 * on the wrong texel against the exact ray-plane intersection.
 *
 * usage: ground_plane OUT W H TEX FOVY NEAR FAR EX EY EZ CX CY CZ
 *                     X0 X1 Z0 Z1 S0 S1 T0 T1
 * Writes W*H RGBA bytes, bottom row first, to OUT.
 * Exit status: 0 ok, 1 usage, 2 OSMesa/IO failure, 3 GL error.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    if (argc != 22) {
        fprintf(stderr, "usage: %s OUT W H TEX FOVY NEAR FAR EX EY EZ CX CY CZ X0 X1 Z0 Z1 S0 S1 T0 T1\n",
                argv[0]);
        return 1;
    }
    int w = atoi(argv[2]), h = atoi(argv[3]), n = atoi(argv[4]);
    double a[17];
    for (int k = 0; k < 17; k++)
        a[k] = atof(argv[5 + k]);
    if (w < 1 || h < 1 || n < 1 || n > 256)
        return 1;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = calloc((size_t)w * h * 4, 1);
    unsigned char *tex = malloc((size_t)n * n * 4);
    if (!ctx || !buf || !tex || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 2;
    for (int k = 0; k < n * n; k++) {
        tex[4 * k] = (unsigned char)(k % n);
        tex[4 * k + 1] = (unsigned char)(k / n);
        tex[4 * k + 2] = 255;
        tex[4 * k + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(a[0], (double)w / h, a[1], a[2]);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(a[3], a[4], a[5], a[6], a[7], a[8], 0.0, 1.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    const double *x = a + 9, *z = a + 11, *s = a + 13, *t = a + 15;
    const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        glTexCoord2d(s[corner[k][0]], t[corner[k][1]]);
        glVertex3d(x[corner[k][0]], 0.0, z[corner[k][1]]);
    }
    glEnd();
    glFinish();
    if (glGetError() != GL_NO_ERROR)
        return 3;
    FILE *f = fopen(argv[1], "wb");
    if (!f || fwrite(buf, 1, (size_t)w * h * 4, f) != (size_t)w * h * 4 || fclose(f) != 0)
        return 2;
    OSMesaDestroyContext(ctx);
    return 0;
}
