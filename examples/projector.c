/*
 * projector.c - the lecture's slide projector, and a spotlight made from a
 * texture.
 *
 * What it shows
 *   A dark room (floor, back wall, left wall) with two cubes and a ball.
 *   A slide projector standing on the left throws a picture (a procedural
 *   test card: colour checks, colour bars, a smiley) onto the cubes, the
 *   ball, the floor and the back wall. A warm spotlight from above is the
 *   same technique with a different picture: a round radial-falloff
 *   texture, projected the same way, modulating the lit colour.
 *
 *   The picture is a projective texture: texture coordinates are generated
 *   from the vertex position (glTexGen GL_EYE_LINEAR on s, t, r and q) and
 *   the TEXTURE matrix holds the projector's own "camera": a bias and scale
 *   from [-1,1] to [0,1], gluPerspective for its lens and gluLookAt for its
 *   position. The rasterizer divides s/q, t/q per pixel exactly as it does
 *   for perspective-correct texturing (GL 1.5 §2.11.4, §3.8, §3.5.1).
 *
 *   Back-projection. A projective mapping cannot tell the points in front
 *   of the projector from those behind it: for a point behind it q < 0,
 *   and s/q, t/q land in [0,1] again, so without a remedy a mirrored copy
 *   of the slide appears on everything behind the projector (here: the
 *   left wall). The remedy used here is the usual fixed-function one: a
 *   second texture unit whose s coordinate is the signed distance in front
 *   of the projector (an eye-linear plane, i.e. the same value as the
 *   projector's q up to scale), sampling a 2x1 black|white texture with
 *   GL_NEAREST and GL_CLAMP_TO_EDGE, modulating: every fragment behind the
 *   projector's plane is multiplied by 0. The slide itself uses
 *   GL_CLAMP_TO_BORDER with a black border so that nothing outside the
 *   projector's frustum is lit by the clamped edge texels. Run with
 *   --no-cutoff to see the mirrored slide on the left wall.
 *
 *   Lighting. Each light's diffuse term (albedo * colour * max(0, N.L)) is
 *   computed per vertex by this program and given as glColor, so the
 *   picture depends on no GL lighting state; the texture environment
 *   (GL_MODULATE) multiplies it by the projected picture. The three light
 *   sources are drawn in three passes added with glBlendFunc(GL_ONE,
 *   GL_ONE) over the same depth (GL_LEQUAL, depth writes off after the
 *   first pass): a dim ambient pass, the projector, the spotlight.
 *
 * GL sections used (GL 1.5 numbering)
 *   §2.11.2 matrices (GL_TEXTURE stack), §2.11.4 texgen GL_EYE_LINEAR and
 *   the eye-plane rule p' = p M^-1, §3.8.7 GL_CLAMP_TO_BORDER /
 *   GL_CLAMP_TO_EDGE, §3.8.8 GL_LINEAR / GL_NEAREST, §3.13 GL_MODULATE,
 *   §2.7/§3.8.15 multitexture (glActiveTexture), §4.1.5 depth test,
 *   §4.1.8 blending; GLU 1.3 gluPerspective, gluLookAt.
 *
 * Build
 *   cc projector.c -o projector -lOSMesa -lGLU -lm          (Mesa)
 *   cc projector.c -o projector -L../target/release -lparvo_gl -lm  (parvo)
 * Run
 *   ./projector out.ppm [WIDTH [HEIGHT]] [--no-cutoff]     (default 512x512)
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "example.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ------------------------------------------------------------------------
 * Small vector and matrix helpers (column-major 4x4, as OpenGL stores them).
 */
typedef struct {
    float x, y, z;
} Vec3;

