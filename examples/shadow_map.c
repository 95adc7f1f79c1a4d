/*
 * The classic two-pass shadow map (ARB_depth_texture, ARB_shadow), as the
 * gallery's `shadow_map` picture draws it (1024x480 by default): a floor, a
 * box, a ball and a torus floating above them, lit by a positional light.
 *
 *   pass 1: the scene's depth from the light into the buffer's lower-left
 *           128x128 pixels (colour writes off, glPolygonOffset(3, 8) against
 *           self-shadowing), taken into a GL_DEPTH_COMPONENT texture with
 *           glCopyTexImage2D;
 *   pass 2: the scene from the camera, twice: first with the light model's
 *           ambient and a little of the light's diffuse, then the rest of
 *           the diffuse and the specular added (glBlendFunc(GL_ONE, GL_ONE))
 *           through the shadow map: eye-linear texgen with the identity's
 *           rows as planes given under the camera's view (so s, t, r, q are
 *           world coordinates), T(1/2) S(1/2) P_light V_light on the texture
 *           stack, GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE with
 *           GL_LEQUAL, GL_MODULATE of the lit colour by the result.
 * Left GL_NEAREST (each pixel lit or not), right GL_LINEAR: the compare
 * results of the 2x2 texels around the sample are filtered, percentage-
 * closer filtering, which softens the shadow map's texel steps.
 *
 * GL 1.5 §2.14 (lighting), §2.11.4 (eye-linear texgen), §3.5.5 (polygon
 * offset), §3.8.2 (glCopyTexImage2D), §3.8.14 (texture comparison),
 * §4.1.8 (blending).
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include "example.h"
#include "shapes.h"

#ifndef GL_TEXTURE_COMPARE_MODE
#define GL_TEXTURE_COMPARE_MODE 0x884C
#define GL_TEXTURE_COMPARE_FUNC 0x884D
#define GL_COMPARE_R_TO_TEXTURE 0x884E
#endif
#ifndef GL_CLAMP_TO_BORDER
#define GL_CLAMP_TO_BORDER 0x812D
#endif

enum { MAP = 128 };

static const GLdouble LIGHT_AT[3] = {-2.5, 6.5, 3.0};
static const GLdouble LIGHT_AIM[3] = {0.0, 0.3, -0.6};
static const GLdouble CAMERA[3] = {1.2, 3.4, 5.6};
static const GLdouble LOOK_AT[3] = {0.0, 0.8, -0.6};

/* The first, unshadowed part of the eye pass: the light model's ambient and
 * the light's diffuse; the shadowed part adds the rest of the diffuse. */
static const float AMBIENT = 0.2f, DIM = 0.15f;

/* The material (ambient and diffuse) of the next object. */
static void paint(float r, float g, float b)
{
    const GLfloat c[4] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
}

/* The scene in world coordinates, under the current modelview. */
static void objects(void)
{
    paint(0.85f, 0.85f, 0.8f);
    shape_floor(6.0f, 24);
    glPushMatrix();
    glTranslatef(-0.9f, 0.6f, -0.5f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    paint(0.9f, 0.55f, 0.45f);
    shape_cube(0.6f);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, 0.75f, -1.2f);
    paint(0.6f, 0.75f, 0.95f);
    shape_sphere(0.75f, 40, 20);
    glPopMatrix();
    /* A torus floating above the others, shadowing the box and the floor. */
    glPushMatrix();
    glTranslatef(-0.3f, 2.2f, 0.2f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    paint(0.7f, 0.9f, 0.6f);
    shape_torus(0.5f, 0.16f, 36, 16);
    glPopMatrix();
}

/* GL lighting for one part of the eye pass: the light at LIGHT_AT (given
 * under the camera's view: world coordinates) with the diffuse and
 * specular intensities given, and the light model's global ambient. */
static void lighting(float ambient, float diffuse, float specular)
{
    const GLfloat model[4] = {ambient, ambient, ambient, 1.0f};
    const GLfloat at[4] = {(float)LIGHT_AT[0], (float)LIGHT_AT[1], (float)LIGHT_AT[2], 1.0f};
    const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat d[4] = {diffuse, diffuse, diffuse, 1.0f};
    const GLfloat s[4] = {specular, specular, specular, 1.0f};
    const GLfloat shiny[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
    glLightfv(GL_LIGHT0, GL_POSITION, at);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
    glLightfv(GL_LIGHT0, GL_SPECULAR, s);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shiny);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

/* The light's projection and view on the current matrix. */
static void light_matrices(void)
{
    gluPerspective(62.0, 1.0, 3.0, 16.0);
    gluLookAt(LIGHT_AT[0], LIGHT_AT[1], LIGHT_AT[2], LIGHT_AIM[0], LIGHT_AIM[1], LIGHT_AIM[2],
              0.0, 1.0, 0.0);
}

/* Pass 1: the light's depth into the lower-left MAP x MAP pixels, then into
 * a new depth texture, left bound. */
static GLuint shadow_map(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLuint tex;
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, MAP, MAP);
    glClear(GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(62.0, 1.0, 3.0, 16.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(LIGHT_AT[0], LIGHT_AT[1], LIGHT_AT[2], LIGHT_AIM[0], LIGHT_AIM[1], LIGHT_AIM[2],
              0.0, 1.0, 0.0);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(3.0f, 8.0f);
    objects();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0);
    /* Outside the light's frustum: the border's depth 1, lit. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    return tex;
}

/* Pass 2 in the current viewport: the unshadowed part, then the light
 * added through the shadow map filtered with `filter`. */
static void eye_pass(double aspect, GLint filter)
{
    static const GLfloat rows[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                   GL_TEXTURE_GEN_Q};
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, aspect, 0.5, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(CAMERA[0], CAMERA[1], CAMERA[2], LOOK_AT[0], LOOK_AT[1], LOOK_AT[2], 0.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    lighting(AMBIENT, DIM, 0.0f);
    objects();

    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    /* Eye planes given under the camera's view: world coordinates. */
    for (i = 0; i < 4; i++) {
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[i], GL_EYE_PLANE, rows[i]);
        glEnable(gens[i]);
    }
    /* World to the light's window coordinates in [0, 1]. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0.5);
    glScaled(0.5, 0.5, 0.5);
    light_matrices();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthFunc(GL_LEQUAL);
    lighting(0.0f, 1.0f - DIM, 0.5f);
    objects();

    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    for (i = 0; i < 4; i++)
        glDisable(gens[i]);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    Example ex;
    GLuint tex;
    int col;
    example_begin_sized(&ex, argc, argv, NULL, NULL, 1024, 480);
    tex = shadow_map();
    glClearColor(0.05f, 0.05f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (col = 0; col < 2; col++) {
        int cw = ex.width / 2 - 8, ch = ex.height - 8;
        example_cell(&ex, 2, 1, col, 0, 4);
        glClear(GL_DEPTH_BUFFER_BIT);
        eye_pass((double)cw / (double)ch, col == 0 ? GL_NEAREST : GL_LINEAR);
    }
    glDisable(GL_SCISSOR_TEST);
    glDeleteTextures(1, &tex);
    example_end(&ex);
    return 0;
}
