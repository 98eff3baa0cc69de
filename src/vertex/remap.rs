//! The index remap of an indexed draw's chunk: each distinct element the chunk names gets one
//! slot (so it is fetched, transformed and lit once), and the chunk's vertex sequence becomes
//! slots. The table is kept from chunk to chunk and draw to draw (a stamp per chunk instead
//! of clearing it), so steady drawing allocates nothing.

#[derive(Default)]
pub struct ChunkRemap {
    /// Per column index: the chunk it was last seen in, and its slot there.
    seen: Vec<(u32, u32)>,
    stamp: u32,
    /// The chunk's distinct column indices, in order of first use (slot order).
    ids: Vec<usize>,
}

impl ChunkRemap {
    /// Appends the slots of `elements` (column indices) to `slots`; returns the distinct
    /// column indices, slot by slot.
    pub fn chunk(&mut self, elements: &[u32], slots: &mut Vec<u32>) -> &[usize] {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // After 2^32 chunks a stamp could repeat: start the table afresh.
            self.seen.clear();
            self.stamp = 1;
        }
        self.ids.clear();
        slots.reserve(elements.len());
        for &e in elements {
            let e = e as usize;
            if e >= self.seen.len() {
                self.seen.resize(e + 1, (0, 0));
            }
            let s = &mut self.seen[e];
            if s.0 != self.stamp {
                *s = (self.stamp, self.ids.len() as u32);
                self.ids.push(e);
            }
            slots.push(s.1);
        }
        &self.ids
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_distinct_element_gets_one_slot_per_chunk() {
        let mut r = ChunkRemap::default();
        let mut slots = Vec::new();
        assert_eq!(r.chunk(&[5, 2, 5, 7, 2], &mut slots), &[5, 2, 7]);
        assert_eq!(slots, [0, 1, 0, 2, 1]);
        // The next chunk starts afresh: its slots count from 0 again.
        slots.clear();
        assert_eq!(r.chunk(&[7, 9, 7], &mut slots), &[7, 9]);
        assert_eq!(slots, [0, 1, 0]);
    }
}
