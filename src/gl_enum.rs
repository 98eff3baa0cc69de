//! The `gl_enum!` macro: a Rust enum with a 1:1 mapping to GL enum values. Every module that
//! decodes a GLenum at the C boundary declares its enums with it (ground floor: it knows
//! nothing but the error type).

/// Declares a Rust enum with a 1:1 mapping to GL enum values, `from_gl` (decoding with
/// GL_INVALID_ENUM for anything else) and `to_gl` (for queries).
macro_rules! gl_enum {
    ($(#[$m:meta])* $name:ident, $what:literal { $($variant:ident = $value:ident),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($variant),+ }
        impl $name {
            pub fn from_gl(value: u32) -> $crate::error::GlResult<Self> {
                match value {
                    $($value => Ok($name::$variant),)+
                    _ => Err($crate::error::GlError::bad_enum($what, value)),
                }
            }
            pub fn to_gl(self) -> u32 {
                match self { $($name::$variant => $value,)+ }
            }
        }
    };
}
pub(crate) use gl_enum;
