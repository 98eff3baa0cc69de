//! `CompleteTexture::sample` for four fragments at once, the span rasterizer's runs of four:
//! the common textures — 2D, borderless, REPEAT or CLAMP_TO_EDGE on both axes — with the
//! four fragments' coordinates reduced, scaled, floored and split into indices and weights
//! in the lanes of one vector, and their texels read and filtered one fragment at a time;
//! and one fragment of those textures with its two axes on its two levels in the lanes
//! (`one_in_lanes`, which `sample` uses).
//!
//! Each lane does `sample`'s operations in the same order, with no fused step (the q
//! division, `finite`, `reduce`, `floor`, `floor_index`, the weights' products and the
//! mipmap mix), so the colours are `sample`'s bit for bit; wherever a lane would leave the
//! range those shortcuts hold for (|s| ≥ 2^22, levels that differ between the four, a
//! border), the four go through `sample` one by one. The tests below compare the two.

use glam::Vec4;

use super::fixed_point::FixedLevel;
use super::image::TexImage;
use super::params::Wrap;
use super::sampler::{bilinear, unorm_vec, CompleteTexture, Pick, ROUND};
use super::target::Target;

/// 2^22: below it, adding `ROUND` rounds a float to an integer (see `sampler::floor`).
const EXACT: f32 = 4_194_304.0;

/// 2^23: a float in [2^23, 2^24) holds the integer it exceeds 2^23 by in its mantissa.
const MANTISSA: f32 = 8_388_608.0;

/// The levels and filter one λ_base picks (`CompleteTexture::choose`), with that λ_base and
/// the unit's bias for the fragments that go through `sample`.
#[derive(Clone, Copy, Debug)]
pub struct LevelChoice {
    pick: Pick,
    lambda: f32,
    bias: f32,
}

impl CompleteTexture {
    /// Whether `sample_four` can take this texture four at a time (decided in `new`).
    pub(super) fn in_lanes(target: Target, wrap: [Wrap; 3]) -> bool {
        let wraps = |w: Wrap| matches!(w, Wrap::Repeat | Wrap::ClampToEdge);
        target == Target::Tex2D && wraps(wrap[0]) && wraps(wrap[1])
    }

    /// `sample` of four fragments: their coordinates `coords` by component (s, t, r and q
    /// of the four, each a vector of four lanes) and λ_base `lambdas`, with the unit's
    /// bias. The same colours as four calls of `sample`.
    pub fn sample_four(&self, coords: [Vec4; 4], lambdas: [f32; 4], unit_bias: f32) -> [Vec4; 4] {
        self.lanes_four(coords, lambdas, unit_bias)
            .unwrap_or_else(|| self.one_by_one(coords, lambdas, unit_bias))
    }

    /// The levels λ_base `lambda` picks with the unit's bias, for `sample_four_chosen`: what
    /// a triangle whose fragments share one λ chooses once.
    pub fn choose(&self, lambda: f32, unit_bias: f32) -> LevelChoice {
        LevelChoice {
            pick: self.pick(self.lod(lambda, unit_bias)),
            lambda,
            bias: unit_bias,
        }
    }

    /// `sample_four` of four fragments whose λ_base is the one `levels` was chosen for.
    #[inline(always)]
    pub fn sample_four_chosen(&self, coords: [Vec4; 4], levels: LevelChoice) -> [Vec4; 4] {
        match self.chosen_four(coords, levels) {
            Some(c) => c,
            None => self.one_by_one(coords, [levels.lambda; 4], levels.bias),
        }
    }

    /// `sample_four_chosen` in lanes, or None where it takes the four one by one.
    #[inline(always)]
    fn chosen_four(&self, coords: [Vec4; 4], levels: LevelChoice) -> Option<[Vec4; 4]> {
        if !self.lanes {
            return None;
        }
        // (s / 1 is s: a q of 1 needs no division.)
        let (s, t) = if coords[3] == Vec4::ONE {
            (coords[0], coords[1])
        } else {
            quotients(coords)
        };
        let f = pick_weight(levels.pick);
        self.picked(levels.pick, [f; 4], s, t)
    }

    /// `sample` of one fragment whose λ_base is the one `levels` was chosen for.
    pub fn sample_chosen(&self, coord: [f32; 4], levels: LevelChoice) -> [f32; 4] {
        self.sample_picked(coord, levels.pick)
    }

    /// `sample` of each of the four.
    #[inline(never)]
    fn one_by_one(&self, coords: [Vec4; 4], lambdas: [f32; 4], unit_bias: f32) -> [Vec4; 4] {
        let [s, t, r, q] = coords;
        std::array::from_fn(|k| {
            let c = [s[k], t[k], r[k], q[k]];
            Vec4::from_array(self.sample(c, lambdas[k], unit_bias))
        })
    }

