//! softgl's speed/accuracy modes: a ground-floor type every stage reads, set by
//! `SOFTGL_QUALITY` or `glHint(GL_LIGHTING_QUALITY_HINT_SOFTGL, …)`.

/// softgl's speed/accuracy modes (GL_LIGHTING_QUALITY_HINT_SOFTGL, `SOFTGL_QUALITY`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Quality {
    /// f64 everywhere: the oracle's picture.
    Reference,
    /// f32 that keeps every lit colour within one level of `Reference` (the default).
    #[default]
    Exact,
    /// Approximations that pay for themselves, each with a measured bound.
    Fast,
    /// Per-fragment (Phong) evaluation of the lighting equation; beyond OpenGL 1.x.
    Pixel,
}

impl Quality {
    /// `SOFTGL_QUALITY=reference|exact|fast|pixel`.
    pub fn from_env() -> Option<Quality> {
        let v = std::env::var("SOFTGL_QUALITY").ok()?;
        Quality::from_name(&v)
    }

    pub fn from_name(name: &str) -> Option<Quality> {
        match name.trim().to_ascii_lowercase().as_str() {
            "reference" => Some(Quality::Reference),
            "exact" => Some(Quality::Exact),
            "fast" => Some(Quality::Fast),
            "pixel" => Some(Quality::Pixel),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Quality::Reference => "reference",
            Quality::Exact => "exact",
            Quality::Fast => "fast",
            Quality::Pixel => "pixel",
        }
    }
}
