//! Triangles with per-fragment inputs: those of the `pixel` quality mode — the lighting
//! equation evaluated at each fragment (Phong shading) on the perspective-correctly
//! interpolated eye position, normal and vertex colour — and textured ones, whose texture
//! coordinates are interpolated per fragment (section 3.8) and whose λ comes from their
//! derivatives there. Coverage, fill rule and depth are `triangle::rasterize_triangle`'s,
//! computed the same way from the same helpers, so these cover exactly the pixels the
//! ordinary path does. Pixel mode's rules are in docs/pixel-mode.md.

use std::cell::RefCell;

use glam::{Vec3, Vec4};

use super::clip::Clippable;
use super::four_lanes::map4;
use super::fragment::{pack_in_order, FragmentOps, FragmentProbe, MemoryOrder, SpanColors};
use super::triangle::{
    depth_offset, fast_rows, perspective_q, sum_colors, DepthOffset, Plane, Planes, Snapped,
};
use super::{ClipVertex, WinVertex};
use crate::lighting::per_fragment::{FragmentLighter, PixelLighting};
use crate::lighting::setup::LightingSetup;
use crate::state::fog::Fog;
use crate::texture::sampler::lambda;
use crate::texture::{
    LevelChoice, PreparedLevels, TextureSnapshot, UnitSampler, MAX_TEXTURE_UNITS,
};
use crate::vertex::batch::TexCoords;

mod vertex_textured;
use vertex_textured::VertexTextured;

/// What per-fragment lighting interpolates from a vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhongVertex {
    /// Eye-space position (homogeneous, as the per-vertex stage has it).
    pub eye: Vec4,
    /// The eye normal (xyz) and its length (w): a fragment's normal has the interpolated
    /// direction and the interpolated length, so unit normals stay unit.
    pub normal: Vec4,
    /// The vertex colour (what GL_COLOR_MATERIAL tracks).
    pub color: Vec4,
    /// Texture coordinates of every unit (zero when the triangle is not textured).
    pub tex: TexCoords,
}

impl PhongVertex {
    pub fn new(eye: Vec4, normal: Vec3, color: Vec4, tex: TexCoords) -> Self {
        // A non-finite normal lights as zero per vertex; keep it zero here.
        let n = if normal.is_finite() {
            normal
        } else {
            Vec3::ZERO
        };
        let len = n.as_dvec3().length() as f32;
        PhongVertex {
            eye,
            normal: n.extend(len),
            color,
            tex,
        }
    }

    #[inline]
    fn lerp(&self, o: &PhongVertex, t: f32) -> PhongVertex {
        PhongVertex {
            eye: self.eye + (o.eye - self.eye) * t,
            normal: self.normal + (o.normal - self.normal) * t,
            color: self.color + (o.color - self.color) * t,
            tex: std::array::from_fn(|u| self.tex[u] + (o.tex[u] - self.tex[u]) * t),
        }
    }
}

/// A clip-space vertex with its per-fragment lighting inputs, cut by the same clipper (the
/// positions, and so the cuts, are exactly those of the `ClipVertex` alone).
#[derive(Clone, Copy, Debug)]
pub struct PhongClipVertex {
    pub base: ClipVertex,
    pub attr: PhongVertex,
}

impl Clippable for PhongClipVertex {
    #[inline]
    fn pos(&self) -> Vec4 {
        self.base.pos
    }
    #[inline]
    fn edge(&self) -> bool {
        self.base.edge
    }
    #[inline]
    fn set_edge(&mut self, edge: bool) {
        self.base.edge = edge;
    }
    #[inline]
    fn lerp(&self, other: &Self, t: f32) -> Self {
        PhongClipVertex {
            base: self.base.lerp(&other.base, t),
            attr: self.attr.lerp(&other.attr, t),
        }
    }
}

/// The side-table entry of a pixel-mode triangle (`RasterQueue` keeps these apart so the
/// ordinary `RasterPrim` does not grow).
#[derive(Clone, Copy, Debug)]
pub struct PhongPrim {
    /// In the order of the queued triangle's window vertices.
    pub v: [PhongVertex; 3],
    /// Index of the draw's `PixelLighting` in the queue (`NONE`: lit per vertex).
    pub lighting: u32,
    /// Index of the draw's `TextureSnapshot` in the queue (`NONE`: untextured).
    pub texture: u32,
    /// Facing (two-sided lighting lights back faces with the back material).
    pub front: bool,
}

impl PhongPrim {
    /// No lighting or texture index.
    pub const NONE: u32 = u32::MAX;
}

