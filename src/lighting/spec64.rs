//! The f64 pieces of section 2.14.1 that every f64 evaluator shares — the oracle
//! (`reference`), the general path's f64 geometry (`geometry::geometry64`) and the f64 form of a
//! light (`setup::Light64`): homogeneous points and the spec's P1P2 rules, unit vectors,
//! att_i, spot_i and the cone's cosine, each with the RULE of docs/lighting-extremes.md where
//! the spec gives no answer.

use glam::{DVec3, Vec4};

/// The cap on every scalar factor (att·spot, its products with n·VP and (n·ĥ)^s) and on every
/// colour component and product: 2^60. Beyond it any non-zero colour term saturates the
/// clamped result anyway, and with it no f32 product can overflow, so ∞·0 = NaN never arises.
pub const SATURATION: f64 = (1u64 << 60) as f64;

/// A homogeneous point as the spec's P1P2 rules see it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Homogeneous {
    /// w ≠ 0: the point xyz / w.
    Point(DVec3),
    /// w = 0: a direction (a point at infinity).
    Direction(DVec3),
    /// RULE: NaN or infinite coordinates, or (0, 0, 0, 0): no direction can be formed.
    Undefined,
}

impl Homogeneous {
    /// A vertex's eye-space position.
    pub fn of(p: Vec4) -> Homogeneous {
        let xyz = p.truncate().as_dvec3();
        let w = p.w as f64;
        if w.is_nan() || !xyz.is_finite() {
            Homogeneous::Undefined
        } else if w == 0.0 {
            if xyz == DVec3::ZERO {
                Homogeneous::Undefined
            } else {
                Homogeneous::Direction(xyz)
            }
        } else {
            Homogeneous::Point(xyz / w)
        }
    }

    /// P_pli, a light's eye-space position. RULE: (0, 0, 0, 0) is a direction of length zero
    /// (VP_pli = 0: only the ambient term lights), and so is a position that is not finite
    /// (both as in Mesa).
    pub fn of_light(p: Vec4) -> Homogeneous {
        if !p.is_finite() {
            Homogeneous::Direction(DVec3::ZERO)
        } else if p.w == 0.0 {
            Homogeneous::Direction(p.truncate().as_dvec3())
        } else {
            Homogeneous::Point(p.truncate().as_dvec3() / p.w as f64)
        }
    }
}

/// "Let P1P2 indicate the unit vector that points from P1 to P2", with the spec's rules for
/// zero w coordinates. RULE: the unit vector of a zero vector is zero.
pub fn unit_from_to(p1: Homogeneous, p2: Homogeneous) -> Option<DVec3> {
    use Homogeneous::*;
    Some(match (p1, p2) {
        (Point(a), Point(b)) => unit(b - a),
        // P2 has zero w, P1 non-zero w: the direction of P2's x, y, z.
        (Point(_), Direction(d)) => unit(d),
        // P1 has zero w, P2 non-zero w: the negative of P1's direction.
        (Direction(d), Point(_)) => -unit(d),
        // Both zero w: the direction P2 − P1.
        (Direction(a), Direction(b)) => unit(b - a),
        _ => return None,
    })
}

/// ‖P1 − P2‖; infinite when either of them is at infinity.
pub fn distance(p1: Homogeneous, p2: Homogeneous) -> f64 {
    match (p1, p2) {
        (Homogeneous::Point(a), Homogeneous::Point(b)) => (b - a).length(),
        _ => f64::INFINITY,
    }
}

/// v / |v|, and zero for the zero vector (a light at the vertex, a zero direction).
pub fn unit(v: DVec3) -> DVec3 {
    let len = v.length();
    if len > 0.0 {
        v / len
    } else {
        DVec3::ZERO
    }
}

/// ŝ_dli: the unit spot direction. RULE: a zero or non-finite direction normalises to zero.
pub fn spot_unit(direction: glam::Vec3) -> DVec3 {
    let d = direction.as_dvec3();
    if d.is_finite() {
        unit(d)
    } else {
        DVec3::ZERO
    }
}

