/*
 * bitmapped_text.c - text drawn with glBitmap from a font of our own.
 *
 * What it shows
 *   A 5x7 pixel font (written out below as little pictures, one string per
 *   row) turned into glBitmap images at three sizes (each font pixel 1, 2
 *   or 3 screen pixels square; rows of 1 or 2 bytes, so
 *   GL_UNPACK_ALIGNMENT is 1). A string is drawn as GLUT's bitmap fonts
 *   draw it: one glRasterPos for the start, then one glBitmap per
 *   character, whose xmove advances the raster position to the next one.
 *
 *   - a title with a drop shadow (the same string twice, one pixel apart);
 *   - lines of text in several colours: the colour of a bitmap's
 *     fragments is the raster colour, the one current when glRasterPos
 *     was called (a glColor between glRasterPos and glBitmap changes
 *     nothing, which the grey line shows);
 *   - a wire cube in perspective with its corners labelled: glRasterPos3f
 *     at each corner is transformed and projected like a vertex, so the
 *     labels follow the cube; one more label placed behind the eye gives
 *     an invalid raster position and draws nothing; the labels are depth
 *     tested at the raster position's depth against the cube's filled
 *     front face, so the label of the corner behind it is hidden;
 *   - a caption placed in window coordinates with glWindowPos2i (GL 1.4).
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.13 the current raster position (glRasterPos, glWindowPos, valid and
 *   invalid positions, the raster colour), §3.7 bitmaps (glBitmap, xmove),
 *   §3.6.1 the unpack alignment, §4.1.5 the depth test of bitmap fragments.
 *
 * Build
 *   cc bitmapped_text.c -o bitmapped_text -lOSMesa -lGLU -lm          (Mesa)
 *   cc bitmapped_text.c -o bitmapped_text -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./bitmapped_text out.ppm [WIDTH [HEIGHT]]          (default 512x512)
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

/* The font: each glyph's seven rows, top first, '#' for a set pixel. */
static const struct {
    char c;
    const char *rows[7];
} font[] = {
    {'A', {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'B', {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "}},
    {'C', {" ### ", "#   #", "#    ", "#    ", "#    ", "#   #", " ### "}},
    {'D', {"#### ", "#   #", "#   #", "#   #", "#   #", "#   #", "#### "}},
    {'E', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"}},
    {'F', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "}},
    {'G', {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"}},
    {'H', {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'I', {" ### ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'J', {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "}},
    {'K', {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"}},
    {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
    {'M', {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"}},
    {'N', {"#   #", "##  #", "# # #", "#  ##", "#   #", "#   #", "#   #"}},
    {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'P', {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "}},
    {'Q', {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"}},
    {'R', {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"}},
    {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
    {'T', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'U', {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'V', {"#   #", "#   #", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'W', {"#   #", "#   #", "#   #", "# # #", "# # #", "## ##", "#   #"}},
    {'X', {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"}},
    {'Y', {"#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'Z', {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"}},
    {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
    {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
    {'3', {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "}},
    {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
    {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
    {'6', {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "}},
    {'7', {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "}},
    {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
    {'9', {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "}},
    {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
    {',', {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "}},
    {':', {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "}},
    {'!', {"  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "     ", "  #  "}},
    {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
    {'\'', {"  #  ", "  #  ", " #   ", "     ", "     ", "     ", "     "}},
    {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
    {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
    {'/', {"    #", "    #", "   # ", "  #  ", " #   ", "#    ", "#    "}},
};
enum { GLYPHS = sizeof font / sizeof font[0], MAX_SCALE = 3 };

/* The bitmaps: per scale, per glyph, 7 * scale rows (bottom first) of
 * (5 * scale + 7) / 8 bytes, most significant bit leftmost. */
static GLubyte bitmaps[MAX_SCALE][GLYPHS][7 * MAX_SCALE * 2];

static void build_font(void)
{
    for (int s = 1; s <= MAX_SCALE; s++) {
        int bytes = (5 * s + 7) / 8;
        for (int g = 0; g < GLYPHS; g++) {
            GLubyte *b = bitmaps[s - 1][g];
            memset(b, 0, sizeof bitmaps[0][0]);
            for (int y = 0; y < 7 * s; y++) {
                const char *row = font[g].rows[6 - y / s];
                for (int x = 0; x < 5 * s; x++)
                    if (row[x / s] == '#')
                        b[y * bytes + x / 8] |= (GLubyte)(0x80 >> (x % 8));
            }
        }
    }
}

/* Draws `text` from the current raster position at `scale`; unknown
 * characters (and spaces) only move. */
static void text(const char *s, int scale)
{
    for (; *s; s++) {
        int g = 0;
        while (g < GLYPHS && font[g].c != *s)
            g++;
        if (g == GLYPHS)
            glBitmap(0, 0, 0, 0, 6.0f * scale, 0, NULL);
        else
            glBitmap(5 * scale, 7 * scale, 0, 0, 6.0f * scale, 0, bitmaps[scale - 1][g]);
    }
}

static void label(const char *s, float x, float y, float z)
{
    glRasterPos3f(x, y, z);
    text(s, 2);
}

int main(int argc, char **argv)
{
    Example ex;
    example_begin(&ex, argc, argv, NULL, NULL);
    build_font();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glViewport(0, 0, ex.width, ex.height);
    glClearColor(0.07f, 0.09f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Window-like coordinates for the 2D text. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, ex.width, 0, ex.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    float top = ex.height - 40.0f;
    glColor3f(0.0f, 0.0f, 0.0f);
    glRasterPos2f(22.0f, top - 2.0f);
    text("BITMAPPED TEXT", 3);
    glColor3f(1.0f, 0.85f, 0.2f);
    glRasterPos2f(20.0f, top);
    text("BITMAPPED TEXT", 3);

    static const struct {
        const char *s;
        GLfloat c[3];
    } lines[] = {
        {"GLBITMAP DRAWS EACH CHARACTER, THEN", {0.9f, 0.9f, 0.9f}},
        {"ITS XMOVE ADVANCES THE RASTER POSITION.", {0.9f, 0.9f, 0.9f}},
        {"COLOURS: THE ONE CURRENT AT GLRASTERPOS,", {0.4f, 0.9f, 0.5f}},
        {"NOT AT GLBITMAP (THIS LINE STAYS GREY).", {0.55f, 0.55f, 0.55f}},
    };
    for (int k = 0; k < 4; k++) {
        glColor3fv(lines[k].c);
        glRasterPos2f(20.0f, top - 36.0f - 14.0f * k);
        /* Too late: the raster colour was taken by glRasterPos. */
        glColor3f(1.0f, 0.2f, 0.2f);
        text(lines[k].s, 1);
    }
    glColor3f(0.5f, 0.8f, 1.0f);
    glRasterPos2f(20.0f, top - 108.0f);
    text("0123456789 - SIZES 1, 2, 3!", 2);

    /* A cube in perspective with labelled corners. */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)ex.width / ex.height, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.6, 2.4, 6.4, 0.0, 0.1, 0.0, 0.0, 1.0, 0.0);
    glTranslatef(0.0f, -0.6f, 0.0f);
    glScalef(0.9f, 0.9f, 0.9f);
    static const float corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    /* The front face (z = 1) filled, translucent-looking dark blue. */
    glColor3f(0.12f, 0.2f, 0.35f);
    glBegin(GL_QUADS);
    glVertex3fv(corner[4]);
    glVertex3fv(corner[5]);
    glVertex3fv(corner[6]);
    glVertex3fv(corner[7]);
    glEnd();
    glColor3f(0.8f, 0.8f, 0.9f);
    glBegin(GL_LINES);
    for (int e = 0; e < 12; e++) {
        glVertex3fv(corner[edges[e][0]]);
        glVertex3fv(corner[edges[e][1]]);
    }
    glEnd();
    static const char *names[8] = {"A", "B", "C", "D", "E", "F", "G", "H"};
    for (int k = 0; k < 8; k++) {
        /* Labels just outside their corner, and a little towards the eye,
         * so that the front corners' labels pass the depth test against
         * the face they lie on. */
        float d = 1.15f;
        glColor3f(k < 4 ? 1.0f : 0.4f, 0.7f, k < 4 ? 0.3f : 1.0f);
        label(names[k], corner[k][0] * d, corner[k][1] * d, corner[k][2] * d + 0.05f);
    }
    glColor3f(1.0f, 0.3f, 0.3f);
    /* Behind the eye: an invalid raster position, nothing drawn. */
    label("BEHIND", 6.0f, 4.0f, 12.0f);
    glDisable(GL_DEPTH_TEST);

    /* A caption in window coordinates (GL 1.4 glWindowPos). */
    glColor3f(0.9f, 0.6f, 0.9f);
    glWindowPos2i(20, 16);
    text("LABEL A, BEHIND THE FRONT FACE, FAILS THE DEPTH TEST.", 1);
    example_end(&ex);
    return 0;
}
