//! glBitmap's fragments (section 3.7): a fragment at window (x + i, y + j) for every bit that
//! is 1 in column i of row j, all with the raster position's depth and colour.

use glam::Vec4;

use super::fragment::{FragmentOps, FragmentProbe};

/// Where a bitmap lands and what its fragments carry; its rows are in a side table of the
/// raster queue (`BitmapPlacement::rows` bytes from `bits`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BitmapPlacement {
    /// The window pixel of the bitmap's lower-left bit: (⌊x_r − x_o⌋, ⌊y_r − y_o⌋).
    pub x: i32,
    pub y: i32,
    pub width: u32,
    pub height: u32,
    pub z: f64,
    /// The raster colour (fog already applied, as for points).
    pub color: Vec4,
    /// Offset of the rows in the queue's bitmap side table.
    pub bits: u32,
}

impl BitmapPlacement {
    /// Bytes per row: ⌈width / 8⌉, most significant bit leftmost.
    pub fn stride(&self) -> usize {
        (self.width as usize).div_ceil(8)
    }

    /// Bytes of all rows.
    pub fn len(&self) -> usize {
        self.stride() * self.height as usize
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The fragments of the bitmap `b` whose rows (bottom first) are `rows`, inside `ops.rect`.
pub fn rasterize_bitmap(
    b: &BitmapPlacement,
    rows: &[u8],
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
) {
    let r = ops.rect;
    let stride = b.stride();
    let (x0, y0) = (b.x as i64, b.y as i64);
    let j0 = (r.y0 as i64 - y0).max(0);
    let j1 = (r.y1 as i64 - y0).min(b.height as i64);
    let i0 = (r.x0 as i64 - x0).max(0);
    let i1 = (r.x1 as i64 - x0).min(b.width as i64);
    for j in j0..j1 {
        let row = &rows[j as usize * stride..(j as usize + 1) * stride];
        for i in i0..i1 {
            if row[i as usize / 8] & (0x80 >> (i % 8)) != 0 {
                ops.fragment((x0 + i) as i32, (y0 + j) as i32, b.z, b.color);
            }
        }
    }
}