static Vec3 v3(float x, float y, float z)
{
    Vec3 v = {x, y, z};
    return v;
}
static Vec3 v_sub(Vec3 a, Vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static float v_dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static Vec3 v_norm(Vec3 a)
{
    float l = sqrtf(v_dot(a, a));
    return l > 0.0f ? v3(a.x / l, a.y / l, a.z / l) : a;
}

/* Rotation by `deg` degrees about the y axis (all this scene needs). */
static Mat4 mat_rotate_y(float deg)
{
    Mat4 r = mat_identity();
    float c = cosf((float)(deg * M_PI / 180.0)), s = sinf((float)(deg * M_PI / 180.0));
    r.m[0] = c;
    r.m[2] = -s;
    r.m[8] = s;
    r.m[10] = c;
    return r;
}

static Vec3 mat_point(const Mat4 *a, Vec3 p)
{
    return v3(a->m[0] * p.x + a->m[4] * p.y + a->m[8] * p.z + a->m[12],
              a->m[1] * p.x + a->m[5] * p.y + a->m[9] * p.z + a->m[13],
              a->m[2] * p.x + a->m[6] * p.y + a->m[10] * p.z + a->m[14]);
}

/* Rigid transforms only: the normal goes through the upper 3x3. */
static Vec3 mat_normal(const Mat4 *a, Vec3 n)
{
    return v_norm(v3(a->m[0] * n.x + a->m[4] * n.y + a->m[8] * n.z,
                     a->m[1] * n.x + a->m[5] * n.y + a->m[9] * n.z,
                     a->m[2] * n.x + a->m[6] * n.y + a->m[10] * n.z));
}

/* ------------------------------------------------------------------------
 * Geometry: meshes of triangles in object space, each with an albedo and
 * an object-to-world matrix. The same vertices are sent in every pass.
 */
typedef struct {
    Vec3 p, n;
} Vertex;

typedef struct {
    Vertex *v;
    int count; /* number of vertices, a multiple of 3 */
    int cap;
    Vec3 albedo;
    Mat4 model;
    int receives; /* 1 if the projector and spotlight light it */
} Mesh;

static void mesh_push(Mesh *m, Vec3 p, Vec3 n)
{
    if (m->count == m->cap) {
        m->cap = m->cap ? 2 * m->cap : 1024;
        m->v = (Vertex *)realloc(m->v, (size_t)m->cap * sizeof(Vertex));
        if (!m->v) {
            fprintf(stderr, "out of memory\n");
            exit(2);
        }
    }
    m->v[m->count].p = p;
    m->v[m->count].n = n;
    m->count++;
}

/* A flat patch origin + u*a + v*b, u, v in [0,1], split into nu x nv quads
 * (finely, because the lighting is evaluated per vertex). */
static void mesh_patch(Mesh *m, Vec3 origin, Vec3 a, Vec3 b, int nu, int nv)
{
    Vec3 n = v_norm(v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x));
    int i, j, k;
    for (j = 0; j < nv; j++)
        for (i = 0; i < nu; i++) {
            float u0 = (float)i / nu, u1 = (float)(i + 1) / nu;
            float w0 = (float)j / nv, w1 = (float)(j + 1) / nv;
            float us[6] = {u0, u1, u1, u0, u1, u0};
            float ws[6] = {w0, w0, w1, w0, w1, w1};
            for (k = 0; k < 6; k++)
                mesh_push(m,
                          v3(origin.x + us[k] * a.x + ws[k] * b.x,
                             origin.y + us[k] * a.y + ws[k] * b.y,
                             origin.z + us[k] * a.z + ws[k] * b.z),
                          n);
        }
}

/* An axis-aligned box centred on the origin, half-sizes hx, hy, hz. */
static void mesh_box(Mesh *m, float hx, float hy, float hz, int steps)
{
    /* Each face: origin corner and two edges, counter-clockwise seen from outside. */
    mesh_patch(m, v3(-hx, -hy, hz), v3(2 * hx, 0, 0), v3(0, 2 * hy, 0), steps, steps);   /* +z */
    mesh_patch(m, v3(hx, -hy, -hz), v3(-2 * hx, 0, 0), v3(0, 2 * hy, 0), steps, steps);  /* -z */
    mesh_patch(m, v3(hx, -hy, hz), v3(0, 0, -2 * hz), v3(0, 2 * hy, 0), steps, steps);   /* +x */
    mesh_patch(m, v3(-hx, -hy, -hz), v3(0, 0, 2 * hz), v3(0, 2 * hy, 0), steps, steps);  /* -x */
    mesh_patch(m, v3(-hx, hy, hz), v3(2 * hx, 0, 0), v3(0, 0, -2 * hz), steps, steps);   /* +y */
    mesh_patch(m, v3(-hx, -hy, -hz), v3(2 * hx, 0, 0), v3(0, 0, 2 * hz), steps, steps);  /* -y */
}

