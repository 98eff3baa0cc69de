//! The stencil test's state (section 4.1.5, table 6.21) and its arithmetic: the comparison
//! of the masked reference with the masked stored value, and the eight operations that
//! replace a stored value, for a buffer of 1–8 bits.

use super::enums::{CompareFunc, StencilOp};

/// What glStencilFunc, glStencilOp and glStencilMask set for one polygon facing (OpenGL 2.0's
/// *Separate commands set each facing; the 1.x commands set both).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilFace {
    pub func: CompareFunc,
    /// As given: comparisons and queries clamp it to [0, 2^s − 1] (`clamped_ref`).
    pub reference: i32,
    pub value_mask: u32,
    /// Stencil test fails; passes but the depth test fails; both pass.
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
    pub write_mask: u32,
}

impl Default for StencilFace {
    /// The spec's initial values: GL_ALWAYS, 0, all ones, GL_KEEP ×3, all ones — the masks'
    /// ones being 8 of them, as Mesa reports (0xff with or without a stencil buffer).
    fn default() -> Self {
        StencilFace {
            func: CompareFunc::Always,
            reference: 0,
            value_mask: 0xff,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Keep,
            write_mask: 0xff,
        }
    }
}

impl StencilFace {
    /// The reference value as comparisons and queries see it with `bits` stencil bits.
    pub fn clamped_ref(&self, bits: u32) -> u32 {
        self.reference.clamp(0, stencil_max(bits) as i32) as u32
    }
}

/// GL_STENCIL_TEST and both facings' state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StencilState {
    pub test: bool,
    pub front: StencilFace,
    pub back: StencilFace,
}

/// 2^bits − 1 for a stencil buffer of `bits` (0–8) bits.
pub fn stencil_max(bits: u32) -> u8 {
    ((1u32 << bits.min(8)) - 1) as u8
}

/// One facing's test and operations prepared for a buffer of `bits` bits: the reference
/// clamped and masked, the masks cut to the buffer's bits — what a fragment needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilTest {
    pub func: CompareFunc,
    /// ref & value mask.
    pub masked_ref: u8,
    pub value_mask: u8,
    /// The unmasked, clamped reference: what GL_REPLACE writes.
    pub reference: u8,
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
    pub write_mask: u8,
    pub max: u8,
}

impl StencilTest {
    pub fn new(f: &StencilFace, bits: u32) -> StencilTest {
        let max = stencil_max(bits);
        let value_mask = (f.value_mask & max as u32) as u8;
        let reference = f.clamped_ref(bits) as u8;
        StencilTest {
            func: f.func,
            masked_ref: reference & value_mask,
            value_mask,
            reference,
            fail: f.fail,
            depth_fail: f.depth_fail,
            depth_pass: f.depth_pass,
            write_mask: (f.write_mask & max as u32) as u8,
            max,
        }
    }

    /// Whether the test passes against `stored`: (ref & mask) func (stored & mask), the
    /// reference on the left as the spec reads it (GL_LESS passes if ref < stored).
    #[inline(always)]
    pub fn passes(&self, stored: u8) -> bool {
        self.func.passes(self.masked_ref, stored & self.value_mask)
    }

    /// The value stored after `op` on `stored`, the write mask applied.
    #[inline(always)]
    pub fn apply(&self, op: StencilOp, stored: u8) -> u8 {
        let new = match op {
            StencilOp::Keep => return stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => self.reference,
            StencilOp::Incr => stored.saturating_add(1).min(self.max),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored & self.max,
            StencilOp::IncrWrap => stored.wrapping_add(1) & self.max,
            StencilOp::DecrWrap => stored.wrapping_sub(1) & self.max,
        };
        (stored & !self.write_mask) | (new & self.write_mask)
    }

    /// Whether any fragment can change the stencil buffer.
    pub fn writes(&self) -> bool {
        self.write_mask != 0
            && [self.fail, self.depth_fail, self.depth_pass]
                .iter()
                .any(|&op| op != StencilOp::Keep)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_with(bits: u32, reference: i32, write_mask: u32) -> StencilTest {
        let f = StencilFace {
            reference,
            write_mask,
            ..StencilFace::default()
        };
        StencilTest::new(&f, bits)
    }

    /// Every operation at 8 bits and at 3 bits, on the values where they saturate or wrap.
    #[test]
    fn operations_saturate_wrap_and_invert_within_the_bits() {
        let t8 = test_with(8, 0x5a, u32::MAX);
        let cases8 = [
            (StencilOp::Keep, 7, 7),
            (StencilOp::Zero, 7, 0),
            (StencilOp::Replace, 7, 0x5a),
            (StencilOp::Incr, 254, 255),
            (StencilOp::Incr, 255, 255),
            (StencilOp::Decr, 1, 0),
            (StencilOp::Decr, 0, 0),
            (StencilOp::Invert, 0x0f, 0xf0),
            (StencilOp::IncrWrap, 255, 0),
            (StencilOp::IncrWrap, 3, 4),
            (StencilOp::DecrWrap, 0, 255),
            (StencilOp::DecrWrap, 9, 8),
        ];
        for (op, stored, want) in cases8 {
            assert_eq!(t8.apply(op, stored), want, "{op:?} on {stored} (8 bits)");
        }
        // 3 bits: values 0..=7, and the reference clamps to 7.
        let t3 = test_with(3, 100, u32::MAX);
        let cases3 = [
            (StencilOp::Replace, 0, 7),
            (StencilOp::Incr, 7, 7),
            (StencilOp::IncrWrap, 7, 0),
            (StencilOp::DecrWrap, 0, 7),
            (StencilOp::Invert, 5, 2),
        ];
        for (op, stored, want) in cases3 {
            assert_eq!(t3.apply(op, stored), want, "{op:?} on {stored} (3 bits)");
        }
        assert_eq!(test_with(3, -4, 0).reference, 0, "negative refs clamp to 0");
    }

    /// The write mask keeps the bits it does not name.
    #[test]
    fn write_mask_keeps_unnamed_bits() {
        let t = test_with(8, 0xff, 0x0f);
        assert_eq!(t.apply(StencilOp::Replace, 0xa0), 0xaf);
        assert_eq!(t.apply(StencilOp::Zero, 0xab), 0xa0);
        assert_eq!(t.apply(StencilOp::IncrWrap, 0x1f), 0x10);
        assert!(!test_with(8, 0, 0).writes());
        assert!(!test_with(8, 0, u32::MAX).writes(), "GL_KEEP everywhere");
    }

    /// The comparison reads ref on the left and masks both sides.
    #[test]
    fn comparison_masks_both_sides_ref_on_the_left() {
        let f = StencilFace {
            func: CompareFunc::Less,
            reference: 0x13,
            value_mask: 0x0f,
            ..StencilFace::default()
        };
        let t = StencilTest::new(&f, 8);
        assert!(t.passes(0x04), "3 < 4");
        assert!(
            !t.passes(0xf3),
            "3 < 3 fails: the high bits are masked away"
        );
        let eq = StencilTest::new(
            &StencilFace {
                func: CompareFunc::Equal,
                reference: 1,
                ..StencilFace::default()
            },
            8,
        );
        assert!(eq.passes(1) && !eq.passes(0));
    }
}