    /// The four in lanes, or None where `sample_four` takes them one by one.
    #[inline(always)]
    fn lanes_four(&self, coords: [Vec4; 4], lambdas: [f32; 4], bias: f32) -> Option<[Vec4; 4]> {
        if !self.lanes {
            return None;
        }
        let (s, t) = quotients(coords);
        if lambdas[1..] == lambdas[..3] || !self.lambda_matters() {
            let pick = self.pick(self.lod(lambdas[0], bias));
            return self.picked(pick, [pick_weight(pick); 4], s, t);
        }
        // Their own λ: in lanes if all four pick the same levels and filter.
        // (Spelled out: `map`'s closure stayed a call per fragment.)
        let pick = |l: f32| self.pick(self.lod(l, bias));
        let picks = [
            pick(lambdas[0]),
            pick(lambdas[1]),
            pick(lambdas[2]),
            pick(lambdas[3]),
        ];
        let same = |a: Pick, b: Pick| match (a, b) {
            (
                Pick::Two { level, linear, .. },
                Pick::Two {
                    level: l,
                    linear: n,
                    ..
                },
            ) => level == l && linear == n,
            _ => a == b,
        };
        if !picks[1..].iter().all(|&p| same(p, picks[0])) {
            return None;
        }
        self.picked(picks[0], picks.map(pick_weight), s, t)
    }

    /// The filtered colours of levels `pick` (the upper one weighted `f` per fragment): None
    /// where the lanes do not take them (then each of the four goes through `sample`).
    #[inline(always)]
    pub(super) fn picked(&self, pick: Pick, f: [f32; 4], s: Vec4, t: Vec4) -> Option<[Vec4; 4]> {
        let [ws, wt, ..] = self.params.wrap;
        match self.resolve(pick)? {
            // (None where one of the four is out of the fixed range.)
            Resolved::Fixed(mix) => mix.filter(true, s, t, [ws, wt], f),
            Resolved::Float(mix, linear) => {
                let (us, ut) = (reduce_four(s, ws)?, reduce_four(t, wt)?);
                mix.filter(linear, us, ut, [ws, wt], f)
            }
        }
    }

    /// The levels `pick` names in the filter that reads them in lanes: `fast`'s fixed point
    /// for a LINEAR pick where it serves, the float lanes otherwise; None for a level they
    /// do not take (`LaneLevel::of`).
    #[inline(always)]
    fn resolve(&self, pick: Pick) -> Option<Resolved<'_>> {
        let (d, two, linear) = match pick {
            Pick::One { level, linear } => (level, false, linear),
            Pick::Two { level, linear, .. } => (level, true, linear),
        };
        Some(if self.fixed && linear {
            // (`fixed_serves` checked every level once.)
            Resolved::Fixed(Mix::of(d, two, |d| Some(FixedLevel::of(self.level(0, d))))?)
        } else {
            Resolved::Float(
                Mix::of(d, two, |d| LaneLevel::of(self.level(0, d)))?,
                linear,
            )
        })
    }
}

/// The levels a triangle's shared λ chose, resolved once for its fragments
/// (`CompleteTexture::prepare`): each level's texels and size, the filter, the wraps. What
/// `chosen_four` looks up and checks per four fragments, looked up and checked once.
#[derive(Clone, Copy)]
pub struct PreparedLevels<'a> {
    levels: Resolved<'a>,
    wrap: [Wrap; 2],
    /// The upper level's weight (`pick_weight`).
    weight: f32,
}

/// The chosen levels in the filter that reads them.
#[derive(Clone, Copy)]
enum Resolved<'a> {
    /// In float lanes, NEAREST or LINEAR (`LaneLevel::filter`).
    Float(Mix<LaneLevel<'a>>, bool),
    /// `fast`'s LINEAR in fixed point (`FixedLevel::four`).
    Fixed(Mix<FixedLevel<'a>>),
}

/// A lower level and, for the *_MIPMAP_LINEAR filters, the upper one.
#[derive(Clone, Copy)]
struct Mix<L> {
    lower: L,
    upper: Option<L>,
}

/// A level as a `Resolved` filter reads it.
trait ReadLevel: Copy {
    /// Four fragments' colours at (s, t) as this filter takes them (reduced for the float
    /// lanes, the quotients for fixed point): None where they go one by one.
    fn four(self, linear: bool, s: Vec4, t: Vec4, wrap: [Wrap; 2]) -> Option<[Vec4; 4]>;
}

impl ReadLevel for LaneLevel<'_> {
    #[inline(always)]
    fn four(self, linear: bool, us: Vec4, ut: Vec4, wrap: [Wrap; 2]) -> Option<[Vec4; 4]> {
        self.filter(linear, us, ut, wrap)
    }
}

