//! The C names of OpenGL 1.x, GLU and OSMesa: type aliases and enum
//! constants, with the values of Mesa's `<GL/gl.h>`, `<GL/glext.h>`,
//! `<GL/glu.h>` and `<GL/osmesa.h>`, so that the C ABI ([`crate::ffi`]) speaks
//! exactly the numbers a C program compiled against those headers passes.
//!
//! Only the constants parvo's entry points read or return are here; the
//! names are GL's own (`GL_TEXTURE_2D`, not `TEXTURE_2D`) so that C code
//! and Rust code read alike.

#![allow(non_camel_case_types, non_upper_case_globals)]

use std::ffi::c_void;

/// `GLenum`: an enumerated value (C `unsigned int`).
pub type GLenum = u32;
/// `GLboolean`: `GL_FALSE` or `GL_TRUE` (C `unsigned char`).
pub type GLboolean = u8;
/// `GLbitfield`: a mask of bits (C `unsigned int`).
pub type GLbitfield = u32;
/// `GLvoid`: untyped memory, used behind pointers only.
pub type GLvoid = c_void;
/// `GLbyte`: signed 8-bit integer.
pub type GLbyte = i8;
/// `GLshort`: signed 16-bit integer.
pub type GLshort = i16;
/// `GLint`: signed 32-bit integer.
pub type GLint = i32;
/// `GLubyte`: unsigned 8-bit integer.
pub type GLubyte = u8;
/// `GLushort`: unsigned 16-bit integer.
pub type GLushort = u16;
/// `GLuint`: unsigned 32-bit integer.
pub type GLuint = u32;
/// `GLsizei`: a size or count (C `int`; negative values are errors).
pub type GLsizei = i32;
/// `GLfloat`: single-precision float.
pub type GLfloat = f32;
/// `GLclampf`: single-precision float, clamped to [0, 1] where used.
pub type GLclampf = f32;
/// `GLdouble`: double-precision float.
pub type GLdouble = f64;
/// `GLclampd`: double-precision float, clamped to [0, 1] where used.
pub type GLclampd = f64;

// Error codes (glGetError, GL 1.5 §2.5).
/// `GL_NO_ERROR`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_NO_ERROR: GLenum = 0;
/// `GL_INVALID_ENUM`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_INVALID_ENUM: GLenum = 0x0500;
/// `GL_INVALID_VALUE`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_INVALID_VALUE: GLenum = 0x0501;
/// `GL_INVALID_OPERATION`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_INVALID_OPERATION: GLenum = 0x0502;
/// `GL_STACK_OVERFLOW`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_STACK_OVERFLOW: GLenum = 0x0503;
/// `GL_STACK_UNDERFLOW`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_STACK_UNDERFLOW: GLenum = 0x0504;
/// `GL_OUT_OF_MEMORY`: one of the error codes (glGetError, GL 1.5 §2.5).
pub const GL_OUT_OF_MEMORY: GLenum = 0x0505;

// Boolean values.
/// `GL_FALSE`: one of the boolean values.
pub const GL_FALSE: GLboolean = 0;
/// `GL_TRUE`: one of the boolean values.
pub const GL_TRUE: GLboolean = 1;

// Primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
/// `GL_POINTS`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_POINTS: GLenum = 0x0000;
/// `GL_LINES`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_LINES: GLenum = 0x0001;
/// `GL_LINE_LOOP`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_LINE_LOOP: GLenum = 0x0002;
/// `GL_LINE_STRIP`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_LINE_STRIP: GLenum = 0x0003;
/// `GL_TRIANGLES`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_TRIANGLES: GLenum = 0x0004;
/// `GL_TRIANGLE_STRIP`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_TRIANGLE_STRIP: GLenum = 0x0005;
/// `GL_TRIANGLE_FAN`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_TRIANGLE_FAN: GLenum = 0x0006;
/// `GL_QUADS`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_QUADS: GLenum = 0x0007;
/// `GL_QUAD_STRIP`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_QUAD_STRIP: GLenum = 0x0008;
/// `GL_POLYGON`: one of the primitive modes (glBegin, glDrawArrays, GL 1.5 §2.6.1).
pub const GL_POLYGON: GLenum = 0x0009;

// Matrix modes (glMatrixMode, GL 1.5 §2.11.2).
/// `GL_MATRIX_MODE`: one of the matrix modes (glMatrixMode, GL 1.5 §2.11.2).
pub const GL_MATRIX_MODE: GLenum = 0x0BA0;
/// `GL_MODELVIEW`: one of the matrix modes (glMatrixMode, GL 1.5 §2.11.2).
pub const GL_MODELVIEW: GLenum = 0x1700;
/// `GL_PROJECTION`: one of the matrix modes (glMatrixMode, GL 1.5 §2.11.2).
pub const GL_PROJECTION: GLenum = 0x1701;
/// `GL_TEXTURE`: one of the matrix modes (glMatrixMode, GL 1.5 §2.11.2).
pub const GL_TEXTURE: GLenum = 0x1702;

// Data types of client arrays and pixels.
/// `GL_BYTE`: one of the data types of client arrays and pixels.
pub const GL_BYTE: GLenum = 0x1400;
/// `GL_UNSIGNED_BYTE`: one of the data types of client arrays and pixels.
pub const GL_UNSIGNED_BYTE: GLenum = 0x1401;
/// `GL_SHORT`: one of the data types of client arrays and pixels.
pub const GL_SHORT: GLenum = 0x1402;
/// `GL_UNSIGNED_SHORT`: one of the data types of client arrays and pixels.
pub const GL_UNSIGNED_SHORT: GLenum = 0x1403;
/// `GL_INT`: one of the data types of client arrays and pixels.
pub const GL_INT: GLenum = 0x1404;
/// `GL_UNSIGNED_INT`: one of the data types of client arrays and pixels.
pub const GL_UNSIGNED_INT: GLenum = 0x1405;
/// `GL_FLOAT`: one of the data types of client arrays and pixels.
pub const GL_FLOAT: GLenum = 0x1406;
/// `GL_DOUBLE`: one of the data types of client arrays and pixels.
pub const GL_DOUBLE: GLenum = 0x140A;

// Client-side vertex arrays (GL 1.5 §2.8).
/// `GL_VERTEX_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_VERTEX_ARRAY: GLenum = 0x8074;
/// `GL_NORMAL_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_NORMAL_ARRAY: GLenum = 0x8075;
/// `GL_COLOR_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_COLOR_ARRAY: GLenum = 0x8076;
/// `GL_INDEX_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_INDEX_ARRAY: GLenum = 0x8077;
/// `GL_TEXTURE_COORD_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_TEXTURE_COORD_ARRAY: GLenum = 0x8078;
/// `GL_EDGE_FLAG_ARRAY`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_EDGE_FLAG_ARRAY: GLenum = 0x8079;
/// `GL_VERTEX_ARRAY_SIZE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_VERTEX_ARRAY_SIZE: GLenum = 0x807A;
/// `GL_VERTEX_ARRAY_TYPE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_VERTEX_ARRAY_TYPE: GLenum = 0x807B;
/// `GL_VERTEX_ARRAY_STRIDE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_VERTEX_ARRAY_STRIDE: GLenum = 0x807C;
/// `GL_NORMAL_ARRAY_TYPE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_NORMAL_ARRAY_TYPE: GLenum = 0x807E;
/// `GL_NORMAL_ARRAY_STRIDE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_NORMAL_ARRAY_STRIDE: GLenum = 0x807F;
/// `GL_COLOR_ARRAY_SIZE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_COLOR_ARRAY_SIZE: GLenum = 0x8081;
/// `GL_COLOR_ARRAY_TYPE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_COLOR_ARRAY_TYPE: GLenum = 0x8082;
/// `GL_COLOR_ARRAY_STRIDE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_COLOR_ARRAY_STRIDE: GLenum = 0x8083;
/// `GL_TEXTURE_COORD_ARRAY_SIZE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_TEXTURE_COORD_ARRAY_SIZE: GLenum = 0x8088;
/// `GL_TEXTURE_COORD_ARRAY_TYPE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_TEXTURE_COORD_ARRAY_TYPE: GLenum = 0x8089;
/// `GL_TEXTURE_COORD_ARRAY_STRIDE`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_TEXTURE_COORD_ARRAY_STRIDE: GLenum = 0x808A;
/// `GL_VERTEX_ARRAY_POINTER`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_VERTEX_ARRAY_POINTER: GLenum = 0x808E;
/// `GL_NORMAL_ARRAY_POINTER`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_NORMAL_ARRAY_POINTER: GLenum = 0x808F;
/// `GL_COLOR_ARRAY_POINTER`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_COLOR_ARRAY_POINTER: GLenum = 0x8090;
/// `GL_TEXTURE_COORD_ARRAY_POINTER`: one of the client-side vertex arrays (GL 1.5 §2.8).
pub const GL_TEXTURE_COORD_ARRAY_POINTER: GLenum = 0x8092;

// Capabilities (glEnable, glDisable, glIsEnabled).
/// `GL_ALPHA_TEST`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_ALPHA_TEST: GLenum = 0x0BC0;
/// `GL_BLEND`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_BLEND: GLenum = 0x0BE2;
/// `GL_CULL_FACE`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_CULL_FACE: GLenum = 0x0B44;
/// `GL_DEPTH_TEST`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_DEPTH_TEST: GLenum = 0x0B71;
/// `GL_DITHER`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_DITHER: GLenum = 0x0BD0;
/// `GL_FOG`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_FOG: GLenum = 0x0B60;
/// `GL_LIGHTING`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHTING: GLenum = 0x0B50;
/// `GL_NORMALIZE`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_NORMALIZE: GLenum = 0x0BA1;
/// `GL_RESCALE_NORMAL`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_RESCALE_NORMAL: GLenum = 0x803A;
/// `GL_SCISSOR_TEST`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_SCISSOR_TEST: GLenum = 0x0C11;
/// `GL_STENCIL_TEST`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_STENCIL_TEST: GLenum = 0x0B90;
/// `GL_TEXTURE_1D`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_1D: GLenum = 0x0DE0;
/// `GL_TEXTURE_2D`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_2D: GLenum = 0x0DE1;
/// `GL_PROXY_TEXTURE_2D`: the proxy target of glTexImage2D and
/// glGetTexLevelParameter (GL 1.5 §3.8.1).
pub const GL_PROXY_TEXTURE_2D: GLenum = 0x8064;
/// `GL_TEXTURE_3D`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_3D: GLenum = 0x806F;
/// `GL_PROXY_TEXTURE_1D`: the proxy target of glTexImage1D and
/// glGetTexLevelParameter (GL 1.5 §3.8.1).
pub const GL_PROXY_TEXTURE_1D: GLenum = 0x8063;
/// `GL_PROXY_TEXTURE_3D`: the proxy target of glTexImage3D and
/// glGetTexLevelParameter (GL 1.5 §3.8.1).
pub const GL_PROXY_TEXTURE_3D: GLenum = 0x8070;
/// `GL_TEXTURE_BINDING_1D`: glGet, the active unit's GL_TEXTURE_1D object.
pub const GL_TEXTURE_BINDING_1D: GLenum = 0x8068;
/// `GL_TEXTURE_BINDING_3D`: glGet, the active unit's GL_TEXTURE_3D object.
pub const GL_TEXTURE_BINDING_3D: GLenum = 0x806A;
/// `GL_MAX_3D_TEXTURE_SIZE`: glGet, the largest side of a 3D texture.
pub const GL_MAX_3D_TEXTURE_SIZE: GLenum = 0x8073;
/// `GL_TEXTURE_DEPTH`: glGetTexLevelParameter, a level's depth (1 but for
/// 3D textures).
pub const GL_TEXTURE_DEPTH: GLenum = 0x8071;
/// `GL_TEXTURE_CUBE_MAP`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_CUBE_MAP: GLenum = 0x8513;
/// `GL_TEXTURE_GEN_S`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_GEN_S: GLenum = 0x0C60;
/// `GL_TEXTURE_GEN_T`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_GEN_T: GLenum = 0x0C61;
/// `GL_TEXTURE_GEN_R`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_GEN_R: GLenum = 0x0C62;
/// `GL_TEXTURE_GEN_Q`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_TEXTURE_GEN_Q: GLenum = 0x0C63;
/// `GL_COLOR_MATERIAL`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_COLOR_MATERIAL: GLenum = 0x0B57;
/// `GL_POLYGON_OFFSET_FILL`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_POLYGON_OFFSET_FILL: GLenum = 0x8037;
/// `GL_POLYGON_OFFSET_LINE`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_POLYGON_OFFSET_LINE: GLenum = 0x2A02;
/// `GL_POLYGON_OFFSET_POINT`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_POLYGON_OFFSET_POINT: GLenum = 0x2A01;
/// `GL_POLYGON_OFFSET_FACTOR`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_POLYGON_OFFSET_FACTOR: GLenum = 0x8038;
/// `GL_POLYGON_OFFSET_UNITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_POLYGON_OFFSET_UNITS: GLenum = 0x2A00;
/// `GL_POLYGON_OFFSET_BIAS_EXT`: one of the state queries (EXT_polygon_offset).
pub const GL_POLYGON_OFFSET_BIAS_EXT: GLenum = 0x8039;
/// `GL_POLYGON_OFFSET_EXT`: EXT_polygon_offset's capability (the value of
/// GL_POLYGON_OFFSET_FILL).
pub const GL_POLYGON_OFFSET_EXT: GLenum = 0x8037;
/// `GL_POINT_SMOOTH`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_POINT_SMOOTH: GLenum = 0x0B10;
/// `GL_LINE_SMOOTH`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LINE_SMOOTH: GLenum = 0x0B20;
/// `GL_POLYGON_SMOOTH`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_POLYGON_SMOOTH: GLenum = 0x0B41;
/// `GL_COLOR_LOGIC_OP`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_COLOR_LOGIC_OP: GLenum = 0x0BF2;
/// `GL_LIGHT0`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT0: GLenum = 0x4000;
/// `GL_LIGHT1`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT1: GLenum = 0x4001;
/// `GL_LIGHT2`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT2: GLenum = 0x4002;
/// `GL_LIGHT3`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT3: GLenum = 0x4003;
/// `GL_LIGHT4`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT4: GLenum = 0x4004;
/// `GL_LIGHT5`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT5: GLenum = 0x4005;
/// `GL_LIGHT6`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT6: GLenum = 0x4006;
/// `GL_LIGHT7`: one of the capabilities (glEnable, glDisable, glIsEnabled).
pub const GL_LIGHT7: GLenum = 0x4007;

