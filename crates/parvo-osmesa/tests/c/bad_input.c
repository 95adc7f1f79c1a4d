/*
 * Bad input to OSMesa and GL: what each call returns, and GL's errors.
 *
 * The first part is calls whose result Mesa defines (it refuses them,
 * or GL reports an error): the test holds parvo's lines to Mesa's. With
 * --beyond-mesa it goes on to calls on which Mesa's OSMesa would crash
 * or read freed memory (NULL or destroyed contexts, no current context,
 * a NULL attribute list, a context current on two threads at once);
 * parvo refuses them, and the test checks parvo's answers. A buffer too
 * small for the size given cannot be detected by any OSMesa (C passes
 * only a pointer), so it is not here.
 *
 * It prints GL_RENDERER once a context is current, and writes "alive" to
 * its output file (`bad_input OUTPUT [--beyond-mesa]`) when it gets to
 * its end.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define SHOW(what, value) printf("%s: %ld\n", what, (long)(value))
#define SHOW_PTR(what, p) printf("%s: %s\n", what, (p) ? "non-null" : "null")

static void show_error(const char *after)
{
    printf("glGetError after %s: 0x%04x\n", after, (unsigned)glGetError());
}

static unsigned char pixels[16 * 16 * 4];
static OSMesaContext shared;

static void *take_shared(void *arg)
{
    GLboolean made = OSMesaMakeCurrent(shared, pixels, GL_UNSIGNED_BYTE, 16, 16);
    (void)arg;
    printf("other thread: make current: %d, current: %s\n", made,
           OSMesaGetCurrentContext() == shared ? "shared" : "none");
    if (made) {
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
    }
    /* The thread ends with the context current: that lets it go. */
    return NULL;
}

static void other_thread(const char *when)
{
    pthread_t t;
    printf("%s\n", when);
    fflush(stdout);
    if (pthread_create(&t, NULL, take_shared, NULL) != 0 || pthread_join(t, NULL) != 0)
        printf("pthread failed\n");
    fflush(stdout);
}

