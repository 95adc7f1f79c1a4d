/*
 * Switching buffers, sizes and contexts with OSMesaMakeCurrent, as an
 * OSMesa program does: two contexts (RGBA and BGRA) take turns; one is
 * bound to a second buffer of the same size, then to one of another size.
 * The first binding of a context sets its viewport to the buffer; later
 * bindings keep it, whatever the size (so the 96x40 buffer is drawn
 * through the 64x64 viewport until the program sets another). Rebinding
 * a context to the buffer it drew last and drawing without glClear adds
 * to that picture. Every buffer is written as an image at the end, after
 * the contexts moved on: what OSMesa left in them.
 *
 * It prints GL_RENDERER, the viewport after each binding, what
 * OSMesaGetColorBuffer and OSMesaGetCurrentContext report; the test
 * compares those lines and the images with Mesa's.
 */
#include <math.h>

#include "harness.h"

static void ortho_unit(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A cleared background and a shaded fan in the viewport; `k` varies it. */
static void draw(float r, float g, float b, int k)
{
    int i;
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ortho_unit();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.05f * k, 0.02f);
    for (i = 0; i <= 6; i++) {
        float a = 0.9f + 1.1f * (float)i + 0.3f * k;
        glColor3f(0.2f * (i % 3), 0.15f * (float)i, 1.0f - 0.1f * (float)i);
        glVertex2f(0.83f * cosf(a), 0.79f * sinf(a));
    }
    glEnd();
    glFinish();
}

static void print_viewport(const char *when)
{
    GLint v[4];
    glGetIntegerv(GL_VIEWPORT, v);
    printf("viewport %s: %d %d %d %d\n", when, v[0], v[1], v[2], v[3]);
}

static void bind(OSMesaContext c, void *buf, int w, int h, const char *when)
{
    if (!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, w, h))
        harness_die(2, "OSMesaMakeCurrent failed");
    print_viewport(when);
}

int main(int argc, char **argv)
{
    Harness h;
    static GLubyte a1[64 * 64 * 4], a2[64 * 64 * 4], a3[96 * 40 * 4], b1[32 * 48 * 4];
    OSMesaContext a, b;
    GLint w, hh, format;
    void *p;

    if (argc != 2)
        harness_die(1, "usage: switching OUTPUT");
    h.out = fopen(argv[1], "wb");
    if (!h.out)
        harness_die(2, "cannot open output file");
    a = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    b = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, NULL);
    if (!a || !b)
        harness_die(2, "OSMesaCreateContextExt failed");

    bind(a, a1, 64, 64, "a on a1 64x64 (first binding)");
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    draw(0.6f, 0.1f, 0.1f, 0);
    bind(b, b1, 32, 48, "b on b1 32x48 (first binding)");
    draw(0.1f, 0.6f, 0.1f, 1);
    bind(a, a2, 64, 64, "a on a2 64x64");
    draw(0.1f, 0.1f, 0.6f, 2);
    bind(a, a3, 96, 40, "a on a3 96x40");
    draw(0.5f, 0.5f, 0.1f, 3);
    glViewport(0, 0, 96, 40);
    print_viewport("a on a3 after glViewport");
    ortho_unit();
    glColor3f(0.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.2f, -0.9f);
    glVertex2f(0.95f, -0.8f);
    glVertex2f(0.6f, 0.9f);
    glEnd();
    glFinish();
    /* b again, on the buffer it drew last: drawing without glClear adds. */
    bind(b, b1, 32, 48, "b on b1 again");
    ortho_unit();
    glColor3f(1.0f, 0.5f, 0.0f);
    glBegin(GL_QUADS);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(-0.2f, -0.9f);
    glVertex2f(-0.2f, -0.1f);
    glVertex2f(-0.9f, -0.1f);
    glEnd();
    glFinish();
    harness_check("drawing");

    if (!OSMesaGetColorBuffer(a, &w, &hh, &format, &p))
        harness_die(2, "OSMesaGetColorBuffer failed");
    printf("a's colour buffer: %dx%d format 0x%x, a3: %s\n", w, hh, (unsigned)format,
           p == (void *)a3 ? "yes" : "no");
    printf("current is b: %s\n", OSMesaGetCurrentContext() == b ? "yes" : "no");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    printf("current after release: %s\n", OSMesaGetCurrentContext() ? "some" : "none");

    harness_write_image(&h, 64, 64, 4, 64 * 4, IMAGE_COMPARED, a1);
    harness_write_image(&h, 32, 48, 4, 32 * 4, IMAGE_COMPARED, b1);
    harness_write_image(&h, 64, 64, 4, 64 * 4, IMAGE_COMPARED, a2);
    harness_write_image(&h, 96, 40, 4, 96 * 4, IMAGE_COMPARED, a3);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
    return fclose(h.out) == 0 ? 0 : 2;
}
