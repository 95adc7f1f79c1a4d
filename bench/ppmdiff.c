/* Compares two binary PPMs (P6, maxval 255) of the same size, as written
 * by `scenes --ppm`: prints one line
 *
 *   DIFF <mean abs diff> <max abs diff> <% pixels off by > 8> <% off by > 32>
 *
 * over all channels of all pixels (0..255 scale). Exit status 1 if the
 * files cannot be read or differ in size.
 *
 *   cc -O2 ppmdiff.c -o ppmdiff && ./ppmdiff a.ppm b.ppm */
#include <stdio.h>
#include <stdlib.h>

static unsigned char *read_ppm(const char *path, int *w, int *h) {
    FILE *f = fopen(path, "rb");
    int maxval;
    if (!f) {
        perror(path);
        return NULL;
    }
    if (fscanf(f, "P6 %d %d %d", w, h, &maxval) != 3 || maxval != 255 || fgetc(f) == EOF) {
        fprintf(stderr, "%s: not a P6 PPM with maxval 255\n", path);
        fclose(f);
        return NULL;
    }
    size_t n = (size_t)*w * *h * 3;
    unsigned char *p = malloc(n);
    if (!p || fread(p, 1, n, f) != n) {
        fprintf(stderr, "%s: short file\n", path);
        fclose(f);
        free(p);
        return NULL;
    }
    fclose(f);
    return p;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s A.ppm B.ppm\n", argv[0]);
        return 2;
    }
    int wa, ha, wb, hb;
    unsigned char *a = read_ppm(argv[1], &wa, &ha), *b = read_ppm(argv[2], &wb, &hb);
    if (!a || !b) return 1;
    if (wa != wb || ha != hb) {
        fprintf(stderr, "sizes differ: %dx%d vs %dx%d\n", wa, ha, wb, hb);
        return 1;
    }
    long pixels = (long)wa * ha, over8 = 0, over32 = 0;
    double sum = 0;
    int max = 0;
    for (long i = 0; i < pixels; i++) {
        int m = 0;
        for (int c = 0; c < 3; c++) {
            int d = abs(a[3 * i + c] - b[3 * i + c]);
            sum += d;
            if (d > m) m = d;
        }
        if (m > max) max = m;
        over8 += m > 8;
        over32 += m > 32;
    }
    printf("DIFF %.3f %d %.3f %.3f\n", sum / (3.0 * pixels), max, 100.0 * over8 / pixels,
           100.0 * over32 / pixels);
    return 0;
}
