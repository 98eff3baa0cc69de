//! Selection (section 5.2): the name stack, the hit flag with the depth range of the
//! primitives that hit since the last record, and the hit records written into the
//! application's buffer.

use super::ClientBuffer;

/// GL_MAX_NAME_STACK_DEPTH (the spec's minimum, and Mesa's).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

#[derive(Default)]
pub struct Selection {
    pub buffer: ClientBuffer<u32>,
    /// Values written since GL_SELECT was entered (may exceed the buffer: overflow).
    written: usize,
    pub overflow: bool,
    /// Hit records written since GL_SELECT was entered.
    pub hits: u32,
    pub names: Vec<u32>,
    /// The smallest and largest window z of the primitives that hit since the last record
    /// (None: the hit flag is clear).
    hit: Option<(f64, f64)>,
}

/// A window z in [0, 1] as a hit record holds it: scaled to [0, 2³² − 1], rounded.
pub fn scaled_depth(z: f64) -> u32 {
    (z.clamp(0.0, 1.0) * u32::MAX as f64).round() as u32
}

impl Selection {
    /// Entering GL_SELECT: an empty buffer, no hit, an empty name stack.
    pub fn start(&mut self) {
        self.written = 0;
        self.overflow = false;
        self.hits = 0;
        self.names.clear();
        self.hit = None;
    }

    /// A primitive (or a valid raster position) at window depth `z` hit the view volume.
    pub fn hit(&mut self, z: f64) {
        let (lo, hi) = self.hit.unwrap_or((z, z));
        self.hit = Some((lo.min(z), hi.max(z)));
    }

    /// Writes the hit record if the hit flag is set (before the name stack changes, and
    /// when GL_SELECT is left), and clears the flag.
    pub fn write_record(&mut self) {
        let Some((lo, hi)) = self.hit.take() else {
            return;
        };
        self.put(self.names.len() as u32);
        self.put(scaled_depth(lo));
        self.put(scaled_depth(hi));
        for i in 0..self.names.len() {
            self.put(self.names[i]);
        }
        self.hits += 1;
    }

    fn put(&mut self, v: u32) {
        match self.buffer.get_mut(self.written) {
            Some(slot) => *slot = v,
            None => self.overflow = true,
        }
        self.written += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depths_scale_to_the_full_unsigned_range() {
        assert_eq!(scaled_depth(0.0), 0);
        assert_eq!(scaled_depth(1.0), u32::MAX);
        assert_eq!(scaled_depth(0.5), 2147483648);
    }

    #[test]
    fn a_record_holds_the_names_and_the_depth_range_of_its_hits() {
        let mut s = Selection {
            buffer: ClientBuffer::Owned(vec![0; 6]),
            ..Default::default()
        };
        s.start();
        s.write_record();
        assert_eq!(s.hits, 0, "no hit: no record");
        s.names.extend([7, 9]);
        s.hit(0.75);
        s.hit(0.25);
        s.write_record();
        assert_eq!(s.hits, 1);
        assert_eq!(
            &s.buffer[..5],
            &[2, scaled_depth(0.25), scaled_depth(0.75), 7, 9]
        );
        assert!(!s.overflow);
        s.hit(0.5);
        s.write_record();
        assert!(s.overflow, "the second record does not fit in 6 values");
    }
}