/// Rasterizes one triangle with per-fragment inputs into `ops`: each fragment that passes
/// the depth test is lit with `lighting` (or takes the interpolated vertex colours), then
/// textured with `texture`, then gets the secondary colour and fog.
///
/// `linear_colors` (`fast`, where `nearly_affine` allows it for the triangle; decided by
/// `phong_fan`, as `rasterize_triangle`'s linear shading is, only for triangles lit per
/// vertex and without fog): the vertex colours interpolated linearly in window space, the
/// texture coordinates still perspective-correct.
#[allow(clippy::too_many_arguments)]
pub fn rasterize_phong(
    verts: [&WinVertex; 3],
    prim: &PhongPrim,
    linear_colors: bool,
    lighting: Option<&PixelLighting>,
    texture: Option<&TextureSnapshot>,
    offset: Option<DepthOffset>,
    lighter: &mut FragmentLighter,
    ops: &mut FragmentOps<'_, impl FragmentProbe>,
) {
    // Coverage and depth: rasterize_triangle's own set-up (`Snapped`), so both cover the same
    // pixels with the same depths.
    let Some(t) = Snapped::new(verts, ops.rect) else {
        return;
    };
    let [a, b, c] = t.order(verts);
    let [pa, pb, pc] = t.order(prim.v);
    let Snapped {
        bx0,
        by0,
        px0,
        px1,
        py0,
        py1,
        mut edges,
        ..
    } = t;
    let Planes { ox, oy, .. } = t.planes;
    let gradient = |v1: f64, v2: f64| t.planes.gradient(v1, v2);
    let z_offset = offset.map_or(0.0, |o| depth_offset(a, b, c, o, ops.depth_resolution));
    let (dzdx, dzdy) = gradient(b.z - a.z, c.z - a.z);
    let z_at0 = a.z + z_offset + dzdx * ox + dzdy * oy;

    // Lighting inputs: attribute/w and 1/w (relative to the first vertex's), as colours are.
    let weights = perspective_q([a, b, c]);
    let plane = |v0: Vec4, v1: Vec4, v2: Vec4| t.planes.vec4([v0, v1, v2], weights);
    // The colours' weights: none where they go linearly (a fragment-lit triangle's eye
    // position and normal, and a fog coordinate, need the weights: never linear).
    debug_assert!(!linear_colors || (lighting.is_none() && ops.fog.is_none()));
    let color_weights = if linear_colors { None } else { weights };
    let perspective = color_weights.is_some();
    let color_plane_of = |v0: Vec4, v1: Vec4, v2: Vec4| t.planes.vec4([v0, v1, v2], color_weights);
    // q and the fog coordinate share one plane (x: q, y: fog·q).
    let qf_plane = color_plane_of(
        Vec4::new(1.0, a.fog, 0.0, 0.0),
        Vec4::new(1.0, b.fog, 0.0, 0.0),
        Vec4::new(1.0, c.fog, 0.0, 0.0),
    );
    let setup = lighting.map(|l| l.for_facing(prim.front));
    // (Eye position and normal only where fragments are lit: a textured triangle lit per
    // vertex interpolates neither.)
    let lit = setup.map(|setup| LitPlanes {
        setup,
        eye: plane(pa.eye, pb.eye, pc.eye),
        normal: plane(pa.normal, pb.normal, pc.normal),
    });
    let tracked = setup.is_some_and(|s| s.tracked != [None, None]);
    let color_plane = tracked.then(|| plane(pa.color, pb.color, pc.color));
    let separate = setup.is_some_and(|s| s.separate_specular);
    // Lit per vertex: the window vertices' colours, interpolated as the ordinary path does.
    let vertex_colors = setup.is_none().then(|| {
        (
            color_plane_of(a.color, b.color, c.color),
            color_plane_of(a.secondary, b.secondary, c.secondary),
        )
    });
    // Per textured unit: the plane of (s, t, r, q) (perspective-weighted always) and, where
    // λ matters, the base level's size for it.
    let sizes = texture.map(|t| t.lod_sizes());
    // (A loop over the units sampled: `from_fn`'s closure stayed a call per unit.)
    let mut tex_planes: [Option<Plane<Vec4>>; MAX_TEXTURE_UNITS] = [None; MAX_TEXTURE_UNITS];
    for s in texture.iter().flat_map(|t| &t.units) {
        let u = s.unit;
        tex_planes[u] = Some(plane(pa.tex[u], pb.tex[u], pc.tex[u]));
    }
    let alone = texture.and_then(|t| AloneUnit::new(t, &tex_planes, sizes.as_ref()?));
    lighter.begin();
    // (Made in its cell: moving a shader into one had cost a copy of it per triangle.)
    let gathers = alone.is_some();
    let shader = RefCell::new(FragmentShader {
        alone,
        qf_plane,
        perspective,
        lit,
        color_plane,
        separate,
        vertex_colors,
        texture: texture.zip(sizes),
        tex_planes,
        fog: ops.fog,
        front: prim.front,
        lighter,
    });

    // Plain per-fragment state (`FastSpans`: no stencil, alpha test, fog, stipple, …): the
    // spans go through the ordinary path's span writer — depths tested four at a time, the
    // same fragments written with the same values as `fragment_at` would.
    if let Some(fast) = ops.fast_spans().filter(|_| t.fits_fast) {
        let rows = t.rows(Plane {
            at0: z_at0,
            dx: dzdx,
            dy: dzdy,
        });
        let order = fast.order;
        let general = |fy, fx| ShadedColors {
            shader: &shader,
            order,
            fx,
            fy,
            gathers,
        };
        // (The commonest textured triangle's runs of four in a lean loop of their own.)
        let lean = VertexTextured::new(&shader.borrow());
        match &lean {
            Some(lean) => fast_rows(&rows, ops, fast, |fy, fx| lean.on_row(general(fy, fx))),
            None => fast_rows(&rows, ops, fast, general),
        }
        return;
    }

    let mut shader = shader.borrow_mut();
    for py in py0..=py1 {
        let row = py - by0;
        let (mut lo, mut hi) = (0, px1 - px0);
        for e in &edges {
            e.clip_span(&mut lo, &mut hi);
        }
        if lo <= hi {
            let (fy_, fx_) = (row as f64, (px0 - bx0 + lo) as f64);
            let mut z = z_at0 + dzdy * fy_ + dzdx * fx_;
            let fyf = row as f32;
            let mut at = ops.cursor((px0 + lo) as i32, py as i32);
            for k in lo..=hi {
                let fxf = (px0 - bx0 + k) as f32;
                if !ops.polygon_stippled_out(px0 + k, py) {
                    ops.fragment_at(at, z.clamp(0.0, 1.0), || shader.shade(fxf, fyf));
                }
                at = at.next();
                z += dzdx;
            }
        }
        for edge in &mut edges {
            edge.row_start += edge.step_y;
        }
    }
}

