//! Immediate mode (GL 1.5 §2.6–2.7): glBegin/glEnd and the current
//! attributes: glVertex, glColor, glNormal, glTexCoord, glMultiTexCoord in
//! every component count and type, scalar and vector (`v`) forms; and the
//! parvo extension's glTangent{3,4}{f,d}\[v\]PARVO.
//!
//! Integer colours and normals are normalized per GL 1.5 table 2.6
//! (unsigned c / (2^b − 1), signed (2c + 1) / (2^b − 1)); integer vertices
//! and texture coordinates are taken as they are.

use super::decode::GlEnum;
use super::{fail, gl_cmd, read_vec, texture_unit, Component};
use crate::gl::*;
use crate::GlError;
use parvo::pipeline::Primitive;

/// The first `N` components converted (normalized or not), the rest from
/// `fill`.
fn widen<T: Component, const N: usize>(v: [T; N], fill: [f32; 4], norm: bool) -> [f32; 4] {
    let mut out = fill;
    for (o, c) in out.iter_mut().zip(v) {
        *o = if norm { c.norm() } else { c.direct() };
    }
    out
}

/// GL's default for missing vertex and texture components: (0, 0, 0, 1).
const FILL: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

/// `glBegin`: GL_INVALID_OPERATION inside another glBegin, GL_INVALID_ENUM
/// for an unknown mode.
#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    gl_cmd(move |os| {
        if os.in_begin() {
            return fail(os, GlError::InvalidOperation);
        }
        match Primitive::from_gl(mode) {
            Some(p) => {
                let _ = os.gl.begin(p);
            }
            None => fail(os, GlError::InvalidEnum),
        }
    })
}

/// `glEnd`: draws the primitive; GL_INVALID_OPERATION without glBegin.
#[no_mangle]
pub extern "C" fn glEnd() {
    gl_cmd(move |os| {
        if os.gl.end().is_ok() {
            os.dirty = true;
        }
    })
}

/// Defines a scalar entry point and its vector (`v`) form, both running
/// `$body` with the components as the array `$v`.
macro_rules! attrib {
    ($name:ident, $vname:ident, $t:ty, [$($a:ident),+], |$os:ident, $v:ident| $body:expr) => {
        #[doc = concat!("`", stringify!($name), "`.")]
        #[no_mangle]
        pub extern "C" fn $name($($a: $t),+) {
            let $v = [$($a),+];
            gl_cmd(move |$os| $body)
        }

        #[doc = concat!("`", stringify!($vname), "`: the vector form of `", stringify!($name), "`; NULL is ignored.")]
        ///
        /// # Safety
        /// `v` must be NULL or point to the components.
        #[no_mangle]
        pub unsafe extern "C" fn $vname(v: *const $t) {
            const N: usize = [$(stringify!($a)),+].len();
            // SAFETY: NULL or N readable components, per the contract.
            let Some($v) = (unsafe { read_vec::<$t, N>(v) }) else {
                return;
            };
            gl_cmd(move |$os| $body)
        }
    };
}

/// As `attrib!`, for glMultiTexCoord: a texture-unit `target` first.
macro_rules! multi_attrib {
    ($name:ident, $vname:ident, $t:ty, [$($a:ident),+]) => {
        #[doc = concat!("`", stringify!($name), "`: GL_INVALID_ENUM for a target past GL_MAX_TEXTURE_UNITS.")]
        #[no_mangle]
        pub extern "C" fn $name(target: GLenum, $($a: $t),+) {
            multi_tex_coord(target, widen([$($a),+], FILL, false));
        }

        #[doc = concat!("`", stringify!($vname), "`: the vector form of `", stringify!($name), "`; NULL is ignored.")]
        ///
        /// # Safety
        /// `v` must be NULL or point to the components.
        #[no_mangle]
        pub unsafe extern "C" fn $vname(target: GLenum, v: *const $t) {
            const N: usize = [$(stringify!($a)),+].len();
            // SAFETY: NULL or N readable components, per the contract.
            let Some(v) = (unsafe { read_vec::<$t, N>(v) }) else {
                return;
            };
            multi_tex_coord(target, widen(v, FILL, false));
        }
    };
}