// Lighting (glLight, glMaterial, glLightModel, glColorMaterial, GL 1.5 §2.14).
/// `GL_AMBIENT`: a light's or material's ambient colour (glLight, glMaterial, glColorMaterial).
pub const GL_AMBIENT: GLenum = 0x1200;
/// `GL_DIFFUSE`: a light's or material's diffuse colour (glLight, glMaterial, glColorMaterial).
pub const GL_DIFFUSE: GLenum = 0x1201;
/// `GL_SPECULAR`: a light's or material's specular colour (glLight, glMaterial, glColorMaterial).
pub const GL_SPECULAR: GLenum = 0x1202;
/// `GL_POSITION`: a light's position (glLight; stored in eye space).
pub const GL_POSITION: GLenum = 0x1203;
/// `GL_SPOT_DIRECTION`: a light's spot direction (glLight; stored in eye space).
pub const GL_SPOT_DIRECTION: GLenum = 0x1204;
/// `GL_SPOT_EXPONENT`: a light's spot exponent, [0, 128] (glLight).
pub const GL_SPOT_EXPONENT: GLenum = 0x1205;
/// `GL_SPOT_CUTOFF`: a light's spot cutoff angle, [0, 90] or 180 (glLight).
pub const GL_SPOT_CUTOFF: GLenum = 0x1206;
/// `GL_CONSTANT_ATTENUATION`: a light's k0 (glLight).
pub const GL_CONSTANT_ATTENUATION: GLenum = 0x1207;
/// `GL_LINEAR_ATTENUATION`: a light's k1 (glLight).
pub const GL_LINEAR_ATTENUATION: GLenum = 0x1208;
/// `GL_QUADRATIC_ATTENUATION`: a light's k2 (glLight).
pub const GL_QUADRATIC_ATTENUATION: GLenum = 0x1209;
/// `GL_EMISSION`: a material's emission (glMaterial, glColorMaterial).
pub const GL_EMISSION: GLenum = 0x1600;
/// `GL_SHININESS`: a material's specular exponent, [0, 128] (glMaterial).
pub const GL_SHININESS: GLenum = 0x1601;
/// `GL_AMBIENT_AND_DIFFUSE`: a material's ambient and diffuse colours at once (glMaterial, glColorMaterial).
pub const GL_AMBIENT_AND_DIFFUSE: GLenum = 0x1602;
/// `GL_COLOR_INDEXES`: colour-index lighting's material indexes (glMaterial; accepted, unused in RGBA).
pub const GL_COLOR_INDEXES: GLenum = 0x1603;
/// `GL_LIGHT_MODEL_LOCAL_VIEWER`: the local viewer (glLightModel, glGet).
pub const GL_LIGHT_MODEL_LOCAL_VIEWER: GLenum = 0x0B51;
/// `GL_LIGHT_MODEL_TWO_SIDE`: two-sided lighting (glLightModel, glGet).
pub const GL_LIGHT_MODEL_TWO_SIDE: GLenum = 0x0B52;
/// `GL_LIGHT_MODEL_AMBIENT`: the scene's ambient colour (glLightModel, glGet).
pub const GL_LIGHT_MODEL_AMBIENT: GLenum = 0x0B53;
/// `GL_LIGHT_MODEL_COLOR_CONTROL`: single or separate specular colour (glLightModel, glGet).
pub const GL_LIGHT_MODEL_COLOR_CONTROL: GLenum = 0x81F8;
/// `GL_SINGLE_COLOR`: a value of GL_LIGHT_MODEL_COLOR_CONTROL (the initial one).
pub const GL_SINGLE_COLOR: GLenum = 0x81F9;
/// `GL_SEPARATE_SPECULAR_COLOR`: a value of GL_LIGHT_MODEL_COLOR_CONTROL.
pub const GL_SEPARATE_SPECULAR_COLOR: GLenum = 0x81FA;
/// `GL_COLOR_MATERIAL_FACE`: glColorMaterial's face (glGet).
pub const GL_COLOR_MATERIAL_FACE: GLenum = 0x0B55;
/// `GL_COLOR_MATERIAL_PARAMETER`: glColorMaterial's mode (glGet).
pub const GL_COLOR_MATERIAL_PARAMETER: GLenum = 0x0B56;
/// `GL_MAX_LIGHTS`: the number of lights, 8 (glGet).
pub const GL_MAX_LIGHTS: GLenum = 0x0D31;
/// `GL_PER_PIXEL_LIGHTING_PARVO` (parvo extension): a capability
/// (glEnable, glDisable, glIsEnabled, initially off). With GL_LIGHTING on
/// and smooth shading, the lighting equation of GL 1.5 §2.14.1 is
/// evaluated at every fragment from the interpolated eye-space normal
/// (renormalized, at the interpolated length) and eye position, with the
/// same lights, materials and light model, before texturing; at the
/// vertices it gives the per-vertex colours. Flat-shaded primitives, and
/// primitives whose material changes between their vertices (glMaterial
/// between glBegin and glEnd), are lit per vertex.
pub const GL_PER_PIXEL_LIGHTING_PARVO: GLenum = 0x6A03;

// Bump mapping (parvo extension; `parvo::pipeline::bump` describes it).
/// `GL_BUMP_PARVO` (parvo extension): a value of GL_TEXTURE_ENV_MODE. The
/// unit's texture perturbs the per-pixel normal (a height map by Blinn's
/// method, or a tangent-space normal map, as GL_BUMP_MAP_PARVO says) and
/// the unit adds no colour; it implies per-pixel lighting
/// (GL_PER_PIXEL_LIGHTING_PARVO) for the draws it is enabled in. The
/// first enabled unit in this mode bumps; later ones pass the colour on.
pub const GL_BUMP_PARVO: GLenum = 0x6A04;
/// `GL_BUMP_MAP_PARVO` (parvo extension): glTexEnv pname (target
/// GL_TEXTURE_ENV): what a GL_BUMP_PARVO unit's texture holds,
/// GL_HEIGHT_MAP_PARVO (initially) or GL_TANGENT_NORMAL_MAP_PARVO.
pub const GL_BUMP_MAP_PARVO: GLenum = 0x6A05;
/// `GL_HEIGHT_MAP_PARVO` (parvo extension): a value of GL_BUMP_MAP_PARVO:
/// heights in [0, 1] (L, I or R; A for GL_ALPHA textures), their
/// derivatives the central differences of the filtered texture at ±½
/// texel of the base level.
pub const GL_HEIGHT_MAP_PARVO: GLenum = 0x6A06;
/// `GL_TANGENT_NORMAL_MAP_PARVO` (parvo extension): a value of
/// GL_BUMP_MAP_PARVO: a tangent-space normal map, RGB = ½ + ½ n in the
/// frame (tangent, bitangent, normal).
pub const GL_TANGENT_NORMAL_MAP_PARVO: GLenum = 0x6A07;
/// `GL_BUMP_SCALE_PARVO` (parvo extension): glTexEnv pname (target
/// GL_TEXTURE_ENV), a float, initially 1: the height a height map's range
/// [0, 1] stands for (in object units for a tangent of length |∂P/∂s|, in
/// units of s for a unit tangent), or the factor on a normal map's x and
/// y. GL_INVALID_VALUE if not finite.
pub const GL_BUMP_SCALE_PARVO: GLenum = 0x6A08;
/// `GL_TANGENT_ARRAY_PARVO` (parvo extension): the tangent client array
/// (glEnableClientState, glTangentPointerPARVO, glIsEnabled).
pub const GL_TANGENT_ARRAY_PARVO: GLenum = 0x6A09;
/// `GL_CURRENT_TANGENT_PARVO` (parvo extension): glGet of the current
/// tangent (x, y, z, w), initially (1, 0, 0, 1).
pub const GL_CURRENT_TANGENT_PARVO: GLenum = 0x6A0A;
/// `GL_TANGENT_ARRAY_SIZE_PARVO` (parvo extension): glGet, the tangent
/// array's size (3 or 4), initially 3.
pub const GL_TANGENT_ARRAY_SIZE_PARVO: GLenum = 0x6A0B;
/// `GL_TANGENT_ARRAY_TYPE_PARVO` (parvo extension): glGet, the tangent
/// array's type, initially GL_FLOAT.
pub const GL_TANGENT_ARRAY_TYPE_PARVO: GLenum = 0x6A0C;
/// `GL_TANGENT_ARRAY_STRIDE_PARVO` (parvo extension): glGet, the tangent
/// array's stride, initially 0.
pub const GL_TANGENT_ARRAY_STRIDE_PARVO: GLenum = 0x6A0D;

// Comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
/// `GL_NEVER`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_NEVER: GLenum = 0x0200;
/// `GL_LESS`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_LESS: GLenum = 0x0201;
/// `GL_EQUAL`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_EQUAL: GLenum = 0x0202;
/// `GL_LEQUAL`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_LEQUAL: GLenum = 0x0203;
/// `GL_GREATER`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_GREATER: GLenum = 0x0204;
/// `GL_NOTEQUAL`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_NOTEQUAL: GLenum = 0x0205;
/// `GL_GEQUAL`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_GEQUAL: GLenum = 0x0206;
/// `GL_ALWAYS`: one of the comparison functions (glDepthFunc, glAlphaFunc, GL_TEXTURE_COMPARE_FUNC).
pub const GL_ALWAYS: GLenum = 0x0207;

// Blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
/// `GL_ZERO`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ZERO: GLenum = 0;
/// `GL_ONE`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ONE: GLenum = 1;
/// `GL_SRC_COLOR`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_SRC_COLOR: GLenum = 0x0300;
/// `GL_ONE_MINUS_SRC_COLOR`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ONE_MINUS_SRC_COLOR: GLenum = 0x0301;
/// `GL_DST_COLOR`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_DST_COLOR: GLenum = 0x0306;
/// `GL_ONE_MINUS_DST_COLOR`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ONE_MINUS_DST_COLOR: GLenum = 0x0307;
/// `GL_SRC_ALPHA`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_SRC_ALPHA: GLenum = 0x0302;
/// `GL_ONE_MINUS_SRC_ALPHA`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ONE_MINUS_SRC_ALPHA: GLenum = 0x0303;
/// `GL_DST_ALPHA`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_DST_ALPHA: GLenum = 0x0304;
/// `GL_ONE_MINUS_DST_ALPHA`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_ONE_MINUS_DST_ALPHA: GLenum = 0x0305;
/// `GL_SRC_ALPHA_SATURATE`: one of the blend factors (glBlendFunc, GL 1.5 tables 4.1, 4.2).
pub const GL_SRC_ALPHA_SATURATE: GLenum = 0x0308;

// Faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
/// `GL_FRONT`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_FRONT: GLenum = 0x0404;
/// `GL_BACK`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_BACK: GLenum = 0x0405;
/// `GL_FRONT_AND_BACK`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_FRONT_AND_BACK: GLenum = 0x0408;
/// `GL_CW`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_CW: GLenum = 0x0900;
/// `GL_CCW`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_CCW: GLenum = 0x0901;
/// `GL_FLAT`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_FLAT: GLenum = 0x1D00;
/// `GL_SMOOTH`: one of the faces, winding and shading (glCullFace, glFrontFace, glShadeModel).
pub const GL_SMOOTH: GLenum = 0x1D01;

// glClear mask bits.
/// `GL_COLOR_BUFFER_BIT`: one of the glClear mask bits.
pub const GL_COLOR_BUFFER_BIT: GLbitfield = 0x00004000;
/// `GL_DEPTH_BUFFER_BIT`: one of the glClear mask bits.
pub const GL_DEPTH_BUFFER_BIT: GLbitfield = 0x00000100;
/// `GL_STENCIL_BUFFER_BIT`: one of the glClear mask bits.
pub const GL_STENCIL_BUFFER_BIT: GLbitfield = 0x00000400;
/// `GL_ACCUM_BUFFER_BIT`: one of the glClear mask bits.
pub const GL_ACCUM_BUFFER_BIT: GLbitfield = 0x00000200;

// Hints (glHint, GL 1.5 §5.6).
/// `GL_PERSPECTIVE_CORRECTION_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_PERSPECTIVE_CORRECTION_HINT: GLenum = 0x0C50;
/// `GL_POINT_SMOOTH_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_POINT_SMOOTH_HINT: GLenum = 0x0C51;
/// `GL_LINE_SMOOTH_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_LINE_SMOOTH_HINT: GLenum = 0x0C52;
/// `GL_POLYGON_SMOOTH_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_POLYGON_SMOOTH_HINT: GLenum = 0x0C53;
/// `GL_FOG_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_FOG_HINT: GLenum = 0x0C54;
/// `GL_GENERATE_MIPMAP_HINT`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_GENERATE_MIPMAP_HINT: GLenum = 0x8192;
/// `GL_DONT_CARE`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_DONT_CARE: GLenum = 0x1100;
/// `GL_FASTEST`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_FASTEST: GLenum = 0x1101;
/// `GL_NICEST`: one of the hints (glHint, GL 1.5 §5.6).
pub const GL_NICEST: GLenum = 0x1102;