impl ReadLevel for FixedLevel<'_> {
    #[inline(always)]
    fn four(self, _: bool, s: Vec4, t: Vec4, wrap: [Wrap; 2]) -> Option<[Vec4; 4]> {
        FixedLevel::four(self, s, t, wrap)
    }
}

impl<L: ReadLevel> Mix<L> {
    /// Level `d` and, if `two`, level d + 1, as `of` reads them.
    #[inline(always)]
    fn of(d: usize, two: bool, of: impl Fn(usize) -> Option<L>) -> Option<Self> {
        Some(Mix {
            lower: of(d)?,
            upper: match two {
                true => Some(of(d + 1)?),
                false => None,
            },
        })
    }

    /// The colours each level gives at (s, t), mixed (`mix_four`) with the upper level
    /// weighted `f` per fragment.
    #[inline(always)]
    fn filter(
        self,
        linear: bool,
        s: Vec4,
        t: Vec4,
        wrap: [Wrap; 2],
        f: [f32; 4],
    ) -> Option<[Vec4; 4]> {
        let a = self.lower.four(linear, s, t, wrap)?;
        match self.upper {
            None => Some(a),
            Some(upper) => Some(mix_four(a, upper.four(linear, s, t, wrap)?, f)),
        }
    }
}

/// One level as the lanes read it (`LaneLevel::of`): borderless, below 2^20 texels across
/// and 2^23 in all, its texels as floats or bytes.
#[derive(Clone, Copy)]
struct LaneLevel<'a> {
    texels: LaneTexels<'a>,
    width: usize,
    /// The width and the height, in every lane.
    size: (Vec4, Vec4),
}

#[derive(Clone, Copy)]
enum LaneTexels<'a> {
    Unorm(&'a [Vec4]),
    Bytes(&'a [super::image::Texel]),
}

/// `LaneLevel`'s limit on a level's width and height: any coordinate reduced, scaled to the
/// level and less ½ is then below 2^22, where `floor_four` holds without its check.
const LANE_LEVEL_SIZE: usize = 1 << 20;

impl CompleteTexture {
    /// `levels` resolved for `sample_four_prepared`: None where `chosen_four` would not
    /// take them in lanes (a texture not in lanes, a level with a border or too large).
    pub fn prepare(&self, levels: LevelChoice) -> Option<PreparedLevels<'_>> {
        if !self.lanes {
            return None;
        }
        let [ws, wt, ..] = self.params.wrap;
        Some(PreparedLevels {
            levels: self.resolve(levels.pick)?,
            wrap: [ws, wt],
            weight: pick_weight(levels.pick),
        })
    }

    /// `sample_four_chosen` of the levels `prepared` resolved (`prepare(levels)`): the same
    /// colours bit for bit.
    #[inline(always)]
    pub fn sample_four_prepared(
        &self,
        coords: [Vec4; 4],
        prepared: &PreparedLevels,
        levels: LevelChoice,
    ) -> [Vec4; 4] {
        let (s, t) = if coords[3] == Vec4::ONE {
            (coords[0], coords[1])
        } else {
            quotients(coords)
        };
        let filtered = prepared.filter(s, t);
        filtered.unwrap_or_else(|| self.one_by_one(coords, [levels.lambda; 4], levels.bias))
    }
}

impl PreparedLevels<'_> {
    /// The four fragments' colours at the quotients (s, t): None where they go one by one.
    #[inline(always)]
    fn filter(&self, s: Vec4, t: Vec4) -> Option<[Vec4; 4]> {
        let (wrap, f) = (self.wrap, [self.weight; 4]);
        match self.levels {
            Resolved::Float(mix, linear) => {
                let (us, ut) = (reduce_prepared(s, wrap[0])?, reduce_prepared(t, wrap[1])?);
                mix.filter(linear, us, ut, wrap, f)
            }
            Resolved::Fixed(mix) => mix.filter(true, s, t, wrap, f),
        }
    }
}

impl<'a> LaneLevel<'a> {
    /// `img` as `filter` reads it: None for a level with a border, over 2^23 texels (their
    /// offsets would not fit the mantissa) or over `LANE_LEVEL_SIZE` across (no texture is:
    /// GL_MAX_TEXTURE_SIZE is 4096).
    #[inline(always)]
    fn of(img: &'a TexImage) -> Option<Self> {
        let large = img.width > LANE_LEVEL_SIZE || img.height > LANE_LEVEL_SIZE;
        if img.border != 0 || large || img.texels().len() > 1 << 23 {
            return None;
        }
        let texels = match img.unorm_texels() {
            Some(unorm) => LaneTexels::Unorm(unorm),
            None => LaneTexels::Bytes(img.texels()),
        };
        let (w, h) = (img.width as f32, img.height as f32);
        Some(LaneLevel {
            texels,
            width: img.width,
            size: (Vec4::splat(w), Vec4::splat(h)),
        })
    }

