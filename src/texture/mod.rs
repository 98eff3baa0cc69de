//! The texture unit (section 3.8 of the 1.5/2.1 specifications): texel storage, unpacking
//! of client images, texture objects and their completeness, sampling with every filter and
//! wrap mode, the texture environment (incl. COMBINE), coordinate generation. Pure safe Rust
//! over typed values: no Context, no GLenums past decoding.
//!
//! ```text
//! format    base internal formats, Table 3.15's mapping (8 bits per component for all)
//! pixels    client pixel data → RGBA (formats, types incl. packed, unpack state), and back
//! image     one level's texels, border included (and, up to 256², as floats)
//! params    per-object parameters (filters, wraps, border colour, LOD, levels)
//! object    targets, texture objects, names, completeness (3.8.10)
//! sampler   LOD, min/mag switch, mipmap selection, wrap, NEAREST/LINEAR, cube faces
//! sampler_four  the same for four fragments of a span at once (2D, REPEAT/CLAMP_TO_EDGE)
//! env       MODULATE, DECAL, BLEND, REPLACE, ADD, COMBINE (3.8.13)
//! texgen    OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP (2.11.4)
//! state     the units, active units and object table of a context
//! snapshot  TextureSnapshot: what a draw samples, immutable and shared
//! reference the f64 transcription of 3.8.8–3.8.13 the tests compare against
//! ```
//!
//! # How the rasterizer uses it (`raster::phong` for triangles, `LineTexture` for lines)
//!
//! 1. When a draw is recorded: `TextureSnapshot::build(&ctx.texture)`. None means no unit
//!    textures: the draw takes the untextured path and nothing below happens.
//! 2. Per vertex (T&L): for each unit u in `snapshot.units`, the coordinates are the current
//!    or array ones, replaced by `texgen::generate` for enabled coordinates (object position,
//!    eye position, eye normal), then multiplied by unit u's texture matrix.
//! 3. Per fragment: (s, t, r, q) of each textured unit, interpolated perspective-correctly
//!    (like colours: s/w, t/w, r/w, q/w interpolated and divided by 1/w); λ_base per unit from
//!    `sampler::lambda(∂(s/q,t/q,r/q)/∂x, ∂…/∂y, snapshot.sizes()[u])` (the derivatives of
//!    the q-divided coordinates in window space: a triangle's are constant for affine
//!    coordinates, per fragment or per span otherwise; points and lines may pass their own);
//!    then `snapshot.shade(&coords, &lambdas, primary)` gives the textured colour, to which
//!    the colour sum (secondary colour) and fog are applied after. A unit alone (outside
//!    COMBINE) is sampled four fragments at a time (`CompleteTexture::sample_four`), and a
//!    triangle whose λ is one value chooses its levels once (`choose`, `sample_four_chosen`).

pub mod env;
mod fixed_point;
pub mod format;
pub mod image;
pub mod mipmap;
pub mod object;
pub mod params;
pub mod pixels;
pub mod sampler;
mod sampler_four;
pub mod snapshot;
pub mod state;
pub mod target;
pub mod texgen;

#[cfg(test)]
mod reference;
#[cfg(test)]
mod tests;

pub use sampler_four::{LevelChoice, PreparedLevels};
pub use snapshot::{TextureSnapshot, UnitSampler};
pub use state::{TextureState, MAX_TEXTURE_UNITS};
