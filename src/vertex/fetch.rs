//! Vertex-array fetch (section 2.8): decodes array elements into positions, normals, colours
//! and edge flags. The C boundary hands over, per enabled array, a byte slice holding exactly
//! the elements a draw references (`element_span` says which bytes); everything here is safe
//! code over those slices, and reads nothing else.
//!
//! A draw's fetched data is kept per array, `None` for a disabled array: its vertices take
//! the current value when the data is drawn, which is what a display list needs (section 5.4:
//! pointers are dereferenced when the list is compiled, current values are taken at replay).

use glam::{Vec3, Vec4};

use crate::error::{GlError, GlResult};
use crate::state::arrays::{ArrayState, DataType};
use crate::state::normalized::ColorComponent;
use crate::texture::MAX_TEXTURE_UNITS;

/// Where elements `first..=last` of `a` lie in the application's memory: (address, length).
/// GL_INVALID_OPERATION for a NULL pointer (softgl's choice: no draw rather than a crash), and
/// GL_INVALID_VALUE if the range does not fit in the address space.
pub fn element_span(a: &ArrayState, first: usize, last: usize) -> GlResult<(usize, usize)> {
    if !a.pointer_is_usable() {
        return Err(GlError::invalid_operation(format!(
            "an enabled array has the pointer {:#x} (NULL, or an offset from it)",
            a.pointer
        )));
    }
    let beyond = || GlError::invalid_value("the array elements lie beyond the address space");
    let (start, len) = a.element_range(first, last).ok_or_else(beyond)?;
    let addr = a.pointer.checked_add(start).ok_or_else(beyond)?;
    if addr.checked_add(len).is_none() || len > isize::MAX as usize {
        return Err(beyond());
    }
    Ok((addr, len))
}

/// One array's elements `first..=last` as bytes, and how to decode them.
#[derive(Clone, Copy, Debug)]
pub struct ArrayView<'a> {
    bytes: &'a [u8],
    /// The element index of `bytes[0]`.
    first: usize,
    step: usize,
    size: usize,
    ty: DataType,
}

impl<'a> ArrayView<'a> {
    /// `bytes` holds elements from `first` on, laid out as `a` says (see `element_span`).
    pub fn new(bytes: &'a [u8], first: usize, a: &ArrayState) -> Self {
        ArrayView {
            bytes,
            first,
            step: a.step(),
            size: a.size,
            ty: a.ty,
        }
    }

    /// Element `i`'s components (unused ones 0). `normalized`: integers mapped to [−1, 1] /
    /// [0, 1] by table 2.9 (normals, colours), otherwise converted as they are. An element
    /// outside the view (which the boundary never asks for) reads as zeros.
    #[inline]
    fn components(&self, i: usize, normalized: bool) -> [f32; 4] {
        if self.ty == DataType::Float {
            if let Some(c) = self.floats(i) {
                return c;
            }
        }
        self.decoded(i, normalized)
    }

    /// `components` of a float array (the common layout), read whole: None where the element
    /// does not lie wholly inside the view (then `decoded` reads what there is).
    #[inline(always)]
    fn floats(&self, i: usize) -> Option<[f32; 4]> {
        Some(match self.size {
            3 => {
                let [x, y, z] = self.float_n::<3>(i)?;
                [x, y, z, 0.0]
            }
            4 => self.float_n::<4>(i)?,
            2 => {
                let [x, y] = self.float_n::<2>(i)?;
                [x, y, 0.0, 0.0]
            }
            1 => [self.float_n::<1>(i)?[0], 0.0, 0.0, 0.0],
            _ => return None,
        })
    }

    /// The first `N` components of element `i` of a float array, read whole (fixed-size
    /// reads, one bounds check an element): None where the element does not lie wholly
    /// inside the view.
    #[inline(always)]
    fn float_n<const N: usize>(&self, i: usize) -> Option<[f32; N]> {
        let base = i.wrapping_sub(self.first).wrapping_mul(self.step);
        let b = self.bytes.get(base..base.checked_add(4 * N)?)?;
        Some(std::array::from_fn(|k| {
            let at = 4 * k;
            f32::from_ne_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
        }))
    }

    /// `components`, one component at a time through `decode` (any type).
    fn decoded(&self, i: usize, normalized: bool) -> [f32; 4] {
        let mut out = [0.0; 4];
        let n = self.ty.size();
        let base = i.wrapping_sub(self.first).wrapping_mul(self.step);
        for (k, slot) in out.iter_mut().enumerate().take(self.size) {
            let at = base.wrapping_add(k * n);
            if let Some(b) = at.checked_add(n).and_then(|end| self.bytes.get(at..end)) {
                *slot = decode(b, self.ty, normalized);
            }
        }
        out
    }