// State queries (glGet*, GL 1.5 §6.2).
/// `GL_VIEWPORT`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_VIEWPORT: GLenum = 0x0BA2;
/// `GL_SCISSOR_BOX`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_SCISSOR_BOX: GLenum = 0x0C10;
/// `GL_DEPTH_RANGE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DEPTH_RANGE: GLenum = 0x0B70;
/// `GL_COLOR_CLEAR_VALUE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_COLOR_CLEAR_VALUE: GLenum = 0x0C22;
/// `GL_DEPTH_CLEAR_VALUE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DEPTH_CLEAR_VALUE: GLenum = 0x0B73;
/// `GL_DEPTH_FUNC`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DEPTH_FUNC: GLenum = 0x0B74;
/// `GL_DEPTH_WRITEMASK`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DEPTH_WRITEMASK: GLenum = 0x0B72;
/// `GL_COLOR_WRITEMASK`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_COLOR_WRITEMASK: GLenum = 0x0C23;
/// `GL_CULL_FACE_MODE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_CULL_FACE_MODE: GLenum = 0x0B45;
/// `GL_FRONT_FACE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_FRONT_FACE: GLenum = 0x0B46;
/// `GL_SHADE_MODEL`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_SHADE_MODEL: GLenum = 0x0B54;
/// `GL_ALPHA_TEST_FUNC`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_ALPHA_TEST_FUNC: GLenum = 0x0BC1;
/// `GL_ALPHA_TEST_REF`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_ALPHA_TEST_REF: GLenum = 0x0BC2;
/// `GL_BLEND_SRC`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_BLEND_SRC: GLenum = 0x0BE1;
/// `GL_BLEND_DST`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_BLEND_DST: GLenum = 0x0BE0;
/// `GL_MODELVIEW_MATRIX`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MODELVIEW_MATRIX: GLenum = 0x0BA6;
/// `GL_PROJECTION_MATRIX`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_PROJECTION_MATRIX: GLenum = 0x0BA7;
/// `GL_TEXTURE_MATRIX`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_TEXTURE_MATRIX: GLenum = 0x0BA8;
/// `GL_MODELVIEW_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MODELVIEW_STACK_DEPTH: GLenum = 0x0BA3;
/// `GL_PROJECTION_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_PROJECTION_STACK_DEPTH: GLenum = 0x0BA4;
/// `GL_TEXTURE_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_TEXTURE_STACK_DEPTH: GLenum = 0x0BA5;
/// `GL_MAX_MODELVIEW_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_MODELVIEW_STACK_DEPTH: GLenum = 0x0D36;
/// `GL_MAX_PROJECTION_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_PROJECTION_STACK_DEPTH: GLenum = 0x0D38;
/// `GL_MAX_TEXTURE_STACK_DEPTH`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_TEXTURE_STACK_DEPTH: GLenum = 0x0D39;
/// `GL_MAX_TEXTURE_SIZE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_TEXTURE_SIZE: GLenum = 0x0D33;
/// `GL_MAX_VIEWPORT_DIMS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_VIEWPORT_DIMS: GLenum = 0x0D3A;
/// `GL_MAX_TEXTURE_UNITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_TEXTURE_UNITS: GLenum = 0x84E2;
/// `GL_MAX_TEXTURE_LOD_BIAS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_TEXTURE_LOD_BIAS: GLenum = 0x84FD;
/// `GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT: GLenum = 0x84FF;
/// `GL_ACTIVE_TEXTURE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_ACTIVE_TEXTURE: GLenum = 0x84E0;
/// `GL_CLIENT_ACTIVE_TEXTURE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_CLIENT_ACTIVE_TEXTURE: GLenum = 0x84E1;
/// `GL_TEXTURE_BINDING_2D`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_TEXTURE_BINDING_2D: GLenum = 0x8069;
/// `GL_CURRENT_COLOR`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_CURRENT_COLOR: GLenum = 0x0B00;
/// `GL_CURRENT_NORMAL`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_CURRENT_NORMAL: GLenum = 0x0B02;
/// `GL_CURRENT_TEXTURE_COORDS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_CURRENT_TEXTURE_COORDS: GLenum = 0x0B03;
/// `GL_RED_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_RED_BITS: GLenum = 0x0D52;
/// `GL_GREEN_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_GREEN_BITS: GLenum = 0x0D53;
/// `GL_BLUE_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_BLUE_BITS: GLenum = 0x0D54;
/// `GL_ALPHA_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_ALPHA_BITS: GLenum = 0x0D55;
/// `GL_DEPTH_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DEPTH_BITS: GLenum = 0x0D56;
/// `GL_STENCIL_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_STENCIL_BITS: GLenum = 0x0D57;
/// `GL_SUBPIXEL_BITS`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_SUBPIXEL_BITS: GLenum = 0x0D50;
/// `GL_DOUBLEBUFFER`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_DOUBLEBUFFER: GLenum = 0x0C32;
/// `GL_RGBA_MODE`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_RGBA_MODE: GLenum = 0x0C31;
/// `GL_MAX_ELEMENTS_VERTICES`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_ELEMENTS_VERTICES: GLenum = 0x80E8;
/// `GL_MAX_ELEMENTS_INDICES`: one of the state queries (glGet*, GL 1.5 §6.2).
pub const GL_MAX_ELEMENTS_INDICES: GLenum = 0x80E9;

// Strings (glGetString).
/// `GL_VENDOR`: one of the strings (glGetString).
pub const GL_VENDOR: GLenum = 0x1F00;
/// `GL_RENDERER`: one of the strings (glGetString).
pub const GL_RENDERER: GLenum = 0x1F01;
/// `GL_VERSION`: one of the strings (glGetString).
pub const GL_VERSION: GLenum = 0x1F02;
/// `GL_EXTENSIONS`: one of the strings (glGetString).
pub const GL_EXTENSIONS: GLenum = 0x1F03;

// Pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
/// `GL_UNPACK_SWAP_BYTES`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_SWAP_BYTES: GLenum = 0x0CF0;
/// `GL_UNPACK_LSB_FIRST`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_LSB_FIRST: GLenum = 0x0CF1;
/// `GL_UNPACK_ROW_LENGTH`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_ROW_LENGTH: GLenum = 0x0CF2;
/// `GL_UNPACK_SKIP_ROWS`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_SKIP_ROWS: GLenum = 0x0CF3;
/// `GL_UNPACK_SKIP_PIXELS`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_SKIP_PIXELS: GLenum = 0x0CF4;
/// `GL_UNPACK_ALIGNMENT`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_ALIGNMENT: GLenum = 0x0CF5;
/// `GL_UNPACK_IMAGE_HEIGHT`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_IMAGE_HEIGHT: GLenum = 0x806E;
/// `GL_UNPACK_SKIP_IMAGES`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_UNPACK_SKIP_IMAGES: GLenum = 0x806D;
/// `GL_PACK_SWAP_BYTES`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_SWAP_BYTES: GLenum = 0x0D00;
/// `GL_PACK_LSB_FIRST`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_LSB_FIRST: GLenum = 0x0D01;
/// `GL_PACK_ROW_LENGTH`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_ROW_LENGTH: GLenum = 0x0D02;
/// `GL_PACK_SKIP_ROWS`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_SKIP_ROWS: GLenum = 0x0D03;
/// `GL_PACK_SKIP_PIXELS`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_SKIP_PIXELS: GLenum = 0x0D04;
/// `GL_PACK_ALIGNMENT`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_ALIGNMENT: GLenum = 0x0D05;
/// `GL_PACK_IMAGE_HEIGHT`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_IMAGE_HEIGHT: GLenum = 0x806C;
/// `GL_PACK_SKIP_IMAGES`: one of the pixel-store modes (glPixelStore, GL 1.5 table 3.1 and §4.3.2).
pub const GL_PACK_SKIP_IMAGES: GLenum = 0x806B;

// Pixel formats (glTexImage2D, glReadPixels).
/// `GL_COLOR_INDEX`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_COLOR_INDEX: GLenum = 0x1900;
/// `GL_STENCIL_INDEX`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_STENCIL_INDEX: GLenum = 0x1901;
/// `GL_DEPTH_COMPONENT`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_DEPTH_COMPONENT: GLenum = 0x1902;
/// `GL_RED`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_RED: GLenum = 0x1903;
/// `GL_GREEN`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_GREEN: GLenum = 0x1904;
/// `GL_BLUE`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_BLUE: GLenum = 0x1905;
/// `GL_ALPHA`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_ALPHA: GLenum = 0x1906;
/// `GL_RGB`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_RGB: GLenum = 0x1907;
/// `GL_RGBA`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_RGBA: GLenum = 0x1908;
/// `GL_LUMINANCE`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_LUMINANCE: GLenum = 0x1909;
/// `GL_LUMINANCE_ALPHA`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_LUMINANCE_ALPHA: GLenum = 0x190A;
/// `GL_BGR`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_BGR: GLenum = 0x80E0;
/// `GL_BGRA`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_BGRA: GLenum = 0x80E1;
/// `GL_INTENSITY`: one of the pixel formats (glTexImage2D, glReadPixels).
pub const GL_INTENSITY: GLenum = 0x8049;

// Sized internal formats (GL 1.5 table 3.16).
/// `GL_ALPHA4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_ALPHA4: GLenum = 0x803B;
/// `GL_ALPHA8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_ALPHA8: GLenum = 0x803C;
/// `GL_ALPHA12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_ALPHA12: GLenum = 0x803D;
/// `GL_ALPHA16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_ALPHA16: GLenum = 0x803E;
/// `GL_LUMINANCE4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE4: GLenum = 0x803F;
/// `GL_LUMINANCE8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE8: GLenum = 0x8040;
/// `GL_LUMINANCE12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE12: GLenum = 0x8041;
/// `GL_LUMINANCE16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE16: GLenum = 0x8042;
/// `GL_LUMINANCE4_ALPHA4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE4_ALPHA4: GLenum = 0x8043;
/// `GL_LUMINANCE6_ALPHA2`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE6_ALPHA2: GLenum = 0x8044;
/// `GL_LUMINANCE8_ALPHA8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE8_ALPHA8: GLenum = 0x8045;
/// `GL_LUMINANCE12_ALPHA4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE12_ALPHA4: GLenum = 0x8046;
/// `GL_LUMINANCE12_ALPHA12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE12_ALPHA12: GLenum = 0x8047;
/// `GL_LUMINANCE16_ALPHA16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_LUMINANCE16_ALPHA16: GLenum = 0x8048;
/// `GL_INTENSITY4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_INTENSITY4: GLenum = 0x804A;
/// `GL_INTENSITY8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_INTENSITY8: GLenum = 0x804B;
/// `GL_INTENSITY12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_INTENSITY12: GLenum = 0x804C;
/// `GL_INTENSITY16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_INTENSITY16: GLenum = 0x804D;
/// `GL_R3_G3_B2`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_R3_G3_B2: GLenum = 0x2A10;
/// `GL_RGB4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB4: GLenum = 0x804F;
/// `GL_RGB5`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB5: GLenum = 0x8050;
/// `GL_RGB8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB8: GLenum = 0x8051;
/// `GL_RGB10`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB10: GLenum = 0x8052;
/// `GL_RGB12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB12: GLenum = 0x8053;
/// `GL_RGB16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB16: GLenum = 0x8054;
/// `GL_RGBA2`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGBA2: GLenum = 0x8055;
/// `GL_RGBA4`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGBA4: GLenum = 0x8056;
/// `GL_RGB5_A1`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB5_A1: GLenum = 0x8057;
/// `GL_RGBA8`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGBA8: GLenum = 0x8058;
/// `GL_RGB10_A2`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGB10_A2: GLenum = 0x8059;
/// `GL_RGBA12`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGBA12: GLenum = 0x805A;
/// `GL_RGBA16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_RGBA16: GLenum = 0x805B;
/// `GL_DEPTH_COMPONENT16`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_DEPTH_COMPONENT16: GLenum = 0x81A5;
/// `GL_DEPTH_COMPONENT24`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_DEPTH_COMPONENT24: GLenum = 0x81A6;
/// `GL_DEPTH_COMPONENT32`: one of the sized internal formats (GL 1.5 table 3.16).
pub const GL_DEPTH_COMPONENT32: GLenum = 0x81A7;

// Texture parameters (glTexParameter, GL 1.5 §3.8.4).
/// `GL_TEXTURE_MAG_FILTER`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MAG_FILTER: GLenum = 0x2800;
/// `GL_TEXTURE_MIN_FILTER`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MIN_FILTER: GLenum = 0x2801;
/// `GL_TEXTURE_WRAP_S`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_WRAP_S: GLenum = 0x2802;
/// `GL_TEXTURE_WRAP_T`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_WRAP_T: GLenum = 0x2803;
/// `GL_TEXTURE_WRAP_R`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_WRAP_R: GLenum = 0x8072;
/// `GL_TEXTURE_BORDER_COLOR`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_BORDER_COLOR: GLenum = 0x1004;
/// `GL_TEXTURE_MIN_LOD`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MIN_LOD: GLenum = 0x813A;
/// `GL_TEXTURE_MAX_LOD`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MAX_LOD: GLenum = 0x813B;
/// `GL_TEXTURE_BASE_LEVEL`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_BASE_LEVEL: GLenum = 0x813C;
/// `GL_TEXTURE_MAX_LEVEL`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MAX_LEVEL: GLenum = 0x813D;
/// `GL_TEXTURE_LOD_BIAS`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_LOD_BIAS: GLenum = 0x8501;
/// `GL_TEXTURE_PRIORITY`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_PRIORITY: GLenum = 0x8066;
/// `GL_TEXTURE_RESIDENT`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_RESIDENT: GLenum = 0x8067;
/// `GL_GENERATE_MIPMAP`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_GENERATE_MIPMAP: GLenum = 0x8191;
/// `GL_TEXTURE_MAX_ANISOTROPY_EXT`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_MAX_ANISOTROPY_EXT: GLenum = 0x84FE;
/// `GL_TEXTURE_COMPARE_MODE`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_COMPARE_MODE: GLenum = 0x884C;
/// `GL_TEXTURE_COMPARE_FUNC`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_COMPARE_FUNC: GLenum = 0x884D;
/// `GL_DEPTH_TEXTURE_MODE`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_DEPTH_TEXTURE_MODE: GLenum = 0x884B;
/// `GL_COMPARE_R_TO_TEXTURE`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_COMPARE_R_TO_TEXTURE: GLenum = 0x884E;
/// `GL_TEXTURE_WIDTH`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_WIDTH: GLenum = 0x1000;
/// `GL_TEXTURE_HEIGHT`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_HEIGHT: GLenum = 0x1001;
/// `GL_TEXTURE_INTERNAL_FORMAT`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_INTERNAL_FORMAT: GLenum = 0x1003;
/// `GL_TEXTURE_BORDER`: one of the texture parameters (glTexParameter, GL 1.5 §3.8.4).
pub const GL_TEXTURE_BORDER: GLenum = 0x1005;
/// `GL_TEXTURE_COMPONENTS`: the GL 1.0 name of GL_TEXTURE_INTERNAL_FORMAT (same value).
pub const GL_TEXTURE_COMPONENTS: GLenum = 0x1003;

