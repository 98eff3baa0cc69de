//! Fixed-function lighting, exactly as section 2.14 of the OpenGL 1.5 spec defines it.
//!
//! - `params`: glLight / glMaterial / glLightModel / glColorMaterial arguments, decoded.
//! - `state`: the lighting state with the spec's initial values (`LightingState`).
//! - `setup`: per-state-change precomputation (enabled lights, colour products), cached in
//!   `LightingState` behind a generation counter.
//! - `geometry`: att·spot, n·VP and n·ĥ of one light at one vertex: f32, with an f64 path
//!   wherever f32 could decide a discontinuity wrongly.
//! - `eval`: `shade`, the per-vertex evaluation used for rendering: the specialized lane
//!   kernel (`kernel`) where the state allows it, the general path otherwise.
//! - `reference`: the f64 oracle, a line-by-line transcription of the spec's equation.
//!
//! Degenerate inputs (light at the vertex, zero attenuation, NaN, overflow) have documented
//! answers: docs/lighting-extremes.md.

pub mod eval;
pub mod geometry;
pub mod kernel;
pub mod params;
pub mod per_fragment;
pub mod reference;
pub mod setup;
pub mod spec64;
pub mod state;

pub use eval::shade;
pub use state::LightingState;

/// The cap on every scalar factor (att·spot, its products with n·VP and (n·ĥ)^s) and on every
/// colour component and product: 2^60. Beyond it any non-zero colour term saturates the
/// clamped result anyway, and with it no f32 product can overflow, so ∞·0 = NaN never arises.
pub const SATURATION: f64 = (1u64 << 60) as f64;
