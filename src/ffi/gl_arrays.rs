//! Vertex arrays (section 2.8): the gl*Pointer calls, glEnableClientState /
//! glDisableClientState, glGetPointerv, glInterleavedArrays, glArrayElement, glDrawArrays,
//! glDrawElements, glDrawRangeElements, glMultiDrawArrays and glMultiDrawElements.
//!
//! Reading the application's arrays is unsafe by nature and happens only here: for each
//! enabled array a draw uses, a byte slice of exactly the elements it references (from the
//! lowest to the highest index; `fetch::element_span` computes the bytes, checked), which
//! the safe fetch (src/vertex/fetch.rs) decodes. An array sourced from a buffer object (1.5)
//! gives the same slice of the buffer's store (`buffer_source::buffer_elements`, safe), and
//! glDrawElements' indices come from the GL_ELEMENT_ARRAY_BUFFER when one is bound. The
//! arrays are read when the command is issued, also while a display list is being compiled
//! (section 5.4).
//!
//! softgl's choices where the spec leaves room (docs/arrays.md):
//! * an enabled array whose pointer is NULL (or a small offset from NULL, below 4096) makes
//!   a draw GL_INVALID_OPERATION and draws nothing; so does a NULL index pointer;
//! * a negative `first` (glDrawArrays) or index (glArrayElement) is GL_INVALID_VALUE;
//! * the current colour, normal and edge flag are left as they were by a draw (the spec
//!   leaves them undefined; Mesa leaves them unchanged) — glArrayElement sets them, as the
//!   spec defines it.
#![allow(non_snake_case)]

use std::ops::Range;

use super::boundary::{c_slice, write_out};
use super::entry::{gl_command, gl_draw_with, gl_record_with, Inside};
use super::types::*;
use crate::commands::arrays::CHUNK;
use crate::context::Context;
use crate::error::{try_vec, GlError, GlResult};
use crate::state::arrays::{
    ArrayState, ClientArray, DataType, IndexType, InterleavedFormat, FIRST_USABLE_ADDRESS,
};
use crate::state::enums::PrimitiveMode;
use crate::texture::MAX_TEXTURE_UNITS;
use crate::vertex::buffer_source::buffer_elements;
use crate::vertex::fetch::{
    element_span, fetch, fetch_element, fetch_into, ArraySources, ArrayView, FetchedVertices,
};

// ----- array state -----

fn set_pointer(
    name: &'static str,
    array: ClientArray,
    size: GLint,
    ty: GlResult<DataType>,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    // Client state: never compiled into display lists; no error between glBegin and glEnd.
    gl_command(name, Inside::Allowed, move |ctx| {
        ctx.arrays
            .set_pointer(array, size, ty?, stride, pointer as usize)
    });
}

#[no_mangle]
pub extern "C" fn glVertexPointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glVertexPointer",
        ClientArray::Vertex,
        size,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glNormalPointer",
        ClientArray::Normal,
        3,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glColorPointer",
        ClientArray::Color,
        size,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glIndexPointer(ty: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    let ty = DataType::from_gl(ty);
    set_pointer("glIndexPointer", ClientArray::Index, 1, ty, stride, pointer);
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glTexCoordPointer",
        ClientArray::TexCoord,
        size,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, pointer: *const GLvoid) {
    // Edge flags are GLboolean, one per element.
    set_pointer(
        "glEdgeFlagPointer",
        ClientArray::EdgeFlag,
        1,
        Ok(DataType::UnsignedByte),
        stride,
        pointer,
    );
}

/// glFogCoordPointer (1.4): one GL_FLOAT or GL_DOUBLE per element.
#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glFogCoordPointer",
        ClientArray::FogCoord,
        1,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glFogCoordPointerEXT(ty: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    glFogCoordPointer(ty, stride, pointer)
}

/// glSecondaryColorPointer (1.4): size 3.
#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    let ty = DataType::from_gl(ty);
    set_pointer(
        "glSecondaryColorPointer",
        ClientArray::SecondaryColor,
        size,
        ty,
        stride,
        pointer,
    );
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointerEXT(
    size: GLint,
    ty: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    glSecondaryColorPointer(size, ty, stride, pointer)
}