// Texture level component sizes (glGetTexLevelParameter, GL 1.5 §6.1.3, table 6.16).
/// `GL_TEXTURE_RED_SIZE`: bits of red in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_RED_SIZE: GLenum = 0x805C;
/// `GL_TEXTURE_GREEN_SIZE`: bits of green in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_GREEN_SIZE: GLenum = 0x805D;
/// `GL_TEXTURE_BLUE_SIZE`: bits of blue in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_BLUE_SIZE: GLenum = 0x805E;
/// `GL_TEXTURE_ALPHA_SIZE`: bits of alpha in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_ALPHA_SIZE: GLenum = 0x805F;
/// `GL_TEXTURE_LUMINANCE_SIZE`: bits of luminance in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_LUMINANCE_SIZE: GLenum = 0x8060;
/// `GL_TEXTURE_INTENSITY_SIZE`: bits of intensity in a texture level (glGetTexLevelParameter).
pub const GL_TEXTURE_INTENSITY_SIZE: GLenum = 0x8061;
/// `GL_TEXTURE_DEPTH_SIZE`: bits of depth in a texture level (ARB_depth_texture).
pub const GL_TEXTURE_DEPTH_SIZE: GLenum = 0x884A;
/// `GL_TEXTURE_COMPRESSED`: whether a texture level is compressed (never, in parvo).
pub const GL_TEXTURE_COMPRESSED: GLenum = 0x86A1;

// parvo's own texture enums. The values lie in 0x6000–0x7FFF, the range the
// GL enum registry reserves for experimental extensions, so no registered
// GL enum can collide with them; they equal the engine's
// `parvo::texture::{GL_TEXTURE_AREA_FILTER_PARVO, GL_EWA_PARVO}`.
/// `GL_NONE`: no value; with GL_TEXTURE_AREA_FILTER_PARVO, the GL filters
/// (anisotropic when GL_TEXTURE_MAX_ANISOTROPY_EXT > 1).
pub const GL_NONE: GLenum = 0;
/// `GL_TEXTURE_AREA_FILTER_PARVO` (parvo extension): glTexParameteri pname
/// selecting an area filter used when minifying with a mipmap min filter.
/// Values: GL_NONE (the default) or GL_EWA_PARVO; any other value is
/// GL_INVALID_ENUM. glGetTexParameteriv returns the value set.
pub const GL_TEXTURE_AREA_FILTER_PARVO: GLenum = parvo::texture::GL_TEXTURE_AREA_FILTER_PARVO;
/// `GL_EWA_PARVO` (parvo extension): the value of
/// GL_TEXTURE_AREA_FILTER_PARVO selecting Heckbert's elliptical weighted
/// average (a Gaussian over the pixel's elliptical preimage in the texture,
/// on the level its minor axis picks); takes precedence over
/// GL_TEXTURE_MAX_ANISOTROPY_EXT.
pub const GL_EWA_PARVO: GLenum = parvo::texture::GL_EWA_PARVO;
/// `GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO` (parvo extension): glTexParameteri
/// pname, a boolean: with GL_TRUE, the levels that glGenerateMipmap and
/// GL_GENERATE_MIPMAP make average R, G and B in linear light (the colours
/// taken as sRGB-encoded, decoded, averaged, re-encoded), alpha as stored.
/// GL_FALSE (the default) averages the stored values, as GL does.
pub const GL_GENERATE_MIPMAP_LINEAR_LIGHT_PARVO: GLenum = 0x6A02;

// Texture filters (GL 1.5 §3.8.8).
/// `GL_NEAREST`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_NEAREST: GLenum = 0x2600;
/// `GL_LINEAR`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_LINEAR: GLenum = 0x2601;
/// `GL_NEAREST_MIPMAP_NEAREST`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_NEAREST_MIPMAP_NEAREST: GLenum = 0x2700;
/// `GL_LINEAR_MIPMAP_NEAREST`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_LINEAR_MIPMAP_NEAREST: GLenum = 0x2701;
/// `GL_NEAREST_MIPMAP_LINEAR`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_NEAREST_MIPMAP_LINEAR: GLenum = 0x2702;
/// `GL_LINEAR_MIPMAP_LINEAR`: one of the texture filters (GL 1.5 §3.8.8).
pub const GL_LINEAR_MIPMAP_LINEAR: GLenum = 0x2703;

// Wrap modes (GL 1.5 §3.8.7).
/// `GL_REPEAT`: one of the wrap modes (GL 1.5 §3.8.7).
pub const GL_REPEAT: GLenum = 0x2901;
/// `GL_CLAMP`: one of the wrap modes (GL 1.5 §3.8.7).
pub const GL_CLAMP: GLenum = 0x2900;
/// `GL_CLAMP_TO_EDGE`: one of the wrap modes (GL 1.5 §3.8.7).
pub const GL_CLAMP_TO_EDGE: GLenum = 0x812F;
/// `GL_CLAMP_TO_BORDER`: one of the wrap modes (GL 1.5 §3.8.7).
pub const GL_CLAMP_TO_BORDER: GLenum = 0x812D;
/// `GL_MIRRORED_REPEAT`: one of the wrap modes (GL 1.5 §3.8.7).
pub const GL_MIRRORED_REPEAT: GLenum = 0x8370;

// Texture environment (glTexEnv, GL 1.5 §3.13).
/// `GL_TEXTURE_ENV`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_TEXTURE_ENV: GLenum = 0x2300;
/// `GL_TEXTURE_ENV_MODE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_TEXTURE_ENV_MODE: GLenum = 0x2200;
/// `GL_TEXTURE_ENV_COLOR`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_TEXTURE_ENV_COLOR: GLenum = 0x2201;
/// `GL_TEXTURE_FILTER_CONTROL`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_TEXTURE_FILTER_CONTROL: GLenum = 0x8500;
/// `GL_MODULATE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_MODULATE: GLenum = 0x2100;
/// `GL_DECAL`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_DECAL: GLenum = 0x2101;
/// `GL_REPLACE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_REPLACE: GLenum = 0x1E01;
/// `GL_ADD`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_ADD: GLenum = 0x0104;
/// `GL_COMBINE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_COMBINE: GLenum = 0x8570;
/// `GL_COMBINE_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_COMBINE_RGB: GLenum = 0x8571;
/// `GL_COMBINE_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_COMBINE_ALPHA: GLenum = 0x8572;
/// `GL_RGB_SCALE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_RGB_SCALE: GLenum = 0x8573;
/// `GL_ALPHA_SCALE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_ALPHA_SCALE: GLenum = 0x0D1C;
/// `GL_ADD_SIGNED`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_ADD_SIGNED: GLenum = 0x8574;
/// `GL_INTERPOLATE`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_INTERPOLATE: GLenum = 0x8575;
/// `GL_SUBTRACT`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SUBTRACT: GLenum = 0x84E7;
/// `GL_DOT3_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_DOT3_RGB: GLenum = 0x86AE;
/// `GL_DOT3_RGBA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_DOT3_RGBA: GLenum = 0x86AF;
/// `GL_CONSTANT`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_CONSTANT: GLenum = 0x8576;
/// `GL_PRIMARY_COLOR`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_PRIMARY_COLOR: GLenum = 0x8577;
/// `GL_PREVIOUS`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_PREVIOUS: GLenum = 0x8578;
/// `GL_SOURCE0_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE0_RGB: GLenum = 0x8580;
/// `GL_SOURCE1_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE1_RGB: GLenum = 0x8581;
/// `GL_SOURCE2_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE2_RGB: GLenum = 0x8582;
/// `GL_SOURCE0_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE0_ALPHA: GLenum = 0x8588;
/// `GL_SOURCE1_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE1_ALPHA: GLenum = 0x8589;
/// `GL_SOURCE2_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_SOURCE2_ALPHA: GLenum = 0x858A;
/// `GL_OPERAND0_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND0_RGB: GLenum = 0x8590;
/// `GL_OPERAND1_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND1_RGB: GLenum = 0x8591;
/// `GL_OPERAND2_RGB`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND2_RGB: GLenum = 0x8592;
/// `GL_OPERAND0_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND0_ALPHA: GLenum = 0x8598;
/// `GL_OPERAND1_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND1_ALPHA: GLenum = 0x8599;
/// `GL_OPERAND2_ALPHA`: one of the texture environment (glTexEnv, GL 1.5 §3.13).
pub const GL_OPERAND2_ALPHA: GLenum = 0x859A;

// Texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
/// `GL_S`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_S: GLenum = 0x2000;
/// `GL_T`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_T: GLenum = 0x2001;
/// `GL_R`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_R: GLenum = 0x2002;
/// `GL_Q`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_Q: GLenum = 0x2003;
/// `GL_TEXTURE_GEN_MODE`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_TEXTURE_GEN_MODE: GLenum = 0x2500;
/// `GL_OBJECT_PLANE`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_OBJECT_PLANE: GLenum = 0x2501;
/// `GL_EYE_PLANE`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_EYE_PLANE: GLenum = 0x2502;
/// `GL_OBJECT_LINEAR`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_OBJECT_LINEAR: GLenum = 0x2401;
/// `GL_EYE_LINEAR`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_EYE_LINEAR: GLenum = 0x2400;
/// `GL_SPHERE_MAP`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_SPHERE_MAP: GLenum = 0x2402;
/// `GL_NORMAL_MAP`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_NORMAL_MAP: GLenum = 0x8511;
/// `GL_REFLECTION_MAP`: one of the texture coordinate generation (glTexGen, GL 1.5 §2.11.4).
pub const GL_REFLECTION_MAP: GLenum = 0x8512;

// Texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
/// `GL_TEXTURE0`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE0: GLenum = 0x84C0;
/// `GL_TEXTURE1`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE1: GLenum = 0x84C1;
/// `GL_TEXTURE2`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE2: GLenum = 0x84C2;
/// `GL_TEXTURE3`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE3: GLenum = 0x84C3;
/// `GL_TEXTURE4`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE4: GLenum = 0x84C4;
/// `GL_TEXTURE5`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE5: GLenum = 0x84C5;
/// `GL_TEXTURE6`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE6: GLenum = 0x84C6;
/// `GL_TEXTURE7`: one of the texture units (glActiveTexture, glClientActiveTexture, GL 1.5 §2.7).
pub const GL_TEXTURE7: GLenum = 0x84C7;

// GLU booleans.
/// `GLU_FALSE`: one of the gLU booleans.
pub const GLU_FALSE: GLboolean = 0;
/// `GLU_TRUE`: one of the gLU booleans.
pub const GLU_TRUE: GLboolean = 1;

// GLU strings (gluGetString).
/// `GLU_VERSION`: one of the gLU strings (gluGetString).
pub const GLU_VERSION: GLenum = 100800;
/// `GLU_EXTENSIONS`: one of the gLU strings (gluGetString).
pub const GLU_EXTENSIONS: GLenum = 100801;

// GLU error codes (gluErrorString).
/// `GLU_INVALID_ENUM`: one of the gLU error codes (gluErrorString).
pub const GLU_INVALID_ENUM: GLenum = 100900;
/// `GLU_INVALID_VALUE`: one of the gLU error codes (gluErrorString).
pub const GLU_INVALID_VALUE: GLenum = 100901;
/// `GLU_OUT_OF_MEMORY`: one of the gLU error codes (gluErrorString).
pub const GLU_OUT_OF_MEMORY: GLenum = 100902;
/// `GLU_INCOMPATIBLE_GL_VERSION`: one of the gLU error codes (gluErrorString).
pub const GLU_INCOMPATIBLE_GL_VERSION: GLenum = 100903;
/// `GLU_INVALID_OPERATION`: one of the gLU error codes (gluErrorString).
pub const GLU_INVALID_OPERATION: GLenum = 100904;

// OSMesa colour buffer formats.
/// `OSMESA_COLOR_INDEX`: one of the OSMesa colour buffer formats.
pub const OSMESA_COLOR_INDEX: GLenum = 0x1900;
/// `OSMESA_RGBA`: one of the OSMesa colour buffer formats.
pub const OSMESA_RGBA: GLenum = 0x1908;
/// `OSMESA_BGRA`: one of the OSMesa colour buffer formats.
pub const OSMESA_BGRA: GLenum = 0x1;
/// `OSMESA_ARGB`: one of the OSMesa colour buffer formats.
pub const OSMESA_ARGB: GLenum = 0x2;
/// `OSMESA_RGB`: one of the OSMesa colour buffer formats.
pub const OSMESA_RGB: GLenum = 0x1907;
/// `OSMESA_BGR`: one of the OSMesa colour buffer formats.
pub const OSMESA_BGR: GLenum = 0x4;
/// `OSMESA_RGB_565`: one of the OSMesa colour buffer formats.
pub const OSMESA_RGB_565: GLenum = 0x5;
/// `GL_UNSIGNED_SHORT_5_6_5`: a GL 1.2 packed pixel type (GL 1.5 table
/// 3.8), also the type of OSMESA_RGB_565 buffers.
pub const GL_UNSIGNED_SHORT_5_6_5: GLenum = 0x8363;
/// `GL_UNSIGNED_BYTE_3_3_2`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_BYTE_3_3_2: GLenum = 0x8032;
/// `GL_UNSIGNED_SHORT_4_4_4_4`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_SHORT_4_4_4_4: GLenum = 0x8033;
/// `GL_UNSIGNED_SHORT_5_5_5_1`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_SHORT_5_5_5_1: GLenum = 0x8034;
/// `GL_UNSIGNED_INT_8_8_8_8`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_INT_8_8_8_8: GLenum = 0x8035;
/// `GL_UNSIGNED_INT_10_10_10_2`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_INT_10_10_10_2: GLenum = 0x8036;
/// `GL_UNSIGNED_BYTE_2_3_3_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_BYTE_2_3_3_REV: GLenum = 0x8362;
/// `GL_UNSIGNED_SHORT_5_6_5_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_SHORT_5_6_5_REV: GLenum = 0x8364;
/// `GL_UNSIGNED_SHORT_4_4_4_4_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_SHORT_4_4_4_4_REV: GLenum = 0x8365;
/// `GL_UNSIGNED_SHORT_1_5_5_5_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_SHORT_1_5_5_5_REV: GLenum = 0x8366;
/// `GL_UNSIGNED_INT_8_8_8_8_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_INT_8_8_8_8_REV: GLenum = 0x8367;
/// `GL_UNSIGNED_INT_2_10_10_10_REV`: a GL 1.2 packed pixel type (GL 1.5 table 3.8).
pub const GL_UNSIGNED_INT_2_10_10_10_REV: GLenum = 0x8368;

