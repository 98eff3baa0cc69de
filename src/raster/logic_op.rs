//! The logical operation (section 4.1.7, table 4.2): with GL_COLOR_LOGIC_OP enabled it
//! replaces blending, combining the fragment's 8-bit colour s with the stored one d bit by
//! bit.

use crate::state::enums::LogicOp;

/// `op` on one 8-bit channel: source `s`, destination `d`.
#[inline(always)]
pub fn logic_op(op: LogicOp, s: u8, d: u8) -> u8 {
    match op {
        LogicOp::Clear => 0,
        LogicOp::And => s & d,
        LogicOp::AndReverse => s & !d,
        LogicOp::Copy => s,
        LogicOp::AndInverted => !s & d,
        LogicOp::Noop => d,
        LogicOp::Xor => s ^ d,
        LogicOp::Or => s | d,
        LogicOp::Nor => !(s | d),
        LogicOp::Equiv => !(s ^ d),
        LogicOp::Invert => !d,
        LogicOp::OrReverse => s | !d,
        LogicOp::CopyInverted => !s,
        LogicOp::OrInverted => !s | d,
        LogicOp::Nand => !(s & d),
        LogicOp::Set => 0xff,
    }
}

/// `op` on each channel of an RGBA pixel.
#[inline(always)]
pub fn logic_op_pixel(op: LogicOp, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    [0, 1, 2, 3].map(|i| logic_op(op, s[i], d[i]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::*;

    /// Each op against its truth table, read from its enum value: the low nibble of
    /// GL_CLEAR (0x1500) … GL_SET (0x150F) holds the result for the (s, d) bit pairs
    /// (1, 1), (1, 0), (0, 1), (0, 0) in bits 0, 1, 2, 3 (GL_AND = 1: only (1, 1) gives 1).
    #[test]
    fn every_op_follows_its_truth_table() {
        for value in GL_CLEAR..=GL_SET {
            let op = LogicOp::from_gl(value).expect("one of the 16");
            let table = value - GL_CLEAR;
            // s = 0b1100, d = 0b1010 put each (s, d) pair in a bit of its own: bit 3 holds
            // (1, 1), bit 2 (1, 0), bit 1 (0, 1), bit 0 (0, 0).
            let got = logic_op(op, 0b1100, 0b1010) & 0x0f;
            let mut want = 0u8;
            for (bit, pair_index) in [(3, 0), (2, 1), (1, 2), (0, 3)] {
                want |= (((table >> pair_index) & 1) as u8) << bit;
            }
            assert_eq!(got, want, "{op:?}");
            assert_eq!(op.to_gl(), value);
        }
    }

    #[test]
    fn named_cases() {
        assert_eq!(logic_op(LogicOp::Xor, 0xf0, 0xff), 0x0f);
        assert_eq!(logic_op(LogicOp::Invert, 0x12, 0x0f), 0xf0);
        assert_eq!(logic_op(LogicOp::CopyInverted, 0x0f, 0x33), 0xf0);
        assert_eq!(logic_op(LogicOp::Nand, 0xff, 0x0f), 0xf0);
        assert_eq!(logic_op(LogicOp::Set, 0, 0), 0xff);
        // XOR twice restores the destination: the rubber band erases itself.
        let (s, d) = ([200, 17, 3, 255], [1, 2, 250, 0]);
        let once = logic_op_pixel(LogicOp::Xor, s, d);
        assert_eq!(logic_op_pixel(LogicOp::Xor, s, once), d);
    }
}
