/*
 * The packed pixel types of GL 1.2 in both directions. For each of the 20
 * (type, format) pairs table 3.8 allows (the 3-component types with GL_RGB,
 * the 4-component ones with GL_RGBA and GL_BGRA) a 16x4 image of known
 * field values, covering 0 and 2^n - 1 of every field:
 * Image 0: the 32x80 framebuffer; row band i (4 rows) holds pair i, at the
 * left as a texture (GL_RGBA8 / GL_RGB8, GL_NEAREST, GL_REPLACE) drawn on
 * a quad, at the right as glDrawPixels.
 * Image 1: glGetTexImage of each texture in its own type and format,
 * decoded here to RGBA8 (f * 255 / (2^n - 1) rounded).
 * Image 2: glReadPixels of each glDrawPixels band in its own type and
 * format, decoded the same way.
 * Image 3: the raw bytes of glReadPixels of band 5 (GL_UNSIGNED_SHORT_4_4_4_4,
 * RGBA) with GL_PACK_SWAP_BYTES, and of band 2 (5_6_5) drawn from
 * byte-swapped client data with GL_UNPACK_SWAP_BYTES, read back plainly.
 * Image 4: GL_BYTE, GL_SHORT and GL_INT luminance textures read back as
 * RGBA unsigned bytes. Image 5: the error codes (low bytes) of mismatched
 * formats: 5_6_5 with GL_RGBA, GL_BGR and GL_LUMINANCE, 4_4_4_4 with GL_RGB,
 * 8_8_8_8_REV with GL_LUMINANCE_ALPHA, in glTexImage2D, glDrawPixels,
 * glReadPixels and glGetTexImage, and GL_DEPTH_COMPONENT with
 * 2_10_10_10_REV in glReadPixels.
 * GL 1.5 §3.6.4 (tables 3.8-3.11), §3.8.1, §4.3.2, §6.1.4.
 */
#include "harness.h"

enum { TW = 16, TH = 4, PAIRS = 20, W = 2 * TW, H = TH * PAIRS };

typedef struct {
    GLenum type;
    unsigned size;      /* bytes per element */
    unsigned n;         /* components */
    unsigned widths[4]; /* in component order */
    int rev;            /* first component in the low bits */
} Packed;

static const Packed TYPES[12] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2, 0}, 0},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {3, 3, 2, 0}, 1},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5, 0}, 0},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5, 0}, 1},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, 0},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, 1},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, 0},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {5, 5, 5, 1}, 1},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, 0},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, 1},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, 0},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {10, 10, 10, 2}, 1},
};

typedef struct {
    const Packed *t;
    GLenum format;
} Pair;

static Pair pairs[PAIRS];

static unsigned shift_of(const Packed *t, unsigned k)
{
    unsigned below = 0, total = 0, i;
    for (i = 0; i < t->n; i++) {
        if (i < k)
            below += t->widths[i];
        total += t->widths[i];
    }
    return t->rev ? below : total - below - t->widths[k];
}

static unsigned max_of(const Packed *t, unsigned k)
{
    return (1u << t->widths[k]) - 1u;
}

static unsigned load(const Packed *t, const GLubyte *b)
{
    GLushort s;
    GLuint i;
    if (t->size == 1)
        return b[0];
    if (t->size == 2) {
        memcpy(&s, b, 2);
        return s;
    }
    memcpy(&i, b, 4);
    return i;
}

static void store(const Packed *t, unsigned e, GLubyte *b)
{
    GLushort s = (GLushort)e;
    GLuint i = e;
    if (t->size == 1)
        b[0] = (GLubyte)e;
    else if (t->size == 2)
        memcpy(b, &s, 2);
    else
        memcpy(b, &i, 4);
}