/// A triangle's per-fragment colour: lit (or the interpolated vertex colours), textured,
/// summed and fogged, at (fx, fy) pixels from its bounding box's first.
struct FragmentShader<'a, 'l> {
    /// q and the fog coordinate (x: q, y: fog·q).
    qf_plane: Plane<Vec4>,
    perspective: bool,
    /// Per-fragment lighting: its set-up and interpolated inputs.
    lit: Option<LitPlanes<'a>>,
    color_plane: Option<Plane<Vec4>>,
    separate: bool,
    /// Lit per vertex: the primary and secondary colour planes.
    vertex_colors: Option<(Plane<Vec4>, Plane<Vec4>)>,
    /// The texture and, per unit, the base level's size where λ matters.
    texture: Option<(&'a TextureSnapshot, LodSizes)>,
    tex_planes: [Option<Plane<Vec4>>; MAX_TEXTURE_UNITS],
    /// The one unit, when `textured_four` samples it four fragments at a time.
    alone: Option<AloneUnit<'a>>,
    fog: Option<Fog>,
    front: bool,
    lighter: &'l mut FragmentLighter,
}

/// A plane on one row: its value at the row's column 0 (`at0 + dy · fy`, the first sum of
/// `Plane::at`) and its change per column, so that `at(fx)` is `Plane::at(fx, fy)` to the bit.
#[derive(Clone, Copy)]
struct OnRow {
    base: Vec4,
    dx: Vec4,
}

impl OnRow {
    #[inline(always)]
    fn new(p: &Plane<Vec4>, fy: f32) -> Self {
        OnRow {
            base: p.at0 + p.dy * fy,
            dx: p.dx,
        }
    }

    #[inline(always)]
    fn at(self, fx: f32) -> Vec4 {
        self.base + self.dx * fx
    }
}

/// `FragmentShader`'s untextured inputs on one row (`FragmentShader::rows`): q and fog, the
/// lighting set-up with eye position and normal, the tracked colour, the vertex colours.
struct ShaderRows<'a> {
    qf: OnRow,
    lit: Option<(&'a LightingSetup, OnRow, OnRow)>,
    color: Option<OnRow>,
    vertex: Option<(OnRow, OnRow)>,
}

/// Per-fragment lighting: its set-up and the planes of its interpolated eye position and
/// normal.
#[derive(Clone, Copy)]
struct LitPlanes<'a> {
    setup: &'a LightingSetup,
    eye: Plane<Vec4>,
    normal: Plane<Vec4>,
}

/// `TextureSnapshot::lod_sizes`.
type LodSizes = [Option<[f32; 3]>; MAX_TEXTURE_UNITS];

