/*
 * picking.c - picking objects under the mouse with GL's selection mode.
 *
 * What it shows
 *   A small scene (a floor, three cubes and a pyramid, some overlapping on
 *   the screen) is drawn once normally. Then, for six fixed "mouse
 *   clicks", the scene is drawn again in GL_SELECT mode, each object under
 *   its own name (glLoadName; the cubes as name 1 with a sub-name per cube,
 *   glPushName), through a projection narrowed by gluPickMatrix to a 7x7
 *   pixel region around the click. GL writes a hit record for each object
 *   that reaches that region after clipping: its names and the minimum and
 *   maximum window depth of what it drew there (scaled to 0 .. 2^32 - 1).
 *   The object nearest the eye is the record with the smallest minimum
 *   depth. Each click is printed (on stdout: the hits, nearest first) and
 *   marked in the picture: a ring in the colour of the object picked (grey
 *   for nothing) on a black one, with a short line to as many dots as the
 *   click had hits.
 *
 *   Nothing of the selection passes reaches the framebuffer: in GL_SELECT
 *   mode primitives are only clipped and counted.
 *
 * GL sections used (GL 1.5 numbering)
 *   §5.2 selection (glSelectBuffer, glRenderMode, glInitNames, glPushName,
 *   glLoadName, glPopName, hit records), §2.11 clipping, §2.10 the
 *   projection; GLU 1.3 gluPickMatrix, gluPerspective, gluLookAt.
 *
 * Build
 *   cc picking.c -o picking -lOSMesa -lGLU -lm          (Mesa)
 *   cc picking.c -o picking -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./picking out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

enum { FLOOR = 1, CUBES = 2, PYRAMID = 3 };

static const GLfloat cube_colour[3][3] = {{0.9f, 0.3f, 0.2f}, {0.2f, 0.7f, 0.3f}, {0.3f, 0.4f, 0.95f}};
static const GLfloat cube_at[3][3] = {{-1.2f, 0.3f, 0.5f}, {0.2f, -0.6f, 0.4f}, {1.0f, 0.9f, 0.7f}};
static const GLfloat cube_size[3] = {0.5f, 0.4f, 0.7f};

static void cube(const GLfloat *at, float s, const GLfloat *colour)
{
    /* Each face with its own shade, as if lit from the upper left. */
    static const float shade[6] = {0.55f, 0.8f, 0.65f, 0.9f, 1.0f, 0.4f};
    static const int face[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1},
                                   {3, 2, 6, 7}, {1, 5, 6, 2}, {0, 3, 7, 4}};
    float v[8][3];
    for (int k = 0; k < 8; k++) {
        v[k][0] = at[0] + ((k & 1) ^ ((k >> 1) & 1) ? s : -s);
        v[k][1] = at[1] + (k & 2 ? s : -s);
        v[k][2] = at[2] + (k & 4 ? s : -s);
    }
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3f(colour[0] * shade[f], colour[1] * shade[f], colour[2] * shade[f]);
        for (int k = 0; k < 4; k++)
            glVertex3fv(v[face[f][k]]);
    }
    glEnd();
}

static void pyramid(void)
{
    static const GLfloat apex[3] = {-0.2f, 1.6f, 1.6f};
    static const GLfloat base[4][3] = {
        {-0.9f, 1.0f, 0.0f}, {0.5f, 1.0f, 0.0f}, {0.5f, 2.3f, 0.0f}, {-0.9f, 2.3f, 0.0f}};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 4; k++) {
        float s = 0.5f + 0.12f * k;
        glColor3f(0.95f * s, 0.8f * s, 0.2f * s);
        glVertex3fv(base[k]);
        glVertex3fv(base[(k + 1) % 4]);
        glVertex3fv(apex);
    }
    glEnd();
}

/* The scene, each object under its name (in GL_RENDER mode the name
 * commands are ignored). */
static void scene(void)
{
    glLoadName(FLOOR);
    glBegin(GL_QUADS);
    for (int j = -3; j < 3; j++)
        for (int i = -3; i < 3; i++) {
            float g = ((i + j) & 1) ? 0.35f : 0.5f;
            glColor3f(g, g, g * 1.1f);
            glVertex3f((float)i, (float)j, 0.0f);
            glVertex3f(i + 1.0f, (float)j, 0.0f);
            glVertex3f(i + 1.0f, j + 1.0f, 0.0f);
            glVertex3f((float)i, j + 1.0f, 0.0f);
        }
    glEnd();
    glLoadName(CUBES);
    for (int c = 0; c < 3; c++) {
        glPushName((GLuint)c);
        cube(cube_at[c], cube_size[c], cube_colour[c]);
        glPopName();
    }
    glLoadName(PYRAMID);
    pyramid();
}

static void projection(int width, int height)
{
    gluPerspective(45.0, (double)width / height, 1.0, 30.0);
}

static void camera(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2.5, -6.0, 4.5, 0.0, 0.3, 0.5, 0.0, 0.0, 1.0);
}

/* A hit: the names and the nearest depth. */
typedef struct {
    GLuint names[4];
    GLuint count;
    GLuint zmin;
} Hit;

