/*
 * glDrawPixels, glCopyPixels and glPixelZoom. Image 1: a 10x6 RGBA image
 * drawn as GL_RGBA, RGB, BGR(A), LUMINANCE(_ALPHA), ALPHA (blended),
 * RED/GREEN/BLUE with UNSIGNED_BYTE, BYTE, (UNSIGNED_)SHORT, (UNSIGNED_)INT
 * and FLOAT data, GL_UNPACK_SKIP_PIXELS, _SKIP_ROWS, _ROW_LENGTH, _ALIGNMENT; zoom factors 2, 3,
 * 1.6, -1, -1.6 and 0.4 (the spec's zoomed rectangle rule); red scale and
 * bias and the RGBA maps. Image 2: glCopyPixels of colour (overlapping, with
 * zoom), glDrawPixels of GL_DEPTH_COMPONENT then a quad depth-tested
 * against it, glCopyPixels of GL_DEPTH, an invalid raster position that
 * draws nothing, and a textured glDrawPixels. GL 1.5 §3.6.1, §3.6.4-3.6.5,
 * §4.3.1, §4.3.3.
 */
#include "harness.h"

enum { W = 128, H = 96, IW = 10, IH = 6 };

static GLubyte img[IH][IW][4];

int main(int argc, char **argv)
{
    Harness h;
    int i, j;
    harness_begin(&h, argc, argv, W, H);
    for (j = 0; j < IH; j++)
        for (i = 0; i < IW; i++) {
            img[j][i][0] = (GLubyte)(20 + 23 * i);
            img[j][i][1] = (GLubyte)(30 + 40 * j);
            img[j][i][2] = (GLubyte)(200 - 15 * i + 5 * j);
            img[j][i][3] = (GLubyte)(255 - 20 * i);
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Image 1. */
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glRasterPos2i(1, 1);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    {
        /* RGB with alignment 1, BGR, BGRA. */
        GLubyte rgb[IH][IW][3], bgra[IH][IW][4];
        for (j = 0; j < IH; j++)
            for (i = 0; i < IW; i++) {
                rgb[j][i][0] = img[j][i][0];
                rgb[j][i][1] = img[j][i][1];
                rgb[j][i][2] = img[j][i][2];
                bgra[j][i][0] = img[j][i][2];
                bgra[j][i][1] = img[j][i][1];
                bgra[j][i][2] = img[j][i][0];
                bgra[j][i][3] = img[j][i][3];
            }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glRasterPos2i(13, 1);
        glDrawPixels(IW, IH, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        glRasterPos2i(25, 1);
        glDrawPixels(IW, IH, GL_BGR, GL_UNSIGNED_BYTE, rgb);
        glRasterPos2i(37, 1);
        glDrawPixels(IW, IH, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
    {
        /* Single components, other types. */
        GLbyte b[IH * IW];
        GLshort s[IH * IW];
        GLushort us[IH * IW * 2];
        GLuint ui[IH * IW];
        GLint si[IH * IW];
        GLfloat f[IH * IW * 4];
        for (i = 0; i < IH * IW; i++) {
            b[i] = (GLbyte)(i * 2);
            s[i] = (GLshort)(i * 500);
            us[2 * i] = (GLushort)(i * 1000);
            us[2 * i + 1] = (GLushort)(65535 - i * 800);
            ui[i] = (GLuint)i * 70000000u;
            si[i] = (GLint)i * 30000000;
            f[4 * i] = (GLfloat)i / 60.0f;
            f[4 * i + 1] = 1.0f - (GLfloat)i / 60.0f;
            f[4 * i + 2] = 0.5f;
            f[4 * i + 3] = 1.0f;
        }
        glRasterPos2i(49, 1);
        glDrawPixels(IW, IH, GL_LUMINANCE, GL_BYTE, b);
        glRasterPos2i(61, 1);
        glDrawPixels(IW, IH, GL_RED, GL_SHORT, s);
        glRasterPos2i(73, 1);
        glDrawPixels(IW, IH, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, us);
        glRasterPos2i(85, 1);
        glDrawPixels(IW, IH, GL_GREEN, GL_UNSIGNED_INT, ui);
        glRasterPos2i(97, 1);
        glDrawPixels(IW, IH, GL_BLUE, GL_INT, si);
        glRasterPos2i(109, 1);
        glDrawPixels(IW, IH, GL_RGBA, GL_FLOAT, f);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor3f(1.0f, 1.0f, 0.0f);
        glRasterPos2i(1, 10);
        glDrawPixels(IW, IH, GL_ALPHA, GL_UNSIGNED_BYTE, b);
        glDisable(GL_BLEND);
    }
    /* Sub-rectangle with skips and row length. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glRasterPos2i(13, 10);
    glDrawPixels(5, 3, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* Zooms. */
    glPixelZoom(2.0f, 3.0f);
    glRasterPos2i(1, 20);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    /* Mesa rounds the raster position of a pixel rectangle to integers
       and its rule for centres on a zoomed edge is not the spec's: these
       zooms put no centre on an edge from an integer raster position. */
    glPixelZoom(1.6f, 1.6f);
    glRasterPos2i(24, 20);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-1.0f, -1.6f);
    glRasterPos2i(55, 60);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(0.4f, 0.4f);
    glRasterPos2i(60, 20);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1.0f, 1.0f);
    /* Transfer: red scale, green bias, then an R→R map. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glRasterPos2i(70, 30);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    {
        /* Two entries each: the spec's round(c (n - 1)) and Mesa's
           texture lookup pick the same entry. */
        GLfloat inv[2] = {1.0f, 0.0f}, id[2] = {0.0f, 1.0f};
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, inv);
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, id);
        glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, inv);
        glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, id);
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        glRasterPos2i(85, 30);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    }
    harness_check("image 1");
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* Image 2. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glRasterPos2i(2, 2);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos2i(6, 4); /* overlapping copy */
    glCopyPixels(2, 2, IW, IH, GL_COLOR);
    glPixelZoom(2.0f, -1.0f);
    glRasterPos2i(20, 20);
    glCopyPixels(2, 2, IW + 4, IH + 2, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    /* (Copies read inside the window only: outside, the values are
       undefined in GL 1.5 §4.3.2.) */
    glEnable(GL_DEPTH_TEST);
    {
        GLfloat depth[16 * 16];
        for (j = 0; j < 16; j++)
            for (i = 0; i < 16; i++)
                depth[j * 16 + i] = (GLfloat)(i + j) / 30.0f;
        glColor3f(0.0f, 0.5f, 1.0f);
        glRasterPos2i(50, 10);
        glDepthFunc(GL_ALWAYS);
        glDrawPixels(16, 16, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
        glDepthFunc(GL_LESS);
        /* A quad at window depth 0.5 shows where the depths are above it. */
        glColor3f(1.0f, 0.5f, 0.0f);
        glBegin(GL_QUADS);
        glVertex3f(48.0f, 8.0f, 0.0f);
        glVertex3f(68.0f, 8.0f, 0.0f);
        glVertex3f(68.0f, 28.0f, 0.0f);
        glVertex3f(48.0f, 28.0f, 0.0f);
        glEnd();
        /* Copy the depths; a quad drawn over the copy. */
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.3f, 0.3f, 0.3f);
        glRasterPos2i(80, 10);
        glCopyPixels(50, 10, 16, 16, GL_DEPTH);
        glDepthFunc(GL_LESS);
        glColor3f(0.0f, 1.0f, 0.0f);
        glBegin(GL_QUADS);
        glVertex3f(78.0f, 8.0f, 0.0f);
        glVertex3f(98.0f, 8.0f, 0.0f);
        glVertex3f(98.0f, 28.0f, 0.0f);
        glVertex3f(78.0f, 28.0f, 0.0f);
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    /* Invalid raster position: nothing. */
    glRasterPos2i(-5, 40);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glCopyPixels(2, 2, IW, IH, GL_COLOR);
    /* Textured: GL_MODULATE with the raster position's coordinates. */
    {
        static const GLubyte tex[16] = {255, 0, 0, 255, 0, 255, 0, 255,
                                        0, 0, 255, 255, 255, 255, 0, 255};
        GLuint name;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        harness_tex_params(GL_REPEAT, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glTexCoord2f(0.25f, 0.75f);
        glRasterPos2i(100, 60);
        glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDisable(GL_TEXTURE_2D);
    }
    harness_check("image 2");
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    return harness_end(&h);
}