impl<'a> FragmentShader<'a, '_> {
    /// The fragment's colour at (fx, fy).
    #[inline(always)]
    fn shade(&mut self, fx: f32, fy: f32) -> Vec4 {
        let (primary, secondary, fog) = self.untextured(fx, fy);
        let primary = match (&self.alone, self.texture) {
            (Some(alone), _) => alone.textured_one(fx, fy, primary),
            (None, Some((t, sizes))) => textured(t, &self.tex_planes, &sizes, fx, fy, primary),
            (None, None) => primary,
        };
        self.finish(primary, secondary, fog)
    }

    /// `shade` of the four fragments at columns `xs` of rows `ys`, their textures sampled
    /// together.
    #[inline(always)]
    fn shade_four(&mut self, xs: [f32; 4], ys: LaneRows) -> [Vec4; 4] {
        let Some((t, sizes)) = self.texture else {
            return std::array::from_fn(|k| self.shade(xs[k], ys.row(k)));
        };
        // (Loops, not array maps: those left their per-fragment closure out of line.)
        let mut primaries = [Vec4::ZERO; 4];
        let mut rest = [(None, 0.0); 4];
        let one_row = match ys {
            LaneRows::One(fy) => Some(self.rows(fy)),
            LaneRows::Each(_) => None,
        };
        for k in 0..4 {
            let (p, s, f) = match &one_row {
                Some(rows) => self.untextured_on(rows, xs[k]),
                None => self.untextured(xs[k], ys.row(k)),
            };
            (primaries[k], rest[k]) = (p, (s, f));
        }
        let primaries = match &self.alone {
            Some(alone) => alone.textured_four(xs, ys, primaries),
            None => std::array::from_fn(|k| {
                textured(t, &self.tex_planes, &sizes, xs[k], ys.row(k), primaries[k])
            }),
        };
        let mut out = [Vec4::ZERO; 4];
        for k in 0..4 {
            out[k] = self.finish(primaries[k], rest[k].0, rest[k].1);
        }
        out
    }

    /// The primary and secondary colour before texturing, and the fog coordinate.
    #[inline(always)]
    fn untextured(&mut self, fx: f32, fy: f32) -> (Vec4, Option<Vec4>, f32) {
        let rows = self.rows(fy);
        self.untextured_on(&rows, fx)
    }

    /// The untextured inputs' planes on row `fy` (what `untextured_on` takes).
    #[inline(always)]
    fn rows(&self, fy: f32) -> ShaderRows<'a> {
        ShaderRows {
            qf: OnRow::new(&self.qf_plane, fy),
            lit: self
                .lit
                .map(|l| (l.setup, OnRow::new(&l.eye, fy), OnRow::new(&l.normal, fy))),
            color: self.color_plane.map(|p| OnRow::new(&p, fy)),
            vertex: self
                .vertex_colors
                .map(|(p, s)| (OnRow::new(&p, fy), OnRow::new(&s, fy))),
        }
    }

    /// `untextured` at column `fx` of the row `rows` are on.
    #[inline(always)]
    fn untextured_on(&mut self, rows: &ShaderRows, fx: f32) -> (Vec4, Option<Vec4>, f32) {
        let qf = rows.qf.at(fx);
        let inv_q = if self.perspective { 1.0 / qf.x } else { 1.0 };
        let (primary, secondary) = match (rows.lit, rows.vertex) {
            (Some((setup, eye, normal)), _) => {
                let eye = eye.at(fx) * inv_q;
                let nl = normal.at(fx) * inv_q;
                let color = rows.color.map_or(Vec4::ONE, |p| p.at(fx) * inv_q);
                let lit = self
                    .lighter
                    .light(setup, self.front, eye, renormalized(nl), color);
                (lit.primary, self.separate.then_some(lit.secondary))
            }
            (None, Some((p, s))) => (p.at(fx) * inv_q, Some(s.at(fx) * inv_q)),
            (None, None) => (Vec4::ONE, None),
        };
        (primary, secondary, qf.y * inv_q)
    }

    /// The colour sum and fog of a textured colour.
    #[inline(always)]
    fn finish(&self, primary: Vec4, secondary: Option<Vec4>, fog: f32) -> Vec4 {
        let out = match secondary {
            Some(s) => sum_colors(primary, s),
            None => primary,
        };
        match self.fog {
            Some(f) => f.apply(out, fog),
            None => out,
        }
    }
}

/// The rows of four fragments `FragmentShader::shade_four` shades: one row (a span's run of
/// four) or each its own (tails gathered across rows).
#[derive(Clone, Copy)]
enum LaneRows {
    One(f32),
    Each([f32; 4]),
}