// OSMesaPixelStore parameters.
/// `OSMESA_ROW_LENGTH`: one of the OSMesaPixelStore parameters.
pub const OSMESA_ROW_LENGTH: GLenum = 0x10;
/// `OSMESA_Y_UP`: one of the OSMesaPixelStore parameters.
pub const OSMESA_Y_UP: GLenum = 0x11;

// OSMesaGetIntegerv parameters.
/// `OSMESA_WIDTH`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_WIDTH: GLenum = 0x20;
/// `OSMESA_HEIGHT`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_HEIGHT: GLenum = 0x21;
/// `OSMESA_FORMAT`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_FORMAT: GLenum = 0x22;
/// `OSMESA_TYPE`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_TYPE: GLenum = 0x23;
/// `OSMESA_MAX_WIDTH`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_MAX_WIDTH: GLenum = 0x24;
/// `OSMESA_MAX_HEIGHT`: one of the OSMesaGetIntegerv parameters.
pub const OSMESA_MAX_HEIGHT: GLenum = 0x25;

// OSMesaCreateContextAttribs attributes.
/// `OSMESA_DEPTH_BITS`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_DEPTH_BITS: GLenum = 0x30;
/// `OSMESA_STENCIL_BITS`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_STENCIL_BITS: GLenum = 0x31;
/// `OSMESA_ACCUM_BITS`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_ACCUM_BITS: GLenum = 0x32;
/// `OSMESA_PROFILE`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_PROFILE: GLenum = 0x33;
/// `OSMESA_CORE_PROFILE`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_CORE_PROFILE: GLenum = 0x34;
/// `OSMESA_COMPAT_PROFILE`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_COMPAT_PROFILE: GLenum = 0x35;
/// `OSMESA_CONTEXT_MAJOR_VERSION`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLenum = 0x36;
/// `OSMESA_CONTEXT_MINOR_VERSION`: one of the OSMesaCreateContextAttribs attributes.
pub const OSMESA_CONTEXT_MINOR_VERSION: GLenum = 0x37;

/// `GL_POINT`: one of the polygon modes (glPolygonMode, GL 1.5 §3.5.4).
pub const GL_POINT: GLenum = 0x1B00;
/// `GL_LINE`: one of the polygon modes (glPolygonMode, GL 1.5 §3.5.4).
pub const GL_LINE: GLenum = 0x1B01;
/// `GL_FILL`: one of the polygon modes (glPolygonMode, GL 1.5 §3.5.4).
pub const GL_FILL: GLenum = 0x1B02;
/// `GL_POINT_SIZE`: point state (glPointSize, GL 1.5 §3.3).
pub const GL_POINT_SIZE: GLenum = 0x0B11;
/// `GL_POINT_SIZE_RANGE`: point state: the smooth point sizes (GL 1.5 §3.3).
pub const GL_POINT_SIZE_RANGE: GLenum = 0x0B12;
/// `GL_SMOOTH_POINT_SIZE_RANGE`: point state: the smooth point sizes (GL 1.5 §3.3).
pub const GL_SMOOTH_POINT_SIZE_RANGE: GLenum = 0x0B12;
/// `GL_POINT_SIZE_GRANULARITY`: point state: the smooth point size step (GL 1.5 §3.3).
pub const GL_POINT_SIZE_GRANULARITY: GLenum = 0x0B13;
/// `GL_SMOOTH_POINT_SIZE_GRANULARITY`: point state: the smooth point size step (GL 1.5 §3.3).
pub const GL_SMOOTH_POINT_SIZE_GRANULARITY: GLenum = 0x0B13;
/// `GL_ALIASED_POINT_SIZE_RANGE`: point state: the aliased point sizes (GL 1.5 §3.3).
pub const GL_ALIASED_POINT_SIZE_RANGE: GLenum = 0x846D;
/// `GL_LINE_WIDTH`: line state (glLineWidth, GL 1.5 §3.4).
pub const GL_LINE_WIDTH: GLenum = 0x0B21;
/// `GL_LINE_WIDTH_RANGE`: line state: the smooth line widths (GL 1.5 §3.4).
pub const GL_LINE_WIDTH_RANGE: GLenum = 0x0B22;
/// `GL_SMOOTH_LINE_WIDTH_RANGE`: line state: the smooth line widths (GL 1.5 §3.4).
pub const GL_SMOOTH_LINE_WIDTH_RANGE: GLenum = 0x0B22;
/// `GL_LINE_WIDTH_GRANULARITY`: line state: the smooth line width step (GL 1.5 §3.4).
pub const GL_LINE_WIDTH_GRANULARITY: GLenum = 0x0B23;
/// `GL_SMOOTH_LINE_WIDTH_GRANULARITY`: line state: the smooth line width step (GL 1.5 §3.4).
pub const GL_SMOOTH_LINE_WIDTH_GRANULARITY: GLenum = 0x0B23;
/// `GL_ALIASED_LINE_WIDTH_RANGE`: line state: the aliased line widths (GL 1.5 §3.4).
pub const GL_ALIASED_LINE_WIDTH_RANGE: GLenum = 0x846E;
/// `GL_LINE_STIPPLE`: one of the capabilities (glEnable: line stipple, GL 1.5 §3.4.2).
pub const GL_LINE_STIPPLE: GLenum = 0x0B24;
/// `GL_LINE_STIPPLE_PATTERN`: line state (glLineStipple, GL 1.5 §3.4.2).
pub const GL_LINE_STIPPLE_PATTERN: GLenum = 0x0B25;
/// `GL_LINE_STIPPLE_REPEAT`: line state (glLineStipple, GL 1.5 §3.4.2).
pub const GL_LINE_STIPPLE_REPEAT: GLenum = 0x0B26;
/// `GL_POLYGON_MODE`: polygon state (glPolygonMode, GL 1.5 §3.5.4).
pub const GL_POLYGON_MODE: GLenum = 0x0B40;
/// `GL_POLYGON_STIPPLE`: one of the capabilities (glEnable: polygon stipple, GL 1.5 §3.5.5).
pub const GL_POLYGON_STIPPLE: GLenum = 0x0B42;
/// `GL_EDGE_FLAG`: the current edge flag (glEdgeFlag, GL 1.5 §2.6.2).
pub const GL_EDGE_FLAG: GLenum = 0x0B43;
/// `GL_EDGE_FLAG_ARRAY_STRIDE`: edge flag array state (glEdgeFlagPointer, GL 1.5 §2.8).
pub const GL_EDGE_FLAG_ARRAY_STRIDE: GLenum = 0x808C;
/// `GL_POINT_SIZE_MIN`: one of the point parameters (glPointParameter, GL 1.5 §3.3).
pub const GL_POINT_SIZE_MIN: GLenum = 0x8126;
/// `GL_POINT_SIZE_MAX`: one of the point parameters (glPointParameter, GL 1.5 §3.3).
pub const GL_POINT_SIZE_MAX: GLenum = 0x8127;
/// `GL_POINT_FADE_THRESHOLD_SIZE`: one of the point parameters (glPointParameter, GL 1.5 §3.3).
pub const GL_POINT_FADE_THRESHOLD_SIZE: GLenum = 0x8128;
/// `GL_POINT_DISTANCE_ATTENUATION`: one of the point parameters (glPointParameter, GL 1.5 §3.3).
pub const GL_POINT_DISTANCE_ATTENUATION: GLenum = 0x8129;
/// `GL_DISTANCE_ATTENUATION_EXT`: EXT_point_parameters' name for
/// GL_POINT_DISTANCE_ATTENUATION.
pub const GL_DISTANCE_ATTENUATION_EXT: GLenum = 0x8129;
// ARB_texture_cube_map (GL 1.3 core; EXT_texture_cube_map has the same
// values) and ARB_seamless_cube_map (GL 3.2 core).

/// `GL_TEXTURE_BINDING_CUBE_MAP`: the cube map bound to the active unit (glGet*).
pub const GL_TEXTURE_BINDING_CUBE_MAP: GLenum = 0x8514;
/// `GL_TEXTURE_CUBE_MAP_POSITIVE_X`: an image target (glTexImage2D, glTexSubImage2D, glGetTexLevelParameter).
pub const GL_TEXTURE_CUBE_MAP_POSITIVE_X: GLenum = 0x8515;
/// `GL_TEXTURE_CUBE_MAP_NEGATIVE_X`: an image target.
pub const GL_TEXTURE_CUBE_MAP_NEGATIVE_X: GLenum = 0x8516;
/// `GL_TEXTURE_CUBE_MAP_POSITIVE_Y`: an image target.
pub const GL_TEXTURE_CUBE_MAP_POSITIVE_Y: GLenum = 0x8517;
/// `GL_TEXTURE_CUBE_MAP_NEGATIVE_Y`: an image target.
pub const GL_TEXTURE_CUBE_MAP_NEGATIVE_Y: GLenum = 0x8518;
/// `GL_TEXTURE_CUBE_MAP_POSITIVE_Z`: an image target.
pub const GL_TEXTURE_CUBE_MAP_POSITIVE_Z: GLenum = 0x8519;
/// `GL_TEXTURE_CUBE_MAP_NEGATIVE_Z`: an image target.
pub const GL_TEXTURE_CUBE_MAP_NEGATIVE_Z: GLenum = 0x851A;
/// `GL_PROXY_TEXTURE_CUBE_MAP`: the proxy target of a cube map's glTexImage2D and
/// glGetTexLevelParameter (ARB_texture_cube_map).
pub const GL_PROXY_TEXTURE_CUBE_MAP: GLenum = 0x851B;
/// `GL_MAX_CUBE_MAP_TEXTURE_SIZE`: the largest face side (glGet*).
pub const GL_MAX_CUBE_MAP_TEXTURE_SIZE: GLenum = 0x851C;
/// `GL_TEXTURE_CUBE_MAP_SEAMLESS`: a capability (glEnable, glDisable, glIsEnabled; ARB_seamless_cube_map).
pub const GL_TEXTURE_CUBE_MAP_SEAMLESS: GLenum = 0x884F;

// Pixel rectangles, bitmaps, the pixel transfer and the raster position
// (GL 1.5 §2.13, §3.6-3.7, §4.3).
/// `GL_MAP_COLOR`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_MAP_COLOR: GLenum = 0x0D10;
/// `GL_MAP_STENCIL`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_MAP_STENCIL: GLenum = 0x0D11;
/// `GL_INDEX_SHIFT`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_INDEX_SHIFT: GLenum = 0x0D12;
/// `GL_INDEX_OFFSET`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_INDEX_OFFSET: GLenum = 0x0D13;
/// `GL_RED_SCALE`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_RED_SCALE: GLenum = 0x0D14;
/// `GL_RED_BIAS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_RED_BIAS: GLenum = 0x0D15;
/// `GL_ZOOM_X`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_ZOOM_X: GLenum = 0x0D16;
/// `GL_ZOOM_Y`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_ZOOM_Y: GLenum = 0x0D17;
/// `GL_GREEN_SCALE`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_GREEN_SCALE: GLenum = 0x0D18;
/// `GL_GREEN_BIAS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_GREEN_BIAS: GLenum = 0x0D19;
/// `GL_BLUE_SCALE`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_BLUE_SCALE: GLenum = 0x0D1A;
/// `GL_BLUE_BIAS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_BLUE_BIAS: GLenum = 0x0D1B;
/// `GL_ALPHA_BIAS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_ALPHA_BIAS: GLenum = 0x0D1D;
/// `GL_DEPTH_SCALE`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_DEPTH_SCALE: GLenum = 0x0D1E;
/// `GL_DEPTH_BIAS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_DEPTH_BIAS: GLenum = 0x0D1F;
/// `GL_PIXEL_MAP_I_TO_I`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_I_TO_I: GLenum = 0x0C70;
/// `GL_PIXEL_MAP_S_TO_S`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_S_TO_S: GLenum = 0x0C71;
/// `GL_PIXEL_MAP_I_TO_R`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_I_TO_R: GLenum = 0x0C72;
/// `GL_PIXEL_MAP_I_TO_G`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_I_TO_G: GLenum = 0x0C73;
/// `GL_PIXEL_MAP_I_TO_B`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_I_TO_B: GLenum = 0x0C74;
/// `GL_PIXEL_MAP_I_TO_A`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_I_TO_A: GLenum = 0x0C75;
/// `GL_PIXEL_MAP_R_TO_R`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_R_TO_R: GLenum = 0x0C76;
/// `GL_PIXEL_MAP_G_TO_G`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_G_TO_G: GLenum = 0x0C77;
/// `GL_PIXEL_MAP_B_TO_B`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_B_TO_B: GLenum = 0x0C78;
/// `GL_PIXEL_MAP_A_TO_A`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_PIXEL_MAP_A_TO_A: GLenum = 0x0C79;
/// `GL_COLOR`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_COLOR: GLenum = 0x1800;
/// `GL_DEPTH`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_DEPTH: GLenum = 0x1801;
/// `GL_STENCIL`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_STENCIL: GLenum = 0x1802;
/// `GL_BITMAP`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_BITMAP: GLenum = 0x1A00;
/// `GL_CURRENT_RASTER_COLOR`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_COLOR: GLenum = 0x0B04;
/// `GL_CURRENT_RASTER_INDEX`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_INDEX: GLenum = 0x0B05;
/// `GL_CURRENT_RASTER_TEXTURE_COORDS`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_TEXTURE_COORDS: GLenum = 0x0B06;
/// `GL_CURRENT_RASTER_POSITION`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_POSITION: GLenum = 0x0B07;
/// `GL_CURRENT_RASTER_POSITION_VALID`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_POSITION_VALID: GLenum = 0x0B08;
/// `GL_CURRENT_RASTER_DISTANCE`: pixel-rectangle state (GL 1.5 §2.13, §3.6–3.7, §4.3).
pub const GL_CURRENT_RASTER_DISTANCE: GLenum = 0x0B09;

