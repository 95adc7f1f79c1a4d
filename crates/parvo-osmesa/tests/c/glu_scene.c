/*
 * Mesa's libGLU drawing through parvo's GL: quadrics (gluSphere,
 * gluCylinder, gluDisk, gluPartialDisk) with texture coordinates, on a
 * texture whose mipmaps Mesa's gluBuild2DMipmaps builds from a
 * non-power-of-two image (it asks GL_PROXY_TEXTURE_2D which size fits,
 * scales the image with its own gluScaleImage and uploads every level
 * with glTexImage2D), under a gluPerspective / gluLookAt camera: first
 * unlit (each object's colour modulates the texture), then lit by two
 * lights through the quadrics' normals.
 *
 * Linked `-lGLU -lOSMesa`, GLU first, so that every glu* call resolves to
 * Mesa's libGLU (parvo's libOSMesa also exports gluPerspective, gluLookAt,
 * gluOrtho2D, gluScaleImage, gluBuild2DMipmaps and gluErrorString, which
 * would win with -lOSMesa first). It prints GL_RENDERER and which library
 * each of gluSphere, gluBuild2DMipmaps and glTexImage2D comes from.
 *
 * GLU 1.3 §3.1-3.2 (mipmaps), §6 (quadrics), §4.1 (matrices);
 * GL 1.5 §3.8.1 (proxy textures), §3.8.8-3.8.9 (mipmap filtering), §2.14
 * (lighting).
 */
#define _GNU_SOURCE
#include <dlfcn.h>

#include "harness.h"

#define SIZE 256

static const char *library_of(const char *symbol)
{
    Dl_info info;
    void *p = dlsym(RTLD_DEFAULT, symbol);
    if (!p || !dladdr(p, &info) || !info.dli_fname)
        return "?";
    return info.dli_fname;
}

/* A 100x60 image: 10-texel checks in two colours, with a darker border
   row and column so that the texture's orientation shows. */
static void make_image(GLubyte *img, int w, int h)
{
    int x, y;
    for (y = 0; y < h; y++) {
        for (x = 0; x < w; x++) {
            GLubyte *p = img + 3 * (y * w + x);
            int check = ((x / 10) + (y / 10)) & 1;
            p[0] = check ? 240 : 40;
            p[1] = check ? 200 : 90;
            p[2] = check ? 60 : 220;
            if (x < 2 || y < 2) {
                p[0] = 20;
                p[1] = 20;
                p[2] = 20;
            }
        }
    }
}

static void draw_objects(GLUquadric *q)
{
    glPushMatrix();
    glTranslated(-0.9, 0.35, 0.0);
    glRotated(-70.0, 1.0, 0.0, 0.0);
    glColor3f(1.0f, 1.0f, 1.0f);
    gluSphere(q, 0.7, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslated(0.9, -0.6, 0.0);
    glRotated(-90.0, 1.0, 0.0, 0.0);
    glColor3f(0.9f, 1.0f, 0.8f);
    gluCylinder(q, 0.45, 0.25, 1.4, 20, 4);
    glTranslated(0.0, 0.0, 1.4);
    gluDisk(q, 0.0, 0.25, 20, 2);
    glPopMatrix();

    glPushMatrix();
    glTranslated(0.0, -1.0, -0.6);
    glRotated(-90.0, 1.0, 0.0, 0.0);
    glColor3f(1.0f, 0.85f, 0.85f);
    gluPartialDisk(q, 0.3, 1.6, 32, 3, 20.0, 320.0);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Harness h;
    GLubyte img[100 * 60 * 3];
    GLuint tex;
    GLUquadric *q;
    GLint built;

    harness_begin(&h, argc, argv, SIZE, SIZE);
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    printf("gluSphere: %s\n", library_of("gluSphere"));
    printf("gluBuild2DMipmaps: %s\n", library_of("gluBuild2DMipmaps"));
    printf("glTexImage2D: %s\n", library_of("glTexImage2D"));

    make_image(img, 100, 60);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    built = gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 100, 60, GL_RGB, GL_UNSIGNED_BYTE, img);
    if (built != 0)
        harness_die(3, "gluBuild2DMipmaps failed");
    harness_check("gluBuild2DMipmaps");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    q = gluNewQuadric();
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricTexture(q, GL_TRUE);

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 5.0, 0.0, -0.1, 0.0, 0.0, 1.0, 0.0);
    draw_objects(q);
    harness_check("quadrics");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* The same, lit (GL 1.5 §2.14): a directional and a positional light,
       the quadrics' smooth normals, each object's colour as its ambient
       and diffuse material (GL_COLOR_MATERIAL), a white specular, and the
       texture modulating the lit colour. */
    {
        static const GLfloat sun[4] = {-0.4f, 0.7f, 0.6f, 0.0f};
        static const GLfloat lamp[4] = {1.5f, 1.0f, 2.0f, 1.0f};
        static const GLfloat warm[4] = {0.9f, 0.8f, 0.6f, 1.0f};
        static const GLfloat cool[4] = {0.3f, 0.4f, 0.6f, 1.0f};
        static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        static const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        gluLookAt(0.0, 1.2, 5.0, 0.0, -0.1, 0.0, 0.0, 1.0, 0.0);
        glLightfv(GL_LIGHT0, GL_POSITION, sun);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
        glLightfv(GL_LIGHT0, GL_SPECULAR, white);
        glLightfv(GL_LIGHT1, GL_POSITION, lamp);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHT1);
        glEnable(GL_LIGHTING);
        draw_objects(q);
        glDisable(GL_LIGHTING);
        harness_check("lit quadrics");
        harness_write_framebuffer(&h, IMAGE_COMPARED);
    }

    gluDeleteQuadric(q);
    glDeleteTextures(1, &tex);
    return harness_end(&h);
}