    /// Four fragments filtered on this level at the reduced coordinates (us, ut) (the
    /// sampler's `filter` in lanes): None where a texel offset is beyond the texels (never,
    /// as the indices are wrapped into the level).
    #[inline(always)]
    fn filter(self, linear: bool, us: Vec4, ut: Vec4, wrap: [Wrap; 2]) -> Option<[Vec4; 4]> {
        match self.texels {
            LaneTexels::Unorm(unorm) => self.filter_with(
                linear,
                (us, ut),
                wrap,
                |o| unorm.get(o).copied(),
                |o| unorm.get(o..o + 2).map(|p| [p[0], p[1]]),
            ),
            LaneTexels::Bytes(texels) => self.filter_with(
                linear,
                (us, ut),
                wrap,
                |o| texels.get(o).map(|&t| unorm_vec(t)),
                |o| {
                    texels
                        .get(o..o + 2)
                        .map(|p| [unorm_vec(p[0]), unorm_vec(p[1])])
                },
            ),
        }
    }

    /// `filter` reading texel `o` as `at(o)` gives it and texels `o` and `o + 1` as
    /// `pair(o)` does. Texel offsets j·w + i are computed in the lanes: integers below
    /// 2^23, held exactly, and after adding 2^23 held in the mantissa's low bits.
    #[inline(always)]
    fn filter_with(
        self,
        linear: bool,
        (us, ut): (Vec4, Vec4),
        [ws, wt]: [Wrap; 2],
        at: impl Fn(usize) -> Option<Vec4>,
        pair: impl Fn(usize) -> Option<[Vec4; 2]>,
    ) -> Option<[Vec4; 4]> {
        let (sw, sh) = self.size;
        let offsets = |i: Vec4, j: Vec4| -> [u32; 4] {
            let o = (j * sw + i) + Vec4::splat(MANTISSA);
            bytemuck::cast(o.to_array().map(|o| o.to_bits() & ((1 << 23) - 1)))
        };
        let mut out = [Vec4::ZERO; 4];
        if linear {
            let (a, i0, i1) = linear_axis_reduced(us, sw, ws);
            let (b, j0, j1) = linear_axis_reduced(ut, sh, wt);
            let (na, nb) = (Vec4::ONE - a, Vec4::ONE - b);
            let w00 = (na * nb).to_array();
            let w10 = (a * nb).to_array();
            let w01 = (na * b).to_array();
            let w11 = (a * b).to_array();
            // Where every fragment's four texels are a 2×2 block (no wrap, no clamp to the
            // edge between them: i1 = i0 + 1, j1 = j0 + 1), two pairs from its corner.
            let one = Vec4::ONE;
            if ((i1 - i0).cmpeq(one) & (j1 - j0).cmpeq(one)).all() {
                let corner = offsets(i0, j0);
                for k in 0..4 {
                    let o = corner[k] as usize;
                    let ([t00, t10], [t01, t11]) = (pair(o)?, pair(o + self.width)?);
                    out[k] = t00 * w00[k] + t10 * w10[k] + t01 * w01[k] + t11 * w11[k];
                }
                return Some(out);
            }
            let (o00, o10) = (offsets(i0, j0), offsets(i1, j0));
            let (o01, o11) = (offsets(i0, j1), offsets(i1, j1));
            for k in 0..4 {
                let tap = |o: [u32; 4]| at(o[k] as usize);
                let (t00, t10, t01, t11) = (tap(o00)?, tap(o10)?, tap(o01)?, tap(o11)?);
                out[k] = t00 * w00[k] + t10 * w10[k] + t01 * w01[k] + t11 * w11[k];
            }
        } else {
            let i = nearest_axis_reduced(us, sw, ws);
            let j = nearest_axis_reduced(ut, sh, wt);
            let o = offsets(i, j);
            for k in 0..4 {
                out[k] = at(o[k] as usize)?;
            }
        }
        Some(out)
    }
}

