//! GL errors: the spec's error codes, plus a human explanation for the debug switch.

use std::borrow::Cow;

use crate::gl;

/// The error codes of OpenGL 1.x (section 2.5 of the spec).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
}

impl ErrorKind {
    pub fn code(self) -> u32 {
        match self {
            ErrorKind::InvalidEnum => gl::GL_INVALID_ENUM,
            ErrorKind::InvalidValue => gl::GL_INVALID_VALUE,
            ErrorKind::InvalidOperation => gl::GL_INVALID_OPERATION,
            ErrorKind::StackOverflow => gl::GL_STACK_OVERFLOW,
            ErrorKind::StackUnderflow => gl::GL_STACK_UNDERFLOW,
            ErrorKind::OutOfMemory => gl::GL_OUT_OF_MEMORY,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            ErrorKind::InvalidEnum => "GL_INVALID_ENUM",
            ErrorKind::InvalidValue => "GL_INVALID_VALUE",
            ErrorKind::InvalidOperation => "GL_INVALID_OPERATION",
            ErrorKind::StackOverflow => "GL_STACK_OVERFLOW",
            ErrorKind::StackUnderflow => "GL_STACK_UNDERFLOW",
            ErrorKind::OutOfMemory => "GL_OUT_OF_MEMORY",
        }
    }
}

/// A failed GL command: the code `glGetError` reports and why, for `SOFTGL_DEBUG`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GlError {
    pub kind: ErrorKind,
    pub why: Cow<'static, str>,
}

impl GlError {
    pub fn new(kind: ErrorKind, why: impl Into<Cow<'static, str>>) -> Self {
        GlError {
            kind,
            why: why.into(),
        }
    }
    pub fn invalid_enum(why: impl Into<Cow<'static, str>>) -> Self {
        Self::new(ErrorKind::InvalidEnum, why)
    }
    pub fn invalid_value(why: impl Into<Cow<'static, str>>) -> Self {
        Self::new(ErrorKind::InvalidValue, why)
    }
    pub fn invalid_operation(why: impl Into<Cow<'static, str>>) -> Self {
        Self::new(ErrorKind::InvalidOperation, why)
    }
    /// The error for an enum argument that is not one of the accepted values.
    pub fn bad_enum(what: &str, value: u32) -> Self {
        Self::invalid_enum(format!("{value:#06x} is not a valid {what}"))
    }
}

/// Room for `n` values of `T` (plus `extra` bytes per value the command will allocate next),
/// or GL_OUT_OF_MEMORY: an allocation a count asks for must fail as a GL error, never abort.
pub fn try_vec<T>(n: usize, extra: usize, what: &str) -> GlResult<Vec<T>> {
    let oom = || {
        GlError::new(
            ErrorKind::OutOfMemory,
            format!("{what}: no memory for {n} values"),
        )
    };
    if extra > 0 {
        // Probe the memory the next allocations will take (returned at once).
        let bytes = n.checked_mul(extra).ok_or_else(oom)?;
        Vec::<u8>::new()
            .try_reserve_exact(bytes)
            .map_err(|_| oom())?;
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| oom())?;
    Ok(v)
}

/// What GL commands return inside softgl: the spec's error, if any, leaves state unchanged.
pub type GlResult<T = ()> = Result<T, GlError>;

/// `SOFTGL_DEBUG=1` (or any value but `0`) prints a line on stderr for every GL error.
pub fn debug_enabled() -> bool {
    use std::sync::OnceLock;
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var("SOFTGL_DEBUG").is_ok_and(|v| !v.is_empty() && v != "0"))
}
