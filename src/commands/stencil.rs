//! The stencil buffer's commands (section 4.1.5): glStencilFunc, glStencilOp, glStencilMask
//! and OpenGL 2.0's per-facing *Separate forms, their queries, and the stencil buffer a
//! drawable is bound with; glLogicOp (section 4.1.7) and its query.

use crate::context::Context;
use crate::framebuffer::StencilBuffer;
use crate::gl::*;
use crate::state::enums::{CompareFunc, Face, LogicOp, StencilOp};
use crate::state::get::GetValue;
use crate::state::stencil::StencilFace;

impl Context {
    /// The facings `face` names (GL_FRONT, GL_BACK or GL_FRONT_AND_BACK), mutably.
    fn stencil_faces(&mut self, face: Face, mut f: impl FnMut(&mut StencilFace)) {
        let s = &mut self.fragment.stencil;
        if face.includes_front() {
            f(&mut s.front);
        }
        if face.includes_back() {
            f(&mut s.back);
        }
    }

    /// glStencilFunc(Separate): the reference is kept as given (clamped where it is used).
    pub fn stencil_func(&mut self, face: Face, func: CompareFunc, reference: i32, mask: u32) {
        self.stencil_faces(face, |s| {
            s.func = func;
            s.reference = reference;
            s.value_mask = mask;
        });
    }

    /// glStencilOp(Separate): what fail, depth-fail and depth-pass fragments do.
    pub fn stencil_op(&mut self, face: Face, ops: [StencilOp; 3]) {
        self.stencil_faces(face, |s| {
            [s.fail, s.depth_fail, s.depth_pass] = ops;
        });
    }

    /// glStencilMask(Separate).
    pub fn stencil_mask(&mut self, face: Face, mask: u32) {
        self.stencil_faces(face, |s| s.write_mask = mask);
    }

    pub fn logic_op(&mut self, op: LogicOp) {
        self.fragment.logic_op = op;
    }

    /// Bits of the bound stencil buffer (0 without one).
    pub fn stencil_bits(&self) -> u32 {
        self.framebuffer.stencil.as_ref().map_or(0, |s| s.bits)
    }

    /// Gives the bound drawable a stencil buffer of `bits` (0: none; at most 8) after
    /// `bind_drawable`: a new one, cleared to 0, when the size or the bits change.
    pub fn bind_stencil(&mut self, bits: u32) {
        let bits = bits.min(8);
        let (w, h) = (self.framebuffer.width(), self.framebuffer.height());
        if bits == 0 {
            self.framebuffer.stencil = None;
            return;
        }
        let same = self
            .framebuffer
            .stencil
            .as_ref()
            .is_some_and(|s| s.bits == bits && s.width == w && s.height == h);
        if !same {
            self.flush_raster();
            self.framebuffer.stencil = Some(StencilBuffer::new(bits, w, h));
        }
    }

    /// glGet* of the stencil and logic-op state; None for other pnames.
    pub fn get_stencil(&self, pname: u32) -> Option<GetValue> {
        let f = &self.fragment;
        let s = &f.stencil;
        let bits = self.stencil_bits();
        let face = |back: bool| if back { &s.back } else { &s.front };
        let back = matches!(
            pname,
            GL_STENCIL_BACK_FUNC
                | GL_STENCIL_BACK_REF
                | GL_STENCIL_BACK_VALUE_MASK
                | GL_STENCIL_BACK_FAIL
                | GL_STENCIL_BACK_PASS_DEPTH_FAIL
                | GL_STENCIL_BACK_PASS_DEPTH_PASS
                | GL_STENCIL_BACK_WRITEMASK
        );
        let st = face(back);
        Some(match pname {
            GL_STENCIL_BITS => GetValue::int(bits as i64),
            GL_STENCIL_FUNC | GL_STENCIL_BACK_FUNC => GetValue::enumerant(st.func.to_gl()),
            GL_STENCIL_REF | GL_STENCIL_BACK_REF => GetValue::int(st.clamped_ref(bits) as i64),
            GL_STENCIL_VALUE_MASK | GL_STENCIL_BACK_VALUE_MASK => {
                GetValue::int(st.value_mask as i64)
            }
            GL_STENCIL_FAIL | GL_STENCIL_BACK_FAIL => GetValue::enumerant(st.fail.to_gl()),
            GL_STENCIL_PASS_DEPTH_FAIL | GL_STENCIL_BACK_PASS_DEPTH_FAIL => {
                GetValue::enumerant(st.depth_fail.to_gl())
            }
            GL_STENCIL_PASS_DEPTH_PASS | GL_STENCIL_BACK_PASS_DEPTH_PASS => {
                GetValue::enumerant(st.depth_pass.to_gl())
            }
            GL_STENCIL_WRITEMASK | GL_STENCIL_BACK_WRITEMASK => GetValue::int(st.write_mask as i64),
            GL_LOGIC_OP_MODE => GetValue::enumerant(f.logic_op.to_gl()),
            _ => return None,
        })
    }
}