impl CompleteTexture {
    /// `sample_picked` of one fragment at the quotients (s, t) with its axes and levels in
    /// the lanes of one vector — (s, t) on the lower level and on the upper — reduced,
    /// scaled, floored and wrapped together, for a texture `sample_four` takes whose two
    /// axes wrap alike: None where it is not that texture, a level has a border or a
    /// coordinate is beyond the lanes' range (`sample_picked` then filters it itself).
    /// Each lane does `linear_axis`' (or NEAREST's) operations, so the colour is the same.
    #[inline(always)]
    pub(super) fn one_in_lanes(&self, s: f32, t: f32, pick: Pick) -> Option<[f32; 4]> {
        let [ws, wt, ..] = self.params.wrap;
        if !self.lanes || ws != wt {
            return None;
        }
        let (d, upper, linear) = match pick {
            Pick::One { level, linear } => (level, None, linear),
            Pick::Two { level, f, linear } => (level, Some(f), linear),
        };
        let lower = self.level(0, d);
        let higher = self.level(0, d + upper.is_some() as usize);
        let size = |img: &TexImage| (img.width as f32, img.height as f32);
        let ((w0, h0), (w1, h1)) = (size(lower), size(higher));
        let sizes = Vec4::new(w0, h0, w1, h1);
        let coords = Vec4::new(s, t, s, t);
        // Each level's taps: its texel offsets (j·width + i) and weights.
        let taps: [Taps; 2] = if linear {
            let (a, i0, i1) = linear_axis_four(coords, sizes, ws)?;
            let (a, i0, i1) = (a.to_array(), i0.to_array(), i1.to_array());
            let (wa, wb) = (lower.width, higher.width);
            std::array::from_fn(|l| {
                let (k, w) = (2 * l, [wa, wb][l]);
                let o = |i: f32, j: f32| j as usize * w + i as usize;
                let (i, j) = ([i0[k], i1[k]], [i0[k + 1], i1[k + 1]]);
                let offsets = [o(i[0], j[0]), o(i[1], j[0]), o(i[0], j[1]), o(i[1], j[1])];
                Taps::Linear(offsets, (a[k], a[k + 1]))
            })
        } else {
            let i = nearest_axis_four(coords, sizes, ws)?.to_array();
            let (wa, wb) = (lower.width, higher.width);
            [
                Taps::Nearest(i[1] as usize * wa + i[0] as usize),
                Taps::Nearest(i[3] as usize * wb + i[2] as usize),
            ]
        };
        let c0 = taps[0].read(lower)?;
        match upper {
            None => Some(c0),
            Some(f) => {
                let c1 = taps[1].read(higher)?;
                Some(std::array::from_fn(|k| (1.0 - f) * c0[k] + f * c1[k]))
            }
        }
    }
}

/// Where one level is read for one fragment: a NEAREST texel or LINEAR's four with their
/// weights (α, β), as offsets j·width + i.
#[derive(Clone, Copy)]
enum Taps {
    Nearest(usize),
    Linear([usize; 4], (f32, f32)),
}

impl Taps {
    /// The filtered colour of `img` at these taps: None for an image with a border. (The
    /// offsets are integers, not `LaneLevel::filter`'s mantissa bits: no limit on the size.)
    #[inline(always)]
    fn read(self, img: &TexImage) -> Option<[f32; 4]> {
        if img.border != 0 {
            return None;
        }
        match img.unorm_texels() {
            Some(unorm) => self.read_with(|o| unorm.get(o).copied()),
            None => {
                let texels = img.texels();
                self.read_with(|o| texels.get(o).map(|&t| unorm_vec(t)))
            }
        }
    }

    #[inline(always)]
    fn read_with(self, at: impl Fn(usize) -> Option<Vec4>) -> Option<[f32; 4]> {
        match self {
            Taps::Nearest(o) => at(o).map(|c| c.to_array()),
            Taps::Linear(offsets, weights) => bilinear(offsets, weights, at),
        }
    }
}

/// `sample`'s mix of two levels' colours for four fragments, component by component:
/// (1 − f)·a + f·b, the upper level weighted `f[k]` at fragment k. (Spelled out: `from_fn`
/// stayed an out-of-line call.)
#[inline(always)]
pub(super) fn mix_four(a: [Vec4; 4], b: [Vec4; 4], f: [f32; 4]) -> [Vec4; 4] {
    let mix = |k: usize| Vec4::splat(1.0 - f[k]) * a[k] + Vec4::splat(f[k]) * b[k];
    [mix(0), mix(1), mix(2), mix(3)]
}

/// The weight of the upper level in a pick (0 for one level).
#[inline(always)]
fn pick_weight(p: Pick) -> f32 {
    match p {
        Pick::Two { f, .. } => f,
        Pick::One { .. } => 0.0,
    }
}

/// The four fragments' s/q and t/q, as lanes.
#[inline(always)]
fn quotients([s, t, _, q]: [Vec4; 4]) -> (Vec4, Vec4) {
    (s / q, t / q)
}

/// `sampler::finite` and `sampler::reduce` (REPEAT or CLAMP_TO_EDGE) in lanes: None when a
/// coordinate is too large for `floor`'s rounding.
#[inline(always)]
fn reduce_four(s: Vec4, wrap: Wrap) -> Option<Vec4> {
    let s = Vec4::select(s.is_nan_mask(), Vec4::ZERO, s);
    let s = s.clamp(Vec4::splat(-1e30), Vec4::splat(1e30));
    if wrap == Wrap::ClampToEdge {
        return Some(s.clamp(Vec4::splat(-1.0), Vec4::splat(2.0)));
    }
    // `sampler::floor` below 2^22: `floor_four`, with the sign of s.
    Some(s - floor_four(s)?.copysign(s))
}

