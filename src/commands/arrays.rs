//! Drawing from vertex arrays (section 2.8) on `Context`: the vertices `vertex::fetch` decoded
//! go through the glBegin/glEnd path (`draw_batch`), and glArrayElement issues one element's
//! values as the immediate-mode commands would.

use std::cell::Cell;
use std::ops::Range;
use std::sync::Arc;

use crate::context::Context;
use crate::error::GlResult;
use crate::lighting::kernel::LANES;
use crate::pipeline::draw::StippleLink;
use crate::quality::Quality;
use crate::state::enums::PrimitiveMode;
use crate::state::CurrentAttribs;
use crate::vertex::batch::{OptionalColumns, TexCoords, VertexBatch};
use crate::vertex::fetch::{FetchedElement, FetchedVertices};

/// Vertices one chunk of a streamed draw holds at most: a multiple of 12, so that a cut
/// keeps whole points, lines, triangles and quads and the parity of strips, and of the
/// lighting kernel's group of lanes, so that every vertex shares its group with the same
/// neighbours as in the uncut draw (`fast` decides some terms per group).
pub const CHUNK: usize = 4080;
const _: () = assert!(CHUNK.is_multiple_of(12) && CHUNK.is_multiple_of(LANES));

/// Where a cut inside glBegin/glEnd may start the next part: whole points, lines, triangles
/// and quads, the parity of strips and the lighting kernel's groups of lanes (as `CHUNK`).
const CUT_ALIGN: usize = 24;
const _: () = assert!(CUT_ALIGN.is_multiple_of(12) && CUT_ALIGN.is_multiple_of(LANES));
const _: () = assert!(CHUNK.is_multiple_of(CUT_ALIGN));

thread_local! {
    /// The vertices a part of a line strip, line loop, fan or polygon holds at most (cut
    /// anywhere outside `fast`, they need no alignment); `usize::MAX`: no draw is cut.
    static PART_SIZE: Cell<usize> = const { Cell::new(CHUNK) };
}

/// Tests: sets `PART_SIZE` on the calling thread (at least 3: a fan's part after the first
/// holds vertex 0 and two more), so that a test draws a long draw cut at other places than
/// `CHUNK`, or uncut (`usize::MAX`) as the reference its parts must match.
#[doc(hidden)]
pub fn set_part_size_for_tests(n: usize) {
    PART_SIZE.set(n.max(3));
}

/// The batch length below which no draw is cut (`Context::immediate_cut`): glBegin reads it
/// once, as reading the thread-local costs a call per vertex in a shared library.
pub fn cut_floor() -> usize {
    CHUNK.min(PART_SIZE.get())
}

/// How a draw of some mode may be cut into parts, each a draw of its own that draws what
/// the uncut draw draws there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cut {
    /// Consecutive parts share their last `n` vertices: 0 for points, lines, triangles and
    /// quads (whole primitives), 2 for triangle and quad strips, 1 for line strips.
    Overlap(usize),
    /// A fan or polygon: parts share their last vertex, and every part after the first
    /// starts with vertex 0 again (the fan's centre, the polygon's first vertex, whose
    /// colour flat-shades it).
    Pivot,
    /// A line loop: line strip parts sharing their last vertex, the last one closed by
    /// vertex 0 (the loop's last segment, drawn last as uncut).
    Loop,
}

impl Cut {
    /// The vertices of a part the next one starts with (vertex 0 of `Pivot` aside).
    pub fn overlap(self) -> usize {
        match self {
            Cut::Overlap(n) => n,
            Cut::Pivot | Cut::Loop => 1,
        }
    }

    /// The vertices a part holds at most.
    fn size(self) -> usize {
        match self {
            Cut::Overlap(0 | 2) => CHUNK,
            _ => PART_SIZE.get(),
        }
    }
}

/// How a draw of `mode` may be cut into parts.
fn cut_of(mode: PrimitiveMode) -> Cut {
    match mode {
        PrimitiveMode::Points
        | PrimitiveMode::Lines
        | PrimitiveMode::Triangles
        | PrimitiveMode::Quads => Cut::Overlap(0),
        PrimitiveMode::TriangleStrip | PrimitiveMode::QuadStrip => Cut::Overlap(2),
        PrimitiveMode::LineStrip => Cut::Overlap(1),
        PrimitiveMode::LineLoop => Cut::Loop,
        PrimitiveMode::TriangleFan | PrimitiveMode::Polygon => Cut::Pivot,
    }
}

/// One part of a draw: the draw's vertices `seq`, after vertex 0 when `lead` (`Cut::Pivot`)
/// and before it when `close` (`Cut::Loop`), drawn as `mode`.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Part {
    mode: PrimitiveMode,
    lead: bool,
    seq: Range<usize>,
    close: bool,
    /// Whether this is the draw's first part, and its last.
    first: bool,
    last: bool,
}

