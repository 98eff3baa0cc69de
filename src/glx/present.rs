//! Turning softgl's colour buffer (RGBA bytes, top row first) into the pixel words of an X
//! TrueColor visual: each channel shifted to where the visual's mask puts it.

/// The shift of an 8-bit channel mask (0xff << n); None for any other mask.
pub fn channel_shift(mask: u64) -> Option<u32> {
    let shift = mask.trailing_zeros();
    (shift <= 24 && mask == 0xff << shift).then_some(shift)
}

/// The shifts of a visual's red, green and blue masks, if each is 8 bits wide.
pub fn shifts(masks: [u64; 3]) -> Option<[u32; 3]> {
    Some([
        channel_shift(masks[0])?,
        channel_shift(masks[1])?,
        channel_shift(masks[2])?,
    ])
}

/// Packs RGBA pixels into `out`, one u32 per pixel (as many as both hold). The one
/// conversion both presentation paths use: XPutImage's buffer and MIT-SHM's segment.
pub fn pack(rgba: &[u8], shifts: [u32; 3], out: &mut [u32]) {
    for (word, p) in out.iter_mut().zip(rgba.chunks_exact(4)) {
        *word =
            (p[0] as u32) << shifts[0] | (p[1] as u32) << shifts[1] | (p[2] as u32) << shifts[2];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packs_into_the_visuals_channels() {
        let s = shifts([0xff0000, 0xff00, 0xff]).unwrap();
        let mut out = [0; 2];
        pack(&[1, 2, 3, 4, 250, 251, 252, 0], s, &mut out);
        assert_eq!(out, [0x010203, 0xfafbfc]);
        assert_eq!(shifts([0xff, 0xff00, 0xff0000]), Some([0, 8, 16]));
        assert_eq!(shifts([0xf800, 0x7e0, 0x1f]), None);
    }
}