int main(int argc, char **argv)
{
    static const int unknown_attribute[] = {0x7777, 1, 0};
    static const int bad_profile[] = {OSMESA_PROFILE, 0x1234, 0};
    static const int major_zero[] = {OSMESA_CONTEXT_MAJOR_VERSION, 0, 0};
    static const int too_new[] = {OSMESA_CONTEXT_MAJOR_VERSION, 9, OSMESA_CONTEXT_MINOR_VERSION, 9, 0};
    static const int negative_depth[] = {OSMESA_DEPTH_BITS, -1, 0};
    int beyond = argc > 2 && strcmp(argv[2], "--beyond-mesa") == 0;
    FILE *out;
    OSMesaContext c, c565, ci;
    GLint v;

    SHOW_PTR("create unknown format", OSMesaCreateContext(0x7777, NULL));
    SHOW_PTR("create negative depth bits", OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL));
    SHOW_PTR("create negative stencil bits", OSMesaCreateContextExt(OSMESA_RGBA, 16, -8, 0, NULL));
    SHOW_PTR("attribs unknown attribute", OSMesaCreateContextAttribs(unknown_attribute, NULL));
    SHOW_PTR("attribs unknown profile", OSMesaCreateContextAttribs(bad_profile, NULL));
    SHOW_PTR("attribs major version 0", OSMesaCreateContextAttribs(major_zero, NULL));
    SHOW_PTR("attribs version 9.9", OSMesaCreateContextAttribs(too_new, NULL));
    SHOW_PTR("attribs negative depth bits", OSMesaCreateContextAttribs(negative_depth, NULL));

    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    c565 = OSMesaCreateContext(OSMESA_RGB_565, NULL);
    ci = OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL);
    SHOW_PTR("create RGBA", c);
    SHOW_PTR("create RGB_565", c565);
    SHOW_PTR("create COLOR_INDEX", ci);
    SHOW("make current NULL buffer", OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, 4, 4));
    SHOW("make current width 0", OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 0, 4));
    SHOW("make current height -1", OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 4, -1));
    SHOW("make current GL_BYTE", OSMesaMakeCurrent(c, pixels, GL_BYTE, 4, 4));
    SHOW("make current 565 with GL_UNSIGNED_BYTE", OSMesaMakeCurrent(c565, pixels, GL_UNSIGNED_BYTE, 4, 4));
    SHOW("make current COLOR_INDEX", OSMesaMakeCurrent(ci, pixels, GL_UNSIGNED_BYTE, 4, 4));
    SHOW_PTR("current after refusals", OSMesaGetCurrentContext());
    SHOW("make current RGBA", OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 16, 16));
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    SHOW("make current again with NULL buffer", OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, 16, 16));
    SHOW("still current", OSMesaGetCurrentContext() == c);
    show_error("OSMesa refusals");

    glEnable(0x7777);
    show_error("glEnable(0x7777)");
    glMatrixMode(0x7777);
    show_error("glMatrixMode(0x7777)");
    /* (glGetError itself is refused between glBegin and glEnd: Mesa
       returns 0 there, parvo the error, so it is asked after glEnd.) */
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    show_error("glBegin inside glBegin");
    glEnd();
    show_error("glEnd without glBegin");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    show_error("glTexImage2D width -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0x7777, NULL);
    show_error("glTexImage2D type 0x7777");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    show_error("glTexParameteri(MIN_FILTER, GL_REPEAT)");
    glPopMatrix();
    show_error("glPopMatrix on an empty stack");
    glViewport(0, 0, -1, 4);
    show_error("glViewport width -1");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    show_error("glDrawArrays count -1");
    SHOW_PTR("glGetString(0x7777)", glGetString(0x7777));
    show_error("glGetString(0x7777)");
    show_error("nothing");

    SHOW("release", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    SHOW_PTR("current after release", OSMesaGetCurrentContext());
    OSMesaDestroyContext(c565);
    OSMesaDestroyContext(ci);

    if (beyond) {
        static const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
        OSMesaContext none;
        GLint w = -1, h = -1, f = -1;
        void *p = pixels;

        printf("-- beyond Mesa\n");
        SHOW_PTR("attribs NULL list", none = OSMesaCreateContextAttribs(NULL, NULL));
        SHOW("depth buffer before any binding", OSMesaGetDepthBuffer(none, &w, &h, &f, &p));
        SHOW_PTR("... its pointer", p);
        OSMesaDestroyContext(none);
        SHOW_PTR("attribs core profile", OSMesaCreateContextAttribs(core, NULL));
        SHOW_PTR("create with a bogus sharelist", OSMesaCreateContext(OSMESA_RGBA, (OSMesaContext)0x1230));
        SHOW("make current 16385 wide", OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 16385, 1));
        SHOW("colour buffer of NULL", OSMesaGetColorBuffer(NULL, &w, &h, &f, &p));
        SHOW("depth buffer of NULL", OSMesaGetDepthBuffer(NULL, &w, &h, &f, &p));
        v = -5;
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        OSMesaGetIntegerv(OSMESA_WIDTH, &v);
        SHOW("OSMesaGetIntegerv without a context", v);
        SHOW("glGetError without a context", glGetError());
        SHOW_PTR("glGetString without a context", glGetString(GL_VERSION));
        glClear(GL_COLOR_BUFFER_BIT);

        shared = OSMesaCreateContext(OSMESA_RGBA, NULL);
        SHOW("make current here", OSMesaMakeCurrent(shared, pixels, GL_UNSIGNED_BYTE, 16, 16));
        other_thread("while current here:");
        SHOW("still current here", OSMesaGetCurrentContext() == shared);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        other_thread("released here:");
        SHOW("make current here after the thread ended", OSMesaMakeCurrent(shared, pixels, GL_UNSIGNED_BYTE, 16, 16));
        SHOW("green from the other thread", pixels[1] == 255 && pixels[0] == 0);
        OSMesaDestroyContext(shared);
        SHOW_PTR("current after destroying it", OSMesaGetCurrentContext());
        SHOW("make current destroyed", OSMesaMakeCurrent(shared, pixels, GL_UNSIGNED_BYTE, 16, 16));
        OSMesaDestroyContext(c);
        SHOW("make current destroyed (2)", OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, 16, 16));
        OSMesaDestroyContext(c);
        OSMesaDestroyContext(NULL);
        OSMesaDestroyContext((OSMesaContext)0x1230);
        printf("-- alive\n");
    } else {
        OSMesaDestroyContext(c);
    }
    (void)v;
    /* The output file says the program got to its end. */
    out = argc > 1 ? fopen(argv[1], "w") : NULL;
    if (!out || fputs("alive\n", out) < 0 || fclose(out) != 0)
        return 2;
    return 0;
}
