//! Vertex transformation (section 2.11): positions to eye and clip space, normals by the
//! inverse transpose of the modelview's upper 3×3, then GL_NORMALIZE / GL_RESCALE_NORMAL.

use std::ops::Range;

use glam::{DMat3, DMat4, DVec3, DVec4, Mat3, Mat4, Vec3, Vec4, Vec4Swizzles};

use crate::lighting::eval::{shade_rounded, shade_with};
use crate::lighting::geometry::{Inputs, NORMAL_BAND};
use crate::lighting::kernel::Accuracy;
use crate::lighting::reference::shade_reference;
use crate::lighting::shared_runs::position_free;
use crate::lighting::{LitColors, LitState};
use crate::quality::Quality;
use crate::state::point_params::PointParams;
use crate::state::TransformState;
use crate::vertex::batch::{ShadedVertices, VertexBatch};

/// The matrices one draw needs, derived once from the stacks.
#[derive(Clone)]
pub struct DrawTransform {
    pub modelview: Mat4,
    pub mvp: Mat4,
    /// The same in f64, for the `reference` quality mode.
    pub modelview64: DMat4,
    pub mvp64: DMat4,
    /// The quality mode of the draw: `reference` transforms in f64 and lights with the f64
    /// oracle, `fast` takes the lighting kernel's approximations, `pixel` lights filled
    /// triangles per fragment (when lighting is on).
    pub quality: Quality,
    /// GL_FOG: each vertex needs its fog coordinate, the eye distance |z_e|.
    pub fog: bool,
    /// Point parameters other than the identity: each vertex gets its derived point size
    /// from the point size and its eye distance.
    pub points: Option<(f32, PointParams)>,
    /// Maps object normals to eye normals (already including the rescale factor).
    pub normal: DMat3,
    /// The same in f32, for normals of ordinary size (see `eye_normal`).
    pub normal32: Mat3,
    pub normalize: bool,
    /// GL_RESCALE_NORMAL as it was (already folded into `normal`).
    pub rescale_normal: bool,
    /// The n·VP band for `exact`'s f32 eye normals (`Inputs::normal_band`).
    pub normal_band: f32,
    /// Per row of the modelview: Σ|m_ij| over the first three columns, and |m_i3|; None when
    /// its last row is not (0, 0, 0, 1). What `eye_error` bounds the f32 product's error by.
    pub eye_rows: Option<(Vec3, Vec3)>,
}

impl DrawTransform {
    pub fn new(t: &TransformState) -> Self {
        Self::new_after(t, None)
    }

    /// `new`, taking the normal matrices from `previous` when its modelview has the same
    /// upper 3×3 (a glTranslate between draws changes only the positions' transform).
    pub fn new_after(t: &TransformState, previous: Option<&DrawTransform>) -> Self {
        let mv: DMat4 = *t.modelview();
        let mvp = *t.projection.top() * mv;
        let same_normals = previous.filter(|p| {
            p.normalize == t.normalize
                && p.rescale_normal == t.rescale_normal
                && DMat3::from_mat4(p.modelview64) == DMat3::from_mat4(mv)
        });
        let (rescaled, normal_band) = match same_normals {
            Some(p) => (p.normal, p.normal_band),
            None => {
                let normal = normal_matrix(&mv);
                let mut rescaled = normal;
                if t.rescale_normal && !t.normalize {
                    // Section 2.11.3: f = 1 / |third row of the inverse's upper 3×3| — the
                    // third column of its transpose, which is what `normal` holds.
                    let len = robust_length(normal.z_axis);
                    if len > 0.0 && len.is_finite() {
                        rescaled = normal * (1.0 / len);
                    }
                }
                (rescaled, normal_band_of(&mv))
            }
        };
        let rows = mv.transpose();
        let eye_rows = (rows.w_axis == DVec4::W).then(|| {
            let sum = |r: DVec4| (r.x.abs() + r.y.abs() + r.z.abs()) as f32;
            (
                Vec3::new(sum(rows.x_axis), sum(rows.y_axis), sum(rows.z_axis)),
                DVec3::new(rows.x_axis.w, rows.y_axis.w, rows.z_axis.w)
                    .abs()
                    .as_vec3(),
            )
        });
        DrawTransform {
            modelview: mv.as_mat4(),
            mvp: mvp.as_mat4(),
            modelview64: mv,
            mvp64: mvp,
            quality: Quality::Exact,
            fog: false,
            points: None,
            normal: rescaled,
            normal32: rescaled.as_mat3(),
            normalize: t.normalize,
            rescale_normal: t.rescale_normal,
            normal_band,
            eye_rows,
        }
    }

