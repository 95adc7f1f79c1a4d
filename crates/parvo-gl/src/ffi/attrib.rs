//! The attribute stacks through the C ABI (GL 1.5 §6.1.14):
//! glPushAttrib/glPopAttrib (compiled into display lists; the groups are
//! restored by [`crate::Context::pop_attrib`], plus the capabilities the C
//! layer keeps and the list base) and glPushClientAttrib/glPopClientAttrib
//! (executed immediately: the pixel-store modes and the vertex-array
//! state, buffer bindings included).

use super::arrays::ClientArrays;
use super::binding::OsContext;
use super::query::Value;
use super::{fail, gl_cmd, refuse_in_begin, with_gl};
use crate::context::{AttribMask, UnpackState, MAX_ATTRIB_STACK_DEPTH};
use crate::gl::*;
use crate::GlError;
use std::collections::BTreeSet;

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// GL_CLIENT_PIXEL_STORE_BIT.
const CLIENT_PIXEL_STORE_BIT: GLbitfield = 0x0000_0001;
/// GL_CLIENT_VERTEX_ARRAY_BIT.
const CLIENT_VERTEX_ARRAY_BIT: GLbitfield = 0x0000_0002;

/// What the C layer saves beside a glPushAttrib.
#[derive(Debug, Clone)]
pub(crate) struct PushedCaps {
    mask: GLbitfield,
    other_caps: BTreeSet<GLenum>,
    list_base: u32,
}

/// One glPushClientAttrib entry.
#[derive(Debug, Clone)]
pub(crate) struct PushedClient {
    mask: GLbitfield,
    pack: UnpackState,
    unpack: UnpackState,
    arrays: ClientArrays,
    array_binding: GLuint,
    element_binding: GLuint,
}

/// The C layer's attribute stacks.
#[derive(Debug, Clone, Default)]
pub(crate) struct AttribStacks {
    server: Vec<PushedCaps>,
    client: Vec<PushedClient>,
}

/// `glPushAttrib` (compiled): saves the groups of `mask`.
/// GL_STACK_OVERFLOW past GL_MAX_ATTRIB_STACK_DEPTH (16),
/// GL_INVALID_OPERATION inside glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    gl_cmd(move |os| {
        if os.gl.push_attrib(AttribMask(mask)).is_ok() {
            let entry = PushedCaps {
                mask,
                other_caps: os.other_caps.clone(),
                list_base: os.lists.base(),
            };
            os.attribs.server.push(entry);
        }
    })
}

/// `glPopAttrib` (compiled): restores the groups of the last push.
/// GL_STACK_UNDERFLOW on an empty stack, GL_INVALID_OPERATION inside
/// glBegin/glEnd.
#[no_mangle]
pub extern "C" fn glPopAttrib() {
    gl_cmd(move |os| {
        if os.gl.pop_attrib().is_err() {
            return;
        }
        let Some(p) = os.attribs.server.pop() else {
            return;
        };
        if p.mask & AttribMask::ENABLE != 0 {
            os.other_caps = p.other_caps;
        }
        if p.mask & AttribMask::LIST != 0 {
            os.lists.set_base(p.list_base);
        }
    })
}

/// `glPushClientAttrib` (executes immediately): saves the pixel-store
/// modes (GL_CLIENT_PIXEL_STORE_BIT) and the vertex arrays with their
/// buffer bindings (GL_CLIENT_VERTEX_ARRAY_BIT). GL_STACK_OVERFLOW past
/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (16).
#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if os.attribs.client.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return fail(os, GlError::StackOverflow);
        }
        let entry = PushedClient {
            mask,
            pack: os.gl.pack_state(),
            unpack: os.gl.unpack_state(),
            arrays: os.arrays.clone(),
            array_binding: os.buffers.array_binding,
            element_binding: os.buffers.element_binding,
        };
        os.attribs.client.push(entry);
    })
}

/// `glPopClientAttrib` (executes immediately). GL_STACK_UNDERFLOW on an
/// empty stack.
#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let Some(p) = os.attribs.client.pop() else {
            return fail(os, GlError::StackUnderflow);
        };
        if p.mask & CLIENT_PIXEL_STORE_BIT != 0 {
            os.gl.set_pack_state(p.pack);
            os.gl.set_unpack_state(p.unpack);
        }
        if p.mask & CLIENT_VERTEX_ARRAY_BIT != 0 {
            os.arrays = p.arrays;
            // Buffers deleted since the push are not bound again.
            let live = |n: GLuint| n == 0 || os.buffers.objects.contains_key(&n);
            let (a, e) = (live(p.array_binding), live(p.element_binding));
            os.buffers.array_binding = if a { p.array_binding } else { 0 };
            os.buffers.element_binding = if e { p.element_binding } else { 0 };
            for arr in os.arrays.all_mut() {
                if !os.buffers.objects.contains_key(&arr.buffer) {
                    arr.buffer = 0;
                }
            }
        }
    })
}

/// The attribute stacks' glGet values: GL_ATTRIB_STACK_DEPTH,
/// GL_CLIENT_ATTRIB_STACK_DEPTH and their maxima.
pub(crate) fn query(os: &OsContext, pname: GLenum) -> Option<Vec<Value>> {
    let v = match pname {
        GL_ATTRIB_STACK_DEPTH => os.gl.attrib_stack_depth(),
        GL_CLIENT_ATTRIB_STACK_DEPTH => os.attribs.client.len(),
        GL_MAX_ATTRIB_STACK_DEPTH => MAX_ATTRIB_STACK_DEPTH,
        GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => MAX_CLIENT_ATTRIB_STACK_DEPTH,
        _ => return None,
    };
    Some(vec![Value::Int(v as i64)])
}

exports! {
    glPushAttrib,
    glPopAttrib,
    glPushClientAttrib,
    glPopClientAttrib,
}