// Blending beyond glBlendFunc and the logical operation (GL 1.5 §4.1.7,
// §4.1.10).
/// `GL_CONSTANT_COLOR`: a blend factor (glBlendColor, GL 1.4).
pub const GL_CONSTANT_COLOR: GLenum = 0x8001;
/// `GL_ONE_MINUS_CONSTANT_COLOR`: a blend factor (GL 1.4).
pub const GL_ONE_MINUS_CONSTANT_COLOR: GLenum = 0x8002;
/// `GL_CONSTANT_ALPHA`: a blend factor (GL 1.4).
pub const GL_CONSTANT_ALPHA: GLenum = 0x8003;
/// `GL_ONE_MINUS_CONSTANT_ALPHA`: a blend factor (GL 1.4).
pub const GL_ONE_MINUS_CONSTANT_ALPHA: GLenum = 0x8004;
/// `GL_BLEND_COLOR`: glBlendColor's colour (glGet).
pub const GL_BLEND_COLOR: GLenum = 0x8005;
/// `GL_FUNC_ADD`: a blend equation (glBlendEquation).
pub const GL_FUNC_ADD: GLenum = 0x8006;
/// `GL_MIN`: a blend equation.
pub const GL_MIN: GLenum = 0x8007;
/// `GL_MAX`: a blend equation.
pub const GL_MAX: GLenum = 0x8008;
/// `GL_BLEND_EQUATION`: the blend equation (glGet).
pub const GL_BLEND_EQUATION: GLenum = 0x8009;
/// `GL_FUNC_SUBTRACT`: a blend equation.
pub const GL_FUNC_SUBTRACT: GLenum = 0x800A;
/// `GL_FUNC_REVERSE_SUBTRACT`: a blend equation.
pub const GL_FUNC_REVERSE_SUBTRACT: GLenum = 0x800B;
/// `GL_BLEND_DST_RGB`: glBlendFuncSeparate's destination RGB factor (glGet).
pub const GL_BLEND_DST_RGB: GLenum = 0x80C8;
/// `GL_BLEND_SRC_RGB`: glBlendFuncSeparate's source RGB factor (glGet).
pub const GL_BLEND_SRC_RGB: GLenum = 0x80C9;
/// `GL_BLEND_DST_ALPHA`: glBlendFuncSeparate's destination alpha factor (glGet).
pub const GL_BLEND_DST_ALPHA: GLenum = 0x80CA;
/// `GL_BLEND_SRC_ALPHA`: glBlendFuncSeparate's source alpha factor (glGet).
pub const GL_BLEND_SRC_ALPHA: GLenum = 0x80CB;
/// `GL_LOGIC_OP_MODE`: glLogicOp's operation (glGet).
pub const GL_LOGIC_OP_MODE: GLenum = 0x0BF0;
/// `GL_CLEAR`: a logical operation (glLogicOp, GL 1.5 table 4.5).
pub const GL_CLEAR: GLenum = 0x1500;
/// `GL_AND`: a logical operation.
pub const GL_AND: GLenum = 0x1501;
/// `GL_AND_REVERSE`: a logical operation.
pub const GL_AND_REVERSE: GLenum = 0x1502;
/// `GL_COPY`: a logical operation (the initial one).
pub const GL_COPY: GLenum = 0x1503;
/// `GL_AND_INVERTED`: a logical operation.
pub const GL_AND_INVERTED: GLenum = 0x1504;
/// `GL_NOOP`: a logical operation.
pub const GL_NOOP: GLenum = 0x1505;
/// `GL_XOR`: a logical operation.
pub const GL_XOR: GLenum = 0x1506;
/// `GL_OR`: a logical operation.
pub const GL_OR: GLenum = 0x1507;
/// `GL_NOR`: a logical operation.
pub const GL_NOR: GLenum = 0x1508;
/// `GL_EQUIV`: a logical operation.
pub const GL_EQUIV: GLenum = 0x1509;
/// `GL_INVERT`: a logical operation.
pub const GL_INVERT: GLenum = 0x150A;
/// `GL_OR_REVERSE`: a logical operation.
pub const GL_OR_REVERSE: GLenum = 0x150B;
/// `GL_COPY_INVERTED`: a logical operation.
pub const GL_COPY_INVERTED: GLenum = 0x150C;
/// `GL_OR_INVERTED`: a logical operation.
pub const GL_OR_INVERTED: GLenum = 0x150D;
/// `GL_NAND`: a logical operation.
pub const GL_NAND: GLenum = 0x150E;
/// `GL_SET`: a logical operation.
pub const GL_SET: GLenum = 0x150F;

// Fog (GL 1.5 §3.10, table 6.9).
/// `GL_FOG_INDEX`: a fog parameter (glFog).
pub const GL_FOG_INDEX: GLenum = 0x0B61;
/// `GL_FOG_DENSITY`: a fog parameter.
pub const GL_FOG_DENSITY: GLenum = 0x0B62;
/// `GL_FOG_START`: a fog parameter.
pub const GL_FOG_START: GLenum = 0x0B63;
/// `GL_FOG_END`: a fog parameter.
pub const GL_FOG_END: GLenum = 0x0B64;
/// `GL_FOG_MODE`: a fog parameter.
pub const GL_FOG_MODE: GLenum = 0x0B65;
/// `GL_FOG_COLOR`: a fog parameter.
pub const GL_FOG_COLOR: GLenum = 0x0B66;
/// `GL_EXP`: a fog mode.
pub const GL_EXP: GLenum = 0x0800;
/// `GL_EXP2`: a fog mode.
pub const GL_EXP2: GLenum = 0x0801;
/// `GL_FOG_COORDINATE_SOURCE`: a fog parameter (GL 1.4).
pub const GL_FOG_COORDINATE_SOURCE: GLenum = 0x8450;
/// `GL_FOG_COORDINATE`: a fog coordinate source (glFogCoord).
pub const GL_FOG_COORDINATE: GLenum = 0x8451;
/// `GL_FRAGMENT_DEPTH`: a fog coordinate source (the initial one).
pub const GL_FRAGMENT_DEPTH: GLenum = 0x8452;
/// `GL_CURRENT_FOG_COORDINATE`: the current fog coordinate (glGet).
pub const GL_CURRENT_FOG_COORDINATE: GLenum = 0x8453;
/// `GL_FOG_COORDINATE_ARRAY_TYPE`: fog coordinate array state (glGet).
pub const GL_FOG_COORDINATE_ARRAY_TYPE: GLenum = 0x8454;
/// `GL_FOG_COORDINATE_ARRAY_STRIDE`: fog coordinate array state (glGet).
pub const GL_FOG_COORDINATE_ARRAY_STRIDE: GLenum = 0x8455;
/// `GL_FOG_COORDINATE_ARRAY`: a client array (glFogCoordPointer).
pub const GL_FOG_COORDINATE_ARRAY: GLenum = 0x8457;

// The colour sum without lighting (GL 1.5 §2.7, §3.9).
/// `GL_COLOR_SUM`: a capability (the secondary colour added after texturing).
pub const GL_COLOR_SUM: GLenum = 0x8458;
/// `GL_CURRENT_SECONDARY_COLOR`: the current secondary colour (glGet).
pub const GL_CURRENT_SECONDARY_COLOR: GLenum = 0x8459;
/// `GL_SECONDARY_COLOR_ARRAY_SIZE`: secondary colour array state (glGet).
pub const GL_SECONDARY_COLOR_ARRAY_SIZE: GLenum = 0x845A;
/// `GL_SECONDARY_COLOR_ARRAY_TYPE`: secondary colour array state (glGet).
pub const GL_SECONDARY_COLOR_ARRAY_TYPE: GLenum = 0x845B;
/// `GL_SECONDARY_COLOR_ARRAY_STRIDE`: secondary colour array state (glGet).
pub const GL_SECONDARY_COLOR_ARRAY_STRIDE: GLenum = 0x845C;
/// `GL_SECONDARY_COLOR_ARRAY`: a client array (glSecondaryColorPointer).
pub const GL_SECONDARY_COLOR_ARRAY: GLenum = 0x845E;

// The colour buffers a context draws into and reads from (GL 1.5 §4.2.1,
// §4.3.2).
/// `GL_DRAW_BUFFER`: the colour buffer drawn into (glDrawBuffer; glGet).
pub const GL_DRAW_BUFFER: GLenum = 0x0C01;
/// `GL_READ_BUFFER`: the colour buffer read from (glReadBuffer; glGet).
pub const GL_READ_BUFFER: GLenum = 0x0C02;
/// `GL_FRONT_LEFT`: a colour buffer.
pub const GL_FRONT_LEFT: GLenum = 0x0400;
/// `GL_FRONT_RIGHT`: a colour buffer (stereo contexts only).
pub const GL_FRONT_RIGHT: GLenum = 0x0401;
/// `GL_BACK_LEFT`: a colour buffer (double-buffered contexts only).
pub const GL_BACK_LEFT: GLenum = 0x0402;
/// `GL_BACK_RIGHT`: a colour buffer (double-buffered stereo contexts only).
pub const GL_BACK_RIGHT: GLenum = 0x0403;
/// `GL_LEFT`: the left colour buffers.
pub const GL_LEFT: GLenum = 0x0406;
/// `GL_RIGHT`: the right colour buffers.
pub const GL_RIGHT: GLenum = 0x0407;
/// `GL_AUX0`: the first auxiliary colour buffer (GL_AUX0 + i).
pub const GL_AUX0: GLenum = 0x0409;
/// `GL_AUX3`: the last auxiliary colour buffer name GL defines.
pub const GL_AUX3: GLenum = 0x040C;
/// `GL_AUX_BUFFERS`: how many auxiliary colour buffers there are (glGet).
pub const GL_AUX_BUFFERS: GLenum = 0x0C00;
/// `GL_STEREO`: whether the context has left and right buffers (glGet).
pub const GL_STEREO: GLenum = 0x0C33;

// Colour-index state, kept (and without effect) in an RGBA context (GL 1.5
// §2.7, §4.2.2, §4.2.3).
/// `GL_CURRENT_INDEX`: the current colour index (glIndex; glGet).
pub const GL_CURRENT_INDEX: GLenum = 0x0B01;
/// `GL_INDEX_CLEAR_VALUE`: glClearIndex's value (glGet).
pub const GL_INDEX_CLEAR_VALUE: GLenum = 0x0C20;
/// `GL_INDEX_WRITEMASK`: glIndexMask's mask (glGet).
pub const GL_INDEX_WRITEMASK: GLenum = 0x0C21;
/// `GL_INDEX_MODE`: whether the context is in colour-index mode (glGet).
pub const GL_INDEX_MODE: GLenum = 0x0C30;
/// `GL_INDEX_BITS`: the colour-index buffer's bits (glGet).
pub const GL_INDEX_BITS: GLenum = 0x0D51;
/// `GL_INDEX_ARRAY_TYPE`: colour-index array state (glGet).
pub const GL_INDEX_ARRAY_TYPE: GLenum = 0x8085;
/// `GL_INDEX_ARRAY_STRIDE`: colour-index array state (glGet).
pub const GL_INDEX_ARRAY_STRIDE: GLenum = 0x8086;
/// `GL_INDEX_ARRAY_POINTER`: colour-index array state (glGetPointerv).
pub const GL_INDEX_ARRAY_POINTER: GLenum = 0x8091;

// Multisampling (GL 1.5 §3.2.1, §4.1.3): parvo's buffers have one sample,
// so the state is kept and has no effect, as the spec says for
// GL_SAMPLE_BUFFERS = 0.
/// `GL_MULTISAMPLE`: a capability (on by default).
pub const GL_MULTISAMPLE: GLenum = 0x809D;
/// `GL_SAMPLE_ALPHA_TO_COVERAGE`: a capability.
pub const GL_SAMPLE_ALPHA_TO_COVERAGE: GLenum = 0x809E;
/// `GL_SAMPLE_ALPHA_TO_ONE`: a capability.
pub const GL_SAMPLE_ALPHA_TO_ONE: GLenum = 0x809F;
/// `GL_SAMPLE_COVERAGE`: a capability.
pub const GL_SAMPLE_COVERAGE: GLenum = 0x80A0;
/// `GL_SAMPLE_BUFFERS`: the number of multisample buffers (glGet: 0).
pub const GL_SAMPLE_BUFFERS: GLenum = 0x80A8;
/// `GL_SAMPLES`: samples per pixel of the multisample buffer (glGet: 0).
pub const GL_SAMPLES: GLenum = 0x80A9;
/// `GL_SAMPLE_COVERAGE_VALUE`: glSampleCoverage's value (glGet).
pub const GL_SAMPLE_COVERAGE_VALUE: GLenum = 0x80AA;
/// `GL_SAMPLE_COVERAGE_INVERT`: glSampleCoverage's invert flag (glGet).
pub const GL_SAMPLE_COVERAGE_INVERT: GLenum = 0x80AB;
/// `GL_MULTISAMPLE_BIT`: the multisample attribute group (glPushAttrib).
pub const GL_MULTISAMPLE_BIT: GLbitfield = 0x20000000;

// Compressed textures (GL 1.5 §3.8.3): the commands exist, and no specific
// compressed format is supported (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0).
/// `GL_COMPRESSED_ALPHA`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_ALPHA: GLenum = 0x84E9;
/// `GL_COMPRESSED_LUMINANCE`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_LUMINANCE: GLenum = 0x84EA;
/// `GL_COMPRESSED_LUMINANCE_ALPHA`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_LUMINANCE_ALPHA: GLenum = 0x84EB;
/// `GL_COMPRESSED_INTENSITY`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_INTENSITY: GLenum = 0x84EC;
/// `GL_COMPRESSED_RGB`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_RGB: GLenum = 0x84ED;
/// `GL_COMPRESSED_RGBA`: a generic compressed internal format (stored uncompressed).
pub const GL_COMPRESSED_RGBA: GLenum = 0x84EE;
/// `GL_TEXTURE_COMPRESSION_HINT`: a hint target.
pub const GL_TEXTURE_COMPRESSION_HINT: GLenum = 0x84EF;
/// `GL_TEXTURE_COMPRESSED_IMAGE_SIZE`: a texture level's compressed size (glGetTexLevelParameter).
pub const GL_TEXTURE_COMPRESSED_IMAGE_SIZE: GLenum = 0x86A0;
/// `GL_NUM_COMPRESSED_TEXTURE_FORMATS`: how many specific compressed formats there are (glGet: 0).
pub const GL_NUM_COMPRESSED_TEXTURE_FORMATS: GLenum = 0x86A2;
/// `GL_COMPRESSED_TEXTURE_FORMATS`: the specific compressed formats (glGet: none).
pub const GL_COMPRESSED_TEXTURE_FORMATS: GLenum = 0x86A3;

