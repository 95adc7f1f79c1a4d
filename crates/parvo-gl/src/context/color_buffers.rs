//! The colour buffers a context draws into and reads from: glDrawBuffer
//! (GL 1.5 §4.2.1) and glReadBuffer (§4.3.2).
//!
//! A parvo context has one colour buffer, the front left one: it is single
//! buffered, mono and has no auxiliary buffers (GL_DOUBLEBUFFER and
//! GL_STEREO are false, GL_AUX_BUFFERS is 0), as an OSMesa context is. So
//! glDrawBuffer accepts GL_NONE and the names that include the front left
//! buffer (GL_FRONT, GL_LEFT, GL_FRONT_LEFT, GL_FRONT_AND_BACK) and refuses
//! the others with GL_INVALID_OPERATION, as the spec says for a buffer the
//! context does not have; glReadBuffer does the same without GL_NONE and
//! GL_FRONT_AND_BACK, which GL 1.5 does not list for it (GL_INVALID_ENUM).
//! Mesa 22's OSMesa also accepts GL_BACK and GL_BACK_LEFT although it
//! reports GL_DOUBLEBUFFER false; parvo follows the spec.
//!
//! Drawing with GL_NONE writes no colour (glClear's colour included);
//! depth is written as usual. Reading needs no switch: every name
//! glReadBuffer accepts names the one buffer.

use super::{Context, GlError, GlResult};

/// A colour buffer name, as glDrawBuffer and glReadBuffer take them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorBuffer {
    /// GL_NONE: no colour buffer.
    None,
    /// GL_FRONT_LEFT.
    FrontLeft,
    /// GL_FRONT_RIGHT.
    FrontRight,
    /// GL_BACK_LEFT.
    BackLeft,
    /// GL_BACK_RIGHT.
    BackRight,
    /// GL_FRONT: the front left and right buffers.
    Front,
    /// GL_BACK: the back left and right buffers.
    Back,
    /// GL_LEFT: the front and back left buffers.
    Left,
    /// GL_RIGHT: the front and back right buffers.
    Right,
    /// GL_FRONT_AND_BACK: all four.
    FrontAndBack,
    /// GL_AUX0 + i: auxiliary buffer i.
    Aux(u32),
}

impl ColorBuffer {
    /// Whether the name includes the front left buffer, the one a parvo
    /// context has.
    pub fn includes_front_left(self) -> bool {
        matches!(
            self,
            ColorBuffer::FrontLeft
                | ColorBuffer::Front
                | ColorBuffer::Left
                | ColorBuffer::FrontAndBack
        )
    }
}

/// The glDrawBuffer and glReadBuffer selections.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ColorBuffers {
    /// GL_DRAW_BUFFER (initially GL_FRONT in a single-buffered context).
    pub draw: ColorBuffer,
    /// GL_READ_BUFFER (initially GL_FRONT in a single-buffered context).
    pub read: ColorBuffer,
}

impl Default for ColorBuffers {
    fn default() -> ColorBuffers {
        ColorBuffers {
            draw: ColorBuffer::Front,
            read: ColorBuffer::Front,
        }
    }
}

impl ColorBuffers {
    /// Whether drawing writes colour at all (the draw buffer is not GL_NONE).
    pub fn draws_color(&self) -> bool {
        self.draw != ColorBuffer::None
    }
}

impl Context {
    /// glDrawBuffer: GL_INVALID_OPERATION for a buffer the context does not
    /// have (anything but GL_NONE and the names including the front left
    /// buffer).
    pub fn draw_buffer(&mut self, buffer: ColorBuffer) -> GlResult {
        self.command(|c| {
            if buffer != ColorBuffer::None && !buffer.includes_front_left() {
                return Err(GlError::InvalidOperation);
            }
            c.state.color_buffers.draw = buffer;
            Ok(())
        })
    }

    /// glReadBuffer: GL_INVALID_ENUM for GL_NONE and GL_FRONT_AND_BACK (not
    /// sources in GL 1.5), GL_INVALID_OPERATION for a buffer the context
    /// does not have.
    pub fn read_buffer(&mut self, buffer: ColorBuffer) -> GlResult {
        self.command(|c| {
            match buffer {
                ColorBuffer::None | ColorBuffer::FrontAndBack => return Err(GlError::InvalidEnum),
                b if !b.includes_front_left() => return Err(GlError::InvalidOperation),
                _ => {}
            }
            c.state.color_buffers.read = buffer;
            Ok(())
        })
    }
}
