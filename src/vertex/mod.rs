//! Vertices before transformation: the batch format, vertex-array fetch, primitive assembly, the
//! index remap of indexed draws.

pub mod assemble;
pub mod batch;
pub mod buffer_source;
pub mod fetch;
pub mod remap;
