/* parvo's extensions for the examples that use them: per-pixel lighting
 * (GL_PER_PIXEL_LIGHTING_PARVO) and bump mapping (GL_BUMP_PARVO units and
 * the tangent attribute). Mesa's headers do not know them, so their enums
 * are defined here; the entry points are looked up at run time with
 * OSMesaGetProcAddress, so that the same program builds and runs against
 * Mesa too: there the look-up fails and the program draws its GL-only
 * fallback (as it does everywhere with --gl-only). */
#ifndef PARVO_EXT_H
#define PARVO_EXT_H

#include <GL/osmesa.h>

/* Each guarded on its own: parvo's own headers may define some of them. */
#ifndef GL_PER_PIXEL_LIGHTING_PARVO
/* glEnable: the lighting equation at every pixel (parvo extension). */
#define GL_PER_PIXEL_LIGHTING_PARVO 0x6A03
#endif
#ifndef GL_BUMP_PARVO
/* GL_TEXTURE_ENV_MODE: the unit's texture perturbs the per-pixel normal
 * and adds no colour; implies per-pixel lighting. */
#define GL_BUMP_PARVO 0x6A04
#endif
#ifndef GL_BUMP_MAP_PARVO
/* glTexEnv pname: what a GL_BUMP_PARVO unit's texture holds. */
#define GL_BUMP_MAP_PARVO 0x6A05
#endif
#ifndef GL_HEIGHT_MAP_PARVO
/* ... a height map (Blinn's method; the initial value) */
#define GL_HEIGHT_MAP_PARVO 0x6A06
#endif
#ifndef GL_TANGENT_NORMAL_MAP_PARVO
/* ... or a tangent-space normal map, RGB = 1/2 + 1/2 n. */
#define GL_TANGENT_NORMAL_MAP_PARVO 0x6A07
#endif
#ifndef GL_BUMP_SCALE_PARVO
/* glTexEnvf pname: the bump scale (a height map's height for [0, 1]). */
#define GL_BUMP_SCALE_PARVO 0x6A08
#endif
#ifndef GL_TANGENT_ARRAY_PARVO
/* glEnableClientState: the tangent array. */
#define GL_TANGENT_ARRAY_PARVO 0x6A09
#endif
#ifndef GL_CURRENT_TANGENT_PARVO
/* glGet: the current tangent. */
#define GL_CURRENT_TANGENT_PARVO 0x6A0A
#endif

/* The entry points the examples use, or NULL where parvo is not there. */
typedef struct {
    void (*tangent3f)(GLfloat x, GLfloat y, GLfloat z);
    void (*tangent4f)(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
    /* Whether the extensions are used: found, and not --gl-only. */
    int on;
} ParvoExt;

/* Looks the extensions up (with a context current); with `gl_only` set
 * they are not used. Mesa's OSMesaGetProcAddress hands out a do-nothing
 * stub for any unknown gl* name, so the enums are probed too: glIsEnabled
 * of GL_PER_PIXEL_LIGHTING_PARVO is GL_INVALID_ENUM where parvo is not. */
static inline void parvo_ext_load(ParvoExt *ext, int gl_only)
{
    int known;
    while (glGetError() != GL_NO_ERROR)
        ;
    (void)glIsEnabled(GL_PER_PIXEL_LIGHTING_PARVO);
    known = glGetError() == GL_NO_ERROR;
    ext->tangent3f = (void (*)(GLfloat, GLfloat, GLfloat))OSMesaGetProcAddress("glTangent3fPARVO");
    ext->tangent4f =
        (void (*)(GLfloat, GLfloat, GLfloat, GLfloat))OSMesaGetProcAddress("glTangent4fPARVO");
    ext->on = !gl_only && known && ext->tangent3f && ext->tangent4f;
}

#endif