/* A UV sphere of radius r centred on the origin. */
static void mesh_sphere(Mesh *m, float r, int slices, int stacks)
{
    int i, j, k;
    for (j = 0; j < stacks; j++)
        for (i = 0; i < slices; i++) {
            int is[6] = {i, i + 1, i + 1, i, i + 1, i};
            int js[6] = {j, j, j + 1, j, j + 1, j + 1};
            for (k = 0; k < 6; k++) {
                double phi = 2.0 * M_PI * is[k] / slices;
                double theta = M_PI * js[k] / stacks - M_PI / 2.0;
                Vec3 n = v3((float)(cos(theta) * sin(phi)), (float)sin(theta),
                            (float)(cos(theta) * cos(phi)));
                mesh_push(m, v3(r * n.x, r * n.y, r * n.z), n);
            }
        }
}

/* ------------------------------------------------------------------------
 * Lights. Each pass lights the scene with one of them; the diffuse term is
 * evaluated per vertex in world space.
 */
typedef struct {
    Vec3 position;
    Vec3 colour;
    int directional; /* position is then the direction towards the light */
} Light;

/* albedo * (ambient + colour * max(0, N.L)) at a world-space vertex. */
static void light_vertex(const Light *l, Vec3 ambient, Vec3 albedo, Vec3 p, Vec3 n)
{
    Vec3 to = l->directional ? v_norm(l->position) : v_norm(v_sub(l->position, p));
    float d = v_dot(n, to);
    if (d < 0.0f)
        d = 0.0f;
    glColor3f(albedo.x * (ambient.x + l->colour.x * d), albedo.y * (ambient.y + l->colour.y * d),
              albedo.z * (ambient.z + l->colour.z * d));
}

/* Sends a mesh under MODELVIEW = view * model, coloured by one light. */
static void draw_mesh(const Mesh *m, const Light *l, Vec3 ambient)
{
    int k;
    glPushMatrix();
    glMultMatrixf(m->model.m);
    glBegin(GL_TRIANGLES);
    for (k = 0; k < m->count; k++) {
        Vec3 p = mat_point(&m->model, m->v[k].p);
        Vec3 n = mat_normal(&m->model, m->v[k].n);
        light_vertex(l, ambient, m->albedo, p, n);
        glVertex3f(m->v[k].p.x, m->v[k].p.y, m->v[k].p.z);
    }
    glEnd();
    glPopMatrix();
}

/* ------------------------------------------------------------------------
 * Textures, all generated here.
 */

/* The slide: a test card. Soft colour checks whose hue changes across the
 * card (so any flip shows), colour bars along the top, a smiley in the
 * middle and a white frame. */
#define SLIDE 256
static void make_slide(GLubyte *rgb)
{
    static const GLubyte bars[7][3] = {{255, 255, 255}, {255, 230, 0}, {0, 220, 230}, {0, 210, 0},
                                       {230, 0, 220},   {230, 20, 20}, {20, 40, 240}};
    int x, y;
    for (y = 0; y < SLIDE; y++)
        for (x = 0; x < SLIDE; x++) {
            GLubyte *p = rgb + 3 * (y * SLIDE + x);
            double u = (x + 0.5) / SLIDE, v = (y + 0.5) / SLIDE; /* v = 0 is the bottom row */
            double dx = u - 0.5, dy = v - 0.45, r = sqrt(dx * dx + dy * dy);
            int cx = x / 32, cy = y / 32;
            double R, G, B;
            if ((cx + cy) & 1) {
                R = 0.25 + 0.6 * u;
                G = 0.25 + 0.5 * v;
                B = 0.85;
            } else {
                R = 0.95;
                G = 0.85 - 0.4 * u;
                B = 0.35 + 0.3 * v;
            }
            if (v > 0.84) { /* colour bars */
                int bar = x * 7 / SLIDE;
                R = bars[bar][0] / 255.0;
                G = bars[bar][1] / 255.0;
                B = bars[bar][2] / 255.0;
            }
            if (r < 0.30) { /* the smiley: a yellow face with a dark outline */
                double ex = fabs(dx) - 0.105, ey = dy - 0.08;
                double er = sqrt(ex * ex + (ey * ey) / 1.8);
                double mouth = sqrt(dx * dx + (dy + 0.02) * (dy + 0.02));
                R = 1.0;
                G = 0.85;
                B = 0.1;
                if (r > 0.275)
                    R = G = B = 0.08;
                else if (er < 0.045)
                    R = G = B = 0.08;
                else if (mouth > 0.15 && mouth < 0.19 && dy + 0.02 < -0.06)
                    R = 0.6, G = 0.05, B = 0.05;
            }
            if (x < 4 || y < 4 || x >= SLIDE - 4 || y >= SLIDE - 4)
                R = G = B = 1.0; /* the frame */
            p[0] = (GLubyte)(R * 255.0 + 0.5);
            p[1] = (GLubyte)(G * 255.0 + 0.5);
            p[2] = (GLubyte)(B * 255.0 + 0.5);
        }
}