impl Part {
    /// The positions in the draw's vertex sequence of the part's vertices, in order.
    fn positions(&self) -> impl Iterator<Item = usize> + Clone {
        let zero = |on: bool| on.then_some(0).into_iter();
        zero(self.lead)
            .chain(self.seq.clone())
            .chain(zero(self.close))
    }

    /// The same, as ranges (in place: one part after another allocates nothing).
    fn ranges(&self) -> PartRanges {
        let mut r = PartRanges {
            ranges: [0..1, self.seq.clone(), 0..1],
            from: 1,
            to: 2,
        };
        if self.lead {
            r.from = 0;
        }
        if self.close {
            r.to = 3;
        }
        r
    }

    /// Whether it is the whole draw.
    fn whole(&self) -> bool {
        self.first && self.last
    }
}

/// A part's vertex ranges: its run, after vertex 0 when it leads, before it when it closes.
struct PartRanges {
    ranges: [Range<usize>; 3],
    from: usize,
    to: usize,
}

impl std::ops::Deref for PartRanges {
    type Target = [Range<usize>];
    fn deref(&self) -> &[Range<usize>] {
        &self.ranges[self.from..self.to]
    }
}

/// The parts of an `n`-vertex draw of `mode` drawn one after the other: `CHUNK` vertices
/// at most each, cut as `cut` says (the whole draw once when None).
struct Parts {
    next: Option<usize>,
    n: usize,
    mode: PrimitiveMode,
    cut: Option<Cut>,
}

impl Iterator for Parts {
    type Item = Part;

    fn next(&mut self) -> Option<Part> {
        let start = self.next?;
        let Some(cut) = self.cut else {
            self.next = None;
            return Some(Part {
                mode: self.mode,
                lead: false,
                seq: start..self.n,
                close: false,
                first: true,
                last: true,
            });
        };
        let lead = cut == Cut::Pivot && start > 0;
        let end = (start + cut.size() - usize::from(lead)).min(self.n);
        let (first, last) = (start == 0, end >= self.n);
        self.next = (!last).then(|| end - cut.overlap());
        let looped = cut == Cut::Loop && !(first && last);
        Some(Part {
            mode: if looped {
                PrimitiveMode::LineStrip
            } else {
                self.mode
            },
            lead,
            seq: start..end,
            close: looped && last,
            first,
            last,
        })
    }
}

/// A part of a polygon that is not the whole polygon: the edge from vertex 0 to the part's
/// second vertex is the polygon's only in its first part, the edge from the part's last
/// vertex back to vertex 0 only in its last; elsewhere they are diagonals inside it, not
/// drawn by GL_LINE / GL_POINT polygon modes. (Edge flags are per vertex: the batch's.)
pub fn polygon_part_edges(b: &mut VertexBatch, first: bool, last: bool) {
    debug_assert!(b.elements.is_empty());
    if !first {
        if let Some(e) = b.edge.first_mut() {
            *e = false;
        }
    }
    if !last {
        if let Some(e) = b.edge.last_mut() {
            *e = false;
        }
    }
}

impl Context {
    /// Draws fetched vertices as `mode` through the path glEnd uses (`draw_batch`); disabled
    /// arrays take the current values. The current values are left as they were: the spec
    /// makes them undefined after a draw, and Mesa leaves them unchanged, so softgl does too.
    ///
    /// A large draw goes in parts of at most `CHUNK` vertices (each a draw of its own, with
    /// the same snapshot and the same primitives in the same order), so that its working
    /// memory is bounded and its parts spread over the worker threads; an indexed draw's
    /// part holds each distinct element once (lit once) and its vertex sequence as indices.
    /// Explain and feedback/select modes see the draw whole, vertex by vertex, as before.
    pub fn draw_fetched(&mut self, mode: PrimitiveMode, v: &FetchedVertices) {
        if v.position.is_none() {
            return;
        }
        let (parts, shared) = self.parts(mode, v.len());
        let chain = self.stipple_chain(mode, &parts);
        for part in parts {
            let (ids, span) = (part.positions(), part.seq.clone());
            self.draw_part(&part, v, (ids, span), shared, &chain);
        }
    }

    /// Draws an `n`-vertex draw of `mode` whose vertices `fetch` gives part by part: it is
    /// asked for each part `draw_fetched` would cut the draw into (the whole draw where it
    /// is not cut), as ranges of the draw's vertex sequence (in order), so that only one
    /// part's vertices are held at a time. Drawn as `draw_fetched` draws the whole; an
    /// error of `fetch` ends the draw (the caller checks the draw whole before it starts).
    pub fn draw_streamed(
        &mut self,
        mode: PrimitiveMode,
        n: usize,
        mut fetch: impl FnMut(&Context, &[Range<usize>], &mut FetchedVertices) -> GlResult,
    ) -> GlResult {
        let (parts, shared) = self.parts(mode, n);
        let chain = self.stipple_chain(mode, &parts);
        // The parts' vertices go through one set of columns, kept for the next draw.
        let mut v = std::mem::take(&mut self.draw.fetched);
        let mut result = Ok(());
        for part in parts {
            if let Err(e) = fetch(self, &part.ranges(), &mut v) {
                result = Err(e);
                break;
            }
            if v.position.is_none() {
                break;
            }
            self.draw_part(&part, &v, (0..v.len(), 0..v.len()), shared, &chain);
        }
        self.draw.fetched = v;
        result
    }