/// `reduce_four` where the levels are prepared: None for a coordinate `floor_four` would
/// refuse (|s| ≥ 2^22, NaN), which `reduce_four` takes finite and clamped first (REPEAT);
/// NaN made 0 and the clamp to [−1, 2] alone (CLAMP_TO_EDGE: clamping to ±10^30 first
/// changes no finite s's clamp).
#[inline(always)]
fn reduce_prepared(s: Vec4, wrap: Wrap) -> Option<Vec4> {
    if wrap == Wrap::ClampToEdge {
        let s = Vec4::select(s.is_nan_mask(), Vec4::ZERO, s);
        return Some(s.clamp(Vec4::splat(-1.0), Vec4::splat(2.0)));
    }
    if !s.abs().cmplt(Vec4::splat(EXACT)).all() {
        return None;
    }
    Some(s - floor_unchecked(s).copysign(s))
}

/// `linear_axis_four` of a reduced coordinate `u` on a prepared level (below 2^20 texels
/// across, so that u · size − ½ needs no range check).
#[inline(always)]
fn linear_axis_reduced(u: Vec4, size: Vec4, wrap: Wrap) -> (Vec4, Vec4, Vec4) {
    let x = u * size - Vec4::splat(0.5);
    linear_taps(x, floor_unchecked(x), size, wrap)
}

/// `nearest_axis_four` of a reduced coordinate `u` on a prepared level.
#[inline(always)]
fn nearest_axis_reduced(u: Vec4, size: Vec4, wrap: Wrap) -> Vec4 {
    nearest_wrapped(floor_unchecked(u * size), size, wrap)
}

/// `sampler::linear_axis` in lanes: the weights and the two wrapped indices of each lane
/// (integers, as floats), lane k's image `size[k]` texels along its axis.
#[inline(always)]
fn linear_axis_four(s: Vec4, size: Vec4, wrap: Wrap) -> Option<(Vec4, Vec4, Vec4)> {
    let x = reduce_four(s, wrap)? * size - Vec4::splat(0.5);
    Some(linear_taps(x, floor_four(x)?, size, wrap))
}

/// The weight x − ⌊x⌋ and the wrapped indices ⌊x⌋, ⌊x⌋ + 1 of a LINEAR axis, ⌊x⌋ being `f`.
#[inline(always)]
fn linear_taps(x: Vec4, f: Vec4, size: Vec4, wrap: Wrap) -> (Vec4, Vec4, Vec4) {
    let (one, top) = (Vec4::ONE, size - Vec4::ONE);
    let next = f + one;
    let (i0, i1) = if wrap == Wrap::Repeat {
        // ⌊x⌋ is at least −1 and at most size − 1 (see `linear_axis`).
        (
            Vec4::select(f.cmplt(Vec4::ZERO), top, f),
            Vec4::select(next.cmpgt(top), Vec4::ZERO, next),
        )
    } else {
        (f.clamp(Vec4::ZERO, top), next.clamp(Vec4::ZERO, top))
    };
    (x - f, i0, i1)
}

/// The NEAREST index of each lane (`filter_any`'s: ⌊reduce(s) · size⌋ wrapped), as floats.
#[inline(always)]
fn nearest_axis_four(s: Vec4, size: Vec4, wrap: Wrap) -> Option<Vec4> {
    Some(nearest_wrapped(
        floor_four(reduce_four(s, wrap)? * size)?,
        size,
        wrap,
    ))
}

/// A NEAREST index ⌊u · size⌋, `f`, wrapped into the level.
#[inline(always)]
fn nearest_wrapped(f: Vec4, size: Vec4, wrap: Wrap) -> Vec4 {
    let top = size - Vec4::ONE;
    // REPEAT's reduced u is in [0, size]: only `size` itself wraps (to 0).
    let f = if wrap == Wrap::Repeat {
        Vec4::select(f.cmpgt(top), Vec4::ZERO, f)
    } else {
        f
    };
    f.clamp(Vec4::ZERO, top)
}

/// ⌊x⌋ of each lane as `sampler::floor_index` gives it, for |x| < 2^22 (None otherwise):
/// x + 1.5·2^23 rounds to an integer, one less where that went up. (A ⌊x⌋ of 0 comes out
/// +0, as there.)
#[inline(always)]
fn floor_four(x: Vec4) -> Option<Vec4> {
    if !x.abs().cmplt(Vec4::splat(EXACT)).all() {
        return None;
    }
    Some(floor_unchecked(x))
}