    /// A position or texture coordinate: missing y and z are 0, missing w is 1.
    #[inline]
    fn coords(&self, i: usize) -> Vec4 {
        let c = self.components(i, false);
        match self.size {
            1 => Vec4::new(c[0], 0.0, 0.0, 1.0),
            2 => Vec4::new(c[0], c[1], 0.0, 1.0),
            3 => Vec4::new(c[0], c[1], c[2], 1.0),
            _ => Vec4::from_array(c),
        }
    }

    #[inline]
    fn normal(&self, i: usize) -> Vec3 {
        let c = self.components(i, true);
        Vec3::new(c[0], c[1], c[2])
    }

    /// A colour as glColor would store it: missing alpha 1, clamped, NaN made 0.
    #[inline]
    fn color(&self, i: usize) -> Vec4 {
        let mut c = Vec4::from_array(self.components(i, true));
        if self.size == 3 {
            c.w = 1.0;
        }
        Vec4::select(c.is_nan_mask(), Vec4::ZERO, c).clamp(Vec4::ZERO, Vec4::ONE)
    }

    fn edge(&self, i: usize) -> bool {
        self.components(i, false)[0] != 0.0
    }

    fn index(&self, i: usize) -> f32 {
        self.components(i, false)[0]
    }

    /// A fog coordinate, or a secondary colour (three components, alpha 1, clamped).
    fn fog_coord(&self, i: usize) -> f32 {
        self.components(i, false)[0]
    }
}

/// One component from exactly `ty.size()` bytes in the machine's byte order.
fn decode(b: &[u8], ty: DataType, normalized: bool) -> f32 {
    fn conv<T: ColorComponent + Into<f64>>(v: T, normalized: bool) -> f32 {
        if normalized {
            v.to_unit()
        } else {
            v.into() as f32
        }
    }
    // `b` has the right length (the caller sliced it so); a short one decodes as 0.
    macro_rules! read {
        ($t:ty) => {
            b.try_into()
                .map_or(0.0, |a| conv(<$t>::from_ne_bytes(a), normalized))
        };
    }
    match ty {
        DataType::Byte => read!(i8),
        DataType::UnsignedByte => read!(u8),
        DataType::Short => read!(i16),
        DataType::UnsignedShort => read!(u16),
        DataType::Int => read!(i32),
        DataType::UnsignedInt => read!(u32),
        DataType::Float => read!(f32),
        DataType::Double => read!(f64),
    }
}

/// The enabled arrays of one draw (None: disabled).
#[derive(Clone, Copy, Debug, Default)]
pub struct ArraySources<'a> {
    pub position: Option<ArrayView<'a>>,
    pub normal: Option<ArrayView<'a>>,
    pub color: Option<ArrayView<'a>>,
    pub edge: Option<ArrayView<'a>>,
    /// Each unit's texture coordinate array.
    pub tex_coord: [Option<ArrayView<'a>>; MAX_TEXTURE_UNITS],
    pub index: Option<ArrayView<'a>>,
    pub fog_coord: Option<ArrayView<'a>>,
    pub secondary: Option<ArrayView<'a>>,
}

/// What a draw dereferenced; `None` for a disabled array. The columns hold each element the
/// draw names once, in the order of first use; `elements` is the draw's vertex sequence as
/// indices into them (None: the columns are the sequence, as for glDrawArrays).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FetchedVertices {
    pub elements: Option<Vec<u32>>,
    /// None: the vertex array is disabled, so nothing is drawn.
    pub position: Option<Vec<Vec4>>,
    pub normal: Option<Vec<Vec3>>,
    pub color: Option<Vec<Vec4>>,
    pub edge: Option<Vec<bool>>,
    /// Each unit's texture coordinates (glClientActiveTexture + glTexCoordPointer).
    pub tex_coord: [Option<Vec<Vec4>>; MAX_TEXTURE_UNITS],
    pub fog_coord: Option<Vec<f32>>,
    pub secondary: Option<Vec<Vec4>>,
}

