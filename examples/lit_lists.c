/*
 * lit_lists.c - a lit scene built from display lists.
 *
 * What it shows
 *   A small courtyard at dusk: a checkered floor, a ring of eight pieces
 *   (columns capped with spheres, in four materials) around a larger
 *   polished sphere, lit by a warm positional lamp with attenuation and a
 *   cool directional sky light. Every piece of geometry is compiled once
 *   into a display list and drawn by calling lists:
 *
 *     SPHERE, COLUMN     unit shapes as triangle strips with normals
 *                        (glNormal3f, glVertex3f compiled into the list);
 *     FLOOR              the checkerboard, its two materials set by
 *                        glMaterialfv inside the list;
 *     PIECE + k          one list per material: glPushAttrib(
 *                        GL_LIGHTING_BIT), glMaterialfv, glPushMatrix,
 *                        glCallList(COLUMN), glTranslatef, glScalef,
 *                        glCallList(SPHERE), glPopMatrix, glPopAttrib:
 *                        lists nested three deep, the material pushed and
 *                        popped around it;
 *     RING               glCallLists(8, GL_UNSIGNED_BYTE, ...) over the
 *                        pieces with glListBase(PIECE), each piece list
 *                        also rotating about the centre, so one call draws
 *                        the whole ring;
 *     SCENE              the floor, the ring and the centre sphere,
 *                        compiled GL_COMPILE_AND_EXECUTE in the first of
 *                        two views and called again for the second.
 *
 *   The picture has two views side by side of the same lists: from the
 *   front, and from higher up after the lamp moved (the lamp's glLightfv
 *   position is not in any list, so calling SCENE again relights it).
 *
 * GL sections used (GL 1.5 numbering)
 *   §5.4 display lists (glGenLists, glNewList with GL_COMPILE and
 *   GL_COMPILE_AND_EXECUTE, glCallList, glCallLists, glListBase), §2.14
 *   lighting (glLight positional with attenuation and directional,
 *   glLightModel ambient, glMaterial with specular and shininess,
 *   GL_NORMALIZE §2.11.3), §6.1.14 glPushAttrib(GL_LIGHTING_BIT), §2.10
 *   matrices, §4.1.5 depth test, §2.11 glScissor for the two views; GLU
 *   1.3 gluPerspective, gluLookAt.
 *
 * Build
 *   cc lit_lists.c -o lit_lists -lOSMesa -lGLU -lm                  (Mesa)
 *   cc lit_lists.c -o lit_lists -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./lit_lists out.ppm [WIDTH [HEIGHT]]          (default 768x384)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

#define PI 3.14159265358979323846

/* The unit sphere as `stacks` triangle strips of `slices` quads each. */
static void sphere(int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double a0 = PI * i / stacks - PI / 2, a1 = PI * (i + 1) / stacks - PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double b = 2 * PI * j / slices;
            float x0 = (float)(cos(a0) * cos(b)), y0 = (float)sin(a0), z0 = (float)(cos(a0) * sin(b));
            float x1 = (float)(cos(a1) * cos(b)), y1 = (float)sin(a1), z1 = (float)(cos(a1) * sin(b));
            glNormal3f(x1, y1, z1);
            glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

/* A column of radius 0.25 from y = 0 to y = 1.6: its side as strips of
 * height 0.2, its top as a fan. */
static void column(int slices)
{
    int i, j;
    for (i = 0; i < 8; i++) {
        float y0 = 0.2f * i, y1 = 0.2f * (i + 1);
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double b = 2 * PI * j / slices;
            float c = (float)cos(b), s = (float)sin(b);
            glNormal3f(c, 0.0f, s);
            glVertex3f(0.25f * c, y1, 0.25f * s);
            glVertex3f(0.25f * c, y0, 0.25f * s);
        }
        glEnd();
    }
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(0.0f, 1.6f, 0.0f);
    for (j = slices; j >= 0; j--) {
        double b = 2 * PI * j / slices;
        glVertex3f(0.25f * (float)cos(b), 1.6f, 0.25f * (float)sin(b));
    }
    glEnd();
}

/* Sets the front material: diffuse (and ambient) `d`, specular `s`, shininess `n`. */
static void material(const GLfloat d[4], const GLfloat s[4], GLfloat n)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, n);
}

/* The 12x12 checkerboard on y = 0 from -6 to 6, each square a strip of
 * 2x2 quads (so the positional lamp's falloff is sampled finely enough). */