    /// The parts of an `n`-vertex draw of `mode` drawn as draws of their own, and whether
    /// an indexed part shares its repeated elements.
    fn parts(&self, mode: PrimitiveMode, n: usize) -> (Parts, bool) {
        let streamed =
            self.render.mode == crate::render_mode::RenderMode::Render && self.explain.is_none();
        // (Every quality lights a vertex alike beside any neighbours: parts and shared
        // elements draw what the whole draw would.)
        let on = PART_SIZE.get() != usize::MAX;
        let cut = Some(cut_of(mode)).filter(|_| on && streamed);
        let parts = Parts {
            next: Some(0),
            n,
            mode,
            cut,
        };
        (parts, streamed)
    }

    /// The stipple chain of a draw cut into `parts` whose line stipple counter runs on from
    /// part to part: a stippled line strip or loop, or a stippled polygon drawn as lines.
    /// (Fans, strips and the rest restart it at every primitive.)
    fn stipple_chain(&self, mode: PrimitiveMode, parts: &Parts) -> Option<StippleLink> {
        let cut = parts.cut.is_some_and(|c| parts.n > c.size());
        (cut && self.stipple_runs_on(mode)).then(|| StippleLink {
            carry: Default::default(),
            more: true,
        })
    }

    /// Whether the line stipple counter of a draw of `mode` runs on over its primitives.
    pub fn stipple_runs_on(&self, mode: PrimitiveMode) -> bool {
        let outlined = |m| m == crate::state::enums::PolygonMode::Line;
        self.misc.active_line_stipple().is_some()
            && match mode {
                PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => true,
                PrimitiveMode::Polygon => {
                    outlined(self.raster.polygon_mode_front)
                        || outlined(self.raster.polygon_mode_back)
                }
                _ => false,
            }
    }

    /// Inside glBegin/glEnd: how the vertices recorded may be cut now (`cut_immediate`:
    /// drawn as a draw of their own, the next part started with what it keeps), now that
    /// there are `CHUNK` or more of them; None while they are to be drawn whole at glEnd.
    /// Every part must draw what the uncut draw draws there:
    /// * the next part of whole primitives or strips starts on a whole primitive, at the
    ///   strip's parity and on a group of lanes (`CUT_ALIGN`; a part's first vertex is the
    ///   group's first);
    /// * not before a glMaterial's segment has ended behind the kept vertices;
    /// * never in `pixel` with lighting on: a draw is lit per fragment unless a glMaterial
    ///   came inside it, which a part drawn now cannot know of a glMaterial still to come.
    pub fn immediate_cut(&self, mode: PrimitiveMode) -> Option<Cut> {
        let len = self.draw.batch.len();
        if len < cut_floor() || (self.quality == Quality::Pixel && self.lighting.enabled) {
            return None;
        }
        let (parts, _) = self.parts(mode, len);
        let cut = parts.cut.filter(|c| len >= c.size())?;
        let start = len - cut.overlap();
        let open_from = self.draw.segments.last().map_or(0, |s| s.end);
        let aligned = match cut {
            Cut::Overlap(0 | 2) => start.is_multiple_of(CUT_ALIGN),
            _ => true,
        };
        (aligned && open_from <= start).then_some(cut)
    }