impl FetchedVertices {
    /// The number of vertices the draw specifies (repeats counted).
    pub fn len(&self) -> usize {
        match &self.elements {
            Some(e) if self.position.is_some() => e.len(),
            _ => self.position.as_ref().map_or(0, Vec::len),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Fetches the elements `indices` (in order, repeats allowed) from the arrays a draw uses,
/// each distinct element once (so that it is transformed and lit once: `elements` repeats
/// it). Colour indices are not fetched: softgl does not draw them.
pub fn fetch(src: &ArraySources, indices: &[usize]) -> FetchedVertices {
    let mut out = FetchedVertices::default();
    fetch_into(src, indices, &mut out);
    out
}

/// `fetch` into `out`, reusing its columns' allocations (a streamed draw's parts, and
/// draw after draw, fill the same ones).
pub fn fetch_into(src: &ArraySources, indices: &[usize], out: &mut FetchedVertices) {
    let unique = match distinct(indices) {
        Some((unique, elements)) => {
            out.elements = Some(elements);
            Some(unique)
        }
        None => {
            out.elements = None;
            None
        }
    };
    let used = unique.as_deref().unwrap_or(indices);
    refill_coords(&mut out.position, &src.position, used);
    refill_normals(&mut out.normal, &src.normal, used);
    refill(&mut out.color, &src.color, used, ArrayView::color);
    refill(&mut out.edge, &src.edge, used, ArrayView::edge);
    for (col, t) in out.tex_coord.iter_mut().zip(&src.tex_coord) {
        refill_coords(col, t, used);
    }
    refill(
        &mut out.fog_coord,
        &src.fog_coord,
        used,
        ArrayView::fog_coord,
    );
    refill(&mut out.secondary, &src.secondary, used, ArrayView::color);
}

/// The distinct values of `indices` in order of first use, and `indices` as positions in
/// that list; None when there is nothing to share (no value repeats, as in glDrawArrays'
/// ascending run) or the values are too spread out for a table.
fn distinct(indices: &[usize]) -> Option<(Vec<usize>, Vec<u32>)> {
    if indices.windows(2).all(|w| w[1] > w[0]) {
        return None;
    }
    let lo = *indices.iter().min()?;
    let span = indices.iter().max()? - lo + 1;
    if span > 4 * indices.len() + 1024 || indices.len() > u32::MAX as usize {
        return None;
    }
    let mut slot = vec![u32::MAX; span];
    let mut unique = Vec::new();
    let elements = indices
        .iter()
        .map(|&i| {
            let s = &mut slot[i - lo];
            if *s == u32::MAX {
                *s = unique.len() as u32;
                unique.push(i);
            }
            *s
        })
        .collect();
    (unique.len() < indices.len()).then_some((unique, elements))
}

/// `col` made `f` of every element in `indices` if the array is enabled (in the column's
/// allocation, if it has one), None otherwise.
#[inline(always)]
fn refill<'a, T>(
    col: &mut Option<Vec<T>>,
    v: &Option<ArrayView<'a>>,
    indices: &[usize],
    f: impl Fn(&ArrayView<'a>, usize) -> T,
) {
    match v {
        Some(v) => {
            let c = col.get_or_insert_with(Vec::new);
            c.clear();
            c.extend(indices.iter().map(|&i| f(v, i)));
        }
        None => *col = None,
    }
}

/// `refill` with `ArrayView::coords`, the loop compiled for the layout of float arrays of 2,
/// 3 or 4 components (the common ones), so that an element costs its reads alone.
fn refill_coords(col: &mut Option<Vec<Vec4>>, v: &Option<ArrayView<'_>>, indices: &[usize]) {
    let float = |n| v.is_some_and(|a| a.ty == DataType::Float && a.size == n);
    if float(3) {
        refill(col, v, indices, |a, i| match a.float_n::<3>(i) {
            Some([x, y, z]) => Vec4::new(x, y, z, 1.0),
            None => a.coords(i),
        })
    } else if float(4) {
        refill(col, v, indices, |a, i| {
            a.float_n::<4>(i)
                .map_or_else(|| a.coords(i), Vec4::from_array)
        })
    } else if float(2) {
        refill(col, v, indices, |a, i| match a.float_n::<2>(i) {
            Some([x, y]) => Vec4::new(x, y, 0.0, 1.0),
            None => a.coords(i),
        })
    } else {
        refill(col, v, indices, ArrayView::coords)
    }
}

/// `refill` with `ArrayView::normal`, float normals read by a loop of their own.
fn refill_normals(col: &mut Option<Vec<Vec3>>, v: &Option<ArrayView<'_>>, indices: &[usize]) {
    if v.is_some_and(|a| a.ty == DataType::Float && a.size == 3) {
        refill(col, v, indices, |a, i| {
            a.float_n::<3>(i)
                .map_or_else(|| a.normal(i), Vec3::from_array)
        })
    } else {
        refill(col, v, indices, ArrayView::normal)
    }
}

/// One element as glArrayElement dereferences it; `None` for a disabled array.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FetchedElement {
    pub position: Option<Vec4>,
    pub normal: Option<Vec3>,
    pub color: Option<Vec4>,
    pub edge: Option<bool>,
    pub tex_coord: [Option<Vec4>; MAX_TEXTURE_UNITS],
    pub index: Option<f32>,
    pub fog_coord: Option<f32>,
    pub secondary: Option<Vec4>,
}

pub fn fetch_element(src: &ArraySources, i: usize) -> FetchedElement {
    FetchedElement {
        position: src.position.map(|v| v.coords(i)),
        normal: src.normal.map(|v| v.normal(i)),
        color: src.color.map(|v| v.color(i)),
        edge: src.edge.map(|v| v.edge(i)),
        tex_coord: src.tex_coord.map(|t| t.map(|v| v.coords(i))),
        index: src.index.map(|v| v.index(i)),
        fog_coord: src.fog_coord.map(|v| v.fog_coord(i)),
        secondary: src.secondary.map(|v| v.color(i)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::arrays::{ClientArray, ClientArrays};

    fn state(size: i32, ty: DataType, stride: i32) -> ArrayState {
        let mut a = ClientArrays::default();
        a.set_pointer(ClientArray::Color, size, ty, stride, 8192)
            .unwrap();
        a.color
    }

    #[test]
    fn spans_cover_exactly_the_elements() {
        let a = state(3, DataType::Float, 24);
        assert_eq!(element_span(&a, 2, 5).unwrap(), (8192 + 48, 3 * 24 + 12));
        assert_eq!(element_span(&a, 0, 0).unwrap(), (8192, 12));
        let null = ArrayState { pointer: 0, ..a };
        assert!(element_span(&null, 0, 3).is_err());
        assert!(element_span(&a, 0, usize::MAX / 8).is_err());
    }

    #[test]
    fn integers_map_by_table_2_9() {
        let a = state(4, DataType::UnsignedByte, 0);
        let bytes = [255u8, 0, 51, 128, 0, 255, 0, 255];
        let v = ArrayView::new(&bytes, 0, &a);
        assert_eq!(v.color(0), Vec4::new(1.0, 0.0, 0.2, 128.0 / 255.0));
        let s = state(3, DataType::Short, 0);
        let b: Vec<u8> = [i16::MAX, i16::MIN, 0]
            .iter()
            .flat_map(|x| x.to_ne_bytes())
            .collect();
        let n = ArrayView::new(&b, 0, &s).normal(0);
        assert_eq!(n.x, 1.0);
        assert_eq!(n.y, -1.0);
        assert!((n.z - 1.0 / 65535.0).abs() < 1e-9);
    }

    #[test]
    fn views_start_at_their_first_element_and_never_read_outside() {
        let a = state(3, DataType::Float, 0);
        let b: Vec<u8> = [7.0f32, 8.0, 9.0]
            .iter()
            .flat_map(|x| x.to_ne_bytes())
            .collect();
        let v = ArrayView::new(&b, 5, &a);
        assert_eq!(v.coords(5), Vec4::new(7.0, 8.0, 9.0, 1.0));
        assert_eq!(v.coords(6), Vec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(v.coords(0), Vec4::new(0.0, 0.0, 0.0, 1.0));
    }

    #[test]
    fn float_loops_fetch_what_the_generic_decode_does() {
        // Elements 3..=6 of float arrays of 2, 3 and 4 components (stride 20), the view cut
        // inside element 6: the compiled loops must give `coords` / `normal`'s values,
        // a partly visible element included.
        let floats: Vec<f32> = (0..40).map(|k| k as f32 * 0.5 - 3.0).collect();
        let bytes: Vec<u8> = floats.iter().flat_map(|x| x.to_ne_bytes()).collect();
        let indices = [3, 4, 5, 6, 4, 3];
        for size in [2, 3, 4] {
            let mut a = ClientArrays::default();
            a.set_pointer(ClientArray::Vertex, size, DataType::Float, 20, 4096)
                .unwrap();
            a.set_pointer(ClientArray::Normal, 3, DataType::Float, 20, 4096)
                .unwrap();
            let cut = &bytes[..3 * 20 + 4 * size as usize - 2];
            let pos = ArrayView::new(cut, 3, &a.vertex);
            let nor = ArrayView::new(cut, 3, &a.normal);
            let src = ArraySources {
                position: Some(pos),
                normal: Some(nor),
                ..Default::default()
            };
            let got = fetch(&src, &indices);
            let order: Vec<usize> = match &got.elements {
                Some(e) => e.iter().map(|&k| [3, 4, 5, 6][k as usize]).collect(),
                None => indices.to_vec(),
            };
            let want_pos: Vec<Vec4> = [3, 4, 5, 6].iter().map(|&i| pos.coords(i)).collect();
            let want_nor: Vec<Vec3> = [3, 4, 5, 6].iter().map(|&i| nor.normal(i)).collect();
            assert_eq!(got.position.as_deref(), Some(&want_pos[..]), "size {size}");
            assert_eq!(got.normal.as_deref(), Some(&want_nor[..]), "size {size}");
            assert_eq!(order, indices, "size {size}");
            // The cut element reads as the generic decode reads it: what lies in view.
            assert_eq!(want_pos[3].x, floats[15]);
        }
    }
}
