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
    /// Slot by slot, the key of its vertex.
    keys: Vec<Key>,
    /// The last chunk found not worth sharing, as `Look` sees it, and how many chunks that
    /// looked the same have been let through unhashed since.
    unshared: Option<(Look, u32)>,
}

/// How a chunk looks at a glance: its length and its first and last vertices' keys. A
/// program drawing one mesh again and again gives the same look each time.
type Look = (usize, Key, Key);

/// A chunk that looks like the last one not worth sharing is drawn unshared without hashing
/// it (which only costs lighting a few repeats, never a different picture), but every
/// `RECHECK`-th such chunk is hashed again, so a mesh whose values changed is seen.
const RECHECK: u32 = 16;

/// A vertex's position, normal and colour as bits (zeros for a column not fetched): what
/// most draws fetch, compared and hashed at once. Other columns are compared apart.
type Key = [u64; 6];

/// A chunk whose distinct vertices are more than this share of its vertices is drawn
/// without its remap: sharing so little saves less than the remap costs.
const WORTH: (usize, usize) = (7, 8);

impl ValueRemap {
    /// The slots of the vertices `ids` (column indices of `v`) appended to `slots`, and the
    /// distinct column indices slot by slot; None (and `slots` as it was) when the chunk
    /// shares too few vertices to be worth it.
    pub fn chunk(
        &mut self,
        v: &FetchedVertices,
        ids: impl Iterator<Item = usize> + Clone,
        slots: &mut Vec<u32>,
    ) -> Option<&[usize]> {
        let position = v.position.as_deref()?;
        let mut it = ids.clone();
        let first = it.next()?;
        let (n, last) = it.fold((1, first), |(n, _), i| (n + 1, i));
        if n < 4 || n > u32::MAX as usize / 2 {
            return None;
        }
        let (normal, color) = (v.normal.as_deref(), v.color.as_deref());
        let look = (
            n,
            key(position, normal, color, first),
            key(position, normal, color, last),
        );
        match &mut self.unshared {
            Some((seen, skipped)) if *seen == look && *skipped < RECHECK => {
                *skipped += 1;
                return None;
            }
            _ => self.unshared = None,
        }
        let others = v.edge.is_some()
            || v.tex_coord.iter().any(Option::is_some)
            || v.fog_coord.is_some()
            || v.secondary.is_some();
        let size = (2 * n).next_power_of_two();
        self.table.clear();
        self.table.resize(size, 0);
        self.ids.clear();
        self.keys.clear();
        let start = slots.len();
        slots.reserve(n);
        let mask = size - 1;
        for i in ids {
            let k = key(position, normal, color, i);
            let mut b = (hash(&k) as usize) & mask;
            let slot = loop {
                match self.table[b] {
                    0 => {
                        let s = self.ids.len() as u32;
                        self.table[b] = s + 1;
                        self.ids.push(i);
                        self.keys.push(k);
                        break s;
                    }
                    s if same_key(&self.keys[s as usize - 1], &k)
                        && (!others || same_others(v, self.ids[s as usize - 1], i)) =>
                    {
                        break s - 1
                    }
                    _ => b = (b + 1) & mask,
                }
            };
            slots.push(slot);
        }
        if self.ids.len() * WORTH.1 > n * WORTH.0 {
            slots.truncate(start);
            self.unshared = Some((look, 0));
            return None;
        }
        Some(&self.ids)
    }
}

#[inline(always)]
fn key(position: &[Vec4], normal: Option<&[Vec3]>, color: Option<&[Vec4]>, i: usize) -> Key {
    let bits = |x: f32| x.to_bits() as u64;
    let pair = |a: f32, b: f32| bits(a) | bits(b) << 32;
    let [px, py, pz, pw] = position[i].to_array();
    let [nx, ny, nz] = normal.map_or([0.0; 3], |c| c[i].to_array());
    let [cr, cg, cb, ca] = color.map_or([0.0; 4], |c| c[i].to_array());
    // (An absent column reads as +0.0 bits: every vertex of the draw alike.)
    [
        pair(px, py),
        pair(pz, pw),
        pair(nx, ny),
        pair(nz, cr),
        pair(cg, cb),
        bits(ca),
    ]
}

/// Whether two keys hold the same bits: the words' differences or-ed (no call to memcmp,
/// which comparing the arrays became).
#[inline(always)]
fn same_key(a: &Key, b: &Key) -> bool {
    a.iter().zip(b).fold(0, |d, (x, y)| d | (x ^ y)) == 0
}

/// The key's words each multiplied by an odd constant (independent products, no chain of
/// them), rotated apart and folded, then mixed so the bucket (the low bits) depends on every
/// bit of every word.
#[inline(always)]
fn hash(k: &Key) -> u64 {
    const K: u64 = 0x517c_c1b7_2722_0a95;
    let mut h = 0u64;
    for (j, &w) in k.iter().enumerate() {
        h ^= w.wrapping_mul(K).rotate_left(11 * j as u32);
    }
    let h = (h ^ h >> 32).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    h ^ h >> 29
}