#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    let a = ClientArray::from_gl(array);
    gl_command("glEnableClientState", Inside::Allowed, move |ctx| {
        ok!(ctx.arrays.set_enabled(a?, true))
    });
}

#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    let a = ClientArray::from_gl(array);
    gl_command("glDisableClientState", Inside::Allowed, move |ctx| {
        ok!(ctx.arrays.set_enabled(a?, false))
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    gl_command("glGetPointerv", Inside::Allowed, |ctx| {
        let p = ctx
            .arrays
            .pointer(pname)
            .ok_or_else(|| GlError::bad_enum("glGetPointerv name", pname))?;
        // SAFETY: the application passes room for one pointer, or NULL.
        ok!(unsafe { write_out(params, &[p as *mut GLvoid]) })
    });
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    let format = InterleavedFormat::from_gl(format);
    // Client state (section 5.4 lists it among the commands that are not compiled).
    gl_command("glInterleavedArrays", Inside::Allowed, move |ctx| {
        ctx.arrays.interleaved(format?, stride, pointer as usize)
    });
}

// ----- reading the application's memory -----

/// Bytes a fetched vertex takes on its way to the raster (position, normal, colour, edge flag
/// and the batch and shading behind them): probed before a draw's memory is taken, so that a
/// count too large for the machine is GL_OUT_OF_MEMORY rather than an abort.
const FETCHED_BYTES: usize = 128;

/// Elements `first..=last` of `a`, if it is enabled: from its buffer object if it has one,
/// otherwise from the application's memory.
///
/// # Safety
/// The application must have made those elements readable (it did, by enabling the array
/// and issuing a draw that references them); NULL and overflow are refused before reading.
#[inline(always)]
unsafe fn view<'a>(
    a: &ArrayState,
    ctx: &'a Context,
    first: usize,
    last: usize,
) -> GlResult<Option<ArrayView<'a>>> {
    // (Most arrays of a draw are disabled: that answer costs no call.)
    if !a.enabled {
        return Ok(None);
    }
    // SAFETY: forwarded from the caller.
    unsafe { enabled_view(a, ctx, first, last) }.map(Some)
}

/// `view` of an enabled array.
///
/// # Safety
/// As for `view`.
#[inline(never)]
unsafe fn enabled_view<'a>(
    a: &ArrayState,
    ctx: &'a Context,
    first: usize,
    last: usize,
) -> GlResult<ArrayView<'a>> {
    let bytes = if a.buffer != 0 {
        buffer_elements(a, &ctx.buffers, first, last)?
    } else {
        let (addr, len) = element_span(a, first, last)?;
        // SAFETY: see above; `element_span` checked that the range is non-NULL and fits.
        unsafe { c_slice(addr as *const u8, len) }.map_err(|e| e.gl("an array"))?
    };
    Ok(ArrayView::new(bytes, first, a))
}

/// The enabled arrays as views of elements `first..=last`. `all`: colour indices too
/// (glArrayElement sets them; a draw has no use for them).
///
/// # Safety
/// As for `view`.
unsafe fn sources(
    ctx: &Context,
    first: usize,
    last: usize,
    all: bool,
) -> GlResult<ArraySources<'_>> {
    let arrays = &ctx.arrays;
    // SAFETY: forwarded from the caller.
    unsafe {
        Ok(ArraySources {
            position: view(&arrays.vertex, ctx, first, last)?,
            normal: view(&arrays.normal, ctx, first, last)?,
            color: view(&arrays.color, ctx, first, last)?,
            edge: view(&arrays.edge_flag, ctx, first, last)?,
            tex_coord: tex_coord_views(ctx, first, last)?,
            fog_coord: view(&arrays.fog_coord, ctx, first, last)?,
            secondary: view(&arrays.secondary_color, ctx, first, last)?,
            index: if all {
                view(&arrays.index, ctx, first, last)?
            } else {
                None
            },
        })
    }
}