/// `floor_four` of lanes known to be below 2^22.
#[inline(always)]
fn floor_unchecked(x: Vec4) -> Vec4 {
    let n = (x + Vec4::splat(ROUND)) - Vec4::splat(ROUND);
    Vec4::select(n.cmpgt(x), n - Vec4::ONE, n)
}

/// A `w` × `h` RGBA texture with its whole mipmap chain, each texel `texel()` (for tests).
#[cfg(test)]
pub(super) fn mipmapped(
    w: usize,
    h: usize,
    params: super::params::TexParams,
    mut texel: impl FnMut() -> [f32; 4],
) -> CompleteTexture {
    use super::format::BaseFormat;
    use std::sync::Arc;
    let mut levels = Vec::new();
    let (mut lw, mut lh) = (w, h);
    loop {
        let rgba: Vec<[f32; 4]> = (0..lw * lh).map(|_| texel()).collect();
        let img = TexImage::from_rgba([lw, lh, 1], 2, 0, 0x1908, BaseFormat::Rgba, &rgba);
        levels.push(Arc::new(img));
        if lw == 1 && lh == 1 {
            break;
        }
        (lw, lh) = ((lw / 2).max(1), (lh / 2).max(1));
    }
    let n = levels.len();
    CompleteTexture::new(Target::Tex2D, levels, n, params)
}

#[cfg(test)]
mod tests {
    use glam::Vec4;

    use super::super::params::{MagFilter, MinFilter, TexParams, Wrap};
    use super::super::sampler::CompleteTexture;
    use crate::test_rng::xorshift64;

    /// A `w` × `h` RGBA texture with its whole mipmap chain of random texels.
    fn texture(
        w: usize,
        h: usize,
        params: TexParams,
        next: &mut impl FnMut() -> u64,
    ) -> CompleteTexture {
        super::mipmapped(w, h, params, || {
            [0; 4].map(|_: i32| (next() % 256) as f32 / 255.0)
        })
    }

