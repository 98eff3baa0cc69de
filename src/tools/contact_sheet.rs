//! Contact sheets: many frames in one picture, in reading order, on a dark grid, each
//! labelled underneath (with GLUT's 8×13 bitmap font).

use std::path::{Path, PathBuf};

use image::{imageops, Rgb, RgbImage};

use crate::glut::fonts::{BitmapFont, FIXED_8_BY_13};

/// Largest side of one cell; bigger frames are scaled down to fit.
const MAX_CELL: u32 = 320;
const GAP: u32 = 4;
const BACKGROUND: Rgb<u8> = Rgb([40, 40, 40]);
const LABEL_COLOUR: Rgb<u8> = Rgb([230, 230, 230]);
/// The label font and the strip under each cell that holds one line of it.
const LABEL_FONT: &BitmapFont = &FIXED_8_BY_13;
const LABEL_STRIP: u32 = 15;

/// How the frames are arranged.
#[derive(Clone, Copy, Debug, Default)]
pub struct Layout {
    /// Frames per row (default: about the square root of the count).
    pub columns: Option<usize>,
    /// A label under each frame.
    pub labels: bool,
}

/// The PNG files of `dir`, sorted by name.
pub fn pngs_in(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    let mut files: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("png")))
        .collect();
    files.sort();
    Ok(files)
}

/// A frame's label: its file name without the extension.
pub fn label_of(frame: &Path) -> String {
    frame
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Writes one sheet of `frames` to `out`, labelled with their file names.
pub fn write(frames: &[PathBuf], out: &Path, layout: &Layout) -> Result<(), String> {
    let labels: Vec<String> = frames.iter().map(|f| label_of(f)).collect();
    write_labelled(frames, &labels, out, layout)
}

/// Writes one sheet of `frames` to `out`, `labels[k]` under frame k (when the layout has
/// labels), each frame scaled to fit a cell of at most 320 pixels a side.
pub fn write_labelled(
    frames: &[PathBuf],
    labels: &[String],
    out: &Path,
    layout: &Layout,
) -> Result<(), String> {
    if frames.is_empty() {
        return Err("no frames for the contact sheet".into());
    }
    let mut images = Vec::with_capacity(frames.len());
    for f in frames {
        let img = image::open(f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
        images.push(img.to_rgb8());
    }
    let cell_w = images.iter().map(|i| i.width()).max().unwrap_or(1);
    let cell_h = images.iter().map(|i| i.height()).max().unwrap_or(1);
    let scale = (MAX_CELL as f64 / cell_w.max(cell_h) as f64).min(1.0);
    let fit = |v: u32| ((v as f64 * scale).round() as u32).max(1);
    let (cell_w, cell_h) = (fit(cell_w), fit(cell_h));
    let strip = if layout.labels { LABEL_STRIP } else { 0 };
    let n = images.len();
    let columns = layout
        .columns
        .unwrap_or_else(|| (n as f64).sqrt().ceil() as usize)
        .clamp(1, n);
    let rows = n.div_ceil(columns);
    let sheet_w = GAP + columns as u32 * (cell_w + GAP);
    let sheet_h = GAP + rows as u32 * (cell_h + strip + GAP);
    let mut sheet = RgbImage::from_pixel(sheet_w, sheet_h, BACKGROUND);
    for (k, img) in images.iter().enumerate() {
        let thumb = if scale < 1.0 {
            imageops::resize(
                img,
                fit(img.width()),
                fit(img.height()),
                imageops::FilterType::Triangle,
            )
        } else {
            img.clone()
        };
        let (col, row) = ((k % columns) as u32, (k / columns) as u32);
        let cell_x = GAP + col * (cell_w + GAP);
        let cell_y = GAP + row * (cell_h + strip + GAP);
        let x = cell_x + (cell_w - thumb.width()) / 2;
        let y = cell_y + (cell_h - thumb.height()) / 2;
        imageops::replace(&mut sheet, &thumb, x as i64, y as i64);
        if let (true, Some(label)) = (layout.labels, labels.get(k)) {
            // The label's baseline sits 3 pixels above the strip's bottom.
            let baseline = (cell_y + cell_h + strip - 3) as i64;
            draw_text(&mut sheet, label, cell_x as i64, baseline, cell_w as i64);
        }
    }
    super::picture_format::save(&sheet, out)
}

/// Draws `text` left-aligned from `x` on `baseline` (image rows, top down), cut at `width`
/// pixels.
fn draw_text(img: &mut RgbImage, text: &str, x: i64, baseline: i64, width: i64) {
    let mut pen = x;
    for c in text.chars() {
        let Some(g) = LABEL_FONT.glyph(c as i32) else {
            continue;
        };
        if pen + g.advance as i64 > x + width {
            break;
        }
        let row_bytes = (g.width as usize).div_ceil(8);
        // Rows are stored bottom row first; row r sits yorig rows below the baseline at 0.
        for (r, row) in LABEL_FONT.rows(g).chunks(row_bytes.max(1)).enumerate() {
            let py = baseline + g.yorig as i64 - r as i64;
            for col in 0..g.width as usize {
                if row[col / 8] & (0x80 >> (col % 8)) == 0 {
                    continue;
                }
                let px = pen - g.xorig as i64 + col as i64;
                if px >= 0 && py >= 0 && (px as u32) < img.width() && (py as u32) < img.height() {
                    img.put_pixel(px as u32, py as u32, LABEL_COLOUR);
                }
            }
        }
        pen += g.advance as i64;
    }
}
