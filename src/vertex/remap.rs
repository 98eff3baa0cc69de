//! The remaps that let a draw's chunk transform and light each distinct vertex once. The index
//! remap of an indexed draw's chunk: each distinct element the chunk names gets one
//! slot (so it is fetched, transformed and lit once), and the chunk's vertex sequence becomes
//! slots. The table is kept from chunk to chunk and draw to draw (a stamp per chunk instead
//! of clearing it), so steady drawing allocates nothing.
//!
//! The value remap does the same for a chunk that names no element twice (glDrawArrays), by
//! the fetched values: a mesh stored as a triangle list repeats each vertex's values several
//! times, and vertices with the same inputs get the same results, so lighting one of them
//! is lighting all of them.

use glam::{Vec3, Vec4};

use super::fetch::FetchedVertices;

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

/// The value remap of a chunk of fetched columns (`FetchedVertices`, no `elements`): one
/// slot per distinct vertex, two vertices being the same when every fetched column holds
/// the same bits for both (so -0.0 and 0.0 differ, and a NaN matches only its own bits).
/// Its table is kept from chunk to chunk.
#[derive(Default)]
pub struct ValueRemap {
    /// Open addressing, a power of two long: 0 for an empty bucket, else slot + 1.
    table: Vec<u32>,
    /// The chunk's distinct column indices, in order of first use (slot order).
    ids: Vec<usize>,
}

/// A chunk whose distinct vertices are more than this share of its vertices is drawn
/// without its remap: sharing so little saves less than the remap costs.
const WORTH: (usize, usize) = (7, 8);

impl ValueRemap {
    /// The slots of the vertices `ids` (column indices of `v`, `n` of them) appended to
    /// `slots`, and the distinct column indices slot by slot; None (and `slots` as it was)
    /// when the chunk shares too few vertices to be worth it.
    pub fn chunk(
        &mut self,
        v: &FetchedVertices,
        ids: impl Iterator<Item = usize>,
        n: usize,
        slots: &mut Vec<u32>,
    ) -> Option<&[usize]> {
        let position = v.position.as_deref()?;
        if n < 4 || n > u32::MAX as usize / 2 {
            return None;
        }
        let size = (2 * n).next_power_of_two();
        self.table.clear();
        self.table.resize(size, 0);
        self.ids.clear();
        let start = slots.len();
        slots.reserve(n);
        let mask = size - 1;
        for i in ids {
            let mut b = (hash(v, position, i) as usize) & mask;
            let slot = loop {
                match self.table[b] {
                    0 => {
                        self.table[b] = self.ids.len() as u32 + 1;
                        self.ids.push(i);
                        break self.ids.len() as u32 - 1;
                    }
                    s if same(v, position, self.ids[s as usize - 1], i) => break s - 1,
                    _ => b = (b + 1) & mask,
                }
            };
            slots.push(slot);
        }
        if self.ids.len() * WORTH.1 > n * WORTH.0 {
            slots.truncate(start);
            return None;
        }
        Some(&self.ids)
    }
}

/// One step of the row hash (a multiply-rotate mix: cheap, and spreads float bits well).
#[inline(always)]
fn mix(h: u64, word: u32) -> u64 {
    (h.rotate_left(5) ^ word as u64).wrapping_mul(0x517c_c1b7_2722_0a95)
}

fn mix4(h: u64, c: Vec4) -> u64 {
    c.to_array().iter().fold(h, |h, x| mix(h, x.to_bits()))
}

fn mix3(h: u64, c: Vec3) -> u64 {
    c.to_array().iter().fold(h, |h, x| mix(h, x.to_bits()))
}

/// The hash of vertex `i`'s fetched values (the bucket is its top bits' fold).
#[inline(always)]
fn hash(v: &FetchedVertices, position: &[Vec4], i: usize) -> u64 {
    let mut h = mix4(0, position[i]);
    if let Some(n) = &v.normal {
        h = mix3(h, n[i]);
    }
    if let Some(c) = &v.color {
        h = mix4(h, c[i]);
    }
    if let Some(e) = &v.edge {
        h = mix(h, e[i] as u32);
    }
    for t in v.tex_coord.iter().flatten() {
        h = mix4(h, t[i]);
    }
    if let Some(f) = &v.fog_coord {
        h = mix(h, f[i].to_bits());
    }
    if let Some(s) = &v.secondary {
        h = mix4(h, s[i]);
    }
    h ^ (h >> 29)
}

/// Whether vertices `a` and `b` hold the same bits in every fetched column.
fn same(v: &FetchedVertices, position: &[Vec4], a: usize, b: usize) -> bool {
    fn bits<const N: usize>(x: [f32; N]) -> [u32; N] {
        x.map(f32::to_bits)
    }
    let eq4 = |c: &[Vec4]| bits(c[a].to_array()) == bits(c[b].to_array());
    eq4(position)
        && v.normal
            .as_ref()
            .is_none_or(|c| bits(c[a].to_array()) == bits(c[b].to_array()))
        && v.color.as_deref().is_none_or(eq4)
        && v.edge.as_ref().is_none_or(|c| c[a] == c[b])
        && v.tex_coord.iter().flatten().all(|c| eq4(c))
        && v.fog_coord
            .as_ref()
            .is_none_or(|c| c[a].to_bits() == c[b].to_bits())
        && v.secondary.as_deref().is_none_or(eq4)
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

    #[test]
    fn vertices_with_the_same_bits_share_a_slot() {
        let p = |x: f32| Vec4::new(x, 1.0, 2.0, 1.0);
        let v = FetchedVertices {
            position: Some(vec![p(0.0), p(1.0), p(0.0), p(-0.0), p(0.0), p(f32::NAN)]),
            normal: Some(vec![Vec3::Z, Vec3::Z, Vec3::Z, Vec3::Z, Vec3::X, Vec3::Z]),
            ..Default::default()
        };
        let mut r = ValueRemap::default();
        let mut slots = vec![9];
        // Vertex 2 repeats vertex 0; 3 differs in the sign of zero, 4 in its normal, and the
        // NaN vertex, seen twice (5, then 5 again), matches its own bits.
        let ids = [0, 1, 2, 3, 4, 5, 5, 1];
        let got = r
            .chunk(&v, ids.into_iter(), ids.len(), &mut slots)
            .map(<[_]>::to_vec);
        assert_eq!(got, Some(vec![0, 1, 3, 4, 5]));
        assert_eq!(slots, [9, 0, 1, 0, 2, 3, 4, 4, 1]);
        // Five distinct of six is still worth it (at most 7 in 8 distinct).
        assert_eq!(r.chunk(&v, 0..6, 6, &mut slots), Some(&[0, 1, 3, 4, 5][..]));
        assert_eq!(slots.len(), 15);
        slots.truncate(9);
        // All distinct: not worth a remap, and the slots are left as they were.
        let v = FetchedVertices {
            position: Some((0..16).map(|k| p(k as f32)).collect()),
            ..Default::default()
        };
        assert!(r.chunk(&v, 0..16, 16, &mut slots).is_none());
        assert_eq!(slots.len(), 9);
    }
}
