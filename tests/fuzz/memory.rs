//! The memory the fuzzer hands to softgl: every buffer has guard bytes on both sides, checked
//! after the calls that could write there, so a write outside a buffer is seen at once.

pub const GUARD: usize = 64;
const GUARD_BYTE: u8 = 0xA5;

/// Bytes of each fixed buffer: room for any array, image or map the vocabulary's bounded
/// sizes can describe (e.g. a 3D image of 8×8×4 RGBA floats with row length 32, image height
/// 32 and skips).
pub const BIG: usize = 256 * 1024;

/// The fixed buffers: 0–5 hold floats (array data, images, bitmaps), 6–8 hold indices below
/// 64 as GLubyte, GLushort and GLuint.
pub const FLOAT_BUFFERS: usize = 6;
pub const INDEX8: usize = 6;
pub const INDEX16: usize = 7;
pub const INDEX32: usize = 8;
pub const BUFFERS: usize = 9;

/// An 8-byte-aligned allocation of `len` bytes between two guards.
pub struct Guarded {
    words: Vec<u64>,
    len: usize,
}

impl Guarded {
    pub fn zeroed(len: usize) -> Guarded {
        let total = (GUARD + len + GUARD).div_ceil(8);
        let mut g = Guarded {
            words: vec![0; total],
            len,
        };
        let end = g.words.len() * 8;
        let bytes = g.all_mut();
        bytes[..GUARD].fill(GUARD_BYTE);
        bytes[GUARD + len..end].fill(GUARD_BYTE);
        g
    }

    pub fn from_bytes(data: &[u8]) -> Guarded {
        let mut g = Guarded::zeroed(data.len());
        g.data_mut().copy_from_slice(data);
        g
    }

    fn all(&self) -> &[u8] {
        // SAFETY: the words are plain memory; viewing them as bytes is always valid.
        unsafe { std::slice::from_raw_parts(self.words.as_ptr().cast(), self.words.len() * 8) }
    }

    fn all_mut(&mut self) -> &mut [u8] {
        // SAFETY: as above.
        unsafe {
            std::slice::from_raw_parts_mut(self.words.as_mut_ptr().cast(), self.words.len() * 8)
        }
    }

    pub fn data(&self) -> &[u8] {
        &self.all()[GUARD..GUARD + self.len]
    }

    pub fn data_mut(&mut self) -> &mut [u8] {
        let len = self.len;
        &mut self.all_mut()[GUARD..GUARD + len]
    }

    pub fn ptr(&mut self) -> *mut u8 {
        self.data_mut().as_mut_ptr()
    }

    /// Whether both guards still hold their pattern.
    pub fn intact(&self) -> bool {
        let all = self.all();
        all[..GUARD].iter().all(|&b| b == GUARD_BYTE)
            && all[GUARD + self.len..].iter().all(|&b| b == GUARD_BYTE)
    }
}

/// The value of float slot `i` of fixed buffer `id` (the C reproducer fills its buffers with
/// the same formula): a multiple of 1/50 in [−2, 2].
pub fn float_fill(id: usize, i: usize) -> f32 {
    (((i * 37 + id * 11) % 201) as i64 - 100) as f32 / 50.0
}

/// Index `i` of an index buffer: below 64, so every indexed draw stays inside the arrays.
pub fn index_fill(i: usize) -> u32 {
    ((i * 13) % 64) as u32
}

pub fn fixed_buffers() -> Vec<Guarded> {
    (0..BUFFERS)
        .map(|id| {
            let mut g = Guarded::zeroed(BIG);
            let data = g.data_mut();
            match id {
                INDEX8 => data
                    .iter_mut()
                    .enumerate()
                    .for_each(|(i, b)| *b = index_fill(i) as u8),
                INDEX16 => data
                    .chunks_exact_mut(2)
                    .enumerate()
                    .for_each(|(i, c)| c.copy_from_slice(&(index_fill(i) as u16).to_ne_bytes())),
                INDEX32 => data
                    .chunks_exact_mut(4)
                    .enumerate()
                    .for_each(|(i, c)| c.copy_from_slice(&index_fill(i).to_ne_bytes())),
                _ => data
                    .chunks_exact_mut(4)
                    .enumerate()
                    .for_each(|(i, c)| c.copy_from_slice(&float_fill(id, i).to_ne_bytes())),
            }
            g
        })
        .collect()
}

/// FNV-1a, folded over everything a sequence produced.
pub fn fold(hash: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(hash, |h, &b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}
