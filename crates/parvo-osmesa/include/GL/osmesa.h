/*
 * <GL/osmesa.h> for parvo: Mesa's off-screen rendering interface, as
 * parvo's libOSMesa.so.8 implements it. A context renders into a buffer
 * the program owns; the picture is there after glFinish or glFlush.
 *
 * The interface is Mesa's of version 11.2 (OSMesaCreateContextAttribs),
 * with the same types, values and return values. What parvo accepts: the
 * formats below with GL_UNSIGNED_BYTE buffers, and with GL_UNSIGNED_SHORT
 * and GL_FLOAT for OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB and OSMESA_RGB
 * (laid out as Mesa lays them out); OSMESA_RGB_565 with
 * GL_UNSIGNED_SHORT_5_6_5; the compatibility profile up to the version
 * glGetString(GL_VERSION) reports. The README's "Coming from Mesa"
 * section has the rest.
 *
 * Kept true by crates/parvo-osmesa/tests/headers.rs.
 */

#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the OSMesa interface this header describes. */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* OSMesa colour buffer formats. */
#define OSMESA_COLOR_INDEX 0x1900
#define OSMESA_RGBA 0x1908
#define OSMESA_BGRA 0x0001
#define OSMESA_ARGB 0x0002
#define OSMESA_RGB 0x1907
#define OSMESA_BGR 0x0004
#define OSMESA_RGB_565 0x0005

/* OSMesaPixelStore parameters. */
#define OSMESA_ROW_LENGTH 0x0010
#define OSMESA_Y_UP 0x0011

/* OSMesaGetIntegerv parameters. */
#define OSMESA_WIDTH 0x0020
#define OSMESA_HEIGHT 0x0021
#define OSMESA_FORMAT 0x0022
#define OSMESA_TYPE 0x0023
#define OSMESA_MAX_WIDTH 0x0024
#define OSMESA_MAX_HEIGHT 0x0025

/* OSMesaCreateContextAttribs attributes. */
#define OSMESA_DEPTH_BITS 0x0030
#define OSMESA_STENCIL_BITS 0x0031
#define OSMESA_ACCUM_BITS 0x0032
#define OSMESA_PROFILE 0x0033
#define OSMESA_CORE_PROFILE 0x0034
#define OSMESA_COMPAT_PROFILE 0x0035
#define OSMESA_CONTEXT_MAJOR_VERSION 0x0036
#define OSMESA_CONTEXT_MINOR_VERSION 0x0037

/* An off-screen rendering context (opaque). */
typedef struct osmesa_context *OSMesaContext;

/* What OSMesaGetProcAddress returns: cast it to the function's own type. */
typedef void (*OSMESAproc)();

/* Contexts */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(
    GLenum format, OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(
    GLenum format, GLint depth_bits, GLint stencil_bits, GLint accum_bits,
    OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(
    const int *attrib_list, OSMesaContext sharelist);
GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(
    OSMesaContext ctx, void *buffer, GLenum type, GLsizei width,
    GLsizei height);
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);

/* The bound buffer and the depth buffer */
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(
    OSMesaContext c, GLint *width, GLint *height, GLint *format,
    void **buffer);
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(
    OSMesaContext c, GLint *width, GLint *height, GLint *bytes_per_value,
    void **buffer);

/* Entry points, colour clamping, post-processing */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *name);
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);
GLAPI void GLAPIENTRY OSMesaPostprocess(
    OSMesaContext osmesa, const char *filter, unsigned int enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
