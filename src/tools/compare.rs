//! `softgl compare`: how far one picture is from another, and whether that is within a
//! tolerance — a largest per-channel difference a pixel may have (`level`) and the share of
//! pixels allowed beyond it. Used by `softgl grade` for every submission.

use std::path::Path;

use image::{Rgb, RgbImage};
use serde::{Deserialize, Serialize};

/// `softgl compare`'s exit status when the pictures differ beyond the tolerance (within: 0).
pub const EXIT_DIFFERS: i32 = 1;
/// … and when a picture cannot be read.
pub const EXIT_UNREADABLE: i32 = 2;

/// What counts as the same picture.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    /// Largest channel difference (in 8-bit levels) of a pixel that counts as equal.
    pub level: u8,
    /// Largest share of pixels, in percent, that may differ by more than `level`.
    pub share_percent: f64,
}

impl Default for Tolerance {
    /// Two levels (rounding differences between renderers) on at most 0.5 % of the pixels
    /// (edge pixels where a tie went the other way).
    fn default() -> Self {
        Tolerance {
            level: 2,
            share_percent: 0.5,
        }
    }
}

/// The figures of one comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    pub expected_size: [u32; 2],
    pub actual_size: [u32; 2],
    pub size_mismatch: bool,
    /// Pixels compared: those of the larger extent of both; a pixel one picture lacks is
    /// 255 levels off.
    pub pixels: u64,
    /// Largest difference of any channel of any pixel.
    pub max_error: u8,
    /// Mean difference over all channels of all pixels.
    pub mean_error: f64,
    /// Percent of pixels with a channel more than 1 level off.
    pub percent_over_1: f64,
    /// Percent of pixels with a channel more than `tolerance.level` off.
    pub percent_over_level: f64,
    pub tolerance: Tolerance,
    /// Same size, and `percent_over_level` within `tolerance.share_percent`.
    pub within_tolerance: bool,
}

impl Comparison {
    /// One line for people.
    pub fn summary(&self) -> String {
        let verdict = if self.within_tolerance {
            "within tolerance"
        } else {
            "DIFFERS"
        };
        let size = if self.size_mismatch {
            format!(
                "; sizes differ: expected {}x{}, actual {}x{}",
                self.expected_size[0],
                self.expected_size[1],
                self.actual_size[0],
                self.actual_size[1]
            )
        } else {
            String::new()
        };
        format!(
            "{verdict}: max {} levels, mean {:.4}, {:.3} % of pixels off by more than 1, {:.3} % \
             by more than {} (allowed {} %){size}",
            self.max_error,
            self.mean_error,
            self.percent_over_1,
            self.percent_over_level,
            self.tolerance.level,
            self.tolerance.share_percent
        )
    }
}

