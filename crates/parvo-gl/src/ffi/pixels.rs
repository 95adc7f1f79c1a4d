//! Pixel transfer entry points: glPixelStore (GL 1.5 §3.6.1, §4.3.2) and
//! glReadPixels (§4.3.2).

use super::binding::OsContext;
use super::{fail, refuse_in_begin, with_gl};
use crate::gl::*;
use crate::{GlError, PixelStoreParam};
use parvo::texture::{PixelFormat, PixelStore, PixelType};
use std::ffi::c_void;

/// The bytes a `width` x `height` image of `format`/`ty` spans in client
/// memory under `store` (GL 1.5 §3.6.4): from the start of the buffer to
/// the end of the last pixel of the last row (the last row's padding is not
/// needed). 0 for an empty image, or for a format the packed type does not
/// take (the command then records GL_INVALID_OPERATION without touching
/// memory).
pub(crate) fn client_image_bytes(
    store: &PixelStore,
    width: GLsizei,
    height: GLsizei,
    format: PixelFormat,
    ty: PixelType,
) -> usize {
    if width <= 0 || height <= 0 {
        return 0;
    }
    store
        .layout(width as u32, height as u32, format, ty)
        .map_or(0, |l| l.needed)
}

/// The bytes a `w` x `h` x `d` image spans in client memory under `store`
/// and the image modes `modes` (GL 1.5 §3.8.1): (SKIP_IMAGES + d − 1)
/// slices of IMAGE_HEIGHT rows (the height when 0), then one slice as
/// [`client_image_bytes`] measures it. 0 for an empty image.
pub(crate) fn client_volume_bytes(
    store: &PixelStore,
    modes: &crate::context::StoreModes,
    size: [u32; 3],
    format: PixelFormat,
    ty: PixelType,
) -> usize {
    let [w, h, d] = size.map(|v| v.min(GLsizei::MAX as u32) as GLsizei);
    let one = client_image_bytes(store, w, h, format, ty);
    if one == 0 || d <= 0 {
        return 0;
    }
    let rows = if modes.image_height > 0 {
        modes.image_height as u128
    } else {
        h as u128
    };
    let row = store
        .layout(w as u32, 1, format, ty)
        .map_or(0, |l| l.row_stride as u128);
    let skipped = (modes.skip_images as u128 + d as u128 - 1) * rows * row;
    usize::try_from(skipped + one as u128).unwrap_or(usize::MAX)
}

/// The glPixelStore of `pname` with `value`.
fn pixel_store(os: &mut OsContext, pname: GLenum, value: GLint) {
    if refuse_in_begin(os) {
        return;
    }
    use PixelStoreParam::*;
    let (pack, param) = match pname {
        GL_PACK_ALIGNMENT => (true, Alignment),
        GL_PACK_ROW_LENGTH => (true, RowLength),
        GL_PACK_SKIP_ROWS => (true, SkipRows),
        GL_PACK_SKIP_PIXELS => (true, SkipPixels),
        GL_UNPACK_ALIGNMENT => (false, Alignment),
        GL_UNPACK_ROW_LENGTH => (false, RowLength),
        GL_UNPACK_SKIP_ROWS => (false, SkipRows),
        GL_UNPACK_SKIP_PIXELS => (false, SkipPixels),
        GL_PACK_SWAP_BYTES => (true, SwapBytes),
        GL_PACK_LSB_FIRST => (true, LsbFirst),
        GL_PACK_IMAGE_HEIGHT => (true, ImageHeight),
        GL_PACK_SKIP_IMAGES => (true, SkipImages),
        GL_UNPACK_SWAP_BYTES => (false, SwapBytes),
        GL_UNPACK_LSB_FIRST => (false, LsbFirst),
        GL_UNPACK_IMAGE_HEIGHT => (false, ImageHeight),
        GL_UNPACK_SKIP_IMAGES => (false, SkipImages),
        _ => return fail(os, GlError::InvalidEnum),
    };
    let _ = os.gl.pixel_store(pack, param, value);
}

/// `glPixelStorei`: GL_INVALID_ENUM for an unknown mode, GL_INVALID_VALUE
/// for a negative value or an alignment other than 1, 2, 4, 8.
#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_gl((), |os| pixel_store(os, pname, param))
}

/// `glPixelStoref`: as glPixelStorei, the value rounded to an integer.
#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    with_gl((), |os| pixel_store(os, pname, param.round() as GLint))
}