    /// A bound on |f32 eye position − the oracle's| (Euclidean) for each of `positions`: the
    /// f32 product errs by at most (3 + 1)·u·Σ_j|m_ij||p_j| per component (u = 2⁻²⁴; the
    /// entries' own rounding is one more u, the oracle's final rounding another), taken with
    /// 8u for margin and √3 < 1.8 for the length. f32::MAX (every decision to f64) for a
    /// projective modelview or non-finite positions.
    pub fn eye_error(&self, positions: &[Vec4]) -> f32 {
        let Some((sums, translation)) = self.eye_rows else {
            return f32::MAX;
        };
        let m = positions.iter().fold(Vec4::ZERO, |a, p| a.max(p.abs()));
        let rows = sums * m.truncate().max_element() + translation * m.w;
        let bound = 1.8 * 8.0 * f32::EPSILON / 2.0 * rows.max_element();
        if bound.is_finite() && m.is_finite() {
            bound
        } else {
            f32::MAX
        }
    }

    /// Sets what the draw does beside its matrices: its quality mode `quality` (see the
    /// field), whether fog (GL_FOG) applies, and its point size `size` with point parameters
    /// `p`. (In place: the transform is large, and this runs at every state change.)
    pub fn set_draw_options(&mut self, quality: Quality, fog: bool, size: f32, p: PointParams) {
        self.quality = quality;
        self.fog = fog;
        self.points = (!p.is_identity()).then_some((size, p));
    }

    /// Whether clip coordinates are computed in f64 exactly as `reference` computes them
    /// (every mode but `fast`): then every decision made on them — clipping against the view
    /// volume and the user planes, the facing sign, culling, the pixel grid — is the oracle's.
    /// (Eye positions and normals stay f32 outside `reference`: the lighting bands their
    /// decisions by `eye_error` and `normal_band`.) docs/lighting-extremes.md, "Decisions
    /// at a jump".
    pub fn clips_in_f64(&self) -> bool {
        self.quality != Quality::Fast
    }

    #[inline]
    pub fn eye_normal(&self, n: Vec3) -> Vec3 {
        // f32 where it is as good as f64 rounded to f32 within a few ulps (far below what a
        // colour level needs): finite results of ordinary length; f64 for the rest. (The
        // lighting's decisions widen their bands by this rounding: `normal_band`.)
        let e = self.normal32 * n;
        let len2 = e.length_squared();
        if self.quality != Quality::Reference && (1e-30..=1e30).contains(&len2) {
            return if self.normalize {
                e * (1.0 / len2.sqrt())
            } else {
                e
            };
        }
        self.eye_normal64(n)
    }

    /// `eye_normal` in f64 throughout: any size, NaN and infinities included.
    pub fn eye_normal64(&self, n: Vec3) -> Vec3 {
        let e = self.normal * n.as_dvec3();
        if self.normalize {
            let len = robust_length(e);
            if len > 0.0 && len.is_finite() {
                return (e / len).as_vec3();
            }
            // Zero stays zero (no diffuse, no specular); non-finite input gives zero too.
            return Vec3::ZERO;
        }
        let v = e.as_vec3();
        if v.is_finite() {
            v
        } else {
            Vec3::ZERO
        }
    }
}

/// The n·VP band of f32 eye normals under `mv`: NORMAL_BAND (the lighting's own arithmetic)
/// plus their rounding, which is at most 8u·(cond∞ + 1) of max|n| for the upper 3×3's
/// condition number (the matrix's rounding, the product's, the normalisation's, the
/// oracle's). Infinite (every such decision to f64) for a singular matrix.
fn normal_band_of(mv: &DMat4) -> f32 {
    let m = DMat3::from_mat4(*mv);
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return f32::MAX;
    }
    let norm = |m: DMat3| {
        let r = m.transpose();
        [r.x_axis, r.y_axis, r.z_axis]
            .map(|r| r.abs().element_sum())
            .into_iter()
            .fold(0.0, f64::max)
    };
    let cond = norm(m) * norm(m.inverse());
    let band = NORMAL_BAND as f64 + 8.0 * f64::from(f32::EPSILON) / 2.0 * (cond + 1.0);
    if band.is_finite() {
        band.min(f32::MAX as f64) as f32
    } else {
        f32::MAX
    }
}