/* The spotlight's cookie: 1 in the middle falling smoothly to 0 at the
 * rim and outside it, so that GL_CLAMP_TO_EDGE keeps it dark outside. */
#define SPOT 64
static void make_spot(GLubyte *lum)
{
    int x, y;
    for (y = 0; y < SPOT; y++)
        for (x = 0; x < SPOT; x++) {
            double dx = (x + 0.5) / SPOT * 2.0 - 1.0, dy = (y + 0.5) / SPOT * 2.0 - 1.0;
            double r2 = (dx * dx + dy * dy) / (0.92 * 0.92);
            double f = r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) : 0.0;
            /* a soft core and a brighter ring make it look like a lamp */
            f = f * (0.75 + 0.25 * exp(-20.0 * (sqrt(r2) - 0.6) * (sqrt(r2) - 0.6)));
            lum[y * SPOT + x] = (GLubyte)(f * 255.0 + 0.5);
        }
}

static GLuint make_texture(GLenum format, int w, int h, const GLubyte *data, GLint wrap, GLint filter)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, w, h, 0, format, GL_UNSIGNED_BYTE, data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    return tex;
}

/* ------------------------------------------------------------------------
 * The projector, as in the lecture.
 */
typedef struct {
    Vec3 position, target;
    double fov; /* degrees */
    GLuint picture;
} Projector;

/* The viewer's camera. */
static const double camera_eye[3] = {-1.0, 3.3, 10.6};
static const double camera_target[3] = {-0.8, 2.0, -1.5};

static void load_camera(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(camera_eye[0], camera_eye[1], camera_eye[2], camera_target[0], camera_target[1],
              camera_target[2], 0.0, 1.0, 0.0);
}

/*
 * Texgen on unit 0: s, t, r, q = the four identity planes, GL_EYE_LINEAR.
 *
 * GL stores an eye plane as p M^-1, M being the MODELVIEW matrix when
 * glTexGen is called (GL 1.5 §2.11.4), and generates p M^-1 (V M_obj x) at
 * draw time. The lecture gives the planes with glTexGen once "where the
 * texture is created" and its projectTexture() puts only the projector's
 * matrices on the TEXTURE stack - no inverse of the viewer's camera. That
 * is right when the planes are given while MODELVIEW holds the viewer's
 * camera matrix V (or when the camera is the identity): the generated
 * (s, t, r, q) are then p V^-1 V M_obj x = M_obj x, the WORLD position,
 * whatever the object's own transform. We follow the lecture's choice and
 * give the planes right after loading the camera (call this with MODELVIEW
 * = V). The other common way - planes given under an identity MODELVIEW,
 * so that s, t, r, q are EYE coordinates - needs one more matrix at the
 * right of the TEXTURE stack, glMultMatrix(V^-1), after the projector's
 * gluLookAt; both give the same picture.
 */
