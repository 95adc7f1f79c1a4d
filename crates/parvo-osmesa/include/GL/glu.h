/*
 * <GL/glu.h> for parvo: the GLU functions parvo's libOSMesa.so.8 exports,
 * which are the ones GL 1.x texture programs use most (matrices, image
 * scaling and mipmap building), and no others. parvo has no quadrics,
 * tessellators or NURBS: a program that needs them keeps Mesa's libGLU
 * (and its <GL/glu.h>), which runs on parvo's GL. Behaviour and values are
 * GLU 1.3's.
 *
 * Kept true by crates/parvo-osmesa/tests/headers.rs.
 */

#ifndef __glu_h__
#define __glu_h__

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* GLU booleans. */
#define GLU_FALSE 0
#define GLU_TRUE 1

/* GLU strings (gluGetString). */
#define GLU_VERSION 100800
#define GLU_EXTENSIONS 100801

/* GLU error codes (gluErrorString). */
#define GLU_INVALID_ENUM 100900
#define GLU_INVALID_VALUE 100901
#define GLU_OUT_OF_MEMORY 100902
#define GLU_INCOMPATIBLE_GL_VERSION 100903
#define GLU_INVALID_OPERATION 100904

/* Matrices (GLU 1.3 §4.1) */
GLAPI void GLAPIENTRY gluOrtho2D(
    GLdouble left, GLdouble right, GLdouble bottom, GLdouble top);
GLAPI void GLAPIENTRY gluPerspective(
    GLdouble fovy, GLdouble aspect, GLdouble z_near, GLdouble z_far);
GLAPI void GLAPIENTRY gluLookAt(
    GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x,
    GLdouble center_y, GLdouble center_z, GLdouble up_x, GLdouble up_y,
    GLdouble up_z);
GLAPI void GLAPIENTRY gluPickMatrix(
    GLdouble x, GLdouble y, GLdouble del_x, GLdouble del_y, GLint *viewport);

/* Images and mipmaps (GLU 1.3 §3.1-3.2) */
GLAPI GLint GLAPIENTRY gluScaleImage(
    GLenum format, GLsizei width_in, GLsizei height_in, GLenum type_in,
    const void *data_in, GLsizei width_out, GLsizei height_out,
    GLenum type_out, void *data_out);
GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(
    GLenum target, GLint internal_format, GLsizei width, GLenum format,
    GLenum type, const void *data);
GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(
    GLenum target, GLint internal_format, GLsizei width, GLsizei height,
    GLsizei depth, GLenum format, GLenum type, const void *data);
GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(
    GLenum target, GLint internal_format, GLsizei width, GLsizei height,
    GLenum format, GLenum type, const void *data);

/* Errors (GLU 1.3 §2.5) */
GLAPI const GLubyte *GLAPIENTRY gluErrorString(GLenum error_code);

#ifdef __cplusplus
}
#endif

#endif /* __glu_h__ */