impl LaneRows {
    #[inline(always)]
    fn row(self, k: usize) -> f32 {
        match self {
            LaneRows::One(fy) => fy,
            LaneRows::Each(ys) => ys[k],
        }
    }
}

/// Four columns from `fx`, each one more than the last.
#[inline(always)]
fn columns(fx: f32) -> [f32; 4] {
    let x1 = fx + 1.0;
    let x2 = x1 + 1.0;
    [fx, x1, x2, x2 + 1.0]
}

/// A span's colours for the fast span writer: the shader's at each fragment's column, in
/// memory order. The column steps by 1.0 from the span's first (exact: `fits_fast`
/// coordinates are far below 2^24), so each fragment is shaded at the (fx, fy) the general
/// loop gives it.
struct ShadedColors<'s, 'a, 'l> {
    shader: &'s RefCell<FragmentShader<'a, 'l>>,
    order: MemoryOrder,
    fx: f32,
    fy: f32,
    /// Whether span tails are gathered across rows (a unit alone samples four at once).
    gathers: bool,
}

impl SpanColors for ShadedColors<'_, '_, '_> {
    #[inline(always)]
    fn pixel(&self) -> u32 {
        pack_in_order(self.color())
    }
    #[inline(always)]
    fn color(&self) -> Vec4 {
        let c = self.shader.borrow_mut().shade(self.fx, self.fy);
        self.order.apply(c)
    }
    #[inline(always)]
    fn step(&mut self) {
        self.fx += 1.0;
    }
    #[inline(always)]
    fn colors_four(&mut self) -> [Vec4; 4] {
        let xs = columns(self.fx);
        let c = self
            .shader
            .borrow_mut()
            .shade_four(xs, LaneRows::One(self.fy));
        self.fx = xs[3] + 1.0;
        map4(c, |c| self.order.apply(c))
    }
    #[inline(always)]
    fn pixels_four(&mut self) -> [u32; 4] {
        map4(self.colors_four(), pack_in_order)
    }
    #[inline(always)]
    fn gathers(&self) -> bool {
        self.gathers
    }
    #[inline(always)]
    fn spot(&self) -> (f32, f32) {
        (self.fx, self.fy)
    }
    #[inline(always)]
    fn colors_at(&self, xs: [f32; 4], ys: [f32; 4], n: usize) -> [Vec4; 4] {
        let mut shader = self.shader.borrow_mut();
        // (One or two fragments cost less one by one than four lanes do.)
        let c = if n <= 2 {
            let mut c = [Vec4::ZERO; 4];
            for k in 0..n {
                c[k] = shader.shade(xs[k], ys[k]);
            }
            c
        } else {
            shader.shade_four(xs, LaneRows::Each(ys))
        };
        map4(c, |c| self.order.apply(c))
    }
}

/// Section 3.8.13 at one fragment: each unit's coordinates from its plane (the ratios
/// s/q, t/q, r/q the sampler takes need no division by the perspective weight, which
/// cancels), λ from their exact derivatives in window space, the environments applied to
/// `primary` in unit order.
#[inline(never)]
fn textured(
    t: &TextureSnapshot,
    planes: &[Option<Plane<Vec4>>; MAX_TEXTURE_UNITS],
    sizes: &[Option<[f32; 3]>; MAX_TEXTURE_UNITS],
    fx: f32,
    fy: f32,
    primary: Vec4,
) -> Vec4 {
    let mut coords = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
    let mut lambdas = [0.0f32; MAX_TEXTURE_UNITS];
    for (u, p) in planes.iter().enumerate() {
        let Some(p) = p else { continue };
        let v = p.at(fx, fy);
        coords[u] = v.to_array();
        // (A unit whose filter is the same at every λ leaves it 0.)
        if let Some(size) = sizes[u] {
            lambdas[u] = lambda_at(p, v, size);
        }
    }
    let c = t.shade(&coords, &lambdas, primary.to_array());
    Vec4::from_array(c)
}

/// A triangle's one textured unit when it reads no other unit's texture (outside COMBINE):
/// its four fragments sampled together (`CompleteTexture::sample_four`).
#[derive(Clone, Copy)]
struct AloneUnit<'a> {
    unit: &'a UnitSampler,
    plane: Plane<Vec4>,
    /// The base level's size, where λ matters.
    size: Option<[f32; 3]>,
    /// The levels every fragment's λ picks, where that λ is the same at all of them.
    levels: Option<LevelChoice>,
    /// Those levels resolved for `sample_four_prepared`, where it takes them.
    prepared: Option<PreparedLevels<'a>>,
}

