//! The image files the C programs write (format described in `tests/c/harness.h`).

/// Magic bytes that start every image in a program's output file.
const MAGIC: &[u8; 4] = b"PVIM";
/// Bytes of one image header: magic plus five little-endian `u32`s.
const HEADER_LEN: usize = 24;
/// Header flag bit: the image is written for inspection only, never compared.
const FLAG_NOT_COMPARED: usize = 1;

/// One image written by a C program: rows bottom first, `stride` bytes each.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Bytes per pixel (3 = RGB, 4 = RGBA).
    pub channels: usize,
    /// Bytes per row, at least `width * channels`; the rest is padding.
    pub stride: usize,
    /// Whether the image takes part in comparisons (see `FLAG_NOT_COMPARED`).
    pub compared: bool,
    /// `height * stride` bytes.
    pub data: Vec<u8>,
}

impl Image {
    /// Number of pixels.
    pub fn pixel_count(&self) -> usize {
        self.width * self.height
    }

    /// The `channels` bytes of pixel (x, y), y counted from the bottom row.
    pub fn pixel(&self, x: usize, y: usize) -> &[u8] {
        let start = y * self.stride + x * self.channels;
        &self.data[start..start + self.channels]
    }

    /// The padding bytes at the end of row y (empty when the rows are packed).
    pub fn padding(&self, y: usize) -> &[u8] {
        &self.data[y * self.stride + self.width * self.channels..(y + 1) * self.stride]
    }
}

fn read_u32(bytes: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]])
}

/// Parses a whole output file into its images, or says what is wrong with it.
pub fn parse_images(bytes: &[u8]) -> Result<Vec<Image>, String> {
    let mut images = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        if bytes.len() - at < HEADER_LEN || &bytes[at..at + 4] != MAGIC {
            return Err(format!(
                "image {} has no valid header at byte {at}",
                images.len()
            ));
        }
        let field = |i: usize| read_u32(bytes, at + 4 + 4 * i) as usize;
        let (width, height, channels, stride, flags) =
            (field(0), field(1), field(2), field(3), field(4));
        if !(1..=4).contains(&channels) || stride < width * channels {
            return Err(format!(
                "image {}: bad shape {width}x{height}x{channels}, stride {stride}",
                images.len()
            ));
        }
        let size = stride
            .checked_mul(height)
            .filter(|&size| size <= bytes.len() - at - HEADER_LEN)
            .ok_or_else(|| format!("image {} is truncated", images.len()))?;
        let data = bytes[at + HEADER_LEN..at + HEADER_LEN + size].to_vec();
        images.push(Image {
            width,
            height,
            channels,
            stride,
            compared: flags & FLAG_NOT_COMPARED == 0,
            data,
        });
        at += HEADER_LEN + size;
    }
    if images.is_empty() {
        return Err("the file holds no image".to_string());
    }
    Ok(images)
}

/// Parses a binary PPM (P6, maxval 255; `#` comments allowed in the header)
/// into an RGB image, rows bottom first like the harness images (PPM stores
/// the top row first).
pub fn parse_ppm(bytes: &[u8]) -> Result<Image, String> {
    let mut at = 0;
    // The next whitespace-separated header token, skipping comments.
    let mut token = || -> Result<String, String> {
        loop {
            while at < bytes.len() && bytes[at].is_ascii_whitespace() {
                at += 1;
            }
            if at < bytes.len() && bytes[at] == b'#' {
                while at < bytes.len() && bytes[at] != b'\n' {
                    at += 1;
                }
                continue;
            }
            break;
        }
        let start = at;
        while at < bytes.len() && !bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        if start == at {
            return Err("truncated PPM header".to_string());
        }
        Ok(String::from_utf8_lossy(&bytes[start..at]).into_owned())
    };
    if token()? != "P6" {
        return Err("not a binary PPM (P6)".to_string());
    }
    let mut number = || -> Result<usize, String> {
        let t = token()?;
        t.parse().map_err(|_| format!("bad PPM header field {t:?}"))
    };
    let (width, height, maxval) = (number()?, number()?, number()?);
    if maxval != 255 || width == 0 || height == 0 {
        return Err(format!("unsupported PPM {width}x{height}, maxval {maxval}"));
    }
    // Exactly one whitespace byte ends the header.
    let data_start = at + 1;
    let stride = width * 3;
    let size = stride * height;
    if bytes.len() < data_start + size {
        return Err(format!(
            "PPM {width}x{height} truncated: {} of {size} bytes",
            bytes.len().saturating_sub(data_start)
        ));
    }
    let rows = &bytes[data_start..data_start + size];
    let mut data = Vec::with_capacity(size);
    for y in (0..height).rev() {
        data.extend_from_slice(&rows[y * stride..(y + 1) * stride]);
    }
    Ok(Image {
        width,
        height,
        channels: 3,
        stride,
        compared: true,
        data,
    })
}