    /// Draws `part` (the vertices of `v` at positions `ids`, which are `span` unless the
    /// part has vertex 0 before or after its run) as one draw; `chain`: the draw's stipple
    /// chain, if its counter runs on from part to part.
    fn draw_part(
        &mut self,
        part: &Part,
        v: &FetchedVertices,
        (ids, span): (impl Iterator<Item = usize> + Clone, Range<usize>),
        shared: bool,
        chain: &Option<StippleLink>,
    ) {
        let textured = self.records_tex_coords();
        self.draw.begin(textured);
        self.draw.columns = self.optional_columns();
        let cols = self.draw.columns;
        let c = self.current;
        let tex = textured.then(|| self.current_tex_coords());
        // A polygon's part marks its edges per vertex: its vertices are not shared.
        let polygon_part = part.mode == PrimitiveMode::Polygon && !part.whole();
        // A glDrawArrays part of separate primitives shares vertices whose values repeat
        // where it is lit: lighting is most of a lit vertex's cost, and the remap's hash a
        // small part of it. (Strips, fans, loops and polygons name each vertex once already.)
        use PrimitiveMode::{Lines, Points, Quads, Triangles};
        let separate = matches!(part.mode, Points | Lines | Triangles | Quads);
        let by_value = shared && separate && self.lighting.enabled;
        match &v.elements {
            None => {
                let path = &mut self.draw;
                let values = &mut path.values;
                let unique = by_value
                    .then(|| values.chunk(v, ids.clone(), &mut path.batch.elements))
                    .flatten();
                match unique {
                    Some(unique) => {
                        gather(&mut path.batch, v, unique.iter().copied(), &c, tex, cols)
                    }
                    None => gather(&mut path.batch, v, ids, &c, tex, cols),
                }
            }
            Some(e) if !shared || polygon_part => gather(
                &mut self.draw.batch,
                v,
                ids.map(|k| e[k] as usize),
                &c,
                tex,
                cols,
            ),
            Some(e) => {
                let path = &mut self.draw;
                let seq: Vec<u32>;
                let seq = if part.lead || part.close {
                    seq = ids.map(|k| e[k]).collect();
                    &seq[..]
                } else {
                    &e[span]
                };
                let ids = path.remap.chunk(seq, &mut path.batch.elements);
                gather(&mut path.batch, v, ids.iter().copied(), &c, tex, cols);
            }
        }
        if polygon_part {
            polygon_part_edges(&mut self.draw.batch, part.first, part.last);
        }
        self.draw.stipple = chain.as_ref().map(|l| StippleLink {
            carry: Arc::clone(&l.carry),
            more: !part.last,
        });
        self.draw_batch(part.mode);
    }

    /// glArrayElement, as the spec defines it: the enabled arrays' values are given in the
    /// order edge flag, texture coordinates, colour, index, normal, and the vertex last.
    pub fn array_element(&mut self, e: &FetchedElement) {
        if let Some(f) = e.edge {
            self.set_edge_flag(f);
        }
        // Unit by unit, as glMultiTexCoord(GL_TEXTURE0 + i, …) would set them.
        for (u, t) in e.tex_coord.iter().enumerate() {
            if let Some(t) = *t {
                self.set_current_tex_coord(u, t);
            }
        }
        if let Some(c) = e.color {
            self.set_color(c);
        }
        if let Some(i) = e.index {
            self.current.index = i;
        }
        if let Some(f) = e.fog_coord {
            self.current.fog_coord = f;
        }
        if let Some(s) = e.secondary {
            self.current.secondary_color = s;
        }
        if let Some(n) = e.normal {
            self.set_normal(n);
        }
        if let Some(p) = e.position {
            self.vertex(p);
        }
    }
}

/// Appends the fetched vertices `ids` (column indices) to `b`, column by column; disabled
/// arrays take the current values `c`, and `tex` (when the draw is textured) has each unit
/// whose texture coordinate array is enabled replaced by that array.
fn gather(
    b: &mut VertexBatch,
    v: &FetchedVertices,
    ids: impl Iterator<Item = usize> + Clone,
    c: &CurrentAttribs,
    tex: Option<TexCoords>,
    cols: OptionalColumns,
) {
    let Some(position) = &v.position else {
        return;
    };
    let n = ids.clone().count();
    b.reserve(n);
    b.position.extend(ids.clone().map(|i| position[i]));
    match &v.normal {
        Some(col) => b.normal.extend(ids.clone().map(|i| col[i])),
        None => b.normal.extend(std::iter::repeat_n(c.normal, n)),
    }
    match &v.color {
        Some(col) => b.color.extend(ids.clone().map(|i| col[i])),
        None => b.color.extend(std::iter::repeat_n(c.color, n)),
    }
    match &v.edge {
        Some(col) => b.edge.extend(ids.clone().map(|i| col[i])),
        None => b.edge.extend(std::iter::repeat_n(c.edge_flag, n)),
    }
    // The optional columns (1.4): each array's values, or the current value for a disabled
    // array; empty when the draw doesn't use them.
    if cols.fog_coord {
        match &v.fog_coord {
            Some(col) => b.fog_coord.extend(ids.clone().map(|i| col[i])),
            None => b.fog_coord.extend(std::iter::repeat_n(c.fog_coord, n)),
        }
    }
    if cols.secondary {
        match &v.secondary {
            Some(col) => b.secondary.extend(ids.clone().map(|i| col[i])),
            None => b
                .secondary
                .extend(std::iter::repeat_n(c.secondary_color, n)),
        }
    }
    if let Some(current) = tex {
        b.tex.extend(ids.map(|i| {
            let mut t = current;
            for (slot, col) in t.iter_mut().zip(&v.tex_coord) {
                if let Some(col) = col {
                    *slot = col[i];
                }
            }
            t
        }));
    }
}