impl<'a> AloneUnit<'a> {
    fn new(
        t: &'a TextureSnapshot,
        planes: &[Option<Plane<Vec4>>; MAX_TEXTURE_UNITS],
        sizes: &LodSizes,
    ) -> Option<Self> {
        let unit = t.alone()?;
        let plane = planes[unit.unit]?;
        let size = sizes[unit.unit];
        let levels = shared_lambda(&plane, size).map(|l| unit.texture.choose(l, unit.env.lod_bias));
        let prepared = levels.and_then(|l| unit.texture.prepare(l));
        Some(AloneUnit {
            unit,
            plane,
            size,
            levels,
            prepared,
        })
    }

    /// `textured` of the fragment at (fx, fy): its coordinates and λ as `textured` computes
    /// them (λ not at all where the levels are chosen), the unit's colour as
    /// `TextureSnapshot::shade` gives it for a unit alone.
    #[inline(never)]
    fn textured_one(&self, fx: f32, fy: f32, primary: Vec4) -> Vec4 {
        let (u, p) = (self.unit, &self.plane);
        let v = p.at(fx, fy);
        let tex = match (self.levels, self.size) {
            (Some(levels), _) => u.texture.sample_chosen(v.to_array(), levels),
            (None, size) => {
                let l = size.map_or(0.0, |size| lambda_at(p, v, size));
                u.sample(v.to_array(), l)
            }
        };
        Vec4::from_array(u.apply_alone(tex, primary.to_array()))
    }

    /// `textured` of the four fragments at columns `xs` of rows `ys`.
    #[inline(never)]
    fn textured_four(&self, xs: [f32; 4], ys: LaneRows, primary: [Vec4; 4]) -> [Vec4; 4] {
        let p = &self.plane;
        // (s, t, r, q) by component, each lane `p.at` of its spot: the row's value
        // (at0 + dy · fy) plus dx · fx, the same sums per lane.
        let columns = Vec4::from_array(xs);
        let dx = p.dx.to_array();
        let rows: [Vec4; 4] = match ys {
            LaneRows::One(fy) => OnRow::new(p, fy).base.to_array().map(Vec4::splat),
            LaneRows::Each(ys) => {
                let (at0, dy, ys) = (p.at0.to_array(), p.dy.to_array(), Vec4::from_array(ys));
                std::array::from_fn(|c| Vec4::splat(at0[c]) + Vec4::splat(dy[c]) * ys)
            }
        };
        let coords: [Vec4; 4] = std::array::from_fn(|c| rows[c] + Vec4::splat(dx[c]) * columns);
        self.textured_at(coords, primary)
    }

    /// The four fragments whose coordinates are `coords` (by component) textured over
    /// `primary`: sampled, the environment applied.
    #[inline(always)]
    fn textured_at(&self, coords: [Vec4; 4], primary: [Vec4; 4]) -> [Vec4; 4] {
        let u = self.unit;
        let tex = match (self.levels, &self.prepared) {
            (Some(levels), Some(prepared)) => {
                u.texture.sample_four_prepared(coords, prepared, levels)
            }
            (Some(levels), None) => u.texture.sample_four_chosen(coords, levels),
            (None, _) => self.sampled_four(coords),
        };
        u.env.apply_four(u.texture.base, tex, primary)
    }

    /// The four fragments at `coords` sampled with their own λ (out of line, so that the
    /// chosen-levels path above stays as lean as an affine triangle's spans need).
    #[inline(never)]
    fn sampled_four(&self, coords: [Vec4; 4]) -> [Vec4; 4] {
        let lambdas = self
            .size
            .map_or([0.0; 4], |size| lambdas_four(&self.plane, coords, size));
        self.unit
            .texture
            .sample_four(coords, lambdas, self.unit.env.lod_bias)
    }
}

/// The λ_base every fragment of a triangle gets from texture-coordinate plane `p`, when that
/// is one value: 0 where λ does not matter (`size` None, as `textured` leaves it), and
/// where q is the same at every fragment (a plane with no change in q: an affine mapping),
/// `textured`'s λ, whose derivatives of s/q, t/q, r/q then do not depend on the fragment.
/// (At a fragment, q is `at0.w` plus zero changes and `ratio_change` subtracts (s, t, r)
/// times a zero change, a zero whatever their finite values: the same numbers, but for the
/// sign of zeros, which λ squares away. The plane is required small enough to keep (s, t, r)
/// finite at any pixel, as a product of ∞ and zero would not be zero.)
fn shared_lambda(p: &Plane<Vec4>, size: Option<[f32; 3]>) -> Option<f32> {
    let Some(size) = size else {
        return Some(0.0);
    };
    let q = p.at0.w;
    let bounded = (p.at0.abs() + (p.dx.abs() + p.dy.abs()) * 16_777_216.0)
        .truncate()
        .cmple(glam::Vec3::splat(1e38))
        .all();
    if p.dx.w != 0.0 || p.dy.w != 0.0 || q == 0.0 || !q.is_finite() || !bounded {
        return None;
    }
    let v = Vec4::new(0.0, 0.0, 0.0, q);
    Some(lambda_at(p, v, size))
}