/// Reads a picture (PNG, PPM, BMP, GIF …) as 8-bit RGB.
pub fn load(path: &Path) -> Result<RgbImage, String> {
    image::open(path)
        .map(|i| i.to_rgb8())
        .map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// The largest channel difference at (x, y); 255 where one picture has no pixel.
fn pixel_error(expected: &RgbImage, actual: &RgbImage, x: u32, y: u32) -> (u8, u32) {
    let (Some(e), Some(a)) = (
        expected.get_pixel_checked(x, y),
        actual.get_pixel_checked(x, y),
    ) else {
        return (255, 3 * 255);
    };
    let d = |c: usize| e.0[c].abs_diff(a.0[c]);
    let (r, g, b) = (d(0), d(1), d(2));
    (r.max(g).max(b), r as u32 + g as u32 + b as u32)
}

pub fn compare(expected: &RgbImage, actual: &RgbImage, tolerance: Tolerance) -> Comparison {
    let w = expected.width().max(actual.width());
    let h = expected.height().max(actual.height());
    let (mut max, mut sum, mut over1, mut over_level) = (0u8, 0u64, 0u64, 0u64);
    for y in 0..h {
        for x in 0..w {
            let (m, s) = pixel_error(expected, actual, x, y);
            max = max.max(m);
            sum += s as u64;
            over1 += (m > 1) as u64;
            over_level += (m > tolerance.level) as u64;
        }
    }
    let pixels = w as u64 * h as u64;
    let percent = |n: u64| match pixels {
        0 => 0.0,
        p => 100.0 * n as f64 / p as f64,
    };
    let size_mismatch = expected.dimensions() != actual.dimensions();
    let percent_over_level = percent(over_level);
    Comparison {
        expected_size: [expected.width(), expected.height()],
        actual_size: [actual.width(), actual.height()],
        size_mismatch,
        pixels,
        max_error: max,
        mean_error: match pixels {
            0 => 0.0,
            p => sum as f64 / (3 * p) as f64,
        },
        percent_over_1: percent(over1),
        percent_over_level,
        tolerance,
        within_tolerance: !size_mismatch && percent_over_level <= tolerance.share_percent,
    }
}

/// A picture of where the two differ: `actual` greyed and dimmed, pixels beyond the
/// tolerance's level red, pixels more than 1 level off (within the level) yellow, pixels
/// only one picture has magenta.
pub fn diff_image(expected: &RgbImage, actual: &RgbImage, tolerance: Tolerance) -> RgbImage {
    let w = expected.width().max(actual.width());
    let h = expected.height().max(actual.height());
    RgbImage::from_fn(w, h, |x, y| {
        let (m, _) = pixel_error(expected, actual, x, y);
        let base = actual
            .get_pixel_checked(x, y)
            .or(expected.get_pixel_checked(x, y));
        match base {
            None => Rgb([255, 0, 255]),
            Some(_) if expected.get_pixel_checked(x, y).is_none() => Rgb([255, 0, 255]),
            Some(_) if actual.get_pixel_checked(x, y).is_none() => Rgb([255, 0, 255]),
            Some(_) if m > tolerance.level => Rgb([255, 0, 0]),
            Some(_) if m > 1 => Rgb([255, 220, 0]),
            Some(p) => {
                let grey = (p.0[0] as u32 * 3 + p.0[1] as u32 * 6 + p.0[2] as u32) / 10;
                let g = (grey / 3) as u8;
                Rgb([g, g, g])
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_counts_pixels_beyond_the_level() {
        let e = RgbImage::from_pixel(10, 10, Rgb([100, 100, 100]));
        let mut a = e.clone();
        a.put_pixel(0, 0, Rgb([103, 100, 100])); // beyond 2 levels
        a.put_pixel(1, 0, Rgb([100, 98, 100])); // 2: within
        let c = compare(&e, &a, Tolerance::default());
        assert_eq!((c.max_error, c.pixels), (3, 100));
        assert_eq!((c.percent_over_1, c.percent_over_level), (2.0, 1.0));
        assert!(!c.within_tolerance, "1 % is more than 0.5 %");
        let loose = Tolerance {
            level: 2,
            share_percent: 1.0,
        };
        assert!(compare(&e, &a, loose).within_tolerance);
        assert!((c.mean_error - 5.0 / 300.0).abs() < 1e-12);
        let d = diff_image(&e, &a, Tolerance::default());
        assert_eq!(d.get_pixel(0, 0).0, [255, 0, 0]);
        assert_eq!(d.get_pixel(1, 0).0, [255, 220, 0]);
    }

    #[test]
    fn a_size_mismatch_never_passes() {
        let e = RgbImage::from_pixel(10, 10, Rgb([0, 0, 0]));
        let a = RgbImage::from_pixel(10, 9, Rgb([0, 0, 0]));
        let everything = Tolerance {
            level: 255,
            share_percent: 100.0,
        };
        let c = compare(&e, &a, everything);
        assert!(c.size_mismatch && !c.within_tolerance);
        assert_eq!(c.max_error, 255);
        assert!((c.percent_over_1 - 10.0).abs() < 1e-12);
    }
}
