//! The attribute stacks through the C ABI (GL 1.5 §6.1.14): each group
//! glPopAttrib restores, what it leaves alone, the client stack, depths,
//! overflow and underflow, and glPushAttrib compiled into a list.

mod ffi_common;
use ffi_common::*;
use parvo_gl::ffi::attrib::*;
use parvo_gl::ffi::lists::*;

fn floats(pname: GLenum) -> Vec<f32> {
    let mut v = [0.0f32; 16];
    // SAFETY: room for the values.
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v.to_vec()
}

fn int(pname: GLenum) -> i32 {
    let mut v = [0i32; 16];
    // SAFETY: room for the values.
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

// §6.1.14: each group restores its own state, and only its own.
#[test]
fn groups_round_trip() {
    let _s = Session::new(8, 8);
    glPushAttrib(GL_CURRENT_BIT | GL_VIEWPORT_BIT);
    glColor3f(0.25, 0.5, 0.75);
    glViewport(1, 2, 3, 4);
    glDepthFunc(GL_GREATER);
    glPopAttrib();
    expect_error(GL_NO_ERROR);
    assert_eq!(floats(GL_CURRENT_COLOR)[..4], [1.0; 4]);
    assert_eq!(int(GL_VIEWPORT), 0);
    assert_eq!(floats(GL_VIEWPORT)[2], 8.0);
    assert_eq!(
        int(GL_DEPTH_FUNC),
        GL_GREATER as i32,
        "not in the groups pushed"
    );

    // GL_ENABLE_BIT restores enables, not the values they enable.
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_BLEND);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    for cap in [GL_BLEND, GL_LIGHTING, GL_LIGHT3, GL_TEXTURE_2D, GL_FOG] {
        assert_eq!(glIsEnabled(cap), GL_FALSE, "{cap:#x}");
    }
    assert_eq!(int(GL_BLEND_SRC), GL_ONE as i32);

    // GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_POLYGON_BIT,
    // GL_LIGHTING_BIT, GL_TRANSFORM_BIT, GL_SCISSOR_BIT, GL_POINT_BIT,
    // GL_LINE_BIT, GL_FOG_BIT, GL_HINT_BIT with GL_ALL_ATTRIB_BITS.
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 1);
    glClearColor(0.5, 0.5, 0.5, 0.5);
    glBlendFunc(GL_ZERO, GL_ZERO);
    glDepthMask(GL_FALSE);
    glCullFace(GL_FRONT);
    glShadeModel(GL_FLAT);
    let diffuse = [0.1f32, 0.2, 0.3, 1.0];
    // SAFETY: four floats.
    unsafe { glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse.as_ptr()) };
    glMatrixMode(GL_PROJECTION);
    glScissor(1, 1, 2, 2);
    glPointSize(5.0);
    glLineWidth(3.0);
    glFogf(GL_FOG_DENSITY, 0.25);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
    glTranslatef(3.0, 0.0, 0.0);
    glPopAttrib();
    expect_error(GL_NO_ERROR);
    assert_eq!(floats(GL_COLOR_CLEAR_VALUE)[..4], [0.0; 4]);
    assert_eq!(int(GL_BLEND_SRC), GL_ONE as i32);
    assert_eq!(int(GL_DEPTH_WRITEMASK), 1);
    assert_eq!(int(GL_CULL_FACE_MODE), GL_BACK as i32);
    assert_eq!(int(GL_SHADE_MODEL), GL_SMOOTH as i32);
    let mut d = [0.0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetLightfv(GL_LIGHT0, GL_DIFFUSE, d.as_mut_ptr()) };
    assert_eq!(d, [1.0; 4]);
    assert_eq!(int(GL_MATRIX_MODE), GL_MODELVIEW as i32);
    assert_eq!(floats(GL_SCISSOR_BOX)[2], 8.0);
    assert_eq!(floats(GL_POINT_SIZE)[0], 1.0);
    assert_eq!(floats(GL_LINE_WIDTH)[0], 1.0);
    assert_eq!(floats(GL_FOG_DENSITY)[0], 1.0);
    assert_eq!(int(GL_PERSPECTIVE_CORRECTION_HINT), GL_DONT_CARE as i32);
    // Matrices are in no group: the projection translation stays.
    glMatrixMode(GL_PROJECTION);
    assert_eq!(floats(GL_PROJECTION_MATRIX)[12], 3.0);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