/// (M⁻¹)ᵀ of the upper 3×3, computed as cofactor / determinant. A singular modelview has no
/// inverse: then the cofactor matrix alone is used, which still maps normals of a flattened
/// object onto the flattening direction and never divides by zero (documented choice).
pub fn normal_matrix(mv: &DMat4) -> DMat3 {
    let m = DMat3::from_mat4(*mv);
    let (c0, c1, c2) = (m.x_axis, m.y_axis, m.z_axis);
    // Columns of the cofactor matrix: the cross products of pairs of columns.
    let cof = DMat3::from_cols(c1.cross(c2), c2.cross(c0), c0.cross(c1));
    let det = c0.dot(c1.cross(c2));
    if det != 0.0 && det.is_finite() && (cof * (1.0 / det)).is_finite() {
        cof * (1.0 / det)
    } else {
        cof
    }
}

/// |v| without overflow or underflow: scaled by the largest component first.
#[inline]
pub fn robust_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return if m.is_nan() { f64::NAN } else { m };
    }
    m * (v / m).length()
}

/// Transforms and shades `batch[range]`, appending to `out`.
pub fn transform_and_shade(
    t: &DrawTransform,
    lighting: &LitState,
    batch: &VertexBatch,
    range: Range<usize>,
    out: &mut ShadedVertices,
) {
    let positions = &batch.position[range.clone()];
    // `reference`: f64 products, rounded once to the f32 the rest of the pipeline stores.
    let reference = t.quality == Quality::Reference;
    let apply = |m: &Mat4, m64: &DMat4, p: Vec4| {
        if reference {
            (*m64 * p.as_dvec4()).as_vec4()
        } else {
            *m * p
        }
    };
    // The oracle's eye position and normal of vertex i of the range, for the lighting's
    // decisions redone in f64 (`exact` transforms them in f32).
    let normals = &batch.normal[range.clone()];
    // `first`: the vertex of the range each shaded vertex is (None: the i-th).
    let shade_fn = |l: &LitState,
                    e: &[Vec4],
                    n: &[Vec3],
                    c: &[Vec4],
                    first: Option<&[usize]>,
                    o: &mut LitColors<'_>| {
        let accuracy = match t.quality {
            Quality::Reference => return shade_reference(l, e, n, c, o),
            Quality::Fast => Accuracy::Fast,
            Quality::Exact | Quality::Pixel => Accuracy::Exact,
        };
        if !l.enabled {
            return shade_with(l, accuracy, e, n, c, o);
        }
        let oracle = |i: usize| {
            let i = first.map_or(i, |f| f[i]);
            let eye = (t.modelview64 * positions[i].as_dvec4()).as_vec4();
            (eye, t.eye_normal64(normals[i]))
        };
        let inputs = Inputs {
            eye_error: t.eye_error(positions),
            normal_band: t.normal_band,
            oracle: Some(&oracle),
            offset: 0,
        };
        shade_rounded(l, accuracy, &inputs, e, n, c, o)
    };
    if t.clips_in_f64() {
        out.clip.extend(
            positions
                .iter()
                .map(|&p| (t.mvp64 * p.as_dvec4()).as_vec4()),
        );
    } else {
        out.clip.extend(positions.iter().map(|&p| t.mvp * p));
    }
    if t.fog && batch.fog_coord.len() >= range.end {
        // GL_FOG_COORDINATE: the vertices' own (glFogCoord, the fog-coordinate array).
        out.fog.extend_from_slice(&batch.fog_coord[range.clone()]);
    } else if t.fog {
        // Fog coordinate: the eye-plane distance |z_e| (what Mesa uses by default).
        // (Of the homogeneous eye position, not divided by w — as Mesa computes it.)
        let row_z = t.modelview64.row(2);
        out.fog.extend(
            positions
                .iter()
                .map(|&p| row_z.dot(p.as_dvec4()).abs() as f32),
        );
    }
    if let Some((size, params)) = t.points {
        // Section 3.3: d is the distance from the eye to the vertex in eye coordinates.
        out.point_size.extend(positions.iter().map(|&p| {
            let e = t.modelview64 * p.as_dvec4();
            let xyz = if e.w != 0.0 { e.xyz() / e.w } else { e.xyz() };
            params.derived_size(size, xyz.length() as f32)
        }));
    }
    if lighting.enabled {
        // The eye-space arrays are moved out while `shade` appends colours to `out`.
        let (mut eye, mut normals) = (
            std::mem::take(&mut out.eye),
            std::mem::take(&mut out.eye_normal),
        );
        let start = eye.len();
        eye.extend(
            positions
                .iter()
                .map(|&p| apply(&t.modelview, &t.modelview64, p)),
        );
        normals.extend(batch.normal[range.clone()].iter().map(|&n| t.eye_normal(n)));
        let (e, n, c) = (
            &eye[start..],
            &normals[start..],
            &batch.color[range.clone()],
        );
        // Lighting that ignores position: each run of one normal and colour lit once.
        let mut runs = std::mem::take(&mut out.runs);
        let kernel = matches!(t.quality, Quality::Exact | Quality::Fast | Quality::Pixel);
        if kernel && position_free(lighting) && runs.find(&batch.normal[range], c, e, n) {
            let mut colors = out.lit_colors();
            let before = colors.lengths();
            let first = Some(&runs.first[..]);
            shade_fn(
                lighting,
                &runs.eye,
                &runs.normal,
                &runs.color,
                first,
                &mut colors,
            );
            runs.expand(&mut colors, before, e.len());
        } else {
            shade_fn(lighting, e, n, c, None, &mut out.lit_colors());
        }
        out.runs = runs;
        (out.eye, out.eye_normal) = (eye, normals);
    } else {
        let c = &batch.color[range.clone()];
        shade_fn(lighting, &[], &[], c, None, &mut out.lit_colors());
        if batch.secondary.len() >= range.end {
            // GL_COLOR_SUM with lighting off: the vertices' secondary colours are summed.
            out.front_secondary
                .extend_from_slice(&batch.secondary[range]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bits of shaded colours: front, front secondary, back, back secondary.
    fn colour_bits(v: &ShadedVertices) -> [Vec<[u32; 4]>; 4] {
        let bits = |c: &[Vec4]| c.iter().map(|c| c.to_array().map(f32::to_bits)).collect();
        [
            bits(&v.front),
            bits(&v.front_secondary),
            bits(&v.back),
            bits(&v.back_secondary),
        ]
    }

    /// Directional lights, the infinite viewer: runs of one normal are lit once
    /// (`shared_runs`). A cube's faces (runs of four, two of them split by the same normal
    /// with -0.0, one by a colour change under colour material, one by a homogeneous
    /// position), two-sided with separate specular, in every quality: the colours equal
    /// lighting each vertex alone, bit for bit.
    #[test]
    fn runs_of_one_normal_light_as_each_vertex_alone() {
        use crate::lighting::params::{
            ColorControl, ColorMaterialMode, LightModelParam, LightParam, MaterialParam,
        };
        use crate::lighting::LightingState;
        use crate::state::enums::Face;
        let mut s = LightingState::default();
        s.enabled = true;
        let mv = DMat4::IDENTITY;
        for (l, d) in [
            (0, Vec4::new(0.3, 0.5, 1.0, 0.0)),
            (1, Vec4::new(-1.0, 0.2, 0.4, 0.0)),
        ] {
            s.set_light_enabled(l, true);
            s.set_light(l, LightParam::Position(d), &mv).unwrap();
            s.set_light(l, LightParam::Specular(Vec4::ONE), &mv)
                .unwrap();
        }
        for p in [
            MaterialParam::Specular(Vec4::new(0.9, 0.8, 0.7, 1.0)),
            MaterialParam::Shininess(24.0),
            MaterialParam::AmbientAndDiffuse(Vec4::new(0.6, 0.3, 0.2, 1.0)),
        ] {
            s.set_material(Face::FrontAndBack, p).unwrap();
        }
        s.set_light_model(LightModelParam::TwoSide(true));
        s.set_light_model(LightModelParam::ColorControl(
            ColorControl::SeparateSpecular,
        ));
        let mut batch = VertexBatch::default();
        let faces = [
            Vec3::X,
            -Vec3::X,
            Vec3::Y,
            -Vec3::Y,
            Vec3::Z,
            Vec3::new(-0.0, 0.0, -1.0),
        ];
        for (f, &n) in faces.iter().enumerate() {
            for k in 0..4 {
                let p = Vec4::new(k as f32 * 0.3, f as f32 * 0.2, -2.0, 1.0);
                // The last face: one homogeneous position, one -0.0 in the normal.
                let p = if f == 5 && k == 2 { p * 2.0 } else { p };
                let n = if f == 4 && k == 3 {
                    Vec3::new(-0.0, 0.0, 1.0)
                } else {
                    n
                };
                let c = Vec4::new(0.5, 0.5, if f == 3 && k >= 2 { 1.0 } else { 0.5 }, 1.0);
                batch.push(p, n, c, true);
            }
        }
        for tracking in [false, true] {
            if tracking {
                s.set_color_material(Face::Front, ColorMaterialMode::Diffuse);
                s.set_color_material_enabled(true, Vec4::ONE);
            }
            let lit = LitState::new(s.clone());
            assert!(crate::lighting::shared_runs::position_free(&lit) || tracking);
            for quality in [Quality::Exact, Quality::Fast, Quality::Pixel] {
                let t = DrawTransform {
                    quality,
                    ..DrawTransform::new(&TransformState::default())
                };
                let mut whole = ShadedVertices::default();
                transform_and_shade(&t, &lit, &batch, 0..24, &mut whole);
                let mut alone = ShadedVertices::default();
                for i in 0..24 {
                    transform_and_shade(&t, &lit, &batch, i..i + 1, &mut alone);
                }
                let (whole, alone) = (colour_bits(&whole), colour_bits(&alone));
                for (a, b) in whole.iter().zip(&alone) {
                    assert_eq!(a.len(), 24, "{quality:?} tracking {tracking}");
                    assert_eq!(a, b, "{quality:?} tracking {tracking}");
                }
            }
        }
    }

    /// Colour material with a colour a vertex (`lighting::lane_faces`): positional lights
    /// (attenuated, a spot) and a directional one, two-sided, with and without separate
    /// specular, every colour material mode on each face, colours changing from vertex to
    /// vertex around a run of one colour, and colours the f32 sums refuse (2·10^6, NaN, a
    /// negative one). In every quality the colours equal those of each vertex lit in a run
    /// of its own colour (eight copies of it: the run path), bit for bit.
    #[test]
    fn per_vertex_colours_light_as_runs_of_one_colour() {
        use crate::lighting::params::{
            ColorControl, ColorMaterialMode, LightModelParam, LightParam, MaterialParam,
        };
        use crate::lighting::LightingState;
        use crate::state::enums::Face;
        let mut base = LightingState::default();
        base.enabled = true;
        let mv = DMat4::IDENTITY;
        let lights = [
            (0, Vec4::new(0.5, 1.0, 1.0, 1.0)),
            (1, Vec4::new(-1.0, 0.2, 0.4, 0.0)),
            (2, Vec4::new(0.0, -0.5, 2.0, 1.0)),
        ];
        for (l, p) in lights {
            base.set_light_enabled(l, true);
            base.set_light(l, LightParam::Position(p), &mv).unwrap();
            base.set_light(l, LightParam::Specular(Vec4::new(1.0, 0.9, 0.8, 1.0)), &mv)
                .unwrap();
        }
        base.set_light(0, LightParam::QuadraticAttenuation(0.2), &mv)
            .unwrap();
        base.set_light(2, LightParam::SpotDirection(Vec3::new(0.0, 0.2, -1.0)), &mv)
            .unwrap();
        base.set_light(2, LightParam::SpotCutoff(40.0), &mv)
            .unwrap();
        base.set_light(2, LightParam::SpotExponent(8.0), &mv)
            .unwrap();
        for p in [
            MaterialParam::Specular(Vec4::new(0.9, 0.8, 0.7, 1.0)),
            MaterialParam::Shininess(24.0),
            MaterialParam::Emission(Vec4::new(0.05, 0.0, 0.1, 1.0)),
        ] {
            base.set_material(Face::FrontAndBack, p).unwrap();
        }
        base.set_light_model(LightModelParam::TwoSide(true));
        let mut batch = VertexBatch::default();
        let n_vertices = 45;
        for i in 0..n_vertices {
            let a = i as f32 * 0.37;
            let p = Vec4::new(a.cos() * 0.8, a.sin() * 0.6, -2.0 + 0.01 * i as f32, 1.0);
            let n = Vec3::new(a.sin(), 0.3, a.cos());
            let c = match i {
                // A run of one colour (the run path, inside a draw of changing colours).
                12..=23 => Vec4::new(0.2, 0.7, 0.4, 1.0),
                5 => Vec4::new(2e6, 0.5, 0.5, 1.0),
                30 => Vec4::new(0.5, f32::NAN, 0.5, 1.0),
                31 => Vec4::new(-0.5, 0.5, 0.25, 0.5),
                _ => Vec4::new(0.5 + 0.5 * a.sin(), 0.5, 0.5 + 0.5 * (2.0 * a).cos(), 0.75),
            };
            batch.push(p, n, c, true);
        }
        let modes = [
            ColorMaterialMode::AmbientAndDiffuse,
            ColorMaterialMode::Diffuse,
            ColorMaterialMode::Ambient,
            ColorMaterialMode::Emission,
            ColorMaterialMode::Specular,
        ];
        let mut checked = 0;
        for (m, mode) in modes.into_iter().enumerate() {
            for face in [Face::Front, Face::Back, Face::FrontAndBack] {
                let mut s = base.clone();
                let control = if m % 2 == 0 {
                    ColorControl::SeparateSpecular
                } else {
                    ColorControl::SingleColor
                };
                s.set_light_model(LightModelParam::ColorControl(control));
                s.set_color_material(face, mode);
                s.set_color_material_enabled(true, Vec4::ONE);
                let lit = LitState::new(s);
                for quality in [Quality::Exact, Quality::Fast, Quality::Pixel] {
                    let t = DrawTransform {
                        quality,
                        ..DrawTransform::new(&TransformState::default())
                    };
                    let mut whole = ShadedVertices::default();
                    transform_and_shade(&t, &lit, &batch, 0..n_vertices, &mut whole);
                    let mut runs = ShadedVertices::default();
                    for i in 0..n_vertices {
                        let mut copies = VertexBatch::default();
                        for _ in 0..8 {
                            copies.push(batch.position[i], batch.normal[i], batch.color[i], true);
                        }
                        let mut eight = ShadedVertices::default();
                        transform_and_shade(&t, &lit, &copies, 0..8, &mut eight);
                        runs.front.push(eight.front[0]);
                        runs.back.push(eight.back[0]);
                        if let Some(&c) = eight.front_secondary.first() {
                            runs.front_secondary.push(c);
                            runs.back_secondary.push(eight.back_secondary[0]);
                        }
                    }
                    let (whole, runs) = (colour_bits(&whole), colour_bits(&runs));
                    for (a, b) in whole.iter().zip(&runs) {
                        assert_eq!(a, b, "{quality:?} {mode:?} {face:?}");
                        checked += a.len();
                    }
                }
            }
        }
        assert!(checked > 5 * 3 * 3 * 2 * n_vertices);
    }

    #[test]
    fn normal_matrix_is_inverse_transpose() {
        let mv = DMat4::from_scale(DVec3::new(2.0, 0.5, 1.0));
        let n = normal_matrix(&mv) * DVec3::new(1.0, 1.0, 0.0);
        assert!((n - DVec3::new(0.5, 2.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn singular_modelview_gives_finite_normals() {
        let flat = DMat4::from_scale(DVec3::new(1.0, 0.0, 1.0));
        let n = normal_matrix(&flat) * DVec3::new(0.3, 0.4, 0.5);
        assert!(n.is_finite());
        assert!(n.x.abs() < 1e-12 && n.z.abs() < 1e-12 && n.y != 0.0);
        let zero = normal_matrix(&DMat4::ZERO);
        assert_eq!(zero * DVec3::ONE, DVec3::ZERO);
    }

    #[test]
    fn normalize_keeps_the_direction_of_tiny_and_huge_normals() {
        let t = TransformState {
            normalize: true,
            ..Default::default()
        };
        let d = DrawTransform::new(&t);
        for s in [1e-30f32, 1e30, 1e-44] {
            let n = d.eye_normal(Vec3::new(3.0, 4.0, 0.0) * s);
            assert!((n - Vec3::new(0.6, 0.8, 0.0)).length() < 1e-6, "{s}: {n}");
        }
        assert_eq!(d.eye_normal(Vec3::ZERO), Vec3::ZERO);
    }
}