    /// Four fragments sampled at once give `sample`'s colours bit for bit (exact and in `fast`'s
    /// fixed point): every filter pair,
    /// REPEAT and CLAMP_TO_EDGE (and CLAMP, which goes one by one) on each axis, square,
    /// oblong and 1-texel images, coordinates near texel centres and edges, far outside,
    /// negative, tiny, huge, NaN and infinite, q of 1, −2, 0.5 and 0, and λ alike or not
    /// within the four (crossing levels, magnified, minified past the last level, NaN).
    #[test]
    fn four_at_once_are_four_samples() {
        let mut next = xorshift64(0x5eed_f00d);
        let mins = [
            MinFilter::Nearest,
            MinFilter::Linear,
            MinFilter::NearestMipmapNearest,
            MinFilter::LinearMipmapNearest,
            MinFilter::NearestMipmapLinear,
            MinFilter::LinearMipmapLinear,
        ];
        let wraps = [Wrap::Repeat, Wrap::ClampToEdge, Wrap::Clamp];
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-9,
            -1e-9,
            3e6,
            -5e6,
            1e30,
            f32::NAN,
            f32::INFINITY,
        ];
        let (mut checked, mut prepared_taken) = (0, 0);
        let (mut case_fast, mut fixed_taken) = (0, 0);
        // (300 × 220 is past `image::UNORM_LIMIT`: its texels are read from their bytes.)
        for (w, h) in [(1, 1), (8, 2), (5, 3), (64, 64), (300, 220)] {
            for min in mins {
                for mag in [MagFilter::Nearest, MagFilter::Linear] {
                    for ws in wraps {
                        for wt in wraps {
                            let params = TexParams {
                                min_filter: min,
                                mag_filter: mag,
                                wrap: [ws, wt, Wrap::Repeat],
                                lod_bias: 0.25,
                                ..TexParams::default()
                            };
                            let tex = texture(w, h, params, &mut next);
                            // (And as `fast` samples it: LINEAR in fixed point where it
                            // serves, prepared as `Resolved::Fixed`.)
                            let fast = case_fast % 2 == 1;
                            case_fast += 1;
                            fixed_taken += (fast && tex.fixed_serves()) as usize;
                            let tex = if fast { tex.fixed_point() } else { tex };
                            for case in 0..60 {
                                let mut coord = |k: u64| -> f32 {
                                    let r = next();
                                    if (r + k).is_multiple_of(13) {
                                        specials[(r >> 8) as usize % specials.len()]
                                    } else {
                                        ((r >> 11) % 40_000) as f32 / 8_000.0 - 2.0
                                    }
                                };
                                let q = [1.0, -2.0, 0.5, 0.0][case % 4];
                                let coords: [Vec4; 4] = std::array::from_fn(|k| {
                                    let (s, t) = (coord(k as u64), coord(k as u64 + 5));
                                    Vec4::new(s * q, t * q, 0.0, q)
                                });
                                let base = ((next() % 160) as f32 - 40.0) / 16.0;
                                let lambdas: [f32; 4] = match case % 3 {
                                    0 => [base; 4],
                                    1 => std::array::from_fn(|k| base + k as f32 * 0.3),
                                    _ => [base, f32::NAN, base + 9.0, -base],
                                };
                                let by_component =
                                    [0, 1, 2, 3].map(|c| Vec4::from_array(coords.map(|v| v[c])));
                                let four = tex.sample_four(by_component, lambdas, -0.5);
                                // One λ for the four: levels chosen once give the same.
                                let levels = tex.choose(base, -0.5);
                                let chosen = (case % 3 == 0)
                                    .then(|| tex.sample_four_chosen(by_component, levels));
                                // And chosen once, resolved once.
                                let prepared = tex.prepare(levels).filter(|_| case % 3 == 0);
                                prepared_taken += prepared.is_some() as usize;
                                let prepared = prepared
                                    .map(|p| tex.sample_four_prepared(by_component, &p, levels));
                                for k in 0..4 {
                                    let one = tex.sample(coords[k].to_array(), lambdas[k], -0.5);
                                    let bits = |c: Vec4| c.to_array().map(f32::to_bits);
                                    let all = [Some(four), chosen, prepared];
                                    for got in all.into_iter().flatten() {
                                        assert_eq!(
                                            bits(got[k]),
                                            one.map(f32::to_bits),
                                            "{w}x{h} {min:?}/{mag:?} {ws:?},{wt:?}: {:?} λ {}",
                                            coords[k],
                                            lambdas[k]
                                        );
                                    }
                                    checked += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 60_000);
        assert!(prepared_taken > 4_000, "{prepared_taken} prepared");
        assert!(fixed_taken > 20, "{fixed_taken} textures in fixed point");
    }

    /// One fragment with its axes and levels in lanes gives the colour of the level-by-level
    /// filter bit for bit, for every filter pair, both wraps alike on the two axes (unlike
    /// wraps and CLAMP are refused), square, oblong, 1-texel and byte-read images, and
    /// coordinates near texel edges, far out, tiny, huge, NaN and infinite.
    #[test]
    fn one_in_lanes_is_the_filter() {
        let mut next = xorshift64(0x0de1_1a7e);
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1e-9,
            3e6,
            -5e6,
            1e30,
            f32::NAN,
            f32::INFINITY,
        ];
        let (mut lanes, mut refused) = (0, 0);
        for (w, h) in [(1, 1), (8, 2), (5, 3), (64, 64), (300, 220)] {
            for min in [
                MinFilter::Nearest,
                MinFilter::LinearMipmapNearest,
                MinFilter::NearestMipmapLinear,
                MinFilter::LinearMipmapLinear,
            ] {
                for mag in [MagFilter::Nearest, MagFilter::Linear] {
                    for wrap in [
                        [Wrap::Repeat; 2],
                        [Wrap::ClampToEdge; 2],
                        [Wrap::Repeat, Wrap::ClampToEdge],
                        [Wrap::Clamp; 2],
                    ] {
                        let params = TexParams {
                            min_filter: min,
                            mag_filter: mag,
                            wrap: [wrap[0], wrap[1], Wrap::Repeat],
                            ..TexParams::default()
                        };
                        let tex = texture(w, h, params, &mut next);
                        for _ in 0..200 {
                            let mut coord = || {
                                let r = next();
                                if r.is_multiple_of(11) {
                                    specials[(r >> 8) as usize % specials.len()]
                                } else {
                                    ((r >> 11) % 64_000) as f32 / 8_000.0 - 4.0
                                }
                            };
                            let (s, t) = (coord(), coord());
                            let lambda = ((next() % 200) as f32 - 50.0) / 16.0;
                            let pick = tex.pick(tex.lod(lambda, 0.0));
                            let by_filter = tex.filtered(0, [s, t, 0.0], pick);
                            match tex.one_in_lanes(s, t, pick) {
                                Some(c) => {
                                    let bits = |c: [f32; 4]| c.map(f32::to_bits);
                                    assert_eq!(
                                        bits(c),
                                        bits(by_filter),
                                        "{w}x{h} {min:?}/{mag:?} {wrap:?} ({s}, {t}) {pick:?}"
                                    );
                                    lanes += 1;
                                }
                                None => refused += 1,
                            }
                        }
                    }
                }
            }
        }
        assert!(
            lanes > 15_000 && refused > 8_000,
            "{lanes} in lanes, {refused} not"
        );
    }
}
