//! Vertices before transformation: the batch format, vertex-array fetch, primitive assembly.

pub mod assemble;
pub mod batch;
pub mod buffer_source;
pub mod fetch;