/// Whether vertices `a` and `b` hold the same bits in the columns their keys leave out.
#[cold]
fn same_others(v: &FetchedVertices, a: usize, b: usize) -> bool {
    let eq4 =
        |c: &Vec<Vec4>| c[a].to_array().map(f32::to_bits) == c[b].to_array().map(f32::to_bits);
    v.edge.as_ref().is_none_or(|c| c[a] == c[b])
        && v.tex_coord.iter().flatten().all(eq4)
        && v.fog_coord
            .as_ref()
            .is_none_or(|c| c[a].to_bits() == c[b].to_bits())
        && v.secondary.as_ref().is_none_or(eq4)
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
    fn vertices_differing_in_any_column_get_slots_of_their_own() {
        let n = 8;
        let base = FetchedVertices {
            position: Some(vec![Vec4::ONE; n]),
            normal: Some(vec![Vec3::Z; n]),
            color: Some(vec![Vec4::ONE; n]),
            edge: Some(vec![true; n]),
            tex_coord: [
                Some(vec![Vec4::ZERO; n]),
                None,
                Some(vec![Vec4::ZERO; n]),
                None,
            ],
            fog_coord: Some(vec![0.5; n]),
            secondary: Some(vec![Vec4::ZERO; n]),
            elements: None,
        };
        let mut r = ValueRemap::default();
        let mut slots = Vec::new();
        assert_eq!(r.chunk(&base, 0..n, &mut slots), Some(&[0][..]));
        // Vertex 5 changed in one column at a time: it alone gets a second slot.
        let changes: [fn(&mut FetchedVertices); 8] = [
            |v| v.position.as_mut().unwrap()[5].w = 2.0,
            |v| v.normal.as_mut().unwrap()[5].y = 1e-30,
            |v| v.color.as_mut().unwrap()[5].z = 0.5,
            |v| v.edge.as_mut().unwrap()[5] = false,
            |v| v.tex_coord[2].as_mut().unwrap()[5].x = 1.0,
            |v| v.fog_coord.as_mut().unwrap()[5] = -0.5,
            |v| v.secondary.as_mut().unwrap()[5].w = 1.0,
            |v| v.tex_coord[0].as_mut().unwrap()[5].w = 3.0,
        ];
        for (k, change) in changes.iter().enumerate() {
            let mut v = base.clone();
            change(&mut v);
            slots.clear();
            assert_eq!(
                r.chunk(&v, 0..n, &mut slots),
                Some(&[0, 5][..]),
                "change {k}"
            );
            assert_eq!(slots, [0, 0, 0, 0, 0, 1, 0, 0], "change {k}");
        }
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
        let got = r.chunk(&v, ids.into_iter(), &mut slots).map(<[_]>::to_vec);
        assert_eq!(got, Some(vec![0, 1, 3, 4, 5]));
        assert_eq!(slots, [9, 0, 1, 0, 2, 3, 4, 4, 1]);
        // Five distinct of six is still worth it (at most 7 in 8 distinct).
        assert_eq!(r.chunk(&v, 0..6, &mut slots), Some(&[0, 1, 3, 4, 5][..]));
        assert_eq!(slots.len(), 15);
        slots.truncate(9);
        // All distinct: not worth a remap, and the slots are left as they were.
        let v = FetchedVertices {
            position: Some((0..16).map(|k| p(k as f32)).collect()),
            ..Default::default()
        };
        assert!(r.chunk(&v, 0..16, &mut slots).is_none());
        assert_eq!(slots.len(), 9);
    }

    #[test]
    fn a_mesh_not_worth_sharing_is_hashed_again_only_every_recheck() {
        let p = |x: f32| Vec4::new(x, 1.0, 2.0, 1.0);
        // 16 distinct vertices: not worth it.
        let distinct = FetchedVertices {
            position: Some((0..16).map(|k| p(k as f32)).collect()),
            ..Default::default()
        };
        // The same first and last vertices and length, but every interior vertex repeated:
        // worth sharing once it is looked at.
        let mut repeats = distinct.clone();
        for k in 1..15 {
            repeats.position.as_mut().unwrap()[k] = p(1.0);
        }
        let mut r = ValueRemap::default();
        let mut slots = Vec::new();
        assert!(r.chunk(&distinct, 0..16, &mut slots).is_none());
        // Looking the same, the next RECHECK chunks go unshared unhashed (slots untouched)…
        for _ in 0..RECHECK {
            assert!(r.chunk(&repeats, 0..16, &mut slots).is_none());
            assert!(slots.is_empty());
        }
        // …then one is hashed again and its sharing found.
        assert_eq!(r.chunk(&repeats, 0..16, &mut slots), Some(&[0, 1, 15][..]));
        assert_eq!(slots.len(), 16);
        // A chunk that looks different is hashed at once.
        slots.clear();
        assert!(r.chunk(&distinct, 0..16, &mut slots).is_none());
        assert_eq!(r.chunk(&repeats, 0..15, &mut slots), Some(&[0, 1][..]));
    }
}