// The transposed matrices (GL 1.5 §2.11.2, ARB_transpose_matrix).
/// `GL_TRANSPOSE_MODELVIEW_MATRIX`: the MODELVIEW matrix, row-major (glGet).
pub const GL_TRANSPOSE_MODELVIEW_MATRIX: GLenum = 0x84E3;
/// `GL_TRANSPOSE_PROJECTION_MATRIX`: the PROJECTION matrix, row-major (glGet).
pub const GL_TRANSPOSE_PROJECTION_MATRIX: GLenum = 0x84E4;
/// `GL_TRANSPOSE_TEXTURE_MATRIX`: the active unit's TEXTURE matrix, row-major (glGet).
pub const GL_TRANSPOSE_TEXTURE_MATRIX: GLenum = 0x84E5;

// Occlusion queries (GL 1.5 §4.1.6, §6.1.12).
/// `GL_SAMPLES_PASSED`: the occlusion query target.
pub const GL_SAMPLES_PASSED: GLenum = 0x8914;
/// `GL_QUERY_COUNTER_BITS`: the bits of a query target's counter (glGetQueryiv).
pub const GL_QUERY_COUNTER_BITS: GLenum = 0x8864;
/// `GL_CURRENT_QUERY`: the active query's name (glGetQueryiv).
pub const GL_CURRENT_QUERY: GLenum = 0x8865;
/// `GL_QUERY_RESULT`: a query object's result (glGetQueryObject).
pub const GL_QUERY_RESULT: GLenum = 0x8866;
/// `GL_QUERY_RESULT_AVAILABLE`: whether a query object's result is ready (glGetQueryObject).
pub const GL_QUERY_RESULT_AVAILABLE: GLenum = 0x8867;
// The stencil buffer (GL 1.5 §4.1.4, §4.2.2, §4.2.3; EXT_stencil_wrap).
/// `GL_KEEP`: a stencil operation (the value kept).
pub const GL_KEEP: GLenum = 0x1E00;
/// `GL_INCR`: a stencil operation (plus one, clamped).
pub const GL_INCR: GLenum = 0x1E02;
/// `GL_DECR`: a stencil operation (minus one, clamped).
pub const GL_DECR: GLenum = 0x1E03;
/// `GL_INCR_WRAP`: a stencil operation (plus one, wrapping; GL 1.4).
pub const GL_INCR_WRAP: GLenum = 0x8507;
/// `GL_DECR_WRAP`: a stencil operation (minus one, wrapping; GL 1.4).
pub const GL_DECR_WRAP: GLenum = 0x8508;
/// `GL_INCR_WRAP_EXT`: EXT_stencil_wrap's name for GL_INCR_WRAP.
pub const GL_INCR_WRAP_EXT: GLenum = 0x8507;
/// `GL_DECR_WRAP_EXT`: EXT_stencil_wrap's name for GL_DECR_WRAP.
pub const GL_DECR_WRAP_EXT: GLenum = 0x8508;
/// `GL_STENCIL_CLEAR_VALUE`: glClearStencil's value (glGet).
pub const GL_STENCIL_CLEAR_VALUE: GLenum = 0x0B91;
/// `GL_STENCIL_FUNC`: glStencilFunc's comparison (glGet).
pub const GL_STENCIL_FUNC: GLenum = 0x0B92;
/// `GL_STENCIL_VALUE_MASK`: glStencilFunc's mask (glGet).
pub const GL_STENCIL_VALUE_MASK: GLenum = 0x0B93;
/// `GL_STENCIL_FAIL`: glStencilOp's stencil-fail operation (glGet).
pub const GL_STENCIL_FAIL: GLenum = 0x0B94;
/// `GL_STENCIL_PASS_DEPTH_FAIL`: glStencilOp's depth-fail operation (glGet).
pub const GL_STENCIL_PASS_DEPTH_FAIL: GLenum = 0x0B95;
/// `GL_STENCIL_PASS_DEPTH_PASS`: glStencilOp's pass operation (glGet).
pub const GL_STENCIL_PASS_DEPTH_PASS: GLenum = 0x0B96;
/// `GL_STENCIL_REF`: glStencilFunc's reference (glGet).
pub const GL_STENCIL_REF: GLenum = 0x0B97;
/// `GL_STENCIL_WRITEMASK`: glStencilMask (glGet).
pub const GL_STENCIL_WRITEMASK: GLenum = 0x0B98;

// User clip planes (GL 1.5 §2.11).
/// `GL_CLIP_PLANE0`: the first user clip plane (GL_CLIP_PLANE0 + i, i < 6).
pub const GL_CLIP_PLANE0: GLenum = 0x3000;
/// `GL_CLIP_PLANE1`: a user clip plane.
pub const GL_CLIP_PLANE1: GLenum = 0x3001;
/// `GL_CLIP_PLANE2`: a user clip plane.
pub const GL_CLIP_PLANE2: GLenum = 0x3002;
/// `GL_CLIP_PLANE3`: a user clip plane.
pub const GL_CLIP_PLANE3: GLenum = 0x3003;
/// `GL_CLIP_PLANE4`: a user clip plane.
pub const GL_CLIP_PLANE4: GLenum = 0x3004;
/// `GL_CLIP_PLANE5`: a user clip plane.
pub const GL_CLIP_PLANE5: GLenum = 0x3005;
/// `GL_MAX_CLIP_PLANES`: how many user clip planes there are (glGet).
pub const GL_MAX_CLIP_PLANES: GLenum = 0x0D32;

// The accumulation buffer (GL 1.5 §4.2.4).
/// `GL_ACCUM`: glAccum's A ← A + value · C.
pub const GL_ACCUM: GLenum = 0x0100;
/// `GL_LOAD`: glAccum's A ← value · C.
pub const GL_LOAD: GLenum = 0x0101;
/// `GL_RETURN`: glAccum's C ← value · A.
pub const GL_RETURN: GLenum = 0x0102;
/// `GL_MULT`: glAccum's A ← value · A.
pub const GL_MULT: GLenum = 0x0103;
/// `GL_ACCUM_CLEAR_VALUE`: glClearAccum's value (glGet).
pub const GL_ACCUM_CLEAR_VALUE: GLenum = 0x0B80;
/// `GL_ACCUM_RED_BITS`: the accumulation buffer's red bits (glGet).
pub const GL_ACCUM_RED_BITS: GLenum = 0x0D58;
/// `GL_ACCUM_GREEN_BITS`: the accumulation buffer's green bits (glGet).
pub const GL_ACCUM_GREEN_BITS: GLenum = 0x0D59;
/// `GL_ACCUM_BLUE_BITS`: the accumulation buffer's blue bits (glGet).
pub const GL_ACCUM_BLUE_BITS: GLenum = 0x0D5A;
/// `GL_ACCUM_ALPHA_BITS`: the accumulation buffer's alpha bits (glGet).
pub const GL_ACCUM_ALPHA_BITS: GLenum = 0x0D5B;

// glBlendEquationSeparate (GL 2.0, EXT_blend_equation_separate).
/// `GL_BLEND_EQUATION_RGB`: the RGB blend equation (glGet; GL_BLEND_EQUATION's value).
pub const GL_BLEND_EQUATION_RGB: GLenum = 0x8009;
/// `GL_BLEND_EQUATION_ALPHA`: the alpha blend equation (glGet).
pub const GL_BLEND_EQUATION_ALPHA: GLenum = 0x883D;
/// `GL_BLEND_EQUATION_RGB_EXT`: EXT_blend_equation_separate's name.
pub const GL_BLEND_EQUATION_RGB_EXT: GLenum = 0x8009;
/// `GL_BLEND_EQUATION_ALPHA_EXT`: EXT_blend_equation_separate's name.
pub const GL_BLEND_EQUATION_ALPHA_EXT: GLenum = 0x883D;
// Display lists (GL 1.5 §5.4).
/// `GL_COMPILE`: glNewList's mode that only records.
pub const GL_COMPILE: GLenum = 0x1300;
/// `GL_COMPILE_AND_EXECUTE`: glNewList's mode that records and executes.
pub const GL_COMPILE_AND_EXECUTE: GLenum = 0x1301;
/// `GL_LIST_BASE`: glGet of glListBase's value.
pub const GL_LIST_BASE: GLenum = 0x0B32;
/// `GL_LIST_INDEX`: glGet of the list being compiled.
pub const GL_LIST_INDEX: GLenum = 0x0B33;
/// `GL_LIST_MODE`: glGet of the mode of the list being compiled.
pub const GL_LIST_MODE: GLenum = 0x0B30;
/// `GL_MAX_LIST_NESTING`: glGet of the deepest glCallList nesting.
pub const GL_MAX_LIST_NESTING: GLenum = 0x0B31;
/// `GL_2_BYTES`: a glCallLists type.
pub const GL_2_BYTES: GLenum = 0x1407;
/// `GL_3_BYTES`: a glCallLists type.
pub const GL_3_BYTES: GLenum = 0x1408;
/// `GL_4_BYTES`: a glCallLists type.
pub const GL_4_BYTES: GLenum = 0x1409;

// glInterleavedArrays formats (GL 1.5 §2.8, table 2.5).
/// `GL_V2F`: an interleaved-array format.
pub const GL_V2F: GLenum = 0x2A20;
/// `GL_V3F`: an interleaved-array format.
pub const GL_V3F: GLenum = 0x2A21;
/// `GL_C4UB_V2F`: an interleaved-array format.
pub const GL_C4UB_V2F: GLenum = 0x2A22;
/// `GL_C4UB_V3F`: an interleaved-array format.
pub const GL_C4UB_V3F: GLenum = 0x2A23;
/// `GL_C3F_V3F`: an interleaved-array format.
pub const GL_C3F_V3F: GLenum = 0x2A24;
/// `GL_N3F_V3F`: an interleaved-array format.
pub const GL_N3F_V3F: GLenum = 0x2A25;
/// `GL_C4F_N3F_V3F`: an interleaved-array format.
pub const GL_C4F_N3F_V3F: GLenum = 0x2A26;
/// `GL_T2F_V3F`: an interleaved-array format.
pub const GL_T2F_V3F: GLenum = 0x2A27;
/// `GL_T4F_V4F`: an interleaved-array format.
pub const GL_T4F_V4F: GLenum = 0x2A28;
/// `GL_T2F_C4UB_V3F`: an interleaved-array format.
pub const GL_T2F_C4UB_V3F: GLenum = 0x2A29;
/// `GL_T2F_C3F_V3F`: an interleaved-array format.
pub const GL_T2F_C3F_V3F: GLenum = 0x2A2A;
/// `GL_T2F_N3F_V3F`: an interleaved-array format.
pub const GL_T2F_N3F_V3F: GLenum = 0x2A2B;
/// `GL_T2F_C4F_N3F_V3F`: an interleaved-array format.
pub const GL_T2F_C4F_N3F_V3F: GLenum = 0x2A2C;
/// `GL_T4F_C4F_N3F_V4F`: an interleaved-array format.
pub const GL_T4F_C4F_N3F_V4F: GLenum = 0x2A2D;

// glGetPointerv (GL 1.5 §6.1.11).
/// `GL_EDGE_FLAG_ARRAY_POINTER`: glGetPointerv of the edge-flag array.
pub const GL_EDGE_FLAG_ARRAY_POINTER: GLenum = 0x8093;
/// `GL_FOG_COORD_ARRAY_POINTER`: glGetPointerv of the fog-coordinate array.
pub const GL_FOG_COORD_ARRAY_POINTER: GLenum = 0x8456;
/// `GL_SECONDARY_COLOR_ARRAY_POINTER`: glGetPointerv of the secondary-colour array.
pub const GL_SECONDARY_COLOR_ARRAY_POINTER: GLenum = 0x845D;

// Buffer objects (GL 1.5 §2.9).
/// `GLsizeiptr`: a size in bytes of buffer data (C `ptrdiff_t`).
pub type GLsizeiptr = isize;
/// `GLintptr`: an offset in bytes into buffer data (C `ptrdiff_t`).
pub type GLintptr = isize;
/// `GL_ARRAY_BUFFER`: the buffer target of vertex arrays.
pub const GL_ARRAY_BUFFER: GLenum = 0x8892;
/// `GL_ELEMENT_ARRAY_BUFFER`: the buffer target of glDrawElements' indices.
pub const GL_ELEMENT_ARRAY_BUFFER: GLenum = 0x8893;
/// `GL_ARRAY_BUFFER_BINDING`: glGet of the buffer bound to GL_ARRAY_BUFFER.
pub const GL_ARRAY_BUFFER_BINDING: GLenum = 0x8894;
/// `GL_ELEMENT_ARRAY_BUFFER_BINDING`: glGet of the buffer bound to GL_ELEMENT_ARRAY_BUFFER.
pub const GL_ELEMENT_ARRAY_BUFFER_BINDING: GLenum = 0x8895;
/// `GL_VERTEX_ARRAY_BUFFER_BINDING`: glGet of the vertex array's buffer.
pub const GL_VERTEX_ARRAY_BUFFER_BINDING: GLenum = 0x8896;
/// `GL_NORMAL_ARRAY_BUFFER_BINDING`: glGet of the normal array's buffer.
pub const GL_NORMAL_ARRAY_BUFFER_BINDING: GLenum = 0x8897;
/// `GL_COLOR_ARRAY_BUFFER_BINDING`: glGet of the colour array's buffer.
pub const GL_COLOR_ARRAY_BUFFER_BINDING: GLenum = 0x8898;
/// `GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING`: glGet of the client-active unit's coordinate array's buffer.
pub const GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: GLenum = 0x889A;
/// `GL_STREAM_DRAW`: a buffer usage.
pub const GL_STREAM_DRAW: GLenum = 0x88E0;
/// `GL_STREAM_READ`: a buffer usage.
pub const GL_STREAM_READ: GLenum = 0x88E1;
/// `GL_STREAM_COPY`: a buffer usage.
pub const GL_STREAM_COPY: GLenum = 0x88E2;
/// `GL_STATIC_DRAW`: a buffer usage.
pub const GL_STATIC_DRAW: GLenum = 0x88E4;
/// `GL_STATIC_READ`: a buffer usage.
pub const GL_STATIC_READ: GLenum = 0x88E5;
/// `GL_STATIC_COPY`: a buffer usage.
pub const GL_STATIC_COPY: GLenum = 0x88E6;
/// `GL_DYNAMIC_DRAW`: a buffer usage.
pub const GL_DYNAMIC_DRAW: GLenum = 0x88E8;
/// `GL_DYNAMIC_READ`: a buffer usage.
pub const GL_DYNAMIC_READ: GLenum = 0x88E9;
/// `GL_DYNAMIC_COPY`: a buffer usage.
pub const GL_DYNAMIC_COPY: GLenum = 0x88EA;
/// `GL_READ_ONLY`: a glMapBuffer access.
pub const GL_READ_ONLY: GLenum = 0x88B8;
/// `GL_WRITE_ONLY`: a glMapBuffer access.
pub const GL_WRITE_ONLY: GLenum = 0x88B9;
/// `GL_READ_WRITE`: a glMapBuffer access.
pub const GL_READ_WRITE: GLenum = 0x88BA;
/// `GL_BUFFER_SIZE`: glGetBufferParameteriv of the data's size.
pub const GL_BUFFER_SIZE: GLenum = 0x8764;
/// `GL_BUFFER_USAGE`: glGetBufferParameteriv of the usage.
pub const GL_BUFFER_USAGE: GLenum = 0x8765;
/// `GL_BUFFER_ACCESS`: glGetBufferParameteriv of the map access.
pub const GL_BUFFER_ACCESS: GLenum = 0x88BB;
/// `GL_BUFFER_MAPPED`: glGetBufferParameteriv of whether it is mapped.
pub const GL_BUFFER_MAPPED: GLenum = 0x88BC;
/// `GL_BUFFER_MAP_POINTER`: glGetBufferPointerv of the mapping.
pub const GL_BUFFER_MAP_POINTER: GLenum = 0x88BD;