/// Sets unit `target`'s current texture coordinates.
fn multi_tex_coord(target: GLenum, c: [f32; 4]) {
    gl_cmd(move |os| match texture_unit(target) {
        Some(unit) => {
            let _ = os.gl.multi_tex_coord4f(unit, c[0], c[1], c[2], c[3]);
        }
        None => fail(os, GlError::InvalidEnum),
    })
}
attrib!(glVertex2d, glVertex2dv, GLdouble, [x, y], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex2f, glVertex2fv, GLfloat, [x, y], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex2i, glVertex2iv, GLint, [x, y], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex2s, glVertex2sv, GLshort, [x, y], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex3d, glVertex3dv, GLdouble, [x, y, z], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex3f, glVertex3fv, GLfloat, [x, y, z], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex3i, glVertex3iv, GLint, [x, y, z], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex3s, glVertex3sv, GLshort, [x, y, z], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex4d, glVertex4dv, GLdouble, [x, y, z, w], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex4f, glVertex4fv, GLfloat, [x, y, z, w], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex4i, glVertex4iv, GLint, [x, y, z, w], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(glVertex4s, glVertex4sv, GLshort, [x, y, z, w], |os, v| {
    let p = widen(v, FILL, false);
    os.gl.vertex4f(p[0], p[1], p[2], p[3])
});
attrib!(
    glColor3b,
    glColor3bv,
    GLbyte,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor3d,
    glColor3dv,
    GLdouble,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor3f,
    glColor3fv,
    GLfloat,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(glColor3i, glColor3iv, GLint, [red, green, blue], |os, v| {
    let c = widen(v, FILL, true);
    os.gl.color4f(c[0], c[1], c[2], c[3])
});
attrib!(
    glColor3s,
    glColor3sv,
    GLshort,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor3ub,
    glColor3ubv,
    GLubyte,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor3ui,
    glColor3uiv,
    GLuint,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor3us,
    glColor3usv,
    GLushort,
    [red, green, blue],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4b,
    glColor4bv,
    GLbyte,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4d,
    glColor4dv,
    GLdouble,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4f,
    glColor4fv,
    GLfloat,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4i,
    glColor4iv,
    GLint,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4s,
    glColor4sv,
    GLshort,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4ub,
    glColor4ubv,
    GLubyte,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4ui,
    glColor4uiv,
    GLuint,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glColor4us,
    glColor4usv,
    GLushort,
    [red, green, blue, alpha],
    |os, v| {
        let c = widen(v, FILL, true);
        os.gl.color4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(glNormal3b, glNormal3bv, GLbyte, [nx, ny, nz], |os, v| {
    let n = widen(v, FILL, true);
    os.gl.normal3f(n[0], n[1], n[2])
});
attrib!(glNormal3d, glNormal3dv, GLdouble, [nx, ny, nz], |os, v| {
    let n = widen(v, FILL, true);
    os.gl.normal3f(n[0], n[1], n[2])
});
attrib!(glNormal3f, glNormal3fv, GLfloat, [nx, ny, nz], |os, v| {
    let n = widen(v, FILL, true);
    os.gl.normal3f(n[0], n[1], n[2])
});
attrib!(glNormal3i, glNormal3iv, GLint, [nx, ny, nz], |os, v| {
    let n = widen(v, FILL, true);
    os.gl.normal3f(n[0], n[1], n[2])
});
attrib!(glNormal3s, glNormal3sv, GLshort, [nx, ny, nz], |os, v| {
    let n = widen(v, FILL, true);
    os.gl.normal3f(n[0], n[1], n[2])
});
// The current tangent (parvo extension, for bump units): x, y, z along
// increasing s, w the handedness (1 for the three-component forms).
attrib!(
    glTangent3dPARVO,
    glTangent3dvPARVO,
    GLdouble,
    [tx, ty, tz],
    |os, v| {
        let t = widen(v, FILL, true);
        os.gl.tangent4f(t[0], t[1], t[2], t[3])
    }
);
attrib!(
    glTangent3fPARVO,
    glTangent3fvPARVO,
    GLfloat,
    [tx, ty, tz],
    |os, v| {
        let t = widen(v, FILL, true);
        os.gl.tangent4f(t[0], t[1], t[2], t[3])
    }
);
attrib!(
    glTangent4dPARVO,
    glTangent4dvPARVO,
    GLdouble,
    [tx, ty, tz, tw],
    |os, v| {
        let t = widen(v, FILL, true);
        os.gl.tangent4f(t[0], t[1], t[2], t[3])
    }
);
attrib!(
    glTangent4fPARVO,
    glTangent4fvPARVO,
    GLfloat,
    [tx, ty, tz, tw],
    |os, v| {
        let t = widen(v, FILL, true);
        os.gl.tangent4f(t[0], t[1], t[2], t[3])
    }
);
attrib!(glTexCoord1d, glTexCoord1dv, GLdouble, [s], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord1f, glTexCoord1fv, GLfloat, [s], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord1i, glTexCoord1iv, GLint, [s], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord1s, glTexCoord1sv, GLshort, [s], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord2d, glTexCoord2dv, GLdouble, [s, t], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord2f, glTexCoord2fv, GLfloat, [s, t], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord2i, glTexCoord2iv, GLint, [s, t], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord2s, glTexCoord2sv, GLshort, [s, t], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord3d, glTexCoord3dv, GLdouble, [s, t, r], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord3f, glTexCoord3fv, GLfloat, [s, t, r], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord3i, glTexCoord3iv, GLint, [s, t, r], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(glTexCoord3s, glTexCoord3sv, GLshort, [s, t, r], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(
    glTexCoord4d,
    glTexCoord4dv,
    GLdouble,
    [s, t, r, q],
    |os, v| {
        let c = widen(v, FILL, false);
        os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(
    glTexCoord4f,
    glTexCoord4fv,
    GLfloat,
    [s, t, r, q],
    |os, v| {
        let c = widen(v, FILL, false);
        os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
    }
);
attrib!(glTexCoord4i, glTexCoord4iv, GLint, [s, t, r, q], |os, v| {
    let c = widen(v, FILL, false);
    os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
});
attrib!(
    glTexCoord4s,
    glTexCoord4sv,
    GLshort,
    [s, t, r, q],
    |os, v| {
        let c = widen(v, FILL, false);
        os.gl.tex_coord4f(c[0], c[1], c[2], c[3])
    }
);
multi_attrib!(glMultiTexCoord1d, glMultiTexCoord1dv, GLdouble, [s]);
multi_attrib!(glMultiTexCoord1f, glMultiTexCoord1fv, GLfloat, [s]);
multi_attrib!(glMultiTexCoord1i, glMultiTexCoord1iv, GLint, [s]);
multi_attrib!(glMultiTexCoord1s, glMultiTexCoord1sv, GLshort, [s]);
multi_attrib!(glMultiTexCoord2d, glMultiTexCoord2dv, GLdouble, [s, t]);
multi_attrib!(glMultiTexCoord2f, glMultiTexCoord2fv, GLfloat, [s, t]);
multi_attrib!(glMultiTexCoord2i, glMultiTexCoord2iv, GLint, [s, t]);
multi_attrib!(glMultiTexCoord2s, glMultiTexCoord2sv, GLshort, [s, t]);
multi_attrib!(glMultiTexCoord3d, glMultiTexCoord3dv, GLdouble, [s, t, r]);
multi_attrib!(glMultiTexCoord3f, glMultiTexCoord3fv, GLfloat, [s, t, r]);
multi_attrib!(glMultiTexCoord3i, glMultiTexCoord3iv, GLint, [s, t, r]);
multi_attrib!(glMultiTexCoord3s, glMultiTexCoord3sv, GLshort, [s, t, r]);
multi_attrib!(
    glMultiTexCoord4d,
    glMultiTexCoord4dv,
    GLdouble,
    [s, t, r, q]
);
multi_attrib!(glMultiTexCoord4f, glMultiTexCoord4fv, GLfloat, [s, t, r, q]);
multi_attrib!(glMultiTexCoord4i, glMultiTexCoord4iv, GLint, [s, t, r, q]);
multi_attrib!(glMultiTexCoord4s, glMultiTexCoord4sv, GLshort, [s, t, r, q]);

exports! {
    glBegin,
    glEnd,
    glVertex2d,
    glVertex2dv,
    glVertex2f,
    glVertex2fv,
    glVertex2i,
    glVertex2iv,
    glVertex2s,
    glVertex2sv,
    glVertex3d,
    glVertex3dv,
    glVertex3f,
    glVertex3fv,
    glVertex3i,
    glVertex3iv,
    glVertex3s,
    glVertex3sv,
    glVertex4d,
    glVertex4dv,
    glVertex4f,
    glVertex4fv,
    glVertex4i,
    glVertex4iv,
    glVertex4s,
    glVertex4sv,
    glColor3b,
    glColor3bv,
    glColor3d,
    glColor3dv,
    glColor3f,
    glColor3fv,
    glColor3i,
    glColor3iv,
    glColor3s,
    glColor3sv,
    glColor3ub,
    glColor3ubv,
    glColor3ui,
    glColor3uiv,
    glColor3us,
    glColor3usv,
    glColor4b,
    glColor4bv,
    glColor4d,
    glColor4dv,
    glColor4f,
    glColor4fv,
    glColor4i,
    glColor4iv,
    glColor4s,
    glColor4sv,
    glColor4ub,
    glColor4ubv,
    glColor4ui,
    glColor4uiv,
    glColor4us,
    glColor4usv,
    glNormal3b,
    glNormal3bv,
    glNormal3d,
    glNormal3dv,
    glNormal3f,
    glNormal3fv,
    glNormal3i,
    glNormal3iv,
    glNormal3s,
    glNormal3sv,
    glTangent3dPARVO,
    glTangent3dvPARVO,
    glTangent3fPARVO,
    glTangent3fvPARVO,
    glTangent4dPARVO,
    glTangent4dvPARVO,
    glTangent4fPARVO,
    glTangent4fvPARVO,
    glTexCoord1d,
    glTexCoord1dv,
    glTexCoord1f,
    glTexCoord1fv,
    glTexCoord1i,
    glTexCoord1iv,
    glTexCoord1s,
    glTexCoord1sv,
    glTexCoord2d,
    glTexCoord2dv,
    glTexCoord2f,
    glTexCoord2fv,
    glTexCoord2i,
    glTexCoord2iv,
    glTexCoord2s,
    glTexCoord2sv,
    glTexCoord3d,
    glTexCoord3dv,
    glTexCoord3f,
    glTexCoord3fv,
    glTexCoord3i,
    glTexCoord3iv,
    glTexCoord3s,
    glTexCoord3sv,
    glTexCoord4d,
    glTexCoord4dv,
    glTexCoord4f,
    glTexCoord4fv,
    glTexCoord4i,
    glTexCoord4iv,
    glTexCoord4s,
    glTexCoord4sv,
    glMultiTexCoord1d,
    glMultiTexCoord1dv,
    glMultiTexCoord1f,
    glMultiTexCoord1fv,
    glMultiTexCoord1i,
    glMultiTexCoord1iv,
    glMultiTexCoord1s,
    glMultiTexCoord1sv,
    glMultiTexCoord2d,
    glMultiTexCoord2dv,
    glMultiTexCoord2f,
    glMultiTexCoord2fv,
    glMultiTexCoord2i,
    glMultiTexCoord2iv,
    glMultiTexCoord2s,
    glMultiTexCoord2sv,
    glMultiTexCoord3d,
    glMultiTexCoord3dv,
    glMultiTexCoord3f,
    glMultiTexCoord3fv,
    glMultiTexCoord3i,
    glMultiTexCoord3iv,
    glMultiTexCoord3s,
    glMultiTexCoord3sv,
    glMultiTexCoord4d,
    glMultiTexCoord4dv,
    glMultiTexCoord4f,
    glMultiTexCoord4fv,
    glMultiTexCoord4i,
    glMultiTexCoord4iv,
    glMultiTexCoord4s,
    glMultiTexCoord4sv;
    alias glMultiTexCoord1dARB => glMultiTexCoord1d(target: GLenum, s: GLdouble);
    unsafe alias glMultiTexCoord1dvARB => glMultiTexCoord1dv(target: GLenum, v: *const GLdouble);
    alias glMultiTexCoord1fARB => glMultiTexCoord1f(target: GLenum, s: GLfloat);
    unsafe alias glMultiTexCoord1fvARB => glMultiTexCoord1fv(target: GLenum, v: *const GLfloat);
    alias glMultiTexCoord1iARB => glMultiTexCoord1i(target: GLenum, s: GLint);
    unsafe alias glMultiTexCoord1ivARB => glMultiTexCoord1iv(target: GLenum, v: *const GLint);
    alias glMultiTexCoord1sARB => glMultiTexCoord1s(target: GLenum, s: GLshort);
    unsafe alias glMultiTexCoord1svARB => glMultiTexCoord1sv(target: GLenum, v: *const GLshort);
    alias glMultiTexCoord2dARB => glMultiTexCoord2d(target: GLenum, s: GLdouble, t: GLdouble);
    unsafe alias glMultiTexCoord2dvARB => glMultiTexCoord2dv(target: GLenum, v: *const GLdouble);
    alias glMultiTexCoord2fARB => glMultiTexCoord2f(target: GLenum, s: GLfloat, t: GLfloat);
    unsafe alias glMultiTexCoord2fvARB => glMultiTexCoord2fv(target: GLenum, v: *const GLfloat);
    alias glMultiTexCoord2iARB => glMultiTexCoord2i(target: GLenum, s: GLint, t: GLint);
    unsafe alias glMultiTexCoord2ivARB => glMultiTexCoord2iv(target: GLenum, v: *const GLint);
    alias glMultiTexCoord2sARB => glMultiTexCoord2s(target: GLenum, s: GLshort, t: GLshort);
    unsafe alias glMultiTexCoord2svARB => glMultiTexCoord2sv(target: GLenum, v: *const GLshort);
    alias glMultiTexCoord3dARB => glMultiTexCoord3d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble);
    unsafe alias glMultiTexCoord3dvARB => glMultiTexCoord3dv(target: GLenum, v: *const GLdouble);
    alias glMultiTexCoord3fARB => glMultiTexCoord3f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat);
    unsafe alias glMultiTexCoord3fvARB => glMultiTexCoord3fv(target: GLenum, v: *const GLfloat);
    alias glMultiTexCoord3iARB => glMultiTexCoord3i(target: GLenum, s: GLint, t: GLint, r: GLint);
    unsafe alias glMultiTexCoord3ivARB => glMultiTexCoord3iv(target: GLenum, v: *const GLint);
    alias glMultiTexCoord3sARB => glMultiTexCoord3s(target: GLenum, s: GLshort, t: GLshort, r: GLshort);
    unsafe alias glMultiTexCoord3svARB => glMultiTexCoord3sv(target: GLenum, v: *const GLshort);
    alias glMultiTexCoord4dARB => glMultiTexCoord4d(target: GLenum, s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble);
    unsafe alias glMultiTexCoord4dvARB => glMultiTexCoord4dv(target: GLenum, v: *const GLdouble);
    alias glMultiTexCoord4fARB => glMultiTexCoord4f(target: GLenum, s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat);
    unsafe alias glMultiTexCoord4fvARB => glMultiTexCoord4fv(target: GLenum, v: *const GLfloat);
    alias glMultiTexCoord4iARB => glMultiTexCoord4i(target: GLenum, s: GLint, t: GLint, r: GLint, q: GLint);
    unsafe alias glMultiTexCoord4ivARB => glMultiTexCoord4iv(target: GLenum, v: *const GLint);
    alias glMultiTexCoord4sARB => glMultiTexCoord4s(target: GLenum, s: GLshort, t: GLshort, r: GLshort, q: GLshort);
    unsafe alias glMultiTexCoord4svARB => glMultiTexCoord4sv(target: GLenum, v: *const GLshort);
}