/* Field k of pixel p: 0 at pixel 0, the maximum at pixel 1, a spread after. */
static unsigned field_value(const Packed *t, unsigned k, unsigned p)
{
    if (p == 0)
        return 0;
    if (p == 1)
        return max_of(t, k);
    return ((p * (2 * k + 3) + 5 * k) * 2654435761u >> 9) & max_of(t, k);
}

static void make_client(const Pair *pr, GLubyte *out)
{
    unsigned p, k;
    for (p = 0; p < TW * TH; p++) {
        unsigned e = 0;
        for (k = 0; k < pr->t->n; k++)
            e |= field_value(pr->t, k, p) << shift_of(pr->t, k);
        store(pr->t, e, out + p * pr->t->size);
    }
}

/* Decodes TW*TH elements of `pr` to RGBA8 at `dst` (row stride `stride`). */
static void decode(const Pair *pr, const GLubyte *src, GLubyte *dst, unsigned stride)
{
    unsigned p, k;
    for (p = 0; p < TW * TH; p++) {
        unsigned e = load(pr->t, src + p * pr->t->size);
        GLubyte rgba[4] = {0, 0, 0, 255};
        for (k = 0; k < pr->t->n; k++) {
            unsigned f = (e >> shift_of(pr->t, k)) & max_of(pr->t, k);
            unsigned slot = (pr->format == GL_BGRA && k < 3) ? 2 - k : k;
            rgba[slot] = (GLubyte)((2u * f * 255u + max_of(pr->t, k)) / (2u * max_of(pr->t, k)));
        }
        memcpy(dst + (p / TW) * stride + (p % TW) * 4, rgba, 4);
    }
}

static GLubyte client[TW * TH * 4];
static GLubyte back[TW * TH * 4];
static GLubyte image[W * H * 4];
static GLuint tex[PAIRS];

