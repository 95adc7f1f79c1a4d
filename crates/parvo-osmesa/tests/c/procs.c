/*
 * OSMesaGetProcAddress for every exported name: the library is opened with
 * dlopen, and for each name in the file given (one a line, as `nm -D`
 * lists the exports) OSMesaGetProcAddress must return the address dlsym
 * finds; a name the library lacks, NULL. Then a context is made and drawn
 * into through pointers from OSMesaGetProcAddress alone, so they work.
 *
 * Usage: procs LIBRARY NAMES_FILE. Prints "ok N" or what is wrong.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef OSMESAproc (*GetProc)(const char *);

int main(int argc, char **argv)
{
    void *lib;
    GetProc get;
    FILE *names;
    char name[256];
    int n = 0, bad = 0;
    if (argc != 3)
        return 1;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        printf("dlopen: %s\n", dlerror());
        return 2;
    }
    get = (GetProc)dlsym(lib, "OSMesaGetProcAddress");
    names = fopen(argv[2], "r");
    if (!get || !names)
        return 2;
    while (fscanf(names, "%255s", name) == 1) {
        void *want = dlsym(lib, name);
        void *got = (void *)get(name);
        n++;
        if (!want || got != want) {
            printf("%s: OSMesaGetProcAddress %p, dlsym %p\n", name, got, want);
            bad++;
        }
    }
    if (get("glNoSuchFunction") || get("") || get("glbegin")) {
        printf("a name the library lacks resolved\n");
        bad++;
    }
    {
        OSMesaContext (*create)(GLenum, OSMesaContext) =
            (OSMesaContext(*)(GLenum, OSMesaContext))get("OSMesaCreateContext");
        GLboolean (*make)(OSMesaContext, void *, GLenum, GLsizei, GLsizei) =
            (GLboolean(*)(OSMesaContext, void *, GLenum, GLsizei, GLsizei))get("OSMesaMakeCurrent");
        void (*clear_color)(GLclampf, GLclampf, GLclampf, GLclampf) =
            (void (*)(GLclampf, GLclampf, GLclampf, GLclampf))get("glClearColor");
        void (*clear)(GLbitfield) = (void (*)(GLbitfield))get("glClear");
        void (*finish)(void) = (void (*)(void))get("glFinish");
        const GLubyte *(*get_string)(GLenum) = (const GLubyte *(*)(GLenum))get("glGetString");
        GLenum (*get_error)(void) = (GLenum(*)(void))get("glGetError");
        static unsigned char px[2 * 2 * 4];
        OSMesaContext c = create(OSMESA_RGBA, NULL);
        const char *renderer;
        if (!c || !make(c, px, GL_UNSIGNED_BYTE, 2, 2))
            return 2;
        clear_color(1.0f, 0.5f, 0.0f, 1.0f);
        clear(GL_COLOR_BUFFER_BIT);
        finish();
        renderer = (const char *)get_string(GL_RENDERER);
        if (!renderer || strncmp(renderer, "parvo", 5) != 0 || px[0] != 255 || px[1] != 128 ||
            px[2] != 0 || get_error() != GL_NO_ERROR) {
            printf("drawing through the pointers failed: %s %d %d %d\n", renderer ? renderer : "(null)",
                   px[0], px[1], px[2]);
            bad++;
        }
    }
    if (bad)
        return 3;
    printf("ok %d\n", n);
    return 0;
}
