/*
 * Bitmapped text as glutBitmapCharacter draws it: an 8x8 font of our own
 * (rows bottom to top, MSB = leftmost pixel), glRasterPos2f / glWindowPos2i,
 * glBitmap with xmove = 9 per character and a NULL bitmap of size zero to
 * move, under a perspective projection (the raster position transformed
 * and clipped: a string starting outside the view volume draws nothing).
 * Image 1: plain text in several colours (the raster colour is the colour
 * current at glRasterPos, not at glBitmap). Image 2: GL_UNPACK_LSB_FIRST
 * with a mirrored font, GL_UNPACK_ALIGNMENT 1 and 8-bit rows, skip pixels,
 * a 12-wide bitmap with 2-byte rows, and the depth and alpha tests against
 * the raster position's depth and alpha; text over a textured quad with
 * texturing on (the fragments take the raster position's coordinates),
 * blended text. GL 1.5 §2.13, §3.6.1, §3.7, §4.1.
 */
#include "harness.h"

enum { W = 128, H = 64 };

/* A few glyphs: space, A, B, G, L, P, R, V, O, 0, 1. */
static const GLubyte glyphs[][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0},
    {0xC3, 0xC3, 0xFF, 0xC3, 0xC3, 0x66, 0x3C, 0x18},
    {0xFE, 0xC3, 0xC3, 0xFE, 0xC3, 0xC3, 0xC3, 0xFE},
    {0x7E, 0xC3, 0xC3, 0xCF, 0xC0, 0xC0, 0xC3, 0x7E},
    {0xFF, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0},
    {0xC0, 0xC0, 0xC0, 0xFE, 0xC3, 0xC3, 0xC3, 0xFE},
    {0xC3, 0xC6, 0xCC, 0xFE, 0xC3, 0xC3, 0xC3, 0xFE},
    {0x18, 0x3C, 0x66, 0x66, 0xC3, 0xC3, 0xC3, 0xC3},
    {0x7E, 0xC3, 0xC3, 0xC3, 0xC3, 0xC3, 0xC3, 0x7E},
    {0x3C, 0x66, 0xE7, 0xDB, 0xE7, 0x66, 0x66, 0x3C},
    {0xFF, 0x18, 0x18, 0x18, 0x18, 0x78, 0x38, 0x18},
};

static int glyph_of(char c)
{
    const char *order = " ABGLPRVO01";
    const char *p = strchr(order, c);
    return p ? (int)(p - order) : 0;
}

static void text(const char *s)
{
    for (; *s; s++)
        glBitmap(8, 8, 0.0f, 0.0f, 9.0f, 0.0f, glyphs[glyph_of(*s)]);
}

static GLubyte mirror(GLubyte b)
{
    GLubyte r = 0;
    int i;
    for (i = 0; i < 8; i++)
        if (b & (1 << i))
            r |= (GLubyte)(0x80 >> i);
    return r;
}

int main(int argc, char **argv)
{
    Harness h;
    int i, j;
    harness_begin(&h, argc, argv, W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Image 1. */
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos2f(2.5f, 50.3f);
    glColor3f(1.0f, 0.0f, 0.0f); /* after glRasterPos: not the text's colour */
    text("PARVO 01");
    glColor3f(0.0f, 1.0f, 1.0f);
    glRasterPos2i(4, 36);
    text("BLOB");
    glBitmap(0, 0, 0.0f, 0.0f, 5.0f, -2.0f, NULL);
    text("GLOP");
    glColor3f(1.0f, 0.5f, 1.0f);
    glWindowPos2i(-4, 20);
    text("AVOLAR");
    glColor4f(0.5f, 1.0f, 0.5f, 1.0f);
    glRasterPos2f(60.0f, 8.0f);
    glBitmap(8, 8, 4.0f, 3.0f, 0.0f, 0.0f, glyphs[1]);
    /* A string starting outside: invalid, nothing drawn. */
    glRasterPos2f(-10.0f, 2.0f);
    text("ROBOL");
    /* Under a perspective projection. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)W / H, 1.0, 10.0);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos3f(0.5f, -0.6f, -3.0f);
    text("GAP");
    harness_check("image 1");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* Image 2. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    {
        GLubyte mirrored[11][8];
        for (i = 0; i < 11; i++)
            for (j = 0; j < 8; j++)
                mirrored[i][j] = mirror(glyphs[i][j]);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
        glColor3f(1.0f, 1.0f, 1.0f);
        glWindowPos2i(2, 54);
        for (i = 1; i < 11; i++)
            glBitmap(8, 8, 0.0f, 0.0f, 9.0f, 0.0f, mirrored[i]);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    }
    {
        /* 12 wide, rows of 2 bytes, 3 pixels skipped. */
        GLubyte wide[10 * 2];
        for (j = 0; j < 10; j++) {
            wide[2 * j] = (GLubyte)(0x1F << (j % 4));
            wide[2 * j + 1] = (GLubyte)(0xA5 ^ (j * 17));
        }
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
        glColor3f(1.0f, 0.6f, 0.0f);
        glWindowPos2i(100, 40);
        glBitmap(12, 10, 0.0f, 0.0f, 0.0f, 0.0f, wide);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    }
    /* Depth: a quad at z = 0 (window 0.5); text at window 0.25 passes,
       at 0.75 fails. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.2f, 0.6f);
    glBegin(GL_QUADS);
    glVertex2f(0.0f, 30.0f);
    glVertex2f(64.0f, 30.0f);
    glVertex2f(64.0f, 50.0f);
    glVertex2f(0.0f, 50.0f);
    glEnd();
    glColor3f(0.0f, 1.0f, 0.0f);
    glWindowPos3f(2.0f, 40.0f, 0.25f);
    text("BOP");
    glColor3f(1.0f, 0.0f, 0.0f);
    glWindowPos3f(2.0f, 32.0f, 0.75f);
    text("RAP");
    glFlush(); /* Mesa's bitmap cache draws with the state of its flush */
    glDisable(GL_DEPTH_TEST);
    /* Alpha test against the raster alpha. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.25f);
    glWindowPos2i(70, 30);
    text("LOL");
    glFlush(); /* Mesa's bitmap cache draws with the state of its flush */
    glColor4f(1.0f, 1.0f, 0.0f, 0.75f);
    glWindowPos2i(70, 20);
    text("POP");
    glFlush(); /* Mesa's bitmap cache draws with the state of its flush */
    glDisable(GL_ALPHA_TEST);
    /* Blended text. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0f, 0.0f, 1.0f, 0.5f);
    glWindowPos2i(70, 10);
    text("BLAB");
    glFlush(); /* Mesa's bitmap cache draws with the state of its flush */
    glDisable(GL_BLEND);
    /* Textured text: a 2x2 texture, GL_NEAREST, coordinates from the raster
       position's texture coordinates. */
    {
        static const GLubyte tex[16] = {255, 0, 0, 255, 0, 255, 0, 255,
                                        0, 0, 255, 255, 255, 255, 0, 255};
        GLuint name;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        harness_tex_params(GL_REPEAT, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glTexCoord2f(0.75f, 0.25f);
        glRasterPos2i(2, 10);
        text("AB");
        glFlush();
        glTexCoord2f(0.25f, 0.75f);
        glRasterPos2i(2, 0);
        text("AB");
        glDisable(GL_TEXTURE_2D);
    }
    harness_check("image 2");
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
