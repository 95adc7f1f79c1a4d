//! Display lists through the Rust API (GL 1.5 §5.4): Context::new_list,
//! list_command, call_list, call_lists, list_base, gen_lists,
//! delete_lists, is_list; the same mechanism as the C ABI.

use parvo::pipeline::Primitive;
use parvo_gl::{ClearMask, Context, GlError, ListMode, ListNameType, MAX_LIST_NESTING};

fn red_quad(gl: &mut Context) {
    gl.color3f(1.0, 0.0, 0.0);
    gl.rect(-1.0, -1.0, 0.0, 1.0).unwrap();
}

// §5.4: a compiled command runs only when the list is called; under
// CompileAndExecute it runs at once too.
#[test]
fn compile_then_call() {
    let mut gl = Context::new(8, 8).unwrap();
    gl.new_list(1, ListMode::Compile).unwrap();
    gl.list_command(red_quad);
    gl.end_list().unwrap();
    assert_eq!(gl.framebuffer().pixel(1, 4), [0, 0, 0, 0]);
    assert_eq!(gl.state().color, [1.0; 4]);
    gl.call_list(1);
    assert_eq!(gl.framebuffer().pixel(1, 4), [255, 0, 0, 255]);
    assert_eq!(gl.framebuffer().pixel(6, 4), [0, 0, 0, 0]);
    gl.clear(ClearMask::COLOR).unwrap();
    gl.new_list(2, ListMode::CompileAndExecute).unwrap();
    gl.list_command(|gl| {
        let _ = gl.translatef(1.0, 0.0, 0.0);
    });
    gl.list_command(|gl| gl.call_list(1));
    gl.end_list().unwrap();
    assert_eq!(gl.framebuffer().pixel(6, 4), [255, 0, 0, 255]);
    assert_eq!(gl.framebuffer().pixel(1, 4), [0, 0, 0, 0]);
    assert_eq!(gl.get_error(), None);
}

// §5.4: the errors, from the Rust API.
#[test]
fn errors() {
    let mut gl = Context::new(4, 4).unwrap();
    assert_eq!(
        gl.new_list(0, ListMode::Compile),
        Err(GlError::InvalidValue)
    );
    assert_eq!(gl.end_list(), Err(GlError::InvalidOperation));
    gl.new_list(1, ListMode::Compile).unwrap();
    assert_eq!(
        gl.new_list(2, ListMode::Compile),
        Err(GlError::InvalidOperation)
    );
    gl.end_list().unwrap();
    assert_eq!(gl.gen_lists(-1), Err(GlError::InvalidValue));
    assert_eq!(gl.delete_lists(1, -1), Err(GlError::InvalidValue));
    assert_eq!(
        gl.call_lists(-1, ListNameType::Byte, &[]),
        Err(GlError::InvalidValue)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.new_list(3, ListMode::Compile),
        Err(GlError::InvalidOperation)
    );
    gl.end().unwrap();
    // A compiled command's error is recorded when the list runs.
    let _ = gl.get_error();
    gl.new_list(4, ListMode::Compile).unwrap();
    gl.list_command(|gl| {
        let _ = gl.viewport(0, 0, -1, 1);
    });
    gl.end_list().unwrap();
    assert_eq!(gl.get_error(), None);
    gl.call_list(4);
    assert_eq!(gl.get_error(), Some(GlError::InvalidValue));
}

// §5.4: names, glCallLists with a base, the nesting limit.
#[test]
fn names_base_and_nesting() {
    let mut gl = Context::new(4, 4).unwrap();
    let first = gl.gen_lists(4).unwrap();
    assert_eq!(first, 1);
    assert!(gl.is_list(4) && !gl.is_list(5));
    for k in 1..=4u32 {
        gl.new_list(k, ListMode::Compile).unwrap();
        gl.list_command(move |gl| {
            let _ = gl.translatef(k as f32, 0.0, 0.0);
        });
        gl.end_list().unwrap();
    }
    gl.list_base(2);
    gl.call_lists(3, ListNameType::UnsignedByte, &[0, 1, 2, 3])
        .unwrap();
    assert_eq!(gl.state().modelview.top().w_axis.x, 2.0 + 3.0 + 4.0);
    assert_eq!(gl.display_lists().base(), 2);
    gl.delete_lists(1, 4).unwrap();
    assert!(!gl.is_list(1));
    gl.load_identity().unwrap();
    gl.new_list(9, ListMode::Compile).unwrap();
    gl.list_command(|gl| {
        let _ = gl.translatef(1.0, 0.0, 0.0);
    });
    gl.list_command(|gl| gl.call_list(9));
    gl.end_list().unwrap();
    gl.call_list(9);
    assert_eq!(gl.state().modelview.top().w_axis.x, MAX_LIST_NESTING as f32);
}