// §6.1.14: GL_TEXTURE_BIT restores the units' bindings, environments and
// generation; GL_LIST_BIT the list base.
#[test]
fn texture_and_list_groups() {
    let _s = Session::new(4, 4);
    let mut t = 0u32;
    // SAFETY: room for one name.
    unsafe { glGenTextures(1, &mut t) };
    glPushAttrib(GL_TEXTURE_BIT | GL_LIST_BIT);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    glListBase(9);
    glPopAttrib();
    assert_eq!(int(GL_ACTIVE_TEXTURE), GL_TEXTURE0 as i32);
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(int(GL_TEXTURE_BINDING_2D), 0);
    let mut mode = 0;
    // SAFETY: room for one value.
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mut mode) };
    assert_eq!(mode, GL_MODULATE as i32);
    let mut g = 0;
    // SAFETY: room for one value.
    unsafe { glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mut g) };
    assert_eq!(g, GL_EYE_LINEAR as i32);
    assert_eq!(int(GL_LIST_BASE), 0);
    expect_error(GL_NO_ERROR);
}

// §6.1.14: overflow past 16, underflow, inside glBegin.
#[test]
fn stack_limits() {
    let _s = Session::new(4, 4);
    assert_eq!(int(GL_MAX_ATTRIB_STACK_DEPTH), 16);
    assert_eq!(int(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
    glPopAttrib();
    expect_error(GL_STACK_UNDERFLOW);
    glPopClientAttrib();
    expect_error(GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        glPushAttrib(GL_CURRENT_BIT);
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    }
    expect_error(GL_NO_ERROR);
    glPushAttrib(GL_CURRENT_BIT);
    expect_error(GL_STACK_OVERFLOW);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    expect_error(GL_STACK_OVERFLOW);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
    assert_eq!(int(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    expect_error(GL_INVALID_OPERATION);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
}

// §6.1.14: the client groups: pixel-store modes and vertex arrays.
#[test]
fn client_groups_round_trip() {
    let _s = Session::new(4, 4);
    let data = [0.0f32; 8];
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    glVertexPointer(3, GL_FLOAT, 4, data.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    parvo_gl::ffi::buffers::glBindBuffer(GL_ARRAY_BUFFER, 3);
    glPopClientAttrib();
    expect_error(GL_NO_ERROR);
    assert_eq!(int(GL_UNPACK_ALIGNMENT), 4);
    assert_eq!(int(GL_PACK_ROW_LENGTH), 0);
    assert_eq!(int(GL_UNPACK_SWAP_BYTES), 0);
    assert_eq!(int(GL_VERTEX_ARRAY_SIZE), 4);
    assert_eq!(int(GL_VERTEX_ARRAY_STRIDE), 0);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
    assert_eq!(int(GL_ARRAY_BUFFER_BINDING), 0);
    // Only the pushed group comes back.
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPopClientAttrib();
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
    assert_eq!(int(GL_UNPACK_ALIGNMENT), 4);
}

// §5.4: glPushAttrib and glPopAttrib are compiled; glPushClientAttrib
// executes immediately.
#[test]
fn attrib_commands_in_lists() {
    let _s = Session::new(4, 4);
    glNewList(1, GL_COMPILE);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.0, 0.0, 0.0);
    glPopAttrib();
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glEndList();
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 0);
    assert_eq!(int(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
    glPopClientAttrib();
    glColor3f(0.5, 0.5, 0.5);
    glCallList(1);
    assert_eq!(floats(GL_CURRENT_COLOR)[..3], [0.5; 3]);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 0);
    expect_error(GL_NO_ERROR);
}