/// Every unit's texture coordinate array as `view` gives it.
///
/// # Safety
/// As for `view`.
unsafe fn tex_coord_views(
    ctx: &Context,
    first: usize,
    last: usize,
) -> GlResult<[Option<ArrayView<'_>>; MAX_TEXTURE_UNITS]> {
    let mut views = [None; MAX_TEXTURE_UNITS];
    for (v, a) in views.iter_mut().zip(&ctx.arrays.tex_coord) {
        // SAFETY: forwarded from the caller.
        *v = unsafe { view(a, ctx, first, last) }?;
    }
    Ok(views)
}

fn count_arg(command: &str, count: GLsizei) -> GlResult<usize> {
    usize::try_from(count)
        .map_err(|_| GlError::invalid_value(format!("{command}: negative count {count}")))
}

/// A draw's vertex sequence as the application gave it, its arguments checked; the memory
/// behind it is read when the draw fetches (whole for a display list, a chunk at a time
/// when it runs at once), never copied whole beforehand.
#[derive(Clone, Copy)]
enum Sequence {
    /// glDrawArrays' elements `first .. first + count`.
    Run { first: usize, count: usize },
    /// `count` indices of `ty` at `at`: an address in the application's memory, or an offset
    /// in the bound GL_ELEMENT_ARRAY_BUFFER (`buffer`).
    Indexed {
        at: usize,
        count: usize,
        ty: IndexType,
        buffer: bool,
    },
}

/// A draw command's sequences: one for glDrawArrays and glDrawElements (held inline, so
/// that a draw allocates nothing for it), several for the glMultiDraw commands.
enum Sequences {
    One(Sequence),
    Many(Vec<Sequence>),
}

impl std::ops::Deref for Sequences {
    type Target = [Sequence];
    fn deref(&self) -> &[Sequence] {
        match self {
            Sequences::One(s) => std::slice::from_ref(s),
            Sequences::Many(v) => v,
        }
    }
}

impl Sequence {
    /// glDrawArrays' `first` and `count`.
    fn run(first: GLint, count: GLsizei) -> GlResult<Sequence> {
        let count = count_arg("glDrawArrays", count)?;
        let first = usize::try_from(first)
            .map_err(|_| GlError::invalid_value(format!("glDrawArrays: negative first {first}")))?;
        first
            .checked_add(count)
            .ok_or_else(|| GlError::invalid_value("glDrawArrays: first + count overflows"))?;
        Ok(Sequence::Run { first, count })
    }

    /// `count` indices of `ty` at `indices` (an offset in the bound GL_ELEMENT_ARRAY_BUFFER
    /// when there is one), checked readable.
    ///
    /// # Safety
    /// Without an element buffer, `indices` must be NULL or point to `count` indices of `ty`
    /// that stay readable for the call.
    unsafe fn indexed(
        command: &str,
        ctx: &Context,
        count: GLsizei,
        ty: IndexType,
        indices: *const GLvoid,
    ) -> GlResult<Sequence> {
        let count = count_arg(command, count)?;
        let buffer = ctx.arrays.element_buffer != 0;
        let at = indices as usize;
        if count > 0 && !buffer && at < FIRST_USABLE_ADDRESS {
            return Err(GlError::invalid_operation(format!(
                "{command}: the index pointer is {indices:?} (NULL, or an offset from it)"
            )));
        }
        let s = Sequence::Indexed {
            at,
            count,
            ty,
            buffer,
        };
        // SAFETY: forwarded from the caller.
        unsafe { s.index_bytes(command, ctx) }?;
        Ok(s)
    }

    fn len(&self) -> usize {
        match *self {
            Sequence::Run { count, .. } | Sequence::Indexed { count, .. } => count,
        }
    }

