/*
 * The classic two-pass shadow map (ARB_depth_texture, ARB_shadow):
 *   pass 1: the scene from the light into a 128x128 corner of the buffer,
 *           depth only (colour mask off), glPolygonOffset(2, 4) on, then
 *           glCopyTexImage2D(GL_DEPTH_COMPONENT) into the shadow map;
 *   pass 2: the scene from the camera with eye-linear texgen (the identity's
 *           rows as planes, given under the camera's view, so s, t, r, q
 *           are world coordinates) and T(1/2) S(1/2) P_light V_light on the
 *           texture stack; GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE,
 *           GL_LEQUAL, GL_LUMINANCE, GL_MODULATE of the vertex colours.
 * A floor, a box on it, and a plate floating above the box: the plate
 * shadows the box's top and the floor, the box shadows the floor.
 *   image 0: GL_NEAREST (0 or 1 per pixel);
 *   image 1: GL_LINEAR (percentage-closer filtering of 2x2 texels);
 *   image 2: the shadow map itself, compare mode GL_NONE (the depth through
 *            GL_DEPTH_TEXTURE_MODE GL_LUMINANCE), copied into a
 *            GL_DEPTH_COMPONENT24 level made by glTexImage2D(NULL) with
 *            glCopyTexSubImage2D.
 * GL 1.5 §3.8.14 (texture comparison), §3.5.5 (polygon offset), §3.8.2
 * (glCopyTexImage2D, glCopyTexSubImage2D), §2.11.4 (eye-linear texgen),
 * §3.8.8 (r/q); ARB_depth_texture, ARB_shadow.
 */
#include "harness.h"

enum { SIZE = 160, MAP = 128 };

static void color(float r, float g, float b)
{
    glColor3f(r, g, b);
}

/* A floor of 8x8 quads over [-3, 3]^2 at y = 0, in two alternating tints. */
static void floor_grid(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            float x0 = -3.0f + 0.75f * i, z0 = -3.0f + 0.75f * j;
            if ((i + j) & 1)
                color(0.9f, 0.85f, 0.7f);
            else
                color(0.7f, 0.8f, 0.9f);
            glVertex3f(x0, 0.0f, z0 + 0.75f);
            glVertex3f(x0 + 0.75f, 0.0f, z0 + 0.75f);
            glVertex3f(x0 + 0.75f, 0.0f, z0);
            glVertex3f(x0, 0.0f, z0);
        }
    }
    glEnd();
}

/* An axis-aligned box from (x0, y0, z0) to (x1, y1, z1), each face its colour. */
static void box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    glBegin(GL_QUADS);
    color(1.0f, 0.4f, 0.3f); /* +y */
    glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0); glVertex3f(x0, y1, z0);
    color(0.3f, 0.9f, 0.4f); /* +z */
    glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    color(0.4f, 0.5f, 1.0f); /* +x */
    glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    color(1.0f, 0.9f, 0.3f); /* -x */
    glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    color(0.8f, 0.4f, 0.9f); /* -z */
    glVertex3f(x1, y0, z0); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0);
    color(0.5f, 0.5f, 0.5f); /* -y */
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glEnd();
}

/* The scene in world coordinates, under the current modelview. */
static void scene(void)
{
    floor_grid();
    box(-0.8f, 0.0f, -0.6f, 0.6f, 1.2f, 0.8f);
    /* The plate: a thin box tilted about x, above the box's top. */
    glPushMatrix();
    glTranslatef(0.2f, 2.1f, 0.3f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.3f);
    box(-0.45f, -0.05f, -0.45f, 0.45f, 0.05f, 0.45f);
    glPopMatrix();
    harness_check("scene");
}

static void light_projection(void)
{
    gluPerspective(70.0, 1.0, 3.0, 14.0);
}

static void light_view(void)
{
    gluLookAt(3.0, 7.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* Pass 1: the light's depth into the lower-left MAP x MAP pixels. */
static void light_pass(void)
{
    glViewport(0, 0, MAP, MAP);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    light_projection();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    light_view();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    scene();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    harness_check("light pass");
}

/* Pass 2: the camera's view, the shadow map compared on unit 0. */
static void eye_pass(GLuint map, GLint filter)
{
    static const GLfloat sp[4] = {1, 0, 0, 0}, tp[4] = {0, 1, 0, 0};
    static const GLfloat rp[4] = {0, 0, 1, 0}, qp[4] = {0, 0, 0, 1};
    glViewport(0, 0, SIZE, SIZE);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(-1.5, 4.5, 6.5, 0.0, 0.6, 0.0, 0.0, 1.0, 0.0);
    /* Eye planes given under the camera's view: world coordinates. */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sp);
    glTexGenfv(GL_T, GL_EYE_PLANE, tp);
    glTexGenfv(GL_R, GL_EYE_PLANE, rp);
    glTexGenfv(GL_Q, GL_EYE_PLANE, qp);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    /* World to the light's window coordinates in [0, 1]. */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    light_projection();
    light_view();
    glMatrixMode(GL_MODELVIEW);

    glBindTexture(GL_TEXTURE_2D, map);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    scene();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    harness_check("eye pass");
}

int main(int argc, char **argv)
{
    GLuint tex[2];
    GLint bits = 0;
    Harness h;
    harness_begin(&h, argc, argv, SIZE, SIZE);
    glGenTextures(2, tex);

    /* The shadow map from glCopyTexImage2D. */
    light_pass();
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
    if (bits < 16)
        harness_die(3, "GL_TEXTURE_DEPTH_SIZE below 16");
    harness_check("glCopyTexImage2D");

    eye_pass(tex[0], GL_NEAREST);
    harness_write_framebuffer(&h, IMAGE_COMPARED);
    eye_pass(tex[0], GL_LINEAR);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    /* The same depths through glTexImage2D(NULL) + glCopyTexSubImage2D,
     * shown as luminance. */
    light_pass();
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, MAP, MAP, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, NULL);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, MAP, MAP);
    harness_check("glCopyTexSubImage2D");
    glViewport(0, 0, SIZE, SIZE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    harness_unit_ortho();
    harness_tex_params(GL_CLAMP_TO_EDGE, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(0.8f, -0.8f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(0.8f, 0.8f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    harness_write_framebuffer(&h, IMAGE_COMPARED);

    glDeleteTextures(2, tex);
    return harness_end(&h);
}