static void floor_squares(void)
{
    static const GLfloat light_stone[4] = {0.75f, 0.72f, 0.65f, 1.0f};
    static const GLfloat dark_stone[4] = {0.25f, 0.27f, 0.32f, 1.0f};
    static const GLfloat dull[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    int x, z, k, m;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (z = 0; z < 12; z++) {
        for (x = 0; x < 12; x++) {
            material((x + z) & 1 ? dark_stone : light_stone, dull, 8.0f);
            for (k = 0; k < 2; k++) {
                float z0 = -6.0f + z + 0.5f * k, z1 = z0 + 0.5f;
                glBegin(GL_TRIANGLE_STRIP);
                for (m = 0; m <= 2; m++) {
                    float xx = -6.0f + x + 0.5f * m;
                    glVertex3f(xx, 0.0f, z1);
                    glVertex3f(xx, 0.0f, z0);
                }
                glEnd();
            }
        }
    }
}

int main(int argc, char **argv)
{
    static const GLfloat materials[4][4] = {
        {0.8f, 0.2f, 0.15f, 1.0f},  /* red clay */
        {0.2f, 0.6f, 0.3f, 1.0f},   /* green glaze */
        {0.85f, 0.7f, 0.25f, 1.0f}, /* brass */
        {0.3f, 0.4f, 0.85f, 1.0f},  /* blue glaze */
    };
    static const GLfloat shiny[4] = {0.9f, 0.9f, 0.85f, 1.0f};
    static const GLfloat soft[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    static const GLfloat pearl[4] = {0.9f, 0.88f, 0.95f, 1.0f};
    static const GLfloat lamp_colour[4] = {1.0f, 0.85f, 0.6f, 1.0f};
    static const GLfloat sky_colour[4] = {0.25f, 0.3f, 0.5f, 1.0f};
    static const GLfloat sky_dir[4] = {-0.3f, 1.0f, 0.6f, 0.0f};
    static const GLfloat ambient[4] = {0.12f, 0.12f, 0.15f, 1.0f};
    static const GLubyte ring_names[8] = {0, 1, 2, 3, 0, 1, 2, 3};
    Example ex;
    GLuint base, sphere_list, column_list, floor_list, piece, scene;
    int k, view;

    example_begin_sized(&ex, argc, argv, NULL, NULL, 768, 384);

    glClearColor(0.08f, 0.07f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, lamp_colour);
    glLightfv(GL_LIGHT0, GL_SPECULAR, lamp_colour);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.04f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, sky_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, sky_colour);

    /* The lists: 4 shapes and scene lists, then 4 pieces in a row. */
    base = glGenLists(5);
    sphere_list = base;
    column_list = base + 1;
    floor_list = base + 2;
    scene = base + 3;
    piece = glGenLists(4);

    glNewList(sphere_list, GL_COMPILE);
    sphere(32, 16);
    glEndList();
    glNewList(column_list, GL_COMPILE);
    column(24);
    glEndList();
    glNewList(floor_list, GL_COMPILE);
    floor_squares();
    glEndList();
    for (k = 0; k < 4; k++) {
        glNewList(piece + (GLuint)k, GL_COMPILE);
        glPushAttrib(GL_LIGHTING_BIT);
        material(materials[k], k == 2 ? shiny : soft, k == 2 ? 60.0f : 12.0f);
        glPushMatrix();
        glTranslatef(3.0f, 0.0f, 0.0f);
        glCallList(column_list);
        glTranslatef(0.0f, 1.95f, 0.0f);
        glScalef(0.35f, 0.35f, 0.35f);
        glCallList(sphere_list);
        glPopMatrix();
        glPopAttrib();
        /* Each piece turns the next one around the centre. */
        glRotatef(45.0f, 0.0f, 1.0f, 0.0f);
        glEndList();
    }

    for (view = 0; view < 2; view++) {
        int w = ex.width / 2;
        GLfloat lamp[4];
        glViewport(view * w, 0, w, ex.height);
        glEnable(GL_SCISSOR_TEST);
        glScissor(view * w, 0, w, ex.height);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(45.0, (double)w / ex.height, 0.5, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        if (view == 0)
            gluLookAt(0.0, 3.0, 10.0, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0);
        else
            gluLookAt(6.0, 8.0, 6.5, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
        /* The lights, in world space after the camera. */
        lamp[0] = view == 0 ? 1.5f : -2.0f;
        lamp[1] = 2.5f;
        lamp[2] = view == 0 ? 2.0f : -1.0f;
        lamp[3] = 1.0f;
        glLightfv(GL_LIGHT0, GL_POSITION, lamp);
        glLightfv(GL_LIGHT1, GL_POSITION, sky_dir);
        if (view == 0) {
            glNewList(scene, GL_COMPILE_AND_EXECUTE);
            glCallList(floor_list);
            glPushMatrix();
            glListBase(piece);
            glCallLists(8, GL_UNSIGNED_BYTE, ring_names);
            glListBase(0);
            glPopMatrix();
            glPushMatrix();
            glTranslatef(0.0f, 1.2f, 0.0f);
            material(pearl, shiny, 90.0f);
            glCallList(sphere_list);
            glPopMatrix();
            glEndList();
        } else {
            glCallList(scene);
        }
    }
    glDeleteLists(base, 5);
    glDeleteLists(piece, 4);
    example_end(&ex);
    return 0;
}
