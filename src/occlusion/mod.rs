//! Occlusion queries (1.5, section 4.1.6A): query objects counting the fragments that pass
//! the depth test between glBeginQuery and glEndQuery. While one is active the draws'
//! fragment state has `count_samples` set and the fragment stage counts (nothing is counted
//! otherwise); glEndQuery rasterizes what is queued, so the result is available at once.

use std::collections::HashMap;

use crate::error::{GlError, GlResult};
use crate::gl::*;

/// GL_QUERY_COUNTER_BITS: the counter is a u64.
pub const COUNTER_BITS: i32 = 64;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct QueryObject {
    pub samples: u64,
    pub available: bool,
}

#[derive(Default)]
pub struct Queries {
    /// Names given by glGenQueries (or taken by glBeginQuery) and not deleted; None: no
    /// object yet (it is made by the first glBeginQuery).
    pub(crate) names: HashMap<u32, Option<QueryObject>>,
    /// The active GL_SAMPLES_PASSED query and the samples counted for it so far.
    pub(crate) active: Option<(u32, u64)>,
}

/// The one query target of 1.5.
pub(crate) fn check_target(command: &str, target: u32) -> GlResult {
    if target == GL_SAMPLES_PASSED {
        Ok(())
    } else {
        Err(GlError::invalid_enum(format!(
            "{command}: {target:#06x} is not GL_SAMPLES_PASSED"
        )))
    }
}

impl Queries {
    /// Samples counted by a flush: the active query's.
    pub fn counted(&mut self, samples: u64) {
        if let Some((_, n)) = self.active.as_mut() {
            *n += samples;
        }
    }

    pub fn is_active(&self) -> bool {
        self.active.is_some()
    }
}