/// λ_base where a unit's coordinate plane `p` has the value `v` (section 3.8.8): from the
/// exact window-space derivatives of its q-divided coordinates, for a base level `size`.
#[inline]
fn lambda_at(p: &Plane<Vec4>, v: Vec4, size: [f32; 3]) -> f32 {
    lambda(ratio_change(v, p.dx), ratio_change(v, p.dy), size)
}

/// `lambda_at` of four fragments whose coordinates are `coords` (s, t, r and q of the four,
/// by component), in the lanes of vectors: each lane does `ratio_change`'s and `lambda`'s
/// operations in their order (f32::max's choice of the number over a NaN included), then
/// its own `log2`, so the λ are `lambda_at`'s bit for bit.
#[inline(always)]
fn lambdas_four(p: &Plane<Vec4>, coords: [Vec4; 4], size: [f32; 3]) -> [f32; 4] {
    let [s, t, r, q] = coords;
    let inv = Vec4::ONE / (q * q);
    let length = |d: Vec4| {
        let [dv, dw] = [d.truncate().to_array(), [d.w; 3]];
        let change = |c: usize, v: Vec4| {
            (Vec4::splat(dv[c]) * q - v * Vec4::splat(dw[c])) * inv * Vec4::splat(size[c])
        };
        let (u, v, w) = (change(0, s), change(1, t), change(2, r));
        Vec4::from_array((u * u + v * v + w * w).to_array().map(f32::sqrt))
    };
    let (x, y) = (length(p.dx), length(p.dy));
    let larger = Vec4::select(x.cmplt(y), y, x);
    let larger = Vec4::select(x.is_nan_mask(), y, Vec4::select(y.is_nan_mask(), x, larger));
    larger.to_array().map(f32::log2)
}

/// The change of (s/q, t/q, r/q) where homogeneous coordinates `v` change by `dv`:
/// d(v.xyz / v.w) = (dv.xyz · v.w − v.xyz · dv.w) / v.w².
#[inline]
fn ratio_change(v: Vec4, dv: Vec4) -> [f32; 3] {
    let r = (dv.truncate() * v.w - v.truncate() * dv.w) * (1.0 / (v.w * v.w));
    [r.x, r.y, r.z]
}

/// Texturing along a line segment (section 3.8.8 for lines): each textured unit's
/// (s, t, r, q) interpolated perspective-correctly between the ends, and λ from ρ =
/// ‖∂(u, v, w)/∂x Δx + ∂(u, v, w)/∂y Δy‖ / l — the derivative of the coordinates along the
/// segment per pixel of its window length l (Δx, Δy: from one end to the other), which
/// the spec gives for lines. Queued lines carry their ends' coordinates in a `PhongPrim`
/// (`v[0]`, `v[1]`).
pub struct LineTexture<'a> {
    texture: &'a TextureSnapshot,
    /// Each unit's (s, t, r, q)·(1/w) at the start (1/w relative to the larger end's, so
    /// that the values stay in range), and its change to the end.
    start: TexCoords,
    change: TexCoords,
    sizes: [[f32; 3]; MAX_TEXTURE_UNITS],
    /// 1 / l.
    inv_length: f32,
}

impl<'a> LineTexture<'a> {
    pub fn new(texture: &'a TextureSnapshot, a: &WinVertex, b: &WinVertex, p: &PhongPrim) -> Self {
        let top = a.inv_w.max(b.inv_w);
        let (wa, wb) = if top > 0.0 && top.is_finite() {
            (a.inv_w / top, b.inv_w / top)
        } else {
            (1.0, 1.0)
        };
        let start: TexCoords = std::array::from_fn(|u| p.v[0].tex[u] * wa);
        let change = std::array::from_fn(|u| p.v[1].tex[u] * wb - start[u]);
        let length = (b.x as f64 - a.x as f64).hypot(b.y as f64 - a.y as f64);
        LineTexture {
            texture,
            start,
            change,
            sizes: texture.sizes(),
            inv_length: (1.0 / length) as f32,
        }
    }

    /// The textured colour of the fragment at window fraction `t` from a to b.
    pub fn shade(&self, t: f64, primary: Vec4) -> Vec4 {
        let t = t as f32;
        let mut coords = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        let mut lambdas = [0.0f32; MAX_TEXTURE_UNITS];
        for s in &self.texture.units {
            let u = s.unit;
            let v = self.start[u] + self.change[u] * t;
            coords[u] = v.to_array();
            let along = ratio_change(v, self.change[u] * self.inv_length);
            lambdas[u] = lambda(along, [0.0; 3], self.sizes[u]);
        }
        Vec4::from_array(self.texture.shade(&coords, &lambdas, primary.to_array()))
    }
}