static void set_identity_eye_planes(void)
{
    static const GLfloat plane_s[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    static const GLfloat plane_t[4] = {0.0f, 1.0f, 0.0f, 0.0f};
    static const GLfloat plane_r[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    static const GLfloat plane_q[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane_s);
    glTexGenfv(GL_T, GL_EYE_PLANE, plane_t);
    glTexGenfv(GL_R, GL_EYE_PLANE, plane_r);
    glTexGenfv(GL_Q, GL_EYE_PLANE, plane_q);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
}

/* The lecture's projectTexture(): world -> the projector's clip space ->
 * [0,1] texture space, on the active unit's TEXTURE stack. */
static void project_texture(const Projector *pr)
{
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslated(0.5, 0.5, 0.5); /* scale and bias [-1,1] to [0,1] */
    glScaled(0.5, 0.5, 0.5);
    /* The projector's lens. Near and far only scale and shift r, which a
     * 2D texture does not read (a shadow map would compare it with the
     * depth map); the lecture's 5 and 7 bracket its scene, 1 and 30 ours. */
    gluPerspective(pr->fov, 1.0, 1.0, 30.0);
    gluLookAt(pr->position.x, pr->position.y, pr->position.z, pr->target.x, pr->target.y,
              pr->target.z, 0.0, 1.0, 0.0);
    glMatrixMode(GL_MODELVIEW);
}

/*
 * Unit 1: the back-projection cutoff. s = 1/2 + (distance of the vertex in
 * front of the projector's plane), from one eye-linear plane given (like
 * unit 0's) under the camera matrix, i.e. a world-space plane: its normal
 * is the projector's viewing direction f and it passes through the
 * projector, s = 1/2 + f.(x - P). That distance is the projector's q (its
 * eye-space -z). The texture is two texels, black then white, with
 * GL_NEAREST and GL_CLAMP_TO_EDGE: s < 1/2 (behind the projector) reads
 * black, s >= 1/2 white; GL_MODULATE then zeroes all light behind it. t is
 * not generated: it stays the current texture coordinate (0).
 */
static void set_cutoff_plane(const Projector *pr)
{
    Vec3 f = v_norm(v_sub(pr->target, pr->position));
    GLfloat plane[4];
    plane[0] = f.x;
    plane[1] = f.y;
    plane[2] = f.z;
    plane[3] = 0.5f - v_dot(f, pr->position);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

/* One additive lighting pass of a projector over the receiving meshes. */
static void projector_pass(const Projector *pr, const Light *light, GLuint cutoff, int use_cutoff,
                           Mesh *const *meshes, int n)
{
    static const Vec3 no_ambient = {0.0f, 0.0f, 0.0f};
    int k;
    load_camera(); /* the planes below are given under the viewer's camera */

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, pr->picture);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    set_identity_eye_planes();
    project_texture(pr);

    if (use_cutoff) {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, cutoff);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        set_cutoff_plane(pr);
    }

    for (k = 0; k < n; k++)
        if (meshes[k]->receives)
            draw_mesh(meshes[k], light, no_ambient);

    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
}

/* ------------------------------------------------------------------------ */

int main(int argc, char **argv)
{
    Example ex;
    int width, height, use_cutoff, no_cutoff, i;
    GLubyte *slide, spot[SPOT * SPOT];
    static const GLubyte cutoff_texels[2] = {0, 255};
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    Mesh floor_mesh, back_wall, left_wall, cube_a, cube_b, ball, projector_body;
    Mesh *scene[7];
    Projector slide_projector, spotlight;
    Light fill, projector_light, spot_light;
    GLuint cutoff;

    example_begin(&ex, argc, argv, "--no-cutoff", &no_cutoff);
    use_cutoff = !no_cutoff;
    width = ex.width;
    height = ex.height;

    /* The scene, in world units (metres, say); y is up. */
    memset(&floor_mesh, 0, sizeof floor_mesh);
    memset(&back_wall, 0, sizeof back_wall);
    memset(&left_wall, 0, sizeof left_wall);
    memset(&cube_a, 0, sizeof cube_a);
    memset(&cube_b, 0, sizeof cube_b);
    memset(&ball, 0, sizeof ball);
    memset(&projector_body, 0, sizeof projector_body);
    mesh_patch(&floor_mesh, v3(-5, 0, 8), v3(10, 0, 0), v3(0, 0, -13), 40, 52);
    floor_mesh.albedo = v3(0.80f, 0.78f, 0.74f);
    floor_mesh.model = mat_identity();
    mesh_patch(&back_wall, v3(-5, 0, -5), v3(10, 0, 0), v3(0, 5.5f, 0), 40, 22);
    back_wall.albedo = v3(0.85f, 0.85f, 0.85f);
    back_wall.model = mat_identity();
    mesh_patch(&left_wall, v3(-5, 0, 8), v3(0, 0, -13), v3(0, 5.5f, 0), 52, 22);
    left_wall.albedo = v3(0.80f, 0.82f, 0.88f);
    left_wall.model = mat_identity();
    mesh_box(&cube_a, 0.9f, 0.9f, 0.9f, 8);
    cube_a.albedo = v3(0.92f, 0.92f, 0.92f);
    cube_a.model = mat_mul(mat_translate(1.1f, 0.9f, -3.3f), mat_rotate_y(50.0f));
    mesh_box(&cube_b, 0.55f, 0.55f, 0.55f, 6);
    cube_b.albedo = v3(0.95f, 0.90f, 0.80f);
    cube_b.model = mat_mul(mat_translate(-1.6f, 0.55f, -2.1f), mat_rotate_y(50.0f));
    mesh_sphere(&ball, 0.75f, 48, 24);
    ball.albedo = v3(0.90f, 0.92f, 0.95f);
    ball.model = mat_translate(-0.1f, 0.75f, -1.3f);
    /* The projector's housing and its stand (lit by the room only). */
    mesh_box(&projector_body, 0.3f, 0.2f, 0.38f, 1);
    mesh_box(&projector_body, 0.05f, 0.85f, 0.05f, 1); /* appended: the stand */
    projector_body.albedo = v3(0.35f, 0.35f, 0.38f);
    floor_mesh.receives = back_wall.receives = left_wall.receives = 1;
    cube_a.receives = cube_b.receives = ball.receives = 1;
    projector_body.receives = 0;
    scene[0] = &floor_mesh;
    scene[1] = &back_wall;
    scene[2] = &left_wall;
    scene[3] = &cube_a;
    scene[4] = &cube_b;
    scene[5] = &ball;
    scene[6] = &projector_body;

    /* The slide projector stands on the left, near the left wall, aimed at
     * the cubes and the back of the room. */
    slide_projector.position = v3(-3.9f, 2.0f, 0.0f);
    slide_projector.target = v3(1.4f, 0.8f, -4.4f);
    slide_projector.fov = 48.0;
    /* The housing's +z axis along the throw direction (atan2(dx, dz)). */
    {
        Vec3 d = v_sub(slide_projector.target, slide_projector.position);
        float yaw = (float)(atan2(d.x, d.z) * 180.0 / M_PI);
        projector_body.model = mat_mul(mat_translate(-3.9f, 2.0f, 0.0f), mat_rotate_y(yaw));
        /* the stand's vertices come after the housing's 36: move them down */
        for (i = 36; i < projector_body.count; i++)
            projector_body.v[i].p.y -= 1.05f;
    }
    /* The spotlight hangs above the front of the room, pointing down. */
    spotlight.position = v3(0.9f, 5.6f, 1.6f);
    spotlight.target = v3(0.1f, 0.0f, -0.9f);
    spotlight.fov = 48.0;

    fill.position = v3(0.4f, 1.0f, 0.7f);
    fill.colour = v3(0.20f, 0.21f, 0.25f);
    fill.directional = 1;
    projector_light.position = slide_projector.position;
    projector_light.colour = v3(1.0f, 1.0f, 1.0f);
    projector_light.directional = 0;
    spot_light.position = spotlight.position;
    spot_light.colour = v3(1.0f, 0.78f, 0.48f);
    spot_light.directional = 0;

    slide = (GLubyte *)malloc(3 * SLIDE * SLIDE);
    if (!slide)
        return 2;
    make_slide(slide);
    make_spot(spot);
    slide_projector.picture = make_texture(GL_RGB, SLIDE, SLIDE, slide, GL_CLAMP_TO_BORDER, GL_LINEAR);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, black);
    spotlight.picture = make_texture(GL_LUMINANCE, SPOT, SPOT, spot, GL_CLAMP_TO_EDGE, GL_LINEAR);
    cutoff = make_texture(GL_LUMINANCE, 2, 1, cutoff_texels, GL_CLAMP_TO_EDGE, GL_NEAREST);
    free(slide);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(54.0, (double)width / height, 0.5, 50.0);
    glViewport(0, 0, width, height);
    glClearColor(0.02f, 0.02f, 0.03f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);

    /* Pass 1: the room in dim ambient and fill light; writes depth. */
    {
        static const Vec3 ambient = {0.09f, 0.09f, 0.10f};
        load_camera();
        for (i = 0; i < 7; i++)
            draw_mesh(scene[i], &fill, ambient);
    }

    /* Passes 2 and 3: each projected light added on the same depth. */
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    projector_pass(&slide_projector, &projector_light, cutoff, use_cutoff, scene, 7);
    projector_pass(&spotlight, &spot_light, cutoff, use_cutoff, scene, 7);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);

    example_end(&ex);
    for (i = 0; i < 7; i++)
        free(scene[i]->v);
    return 0;
}