    /// The index bytes of an indexed sequence (empty for a run): GL_INVALID_VALUE if they do
    /// not fit in the address space, GL_INVALID_OPERATION if they do not lie inside the
    /// element buffer (or it is mapped), as for arrays sourced from buffers.
    ///
    /// # Safety
    /// As for `indexed`.
    unsafe fn index_bytes<'a>(&self, command: &str, ctx: &'a Context) -> GlResult<&'a [u8]> {
        let Sequence::Indexed {
            at,
            count,
            ty,
            buffer,
        } = *self
        else {
            return Ok(&[]);
        };
        if count == 0 {
            return Ok(&[]);
        }
        let len = count.checked_mul(ty.size());
        if buffer {
            let len = len.ok_or_else(|| {
                GlError::invalid_operation(format!("{command}: {count} indices exceed the buffer"))
            })?;
            return ctx.buffers.source(ctx.arrays.element_buffer, at, len);
        }
        let len = len.ok_or_else(|| {
            GlError::invalid_value(format!("{command}: count {count} is too large"))
        })?;
        // SAFETY: the caller's contract: `count` indices of `ty` at `at`.
        unsafe { c_slice(at as *const u8, len) }.map_err(|e| e.gl(&format!("{command}'s indices")))
    }

    /// Appends the elements at positions `seq` of the sequence to `out`.
    ///
    /// # Safety
    /// As for `indexed`.
    unsafe fn elements(
        &self,
        command: &str,
        ctx: &Context,
        seq: Range<usize>,
        out: &mut Vec<usize>,
    ) -> GlResult {
        match *self {
            Sequence::Run { first, .. } => out.extend(first + seq.start..first + seq.end),
            Sequence::Indexed { ty, .. } => {
                // SAFETY: forwarded from the caller.
                let bytes = unsafe { self.index_bytes(command, ctx) }?;
                let n = ty.size();
                ty.decode_into(&bytes[seq.start * n..seq.end * n], out);
            }
        }
        Ok(())
    }

    /// The lowest and highest element the sequence names (None: it names none), read a
    /// chunk at a time.
    ///
    /// # Safety
    /// As for `indexed`.
    unsafe fn bounds(&self, command: &str, ctx: &Context) -> GlResult<Option<(usize, usize)>> {
        let n = self.len();
        if let Sequence::Run { first, .. } = *self {
            return Ok((n > 0).then(|| (first, first + n - 1)));
        }
        let mut part = Vec::new();
        let mut span: Option<(usize, usize)> = None;
        for start in (0..n).step_by(CHUNK) {
            part.clear();
            // SAFETY: forwarded from the caller.
            unsafe { self.elements(command, ctx, start..(start + CHUNK).min(n), &mut part) }?;
            for &e in &part {
                span = Some(span.map_or((e, e), |(lo, hi)| (lo.min(e), hi.max(e))));
            }
        }
        Ok(span)
    }

    /// The enabled arrays as views of the elements the sequence names, checked (the error a
    /// draw of it gives, if any); None when it names none.
    ///
    /// # Safety
    /// As for `indexed`; the application promised the elements by naming them.
    unsafe fn sources<'a>(
        &self,
        ctx: &'a Context,
        bounds: Option<(usize, usize)>,
    ) -> GlResult<Option<ArraySources<'a>>> {
        let Some((lo, hi)) = bounds else {
            return Ok(None);
        };
        // SAFETY: forwarded from the caller.
        unsafe { sources(ctx, lo, hi, false) }.map(Some)
    }

    /// The draw's vertices fetched whole (what a display list keeps).
    ///
    /// # Safety
    /// As for `sources`.
    unsafe fn fetch_whole(&self, command: &str, ctx: &Context) -> GlResult<FetchedVertices> {
        // SAFETY: forwarded from the caller.
        let bounds = unsafe { self.bounds(command, ctx) }?;
        // SAFETY: as above.
        let Some(src) = unsafe { self.sources(ctx, bounds) }? else {
            return Ok(FetchedVertices::default());
        };
        if !ctx.arrays.vertex.enabled {
            // No vertex array, no vertices: nothing is fetched (or allocated).
            return Ok(FetchedVertices::default());
        }
        let mut indices = try_vec(self.len(), FETCHED_BYTES, command)?;
        // SAFETY: as above.
        unsafe { self.elements(command, ctx, 0..self.len(), &mut indices) }?;
        Ok(fetch(&src, &indices))
    }
}