/// cos of an angle in degrees. RULE: cos(90°) is exactly 0 (cos(π/2) in floating point is
/// 6e-17, which would put the cone's edge on the wrong side of a vertex exactly at 90°).
pub fn cos_degrees(degrees: f64) -> f64 {
    if degrees == 90.0 {
        0.0
    } else {
        degrees.to_radians().cos()
    }
}

/// att_i = 1 / (k_0i + k_1i·d + k_2i·d²). RULE: 0·∞ = 0 in the denominator (a zero
/// coefficient ignores an infinite distance; a zero distance ignores an infinite
/// coefficient), 1/0 and anything above is 2^60.
pub fn attenuation(k: [f32; 3], d: f64) -> f64 {
    let term = |k: f32, x: f64| {
        if k == 0.0 || x == 0.0 {
            0.0
        } else {
            k as f64 * x
        }
    };
    let den = k[0] as f64 + term(k[1], d) + term(k[2], d * d);
    if den == 0.0 {
        SATURATION
    } else {
        (1.0 / den).min(SATURATION)
    }
}

/// P_pli V ⊙ ŝ_dli, the cosine the cone test takes, for VP_pli (the light shines along −VP).
pub fn spot_cosine(vp: DVec3, s_hat: DVec3) -> f64 {
    (-vp).dot(s_hat)
}

/// spot_i for a cone (c_rli ≠ 180) from `spot_cosine`: x^s_rli inside (x ≥ cos c_rli),
/// 0 outside.
pub fn spot_factor(x: f64, cos_cutoff: f64, exponent: f32) -> f64 {
    if x >= cos_cutoff {
        x.max(0.0).powf(exponent as f64)
    } else {
        0.0
    }
}

/// RULE: a colour as lighting reads it: NaN components are 0, magnitudes capped at 2^60.
pub fn color(c: Vec4) -> glam::DVec4 {
    let c = c.as_dvec4();
    let fix = |x: f64| {
        if x.is_nan() {
            0.0
        } else {
            x.clamp(-SATURATION, SATURATION)
        }
    };
    glam::DVec4::new(fix(c.x), fix(c.y), fix(c.z), fix(c.w))
}

/// RULE: a product of colours capped at ±2^60.
pub fn cap3(v: DVec3) -> DVec3 {
    v.clamp(DVec3::splat(-SATURATION), DVec3::splat(SATURATION))
}

/// RULE: a scalar factor capped at 2^60.
pub fn cap(x: f64) -> f64 {
    x.min(SATURATION)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attenuation_degenerate_cases() {
        assert_eq!(attenuation([0.0, 0.0, 0.0], 3.0), SATURATION);
        assert_eq!(attenuation([0.0, 1.0, 0.0], 0.0), SATURATION);
        assert_eq!(attenuation([1.0, 0.0, 0.0], f64::INFINITY), 1.0);
        assert_eq!(attenuation([1.0, 1.0, 0.0], f64::INFINITY), 0.0);
        assert_eq!(attenuation([0.0, f32::INFINITY, 0.0], 0.0), SATURATION);
        assert!((attenuation([1.5, 0.5, 0.2], 2.0) - 1.0 / (1.5 + 1.0 + 0.8)).abs() < 1e-7);
    }

    #[test]
    fn cos_of_ninety_is_exactly_zero() {
        assert_eq!(cos_degrees(90.0), 0.0);
        assert_eq!(cos_degrees(0.0), 1.0);
        assert!((cos_degrees(45.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
    }

    #[test]
    fn spot_cone_edges() {
        // On the cone's edge the light is on (x ≥ cos c); just outside it is off.
        assert_eq!(spot_factor(0.5, 0.5, 2.0), 0.25);
        assert_eq!(spot_factor(0.4999, 0.5, 2.0), 0.0);
        // Exponent 0: the full light anywhere inside, even at x = 0 (0^0 = 1).
        assert_eq!(spot_factor(0.0, 0.0, 0.0), 1.0);
        assert_eq!(spot_cosine(DVec3::X, DVec3::NEG_X), 1.0);
    }
}