/* Picks at window pixel (x, y); returns the number of hits (sorted
 * nearest first into `hits`). */
static int pick(const Example *ex, int x, int y, Hit *hits, int max_hits)
{
    static GLuint buffer[512];
    GLint viewport[4] = {0, 0, ex->width, ex->height};
    glSelectBuffer(512, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix(x + 0.5, y + 0.5, 7.0, 7.0, viewport);
    projection(ex->width, ex->height);
    camera();
    scene();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    int n = glRenderMode(GL_RENDER);
    if (n < 0)
        n = 0; /* the buffer overflowed: not with this scene */
    int k = 0, kept = 0;
    for (int h = 0; h < n; h++) {
        Hit hit;
        hit.count = buffer[k];
        hit.zmin = buffer[k + 1];
        for (GLuint i = 0; i < hit.count && i < 4; i++)
            hit.names[i] = buffer[k + 3 + i];
        k += 3 + (int)buffer[k];
        if (kept == max_hits)
            continue;
        /* Insertion by depth, nearest first. */
        int at = kept++;
        while (at > 0 && hits[at - 1].zmin > hit.zmin) {
            hits[at] = hits[at - 1];
            at--;
        }
        hits[at] = hit;
    }
    return kept;
}

static const char *name_of(const Hit *h)
{
    static const char *cubes[3] = {"red cube", "green cube", "blue cube"};
    switch (h->names[0]) {
    case FLOOR: return "floor";
    case CUBES: return h->count > 1 && h->names[1] < 3 ? cubes[h->names[1]] : "cube";
    case PYRAMID: return "pyramid";
    default: return "?";
    }
}

static void colour_of(const Hit *h, int n, GLfloat *c)
{
    c[0] = c[1] = c[2] = 0.6f;
    if (n == 0)
        return;
    if (h->names[0] == CUBES && h->count > 1 && h->names[1] < 3)
        memcpy(c, cube_colour[h->names[1]], sizeof(GLfloat) * 3);
    else if (h->names[0] == PYRAMID)
        c[0] = 0.95f, c[1] = 0.8f, c[2] = 0.2f;
    else if (h->names[0] == FLOOR)
        c[0] = c[1] = c[2] = 1.0f;
}

/* The ring, line and dots of a mark at window (x, y), `width` wide. */
static void mark_shape(int x, int y, int dots, float width)
{
    glLineWidth(width);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 24; k++) {
        float a = (float)k * 6.2831853f / 24.0f;
        glVertex2f(x + 0.5f + 9.0f * cosf(a), y + 0.5f + 9.0f * sinf(a));
    }
    glEnd();
    /* (Off the diagonal: a 45-degree segment through pixel centres is a
     * tie of the diamond-exit rule, where implementations may differ.) */
    glBegin(GL_LINES);
    glVertex2f(x + 9.3f, y + 8.1f);
    glVertex2f(x + 18.6f, y + 16.7f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(width + 3.0f);
    glBegin(GL_POINTS);
    for (int d = 0; d < dots; d++)
        glVertex2f(x + 23.5f + 8.0f * d, y + 17.5f);
    glEnd();
    glPointSize(1.0f);
}

/* A mark in `colour` over a black one of the same shape. */
static void mark(int x, int y, const GLfloat *colour, int dots)
{
    glColor3f(0.0f, 0.0f, 0.0f);
    mark_shape(x, y, dots, 4.0f);
    glColor3fv(colour);
    mark_shape(x, y, dots, 2.0f);
}

int main(int argc, char **argv)
{
    Example ex;
    example_begin(&ex, argc, argv, NULL, NULL);
    glViewport(0, 0, ex.width, ex.height);
    glClearColor(0.1f, 0.12f, 0.16f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    projection(ex.width, ex.height);
    camera();
    glInitNames();
    glPushName(0);
    scene();

    /* Clicks, as fractions of the window. */
    static const float clicks[6][2] = {
        {0.36f, 0.52f}, {0.52f, 0.42f}, {0.62f, 0.62f}, {0.5f, 0.6f}, {0.3f, 0.25f}, {0.08f, 0.92f}};
    int marks[6][2];
    GLfloat colours[6][3];
    int counts[6];
    for (int c = 0; c < 6; c++) {
        int x = (int)(clicks[c][0] * ex.width), y = (int)(clicks[c][1] * ex.height);
        Hit hits[8];
        int n = pick(&ex, x, y, hits, 8);
        printf("click (%d, %d): %d hit%s", x, y, n, n == 1 ? "" : "s");
        for (int h = 0; h < n; h++)
            printf("%s %s (z %.4f)", h ? "," : ":", name_of(&hits[h]),
                   hits[h].zmin / 4294967295.0);
        printf("\n");
        marks[c][0] = x;
        marks[c][1] = y;
        colour_of(hits, n, colours[c]);
        counts[c] = n;
    }

    /* The marks, over the scene in window coordinates. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, ex.width, 0, ex.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int c = 0; c < 6; c++)
        mark(marks[c][0], marks[c][1], colours[c], counts[c]);
    example_end(&ex);
    return 0;
}
