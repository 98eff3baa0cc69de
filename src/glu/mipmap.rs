//! gluScaleImage and the image work of gluBuild1DMipmaps / gluBuild2DMipmaps, on RGBA
//! groups (the C entry points in `ffi::glu` unpack and pack through the GL pixel store).
//!
//! What Mesa's GLU 9 does and softgl follows: gluBuild*Mipmaps first scales the image to a
//! power of two per side, the "nearest" one by Mesa's rule (the largest power of two not
//! above the size, or the next one up when the size's top two bits are both set: 5 → 4,
//! 6 → 8, 640 → 512, 768 → 1024), shrunk while the level-1 proxy reports no room; then halves
//! it level by level down to 1 × 1 with a 2 × 2 box filter, calling glTexImage for each.
//! Scaling is a box filter: each output pixel averages the input area it covers, partial
//! pixels weighted by the part covered (softgl's own code; Mesa filters in the client's type,
//! so its levels can differ from softgl's by rounding).

/// Mesa GLU's nearestPower: see the module comment. 0 for 0.
pub fn nearest_power(value: usize) -> usize {
    if value == 0 {
        return 0;
    }
    let mut v = value;
    let mut i = 1;
    loop {
        if v == 1 {
            return i;
        }
        if v == 3 {
            return i * 4;
        }
        v >>= 1;
        i *= 2;
    }
}

/// One axis of the box filter: for output index o of `n_out`, the input pixels with their
/// coverage weights (summing to 1).
fn footprint(o: usize, n_in: usize, n_out: usize) -> Vec<(usize, f32)> {
    let scale = n_in as f64 / n_out as f64;
    let (lo, hi) = (o as f64 * scale, (o + 1) as f64 * scale);
    let mut out = Vec::new();
    let mut i = lo.floor() as usize;
    while (i as f64) < hi && i < n_in {
        let cover = (hi.min(i as f64 + 1.0) - lo.max(i as f64)).max(0.0);
        if cover > 0.0 {
            out.push((i, (cover / scale) as f32));
        }
        i += 1;
    }
    out
}

/// Scales a w×h RGBA image to nw×nh (all ≥ 1) with the area-weighted box filter.
pub fn scale_rgba(src: &[[f32; 4]], w: usize, h: usize, nw: usize, nh: usize) -> Vec<[f32; 4]> {
    let xs: Vec<_> = (0..nw).map(|x| footprint(x, w, nw)).collect();
    let ys: Vec<_> = (0..nh).map(|y| footprint(y, h, nh)).collect();
    let mut out = Vec::with_capacity(nw * nh);
    for fy in &ys {
        for fx in &xs {
            let mut c = [0f32; 4];
            for &(y, wy) in fy {
                for &(x, wx) in fx {
                    let p = src[y * w + x];
                    (0..4).for_each(|k| c[k] += wx * wy * p[k]);
                }
            }
            out.push(c.map(|v| v.clamp(0.0, 1.0)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_power_follows_mesa() {
        let got: Vec<usize> = [1, 2, 3, 4, 5, 6, 7, 8, 640, 768, 1000]
            .map(nearest_power)
            .to_vec();
        assert_eq!(got, [1, 2, 4, 4, 4, 8, 8, 8, 512, 1024, 1024]);
    }

    #[test]
    fn box_scale_averages_covered_area() {
        // 3 → 2: output 0 covers input 0 and half of 1.
        let src = [[0.0; 4], [1.0; 4], [0.5; 4]];
        let out = scale_rgba(&src, 3, 1, 2, 1);
        assert!((out[0][0] - 1.0 / 3.0).abs() < 1e-6);
        assert!((out[1][0] - 2.0 / 3.0).abs() < 1e-6);
        // Enlarging replicates.
        let out = scale_rgba(&[[0.25; 4]], 1, 1, 3, 2);
        assert!(out.iter().all(|c| (c[0] - 0.25).abs() < 1e-6));
        assert_eq!(out.len(), 6);
    }
}
