//! Drawing from vertex arrays (section 2.8) on `Context`: the vertices `vertex::fetch` decoded
//! go through the glBegin/glEnd path (`draw_batch`), and glArrayElement issues one element's
//! values as the immediate-mode commands would.

use crate::context::Context;
use crate::state::enums::PrimitiveMode;
use crate::vertex::fetch::{FetchedElement, FetchedVertices};

impl Context {
    /// Draws fetched vertices as `mode` through the path glEnd uses (`draw_batch`); disabled
    /// arrays take the current values. The current values are left as they were: the spec
    /// makes them undefined after a draw, and Mesa leaves them unchanged, so softgl does too.
    pub fn draw_fetched(&mut self, mode: PrimitiveMode, v: &FetchedVertices) {
        let Some(position) = &v.position else {
            return;
        };
        let c = self.current;
        let textured = self.records_tex_coords();
        let current_tex = self.current_tex_coords();
        self.draw.begin(textured);
        self.draw.columns = self.optional_columns();
        self.draw.batch.reserve(position.len());
        for (i, &p) in position.iter().enumerate() {
            let normal = v.normal.as_ref().map_or(c.normal, |n| n[i]);
            let color = v.color.as_ref().map_or(c.color, |col| col[i]);
            let edge = v.edge.as_ref().map_or(c.edge_flag, |e| e[i]);
            self.draw.batch.push(p, normal, color, edge);
            if textured {
                let mut tex = current_tex;
                if let Some(t) = &v.tex_coord {
                    tex[0] = t[i];
                }
                self.draw.batch.tex.push(tex);
            }
        }
        self.push_fetched_columns(v);
        self.draw_batch(mode);
    }

    /// glArrayElement, as the spec defines it: the enabled arrays' values are given in the
    /// order edge flag, texture coordinates, colour, index, normal, and the vertex last.
    pub fn array_element(&mut self, e: &FetchedElement) {
        if let Some(f) = e.edge {
            self.set_edge_flag(f);
        }
        if let Some(t) = e.tex_coord {
            self.current.tex_coord = t;
        }
        if let Some(c) = e.color {
            self.set_color(c);
        }
        if let Some(i) = e.index {
            self.current.index = i;
        }
        if let Some(f) = e.fog_coord {
            self.current.fog_coord = f;
        }
        if let Some(s) = e.secondary {
            self.current.secondary_color = s;
        }
        if let Some(n) = e.normal {
            self.set_normal(n);
        }
        if let Some(p) = e.position {
            self.vertex(p);
        }
    }
}