/// `glReadPixels`: the colour of a window rectangle, packed with the pack
/// modes. Also copies the picture into the OSMesa buffer. NULL `pixels`
/// reads nothing.
///
/// # Safety
/// `pixels` must be NULL or have room for the rectangle as the pack modes
/// lay it out.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *mut c_void,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        if format == GL_STENCIL_INDEX {
            // SAFETY: as the contract says, for one value per pixel.
            return unsafe { read_stencil(os, [x, y, width, height], ty, pixels) };
        }
        let Some(f) = super::decode::<PixelFormat>(os, format) else {
            return;
        };
        let Some(t) = super::raster_pos::data_type(ty) else {
            return fail(os, GlError::InvalidEnum);
        };
        if width < 0 || height < 0 {
            return fail(os, GlError::InvalidValue);
        }
        os.sync_to_client();
        if pixels.is_null() {
            return;
        }
        let len = client_image_bytes(&os.gl.state().pack, width, height, f, t);
        // SAFETY: the caller's memory has room for `len` bytes (the
        // rectangle under the pack modes), per the contract.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), len) };
        let _ = os.gl.read_pixels_as(x, y, width, height, f, t, out);
    })
}

/// glReadPixels(GL_STENCIL_INDEX): GL_INVALID_ENUM for an unknown type
/// (GL_BITMAP included), GL_INVALID_OPERATION without a stencil buffer.
///
/// # Safety
/// `pixels` must be NULL or have room for the rectangle's values as the
/// pack modes lay them out.
unsafe fn read_stencil(
    os: &mut super::binding::OsContext,
    rect: [GLint; 4],
    ty: GLenum,
    pixels: *mut c_void,
) {
    let Some(t) = super::raster_pos::data_type(ty) else {
        return fail(os, GlError::InvalidEnum);
    };
    if pixels.is_null() || rect[2] < 0 || rect[3] < 0 {
        if rect[2] < 0 || rect[3] < 0 {
            fail(os, GlError::InvalidValue);
        }
        return;
    }
    let len = client_image_bytes(
        &os.gl.state().pack,
        rect[2],
        rect[3],
        PixelFormat::Luminance,
        t,
    );
    // SAFETY: the caller's memory has room for `len` bytes, per the contract.
    let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), len) };
    let _ = os.gl.read_stencil_pixels(rect, t, out);
}

/// `glGetTexImage` (GL 1.5 §6.1.4): a level of the bound 2D texture,
/// packed with the pack modes. GL_INVALID_ENUM for another target or an
/// unknown format or type, GL_INVALID_VALUE for a bad level. NULL `pixels`
/// reads nothing.
///
/// # Safety
/// `pixels` must be NULL or have room for the level as the pack modes
/// lay it out.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *mut c_void,
) {
    with_gl((), |os| {
        if refuse_in_begin(os) {
            return;
        }
        let target = match target {
            GL_TEXTURE_1D => crate::TextureTarget::Texture1D,
            GL_TEXTURE_2D => crate::TextureTarget::Texture2D,
            GL_TEXTURE_3D => crate::TextureTarget::Texture3D,
            _ => return fail(os, GlError::InvalidEnum),
        };
        let Some(f) = super::decode::<PixelFormat>(os, format) else {
            return;
        };
        let Some(t) = super::raster_pos::data_type(ty) else {
            return fail(os, GlError::InvalidEnum);
        };
        let max_level = match target {
            crate::TextureTarget::Texture3D => parvo::texture::MAX_3D_LEVELS as GLint - 1,
            _ => 14,
        };
        let [w, h, d] = match os.gl.tex_level_extent(target, level) {
            Some(s) => s,
            None if !(0..=max_level).contains(&level) => return fail(os, GlError::InvalidValue),
            None => return,
        };
        if pixels.is_null() {
            return;
        }
        let s = os.gl.state();
        let len = client_volume_bytes(&s.pack, &s.pixels.pack_modes, [w, h, d], f, t);
        // SAFETY: room for the level under the pack modes, per the contract.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), len) };
        let _ = os.gl.get_tex_image(target, level, f, t, out);
    })
}

exports! {
    glPixelStorei,
    glPixelStoref,
    glReadPixels,
    glGetTexImage,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(alignment: u32, row_length: u32, skip_pixels: u32, skip_rows: u32) -> PixelStore {
        PixelStore {
            alignment,
            row_length,
            skip_rows,
            skip_pixels,
        }
    }

    // GL 1.5 §3.6.4: rows padded to the alignment; the last row unpadded.
    #[test]
    fn image_size_follows_3_6_4() {
        let rgb = PixelFormat::Rgb;
        let ub = PixelType::UnsignedByte;
        assert_eq!(
            client_image_bytes(&store(4, 0, 0, 0), 5, 2, rgb, ub),
            16 + 15
        );
        assert_eq!(client_image_bytes(&store(1, 0, 0, 0), 5, 2, rgb, ub), 30);
        assert_eq!(
            client_image_bytes(&store(4, 8, 1, 1), 2, 2, rgb, ub),
            24 + 3 + 24 + 6
        );
        assert_eq!(
            client_image_bytes(
                &store(8, 0, 0, 0),
                3,
                3,
                PixelFormat::Rgba,
                PixelType::Float
            ),
            2 * 48 + 48
        );
        assert_eq!(client_image_bytes(&store(4, 0, 0, 0), 0, 9, rgb, ub), 0);
    }
}
