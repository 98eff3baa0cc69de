//! The one path every GL entry point takes: the panic boundary (`boundary::guard_or`), the
//! current context, the glBegin/glEnd rule, errors. Nothing here knows what a command does.
//!
//! A new GL entry point decodes its GLenums, reads its pointers with `boundary`'s helpers
//! (they cannot panic) and hands a closure to `gl_command` (runs now), `gl_query` (returns a
//! value) or `gl_record` / `gl_record_with` (display lists record it); the closure runs inside
//! the boundary. Work that could panic or allocate without bound goes in the closure.

use std::rc::Rc;

use super::boundary::guard_current;
pub use super::boundary::read_array;
use crate::context::Context;
use crate::error::{debug_enabled, GlError, GlResult};
use crate::lists::{ListCommand, ListMode, Run};

/// `{ body; Ok(()) }` for commands that cannot fail once their arguments are decoded.
macro_rules! ok {
    ($($body:tt)*) => {{ $($body)*; Ok(()) }};
}

/// Whether the spec allows a command between glBegin and glEnd (section 2.6.3).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Inside {
    /// glVertex, glColor, glNormal, glMaterial, glEdgeFlag, glTexCoord, glCallList, …
    Allowed,
    /// Everything else: GL_INVALID_OPERATION there, and the command does nothing.
    Forbidden,
}

/// Runs `f` on the current context: with no context it does nothing and returns
/// `R::default()`; a panic is caught (the boundary), reported on stderr and never crosses
/// into C, and `R::default()` is returned.
pub fn with_context<R: Default>(name: &'static str, f: impl FnOnce(&mut Context) -> R) -> R {
    guard_current(name, R::default, |ptr| {
        if ptr.is_null() {
            if debug_enabled() {
                eprintln!("softgl: {name} called with no current context (ignored)");
            }
            return R::default();
        }
        // SAFETY: the pointer was set by OSMesaMakeCurrent or a GLUT window from a live boxed
        // Context and is cleared when that context is destroyed; contexts are only used from
        // the thread they are current on.
        f(unsafe { &mut *ptr })
    })
}

/// A GL command that returns nothing: errors go to the context's error flag.
pub fn gl_command(name: &'static str, inside: Inside, f: impl FnOnce(&mut Context) -> GlResult) {
    with_context(name, |ctx| {
        if let Err(e) = check_inside(ctx, inside).and_then(|()| f(ctx)) {
            ctx.record_error(name, &e);
        }
    })
}

/// A GL command with a result (glIsEnabled, glGenLists, …): on error, `R::default()`.
pub fn gl_query<R: Default>(
    name: &'static str,
    inside: Inside,
    f: impl FnOnce(&mut Context) -> GlResult<R>,
) -> R {
    with_context(name, |ctx| {
        match check_inside(ctx, inside).and_then(|()| f(ctx)) {
            Ok(r) => r,
            Err(e) => {
                ctx.record_error(name, &e);
                R::default()
            }
        }
    })
}

fn check_inside(ctx: &Context, inside: Inside) -> GlResult {
    if inside == Inside::Forbidden && ctx.in_begin_end() {
        return Err(GlError::invalid_operation(
            "not allowed between glBegin and glEnd",
        ));
    }
    Ok(())
}

/// The error for a NULL array argument.
pub fn null_pointer(what: &str) -> GlError {
    super::boundary::PointerError::Null.gl(what)
}

/// A command that display lists record (section 5.4). `f` holds the command's decoded,
/// dereferenced arguments, so it can run now or be kept and replayed by glCallList.
pub fn gl_record(
    name: &'static str,
    inside: Inside,
    f: impl Fn(&mut Context) -> GlResult + 'static,
) {
    gl_record_with(name, inside, |_| f)
}

/// A recorded command whose arguments include context state read at the call: `build`
/// dereferences it (the vertex arrays of glDrawArrays, …) and returns the command. While a
/// list is being compiled, the command is appended to it (and run as well under
/// GL_COMPILE_AND_EXECUTE); the glBegin/glEnd rule is then checked whenever it runs.
pub fn gl_record_with<F>(name: &'static str, inside: Inside, build: impl FnOnce(&Context) -> F)
where
    F: Fn(&mut Context) -> GlResult + 'static,
{
    with_context(name, |ctx| {
        let Some(mode) = ctx.lists.compile_mode() else {
            let result = check_inside(ctx, inside).and_then(|()| build(ctx)(ctx));
            if let Err(e) = result {
                ctx.record_error(name, &e);
            }
            return;
        };
        let f = build(ctx);
        let run: Run<Context> = Rc::new(move |ctx: &mut Context| {
            check_inside(ctx, inside)?;
            f(ctx)
        });
        ctx.lists.append(ListCommand {
            name,
            run: run.clone(),
        });
        if mode == ListMode::CompileAndExecute {
            if let Err(e) = run(ctx) {
                ctx.record_error(name, &e);
            }
        }
    })
}
