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
use crate::lists::{ListCommand, ListMode, PackedCommand, Run};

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
    with_context(name, |ctx| run_now(ctx, name, inside, f))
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
    match inside {
        Inside::Forbidden => ctx.outside_begin_end(),
        Inside::Allowed => Ok(()),
    }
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
        if ctx.lists.compile_mode().is_some() {
            record(ctx, name, inside, build(ctx));
        } else {
            run_now(ctx, name, inside, |ctx| build(ctx)(ctx));
        }
    })
}

/// A command stored packed in display lists (`PackedCommand`): run now, or appended to the
/// list being compiled (and run as well under GL_COMPILE_AND_EXECUTE) — one path either way,
/// `Context::run_packed`.
pub fn gl_packed(cmd: PackedCommand) {
    with_context(cmd.name(), |ctx| packed(ctx, cmd))
}

/// `gl_packed` for the per-vertex commands (glVertex, glNormal, glColor, glTexCoord), which
/// are allowed between glBegin and glEnd and cannot fail: with no list being compiled, `now`
/// runs at once (what `run_packed` does for `cmd`), so they cost one branch on top of it
/// (issues 13, 14); while one is, `cmd` takes `gl_packed`'s path.
#[inline(always)]
pub fn gl_current(cmd: PackedCommand, now: impl FnOnce(&mut Context)) {
    with_context(cmd.name(), |ctx| {
        if ctx.lists.compile_mode().is_none() {
            now(ctx)
        } else {
            packed(ctx, cmd)
        }
    })
}

/// `gl_packed`'s body: `cmd` appended to the list being compiled, run unless GL_COMPILE.
fn packed(ctx: &mut Context, cmd: PackedCommand) {
    let mode = ctx.lists.compile_mode();
    if mode.is_some() {
        ctx.lists.append_packed(cmd);
    }
    if mode != Some(ListMode::Compile) {
        if let Err(e) = ctx.run_packed(cmd) {
            ctx.record_error(cmd.name(), &e);
        }
    }
}

/// `gl_record_with` for a draw, which need not be kept whole when it runs at once: then
/// `now` draws it (reading the application's arrays a part at a time); while a list is being
/// compiled, `build` dereferences it whole and the command is recorded.
pub fn gl_draw_with<F>(
    name: &'static str,
    inside: Inside,
    build: impl FnOnce(&Context) -> F,
    now: impl FnOnce(&mut Context) -> GlResult,
) where
    F: Fn(&mut Context) -> GlResult + 'static,
{
    with_context(name, |ctx| {
        if ctx.lists.compile_mode().is_some() {
            record(ctx, name, inside, build(ctx));
        } else {
            run_now(ctx, name, inside, now);
        }
    })
}

/// Runs a command outside list compilation: the glBegin/glEnd rule first, errors recorded.
fn run_now(
    ctx: &mut Context,
    name: &'static str,
    inside: Inside,
    f: impl FnOnce(&mut Context) -> GlResult,
) {
    if let Err(e) = check_inside(ctx, inside).and_then(|()| f(ctx)) {
        ctx.record_error(name, &e);
    }
}

/// Appends the command `f` to the list being compiled (and runs it under
/// GL_COMPILE_AND_EXECUTE); the glBegin/glEnd rule is checked whenever it runs.
fn record<F>(ctx: &mut Context, name: &'static str, inside: Inside, f: F)
where
    F: Fn(&mut Context) -> GlResult + 'static,
{
    let run: Run<Context> = Rc::new(move |ctx: &mut Context| {
        check_inside(ctx, inside)?;
        f(ctx)
    });
    ctx.lists.append(ListCommand {
        name,
        run: run.clone(),
    });
    if ctx.lists.compile_mode() == Some(ListMode::CompileAndExecute) {
        if let Err(e) = run(ctx) {
            ctx.record_error(name, &e);
        }
    }
}