// The attribute stacks (GL 1.5 §6.1.14, table 6.5).
/// `GL_CURRENT_BIT`: a glPushAttrib group.
pub const GL_CURRENT_BIT: GLbitfield = 0x00000001;
/// `GL_POINT_BIT`: a glPushAttrib group.
pub const GL_POINT_BIT: GLbitfield = 0x00000002;
/// `GL_LINE_BIT`: a glPushAttrib group.
pub const GL_LINE_BIT: GLbitfield = 0x00000004;
/// `GL_POLYGON_BIT`: a glPushAttrib group.
pub const GL_POLYGON_BIT: GLbitfield = 0x00000008;
/// `GL_POLYGON_STIPPLE_BIT`: a glPushAttrib group.
pub const GL_POLYGON_STIPPLE_BIT: GLbitfield = 0x00000010;
/// `GL_PIXEL_MODE_BIT`: a glPushAttrib group.
pub const GL_PIXEL_MODE_BIT: GLbitfield = 0x00000020;
/// `GL_LIGHTING_BIT`: a glPushAttrib group.
pub const GL_LIGHTING_BIT: GLbitfield = 0x00000040;
/// `GL_FOG_BIT`: a glPushAttrib group.
pub const GL_FOG_BIT: GLbitfield = 0x00000080;
/// `GL_VIEWPORT_BIT`: a glPushAttrib group.
pub const GL_VIEWPORT_BIT: GLbitfield = 0x00000800;
/// `GL_TRANSFORM_BIT`: a glPushAttrib group.
pub const GL_TRANSFORM_BIT: GLbitfield = 0x00001000;
/// `GL_ENABLE_BIT`: a glPushAttrib group.
pub const GL_ENABLE_BIT: GLbitfield = 0x00002000;
/// `GL_HINT_BIT`: a glPushAttrib group.
pub const GL_HINT_BIT: GLbitfield = 0x00008000;
/// `GL_LIST_BIT`: a glPushAttrib group.
pub const GL_LIST_BIT: GLbitfield = 0x00020000;
/// `GL_TEXTURE_BIT`: a glPushAttrib group.
pub const GL_TEXTURE_BIT: GLbitfield = 0x00040000;
/// `GL_SCISSOR_BIT`: a glPushAttrib group.
pub const GL_SCISSOR_BIT: GLbitfield = 0x00080000;
/// `GL_ALL_ATTRIB_BITS`: a glPushAttrib group.
pub const GL_ALL_ATTRIB_BITS: GLbitfield = 0xFFFFFFFF;
/// `GL_CLIENT_PIXEL_STORE_BIT`: a glPushClientAttrib group.
pub const GL_CLIENT_PIXEL_STORE_BIT: GLbitfield = 0x00000001;
/// `GL_CLIENT_VERTEX_ARRAY_BIT`: a glPushClientAttrib group.
pub const GL_CLIENT_VERTEX_ARRAY_BIT: GLbitfield = 0x00000002;
/// `GL_CLIENT_ALL_ATTRIB_BITS`: every glPushClientAttrib group.
pub const GL_CLIENT_ALL_ATTRIB_BITS: GLbitfield = 0xFFFFFFFF;
/// `GL_ATTRIB_STACK_DEPTH`: glGet of the attribute stack's depth.
pub const GL_ATTRIB_STACK_DEPTH: GLenum = 0x0BB0;
/// `GL_CLIENT_ATTRIB_STACK_DEPTH`: glGet of the client attribute stack's depth.
pub const GL_CLIENT_ATTRIB_STACK_DEPTH: GLenum = 0x0BB1;
/// `GL_MAX_ATTRIB_STACK_DEPTH`: glGet of the attribute stack's limit.
pub const GL_MAX_ATTRIB_STACK_DEPTH: GLenum = 0x0D35;
/// `GL_MAX_CLIENT_ATTRIB_STACK_DEPTH`: glGet of the client attribute stack's limit.
pub const GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: GLenum = 0x0D3B;
// Evaluators (GL 1.5 §5.1).
/// `GL_AUTO_NORMAL`: a capability (glMap2 vertices get analytic normals).
pub const GL_AUTO_NORMAL: GLenum = 0x0D80;
/// `GL_MAP1_COLOR_4`: a glMap1 target and capability.
pub const GL_MAP1_COLOR_4: GLenum = 0x0D90;
/// `GL_MAP1_INDEX`: a glMap1 target and capability.
pub const GL_MAP1_INDEX: GLenum = 0x0D91;
/// `GL_MAP1_NORMAL`: a glMap1 target and capability.
pub const GL_MAP1_NORMAL: GLenum = 0x0D92;
/// `GL_MAP1_TEXTURE_COORD_1`: a glMap1 target and capability.
pub const GL_MAP1_TEXTURE_COORD_1: GLenum = 0x0D93;
/// `GL_MAP1_TEXTURE_COORD_2`: a glMap1 target and capability.
pub const GL_MAP1_TEXTURE_COORD_2: GLenum = 0x0D94;
/// `GL_MAP1_TEXTURE_COORD_3`: a glMap1 target and capability.
pub const GL_MAP1_TEXTURE_COORD_3: GLenum = 0x0D95;
/// `GL_MAP1_TEXTURE_COORD_4`: a glMap1 target and capability.
pub const GL_MAP1_TEXTURE_COORD_4: GLenum = 0x0D96;
/// `GL_MAP1_VERTEX_3`: a glMap1 target and capability.
pub const GL_MAP1_VERTEX_3: GLenum = 0x0D97;
/// `GL_MAP1_VERTEX_4`: a glMap1 target and capability.
pub const GL_MAP1_VERTEX_4: GLenum = 0x0D98;
/// `GL_MAP2_COLOR_4`: a glMap2 target and capability.
pub const GL_MAP2_COLOR_4: GLenum = 0x0DB0;
/// `GL_MAP2_INDEX`: a glMap2 target and capability.
pub const GL_MAP2_INDEX: GLenum = 0x0DB1;
/// `GL_MAP2_NORMAL`: a glMap2 target and capability.
pub const GL_MAP2_NORMAL: GLenum = 0x0DB2;
/// `GL_MAP2_TEXTURE_COORD_1`: a glMap2 target and capability.
pub const GL_MAP2_TEXTURE_COORD_1: GLenum = 0x0DB3;
/// `GL_MAP2_TEXTURE_COORD_2`: a glMap2 target and capability.
pub const GL_MAP2_TEXTURE_COORD_2: GLenum = 0x0DB4;
/// `GL_MAP2_TEXTURE_COORD_3`: a glMap2 target and capability.
pub const GL_MAP2_TEXTURE_COORD_3: GLenum = 0x0DB5;
/// `GL_MAP2_TEXTURE_COORD_4`: a glMap2 target and capability.
pub const GL_MAP2_TEXTURE_COORD_4: GLenum = 0x0DB6;
/// `GL_MAP2_VERTEX_3`: a glMap2 target and capability.
pub const GL_MAP2_VERTEX_3: GLenum = 0x0DB7;
/// `GL_MAP2_VERTEX_4`: a glMap2 target and capability.
pub const GL_MAP2_VERTEX_4: GLenum = 0x0DB8;
/// `GL_MAP1_GRID_DOMAIN`: glMapGrid1's u1, u2 (glGet).
pub const GL_MAP1_GRID_DOMAIN: GLenum = 0x0DD0;
/// `GL_MAP1_GRID_SEGMENTS`: glMapGrid1's n (glGet).
pub const GL_MAP1_GRID_SEGMENTS: GLenum = 0x0DD1;
/// `GL_MAP2_GRID_DOMAIN`: glMapGrid2's u1, u2, v1, v2 (glGet).
pub const GL_MAP2_GRID_DOMAIN: GLenum = 0x0DD2;
/// `GL_MAP2_GRID_SEGMENTS`: glMapGrid2's nu, nv (glGet).
pub const GL_MAP2_GRID_SEGMENTS: GLenum = 0x0DD3;
/// `GL_COEFF`: glGetMap's control points.
pub const GL_COEFF: GLenum = 0x0A00;
/// `GL_ORDER`: glGetMap's orders.
pub const GL_ORDER: GLenum = 0x0A01;
/// `GL_DOMAIN`: glGetMap's domain.
pub const GL_DOMAIN: GLenum = 0x0A02;
/// `GL_MAX_EVAL_ORDER`: the largest map order (glGet).
pub const GL_MAX_EVAL_ORDER: GLenum = 0x0D30;

// Selection and feedback (GL 1.5 §5.2, §5.3).
/// `GL_RENDER`: a render mode (glRenderMode).
pub const GL_RENDER: GLenum = 0x1C00;
/// `GL_FEEDBACK`: a render mode (glRenderMode).
pub const GL_FEEDBACK: GLenum = 0x1C01;
/// `GL_SELECT`: a render mode (glRenderMode).
pub const GL_SELECT: GLenum = 0x1C02;
/// `GL_RENDER_MODE`: the render mode (glGet).
pub const GL_RENDER_MODE: GLenum = 0x0C40;
/// `GL_2D`: a feedback type (x, y).
pub const GL_2D: GLenum = 0x0600;
/// `GL_3D`: a feedback type (x, y, z).
pub const GL_3D: GLenum = 0x0601;
/// `GL_3D_COLOR`: a feedback type (x, y, z, colour).
pub const GL_3D_COLOR: GLenum = 0x0602;
/// `GL_3D_COLOR_TEXTURE`: a feedback type (x, y, z, colour, s, t, r, q).
pub const GL_3D_COLOR_TEXTURE: GLenum = 0x0603;
/// `GL_4D_COLOR_TEXTURE`: a feedback type (x, y, z, w, colour, s, t, r, q).
pub const GL_4D_COLOR_TEXTURE: GLenum = 0x0604;
/// `GL_PASS_THROUGH_TOKEN`: a feedback token (glPassThrough).
pub const GL_PASS_THROUGH_TOKEN: GLenum = 0x0700;
/// `GL_POINT_TOKEN`: a feedback token.
pub const GL_POINT_TOKEN: GLenum = 0x0701;
/// `GL_LINE_TOKEN`: a feedback token.
pub const GL_LINE_TOKEN: GLenum = 0x0702;
/// `GL_POLYGON_TOKEN`: a feedback token.
pub const GL_POLYGON_TOKEN: GLenum = 0x0703;
/// `GL_BITMAP_TOKEN`: a feedback token (glBitmap).
pub const GL_BITMAP_TOKEN: GLenum = 0x0704;
/// `GL_DRAW_PIXEL_TOKEN`: a feedback token (glDrawPixels).
pub const GL_DRAW_PIXEL_TOKEN: GLenum = 0x0705;
/// `GL_COPY_PIXEL_TOKEN`: a feedback token (glCopyPixels).
pub const GL_COPY_PIXEL_TOKEN: GLenum = 0x0706;
/// `GL_LINE_RESET_TOKEN`: a feedback token (a segment that resets the stipple).
pub const GL_LINE_RESET_TOKEN: GLenum = 0x0707;
/// `GL_FEEDBACK_BUFFER_POINTER`: glFeedbackBuffer's buffer (glGetPointerv).
pub const GL_FEEDBACK_BUFFER_POINTER: GLenum = 0x0DF0;
/// `GL_FEEDBACK_BUFFER_SIZE`: glFeedbackBuffer's size (glGet).
pub const GL_FEEDBACK_BUFFER_SIZE: GLenum = 0x0DF1;
/// `GL_FEEDBACK_BUFFER_TYPE`: glFeedbackBuffer's type (glGet).
pub const GL_FEEDBACK_BUFFER_TYPE: GLenum = 0x0DF2;
/// `GL_SELECTION_BUFFER_POINTER`: glSelectBuffer's buffer (glGetPointerv).
pub const GL_SELECTION_BUFFER_POINTER: GLenum = 0x0DF3;
/// `GL_SELECTION_BUFFER_SIZE`: glSelectBuffer's size (glGet).
pub const GL_SELECTION_BUFFER_SIZE: GLenum = 0x0DF4;
/// `GL_NAME_STACK_DEPTH`: the name stack's depth (glGet).
pub const GL_NAME_STACK_DEPTH: GLenum = 0x0D70;
/// `GL_MAX_NAME_STACK_DEPTH`: the name stack's capacity (glGet).
pub const GL_MAX_NAME_STACK_DEPTH: GLenum = 0x0D37;