/// The command a display list records for a draw: the sequences fetched whole now (the
/// pointers are dereferenced when the list is compiled) and drawn in order when it runs, or
/// the error found while fetching (reported whenever the command runs).
///
/// # Safety
/// As for `Sequence::sources`, for every sequence.
unsafe fn recorded_draw(
    command: &str,
    ctx: &Context,
    mode: GlResult<PrimitiveMode>,
    seqs: GlResult<Sequences>,
) -> impl Fn(&mut Context) -> GlResult + 'static {
    let fetched: GlResult<Vec<(PrimitiveMode, FetchedVertices)>> = mode.and_then(|m| {
        seqs?
            .iter()
            // SAFETY: forwarded from the caller.
            .map(|s| Ok((m, unsafe { s.fetch_whole(command, ctx) }?)))
            .collect()
    });
    move |ctx| {
        for (mode, v) in fetched.as_ref().map_err(Clone::clone)? {
            ctx.draw_fetched(*mode, v);
        }
        Ok(())
    }
}

/// A draw run at once: every sequence checked first (an error draws nothing), then each
/// drawn with its vertices fetched a chunk at a time (`Context::draw_streamed`), so that no
/// more than a chunk of them is held whatever the draw's size.
///
/// # Safety
/// As for `Sequence::sources`, for every sequence.
unsafe fn draw_now(
    command: &str,
    ctx: &mut Context,
    mode: GlResult<PrimitiveMode>,
    seqs: GlResult<Sequences>,
) -> GlResult {
    let mode = mode?;
    let seqs = seqs?;
    // (The first sequence's bounds apart: a draw of one sequence allocates nothing here.)
    let (mut first, mut bounds) = (None, try_vec(seqs.len().saturating_sub(1), 0, command)?);
    for (k, s) in seqs.iter().enumerate() {
        // SAFETY: forwarded from the caller.
        let b = unsafe { s.bounds(command, ctx) }?;
        // SAFETY: as above (only checked here).
        unsafe { s.sources(ctx, b) }?;
        if k == 0 {
            first = b;
        } else {
            bounds.push(b);
        }
    }
    if !ctx.arrays.vertex.enabled {
        return Ok(());
    }
    let mut indices = std::mem::take(&mut ctx.draw.fetch_indices);
    let mut result = Ok(());
    for (s, b) in seqs.iter().zip(std::iter::once(first).chain(bounds)) {
        if b.is_none() {
            continue;
        }
        result = ctx.draw_streamed(mode, s.len(), |ctx, seqs, out| {
            indices.clear();
            for seq in seqs {
                // SAFETY: as above; `seq` lies inside the sequence, its elements in `b`.
                unsafe { s.elements(command, ctx, seq.clone(), &mut indices) }?;
            }
            // SAFETY: as above.
            match unsafe { s.sources(ctx, b) }? {
                Some(src) => fetch_into(&src, &indices, out),
                None => *out = FetchedVertices::default(),
            }
            Ok(())
        });
        if result.is_err() {
            break;
        }
    }
    ctx.draw.fetch_indices = indices;
    result
}

/// A draw command: recorded whole in a display list being compiled, drawn streamed
/// otherwise. `seqs` reads the arguments (its error, if any, is the command's).
///
/// # Safety
/// `seqs`' sequences must name memory the application made readable for the call.
unsafe fn draw_command(
    command: &'static str,
    mode: GlResult<PrimitiveMode>,
    seqs: impl Fn(&Context) -> GlResult<Sequences>,
) {
    gl_draw_with(
        command,
        Inside::Forbidden,
        // SAFETY: forwarded from the caller.
        |ctx| unsafe { recorded_draw(command, ctx, mode.clone(), seqs(ctx)) },
        |ctx| {
            let s = seqs(ctx);
            // SAFETY: as above.
            unsafe { draw_now(command, ctx, mode.clone(), s) }
        },
    );
}

// ----- drawing -----

