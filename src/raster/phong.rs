//! Triangles of the `pixel` quality mode: the lighting equation evaluated at each fragment
//! (Phong shading) on the perspective-correctly interpolated eye position, normal and vertex
//! colour. Coverage, fill rule and depth are `triangle::rasterize_triangle`'s, computed the
//! same way from the same helpers, so pixel mode covers exactly the pixels exact mode does.
//! The rules (renormalization, facing, what stays per-vertex) are in docs/pixel-mode.md.

use glam::{Vec3, Vec4};

use super::clip::Clippable;
use super::fragment::{FragmentOps, FragmentProbe};
use super::triangle::{depth_offset, perspective_q, sum_colors, DepthOffset, Planes, Snapped};
use super::{ClipVertex, WinVertex};
use crate::lighting::per_fragment::{FragmentLighter, PixelLighting};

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
}

impl PhongVertex {
    pub fn new(eye: Vec4, normal: Vec3, color: Vec4) -> Self {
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
        }
    }

    #[inline]
    fn lerp(&self, o: &PhongVertex, t: f32) -> PhongVertex {
        PhongVertex {
            eye: self.eye + (o.eye - self.eye) * t,
            normal: self.normal + (o.normal - self.normal) * t,
            color: self.color + (o.color - self.color) * t,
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
    /// Index of the draw's `PixelLighting` in the queue.
    pub lighting: u32,
    /// Facing (two-sided lighting lights back faces with the back material).
    pub front: bool,
}

/// Rasterizes one pixel-mode triangle into `ops`, lighting each fragment that passes the
/// depth test.
pub fn rasterize_phong(
    verts: [&WinVertex; 3],
    prim: &PhongPrim,
    lighting: &PixelLighting,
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
    let perspective = weights.is_some();
    let plane = |v0: Vec4, v1: Vec4, v2: Vec4| t.planes.vec4([v0, v1, v2], weights);
    let eye_plane = plane(pa.eye, pb.eye, pc.eye);
    let normal_plane = plane(pa.normal, pb.normal, pc.normal);
    // q and the fog coordinate share one plane (x: q, y: fog·q).
    let qf_plane = plane(
        Vec4::new(1.0, a.fog, 0.0, 0.0),
        Vec4::new(1.0, b.fog, 0.0, 0.0),
        Vec4::new(1.0, c.fog, 0.0, 0.0),
    );
    let setup = lighting.for_facing(prim.front);
    let tracked = setup.tracked != [None, None];
    let color_plane = tracked.then(|| plane(pa.color, pb.color, pc.color));
    let separate = setup.separate_specular;
    let fog = ops.fog;
    let front = prim.front;
    lighter.begin();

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
                    ops.fragment_at(at, z.clamp(0.0, 1.0), || {
                        let qf = qf_plane.at(fxf, fyf);
                        let inv_q = if perspective { 1.0 / qf.x } else { 1.0 };
                        let eye = eye_plane.at(fxf, fyf) * inv_q;
                        let nl = normal_plane.at(fxf, fyf) * inv_q;
                        let color = color_plane.map_or(Vec4::ONE, |p| p.at(fxf, fyf) * inv_q);
                        let lit = lighter.light(setup, front, eye, renormalized(nl), color);
                        let out = if separate {
                            sum_colors(lit.primary, lit.secondary)
                        } else {
                            lit.primary
                        };
                        match fog {
                            Some(f) => f.apply(out, qf.y * inv_q),
                            None => out,
                        }
                    });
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
