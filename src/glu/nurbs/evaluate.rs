//! One vertex of GLU_NURBS_TESSELLATOR mode: each map of the patch evaluated at (u, v),
//! positions divided through, and the normal — the map's, or the unit normal ∂S/∂u × ∂S/∂v
//! of the surface itself.

use super::maps::Role;
use super::output::PatchMap;

/// What the callbacks receive for one vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Evaluated {
    pub position: [f32; 3],
    pub normal: Option<[f32; 3]>,
    pub color: Option<[f32; 4]>,
    /// The texture map's components (1 to 4 used).
    pub tex_coord: Option<([f32; 4], usize)>,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The position at (u, v) and its partials, divided through for homogeneous maps
/// (S = P/w, S' = (P' − S w')/w).
fn position(m: &PatchMap, u: f64, v: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (p, pu, pv) = m.piece.eval(u, v);
    if !m.map.rational() || p[3] == 0.0 {
        return (
            [p[0], p[1], p[2]],
            [pu[0], pu[1], pu[2]],
            [pv[0], pv[1], pv[2]],
        );
    }
    let w = p[3];
    let s: [f64; 3] = std::array::from_fn(|c| p[c] / w);
    let su = std::array::from_fn(|c| (pu[c] - s[c] * pu[3]) / w);
    let sv = std::array::from_fn(|c| (pv[c] - s[c] * pv[3]) / w);
    (s, su, sv)
}

fn unit(n: [f64; 3]) -> Option<[f32; 3]> {
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (len > 1e-12 && len.is_finite()).then(|| n.map(|c| (c / len) as f32))
}

/// The vertex at (u, v); `surface` says whether a missing normal map means the surface's
/// own normal (curves have none).
pub fn evaluate(maps: &[PatchMap], uv: [f64; 2], surface: bool) -> Evaluated {
    let [u, v] = uv;
    let mut out = Evaluated::default();
    let mut has_normal_map = false;
    for m in maps {
        match m.map.role {
            Role::Position => {
                let (s, su, sv) = position(m, u, v);
                out.position = s.map(|c| c as f32);
                if surface && out.normal.is_none() {
                    out.normal = unit(cross(su, sv)).or_else(|| {
                        // A degenerate point (a pole): the normal just inside the patch.
                        let r = m.piece.rect;
                        let nudge = |x: f64, [a, b]: [f64; 2]| x + ((a + b) * 0.5 - x) * 1e-3;
                        let (_, su, sv) = position(m, nudge(u, r[0]), nudge(v, r[1]));
                        unit(cross(su, sv))
                    });
                }
            }
            Role::Normal => {
                let (p, _, _) = m.piece.eval(u, v);
                out.normal = Some([p[0] as f32, p[1] as f32, p[2] as f32]);
                has_normal_map = true;
            }
            Role::Color => {
                let (p, _, _) = m.piece.eval(u, v);
                out.color = Some(p.map(|c| c as f32));
            }
            Role::TexCoord => {
                let (p, _, _) = m.piece.eval(u, v);
                out.tex_coord = Some((p.map(|c| c as f32), m.map.dim));
            }
            Role::Index | Role::Trim => {}
        }
    }
    // A normal map wins over the computed normal whatever the order of the calls.
    if has_normal_map {
        if let Some(m) = maps.iter().find(|m| m.map.role == Role::Normal) {
            let (p, _, _) = m.piece.eval(u, v);
            out.normal = Some([p[0] as f32, p[1] as f32, p[2] as f32]);
        }
    }
    out
}
