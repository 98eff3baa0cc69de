//! The optional per-vertex columns of a draw (1.4): fog coordinates, used while fog is on and
//! GL_FOG_COORDINATE is its source, and secondary colours, which GL_COLOR_SUM adds with
//! lighting off (with lighting on the secondary colour is lighting's own). A draw that uses
//! neither leaves both columns of its batch empty.

use crate::context::Context;
use crate::vertex::batch::OptionalColumns;

impl Context {
    /// The columns a draw begun now records (the state cannot change until it ends).
    pub fn optional_columns(&self) -> OptionalColumns {
        OptionalColumns {
            fog_coord: self.fragment.fog.uses_fog_coords(),
            secondary: self.fragment.color_sum && !self.lighting.enabled,
        }
    }

    /// One vertex's optional columns from the current values (glVertex).
    pub(crate) fn push_current_columns(&mut self) {
        let c = self.draw.columns;
        if c.fog_coord {
            self.draw.batch.fog_coord.push(self.current.fog_coord);
        }
        if c.secondary {
            self.draw.batch.secondary.push(self.current.secondary_color);
        }
    }
}