#[no_mangle]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    let mode = PrimitiveMode::from_gl(mode);
    // SAFETY: the application made the elements it names readable.
    unsafe {
        draw_command("glDrawArrays", mode, |_| {
            Ok(Sequences::One(Sequence::run(first, count)?))
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    ty: GLenum,
    indices: *const GLvoid,
) {
    let mode = PrimitiveMode::from_gl(mode);
    let ty = IndexType::from_gl(ty);
    let command = "glDrawElements";
    // SAFETY: the application passes `count` indices of `ty`.
    unsafe {
        draw_command(command, mode, |ctx| {
            Ok(Sequences::One(Sequence::indexed(
                command,
                ctx,
                count,
                ty.clone()?,
                indices,
            )?))
        })
    };
}

/// glDrawRangeElements: `end < start` is GL_INVALID_VALUE. The range is only a promise
/// about the indices; softgl reads the elements the indices name, as glDrawElements does.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    ty: GLenum,
    indices: *const GLvoid,
) {
    let mode = PrimitiveMode::from_gl(mode);
    let ty = IndexType::from_gl(ty);
    let command = "glDrawRangeElements";
    // SAFETY: the application passes `count` indices of `ty`.
    unsafe {
        draw_command(command, mode, |ctx| {
            if end < start {
                return Err(GlError::invalid_value(format!(
                    "glDrawRangeElements: end {end} < start {start}"
                )));
            }
            Ok(Sequences::One(Sequence::indexed(
                command,
                ctx,
                count,
                ty.clone()?,
                indices,
            )?))
        })
    };
}

/// Reads a parameter array of `n` values (`n` ≥ 0 checked by the caller).
///
/// # Safety
/// `ptr` must be NULL or point to `n` values.
unsafe fn param_array<'a, T: Copy>(what: &str, ptr: *const T, n: usize) -> GlResult<&'a [T]> {
    // SAFETY: the caller's contract.
    unsafe { c_slice(ptr, n) }.map_err(|e| e.gl(what))
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    drawcount: GLsizei,
) {
    let mode = PrimitiveMode::from_gl(mode);
    // SAFETY: the application passes `drawcount` firsts and counts, and the elements they
    // name.
    unsafe {
        draw_command("glMultiDrawArrays", mode, |_| {
            let n = count_arg("glMultiDrawArrays (drawcount)", drawcount)?;
            let firsts = param_array("glMultiDrawArrays' first", first, n)?;
            let counts = param_array("glMultiDrawArrays' count", count, n)?;
            // Every count is checked before anything is drawn.
            for &c in counts {
                count_arg("glMultiDrawArrays", c)?;
            }
            let mut seqs = try_vec(n, 0, "glMultiDrawArrays")?;
            for (&f, &c) in firsts.iter().zip(counts) {
                seqs.push(Sequence::run(f, c)?);
            }
            Ok(Sequences::Many(seqs))
        })
    };
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    ty: GLenum,
    indices: *const *const GLvoid,
    drawcount: GLsizei,
) {
    let mode = PrimitiveMode::from_gl(mode);
    let ty = IndexType::from_gl(ty);
    let command = "glMultiDrawElements";
    // SAFETY: the application passes `drawcount` counts and index pointers, each with its
    // count of indices.
    unsafe {
        draw_command(command, mode, |ctx| {
            let ty = ty.clone()?;
            let n = count_arg("glMultiDrawElements (drawcount)", drawcount)?;
            let counts = param_array("glMultiDrawElements' count", count, n)?;
            let lists = param_array("glMultiDrawElements' indices", indices, n)?;
            for &c in counts {
                count_arg(command, c)?;
            }
            let mut seqs = try_vec(n, 0, command)?;
            for (&c, &list) in counts.iter().zip(lists) {
                seqs.push(Sequence::indexed(command, ctx, c, ty, list)?);
            }
            Ok(Sequences::Many(seqs))
        })
    };
}

/// glArrayElement: element `i` of every enabled array, given as glEdgeFlag, glTexCoord,
/// glColor, glIndex, glNormal and (last) glVertex would give it. (Unsafe, as the draws are:
/// it reads the memory the array pointers name.)
#[no_mangle]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    gl_record_with("glArrayElement", Inside::Allowed, move |ctx| {
        let element = usize::try_from(i)
            .map_err(|_| GlError::invalid_value(format!("glArrayElement: negative index {i}")))
            .and_then(|i| {
                // SAFETY: the application promised element i by naming it.
                let src = unsafe { sources(ctx, i, i, true) }?;
                Ok(fetch_element(&src, i))
            });
        move |ctx: &mut Context| {
            ctx.array_element(element.as_ref().map_err(Clone::clone)?);
            Ok(())
        }
    });
}