int main(int argc, char **argv)
{
    Harness h;
    unsigned i, np = 0;
    for (i = 0; i < 12; i++) {
        if (TYPES[i].n == 3) {
            pairs[np].t = &TYPES[i];
            pairs[np++].format = GL_RGB;
        } else {
            pairs[np].t = &TYPES[i];
            pairs[np++].format = GL_RGBA;
            pairs[np].t = &TYPES[i];
            pairs[np++].format = GL_BGRA;
        }
    }
    harness_begin(&h, argc, argv, W, H);
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(PAIRS, tex);
    for (i = 0; i < PAIRS; i++) {
        const Pair *pr = &pairs[i];
        GLint internal = pr->t->n == 3 ? GL_RGB8 : GL_RGBA8;
        make_client(pr, client);
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, TW, TH, 0, pr->format, pr->t->type, client);
        harness_check("glTexImage2D packed");
        harness_tex_params(GL_CLAMP_TO_EDGE, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0);
        glVertex2f(0, (GLfloat)(TH * i));
        glTexCoord2f(1, 0);
        glVertex2f(TW, (GLfloat)(TH * i));
        glTexCoord2f(1, 1);
        glVertex2f(TW, (GLfloat)(TH * (i + 1)));
        glTexCoord2f(0, 1);
        glVertex2f(0, (GLfloat)(TH * (i + 1)));
        glEnd();
        glDisable(GL_TEXTURE_2D);
        glWindowPos2i(TW, (GLint)(TH * i));
        glDrawPixels(TW, TH, pr->format, pr->t->type, client);
        harness_check("glDrawPixels packed");
    }
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* Image 1: glGetTexImage in each pair's own type. */
    for (i = 0; i < PAIRS; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, pairs[i].format, pairs[i].t->type, back);
        harness_check("glGetTexImage packed");
        decode(&pairs[i], back, image + i * TH * TW * 4, TW * 4);
    }
    harness_write_image(&h, TW, H, 4, TW * 4, IMAGE_COMPARED, image);

    /* Image 2: glReadPixels of the glDrawPixels bands. */
    for (i = 0; i < PAIRS; i++) {
        memset(back, 0, sizeof back);
        glReadPixels(TW, (GLint)(TH * i), TW, TH, pairs[i].format, pairs[i].t->type, back);
        harness_check("glReadPixels packed");
        decode(&pairs[i], back, image + i * TH * TW * 4, TW * 4);
    }
    harness_write_image(&h, TW, H, 4, TW * 4, IMAGE_COMPARED, image);

    /* Image 3: swap bytes, raw. Row 0: band 5 packed with PACK_SWAP_BYTES;
       row 1: band 2's data byte-swapped, drawn with UNPACK_SWAP_BYTES into
       band 2's place, read back plainly. */
    {
        static GLubyte raw[2][TW * TH * 2];
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
        glReadPixels(TW, TH * 5, TW, TH, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, raw[0]);
        glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
        make_client(&pairs[2], client);
        for (i = 0; i < TW * TH; i++) {
            GLubyte t = client[2 * i];
            client[2 * i] = client[2 * i + 1];
            client[2 * i + 1] = t;
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glWindowPos2i(TW, TH * 2);
        glDrawPixels(TW, TH, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, client);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        glReadPixels(TW, TH * 2, TW, TH, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, raw[1]);
        harness_check("swap bytes");
        harness_write_image(&h, TW * TH * 2, 2, 1, TW * TH * 2, IMAGE_COMPARED, raw);
    }

    /* Image 4: signed luminance textures, read back as RGBA bytes. */
    {
        static const GLbyte b[TW] = {-128, -127, -1, 0, 1, 2, 31, 32, 63, 64, 100, 120, 125, 126, 127, 50};
        GLshort s[TW];
        GLint n[TW];
        static GLubyte rows[3][TW * 4];
        for (i = 0; i < TW; i++) {
            s[i] = (GLshort)(b[i] * 256 + (b[i] >= 0 ? 255 : 0));
            n[i] = (GLint)s[i] * 65536 + (b[i] >= 0 ? 65535 : 0);
        }
        glBindTexture(GL_TEXTURE_2D, tex[0]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TW, 1, 0, GL_LUMINANCE, GL_BYTE, b);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows[0]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TW, 1, 0, GL_LUMINANCE, GL_SHORT, s);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TW, 1, 0, GL_LUMINANCE, GL_INT, n);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows[2]);
        harness_check("signed textures");
        harness_write_image(&h, TW, 3, 4, TW * 4, IMAGE_COMPARED, rows);
    }

    /* Image 5: the errors of mismatched formats. */
    {
        static const struct {
            GLenum type, format;
        } bad[] = {
            {GL_UNSIGNED_SHORT_5_6_5, GL_RGBA},
            {GL_UNSIGNED_SHORT_5_6_5, GL_BGR},
            {GL_UNSIGNED_SHORT_5_6_5, GL_LUMINANCE},
            {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGB},
            {GL_UNSIGNED_INT_8_8_8_8_REV, GL_LUMINANCE_ALPHA},
        };
        GLubyte codes[6][4];
        memset(back, 0xCD, sizeof back);
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        for (i = 0; i < 5; i++) {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, bad[i].format, bad[i].type, client);
            codes[i][0] = (GLubyte)glGetError();
            glDrawPixels(2, 2, bad[i].format, bad[i].type, client);
            codes[i][1] = (GLubyte)glGetError();
            glReadPixels(0, 0, 2, 2, bad[i].format, bad[i].type, back);
            codes[i][2] = (GLubyte)glGetError();
            glGetTexImage(GL_TEXTURE_2D, 0, bad[i].format, bad[i].type, back);
            codes[i][3] = (GLubyte)glGetError();
        }
        glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_2_10_10_10_REV, back);
        codes[5][0] = (GLubyte)glGetError();
        codes[5][1] = back[0];
        codes[5][2] = back[15];
        codes[5][3] = 0;
        harness_write_image(&h, 4, 6, 1, 4, IMAGE_COMPARED, codes);
    }
    return harness_end(&h);
}
