//! Fixed-function lighting, exactly as section 2.14 of the OpenGL 1.5 spec defines it.
//!
//! The files, from the ground up (each imports only files above it in this list):
//!
//! - `spec64`: the f64 pieces of the equation with the documented RULEs (homogeneous points,
//!   unit vectors, att_i, spot_i, colour caps), shared by every f64 evaluator.
//! - `params`: glLight / glMaterial / glLightModel / glColorMaterial arguments, decoded.
//! - `lit_colors`: `LitColors`, the colour arrays lighting appends to (borrowed).
//! - `state`: the GL state with the spec's initial values (`LightingState`, its `Light`s and
//!   materials); it caches the set-up behind a generation counter.
//! - `setup`: the state compiled once per change (`LightingSetup`): per enabled light its f64
//!   form (`Light64`) and f32 form (`Light32`), per material side its colour products in f64
//!   (`Face64`), and the specialized kernel's all-f32 `Plan` (`Face32`) when the state has one.
//! - `geometry`: att·spot, n·VP and n·ĥ of one light at one vertex: `geometry32`, with
//!   `geometry64` wherever f32 could decide a discontinuity wrongly.
//! - `general`: the general per-vertex path, for any state (f64 sums).
//! - `lane_faces`: colour material's products lane by lane, for groups of vertices whose
//!   colours differ (each lane's as its own colour's `Face32` has them).
//! - `kernel`: the specialized lane kernel, for a `Plan`; falls back to `general` per vertex.
//! - `shared_runs`: runs of vertices with one normal lit once where the lighting does not
//!   depend on position (directional lights, infinite viewer).
//! - `eval`: `shade`, the entry point for rendering: the kernel where the state has a plan,
//!   the general path otherwise, at the accuracy of the quality (`Accuracy::Fast` is the
//!   `fast` quality; "fast" means nothing else here).
//! - `per_fragment`: the `pixel` quality's per-fragment lighting on the general path.
//! - `reference`: the f64 oracle, a transcription of the spec's equation straight from the
//!   state, with `explain_vertex` reporting the very terms it sums.
//!
//! (The one import against this order: `state` names `setup::LightingSetup` for its cache.)
//!
//! Degenerate inputs (light at the vertex, zero attenuation, NaN, overflow) have documented
//! answers: docs/lighting-extremes.md.

pub mod eval;
pub mod general;
pub mod geometry;
pub mod kernel;
mod lane_faces;
pub mod lit_colors;
pub mod params;
pub mod per_fragment;
pub mod reference;
pub mod setup;
pub mod shared_runs;
pub mod spec64;
pub mod state;

pub use eval::shade;
pub use lit_colors::LitColors;
pub use setup::LitState;
pub use state::LightingState;