/// The fragment's normal: the interpolated direction scaled to the interpolated length
/// (w); zero when there is no direction.
#[inline(always)]
pub fn renormalized(nl: Vec4) -> Vec3 {
    let dir = nl.truncate();
    let len = dir.length();
    if len > 0.0 && len.is_finite() && nl.w.is_finite() {
        dir * (nl.w / len)
    } else {
        Vec3::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::xorshift64;

    /// Where `shared_lambda` gives a triangle one λ, that is `textured`'s λ at every fragment,
    /// bit for bit: planes of every scale, q of either sign and far from 1, derivatives that
    /// are zero or −0; a plane whose q changes, or large enough to overflow at some pixel,
    /// gets none.
    #[test]
    fn a_shared_lambda_is_every_fragments_lambda() {
        let mut next = xorshift64(0x001a_3bda);
        let mut value = || -> f32 {
            let r = next();
            match r % 9 {
                0 => 0.0,
                1 => -0.0,
                _ => {
                    let m = ((r >> 8) % 20_000) as f32 / 100.0 - 100.0;
                    m * 10f32.powi(((r >> 40) % 13) as i32 - 6)
                }
            }
        };
        let sizes = [[64.0, 32.0, 0.0], [1.0, 1.0, 0.0], [128.0, 128.0, 8.0]];
        let mut checked = 0;
        for case in 0..3000 {
            let q = [1.0, 0.5, -2.0, 3e-20, 1e20][case % 5];
            let zero = if case % 2 == 0 { 0.0 } else { -0.0 };
            let p = Plane {
                at0: Vec4::new(value(), value(), value(), q),
                dx: Vec4::new(value(), value(), value(), zero),
                dy: Vec4::new(value(), value(), value(), zero),
            };
            let size = sizes[case % 3];
            let shared = shared_lambda(&p, Some(size)).expect("q does not change");
            for k in 0..16u32 {
                let (fx, fy) = ((k * 37 % 16) as f32 * 255.0, (k * 91 % 16) as f32 * 130.0);
                let v = p.at(fx, fy);
                let each = lambda_at(&p, v, size);
                assert_eq!(each.to_bits(), shared.to_bits(), "{p:?} at ({fx}, {fy})");
                checked += 1;
            }
            let mut changing = p;
            changing.dy.w = 1e-7;
            assert_eq!(shared_lambda(&changing, Some(size)), None);
            let mut huge = p;
            huge.dx.x = 1e33;
            assert_eq!(shared_lambda(&huge, Some(size)), None);
            assert_eq!(shared_lambda(&p, None), Some(0.0));
        }
        assert_eq!(checked, 48_000);
    }

    /// Four fragments' λ in lanes are `lambda_at`'s bit for bit: planes of every scale and
    /// sign, q changing across the triangle, zeros of both signs, NaN and infinite inputs.
    #[test]
    fn four_lambdas_are_each_lambda() {
        let mut next = xorshift64(0x4a3b_da00);
        let mut value = || -> f32 {
            let r = next();
            match r % 23 {
                0 => 0.0,
                1 => -0.0,
                2 => f32::NAN,
                3 => f32::INFINITY,
                4 => -1e-30,
                _ => {
                    let m = ((r >> 8) % 20_000) as f32 / 100.0 - 100.0;
                    m * 10f32.powi(((r >> 40) % 17) as i32 - 8)
                }
            }
        };
        let sizes = [[64.0, 32.0, 0.0], [1.0, 1.0, 0.0], [128.0, 128.0, 8.0]];
        for case in 0..4000 {
            let p = Plane {
                at0: Vec4::new(value(), value(), value(), value()),
                dx: Vec4::new(value(), value(), value(), value()),
                dy: Vec4::new(value(), value(), value(), value()),
            };
            let size = sizes[case % 3];
            let fy = (case % 7) as f32 * 3.0;
            let xs = [0.0, 1.0, 2.0, 3.0].map(|x| x + (case % 5) as f32 * 40.0);
            let at: [Vec4; 4] = xs.map(|fx| p.at(fx, fy));
            let by_component: [Vec4; 4] =
                std::array::from_fn(|c| Vec4::from_array(at.map(|v| v[c])));
            let four = lambdas_four(&p, by_component, size);
            for k in 0..4 {
                let each = lambda_at(&p, at[k], size);
                assert!(
                    each.to_bits() == four[k].to_bits() || (each.is_nan() && four[k].is_nan()),
                    "{p:?} at {}: {each} against {}",
                    xs[k],
                    four[k]
                );
            }
        }
    }
}
