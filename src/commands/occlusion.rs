//! Occlusion-query commands on the context (1.5: glBeginQuery, glEndQuery, glGetQuery*);
//! the query objects are `crate::occlusion`'s.

use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::gl::*;
use crate::occlusion::*;

impl Context {
    /// glGenQueries: `n` unused names (no object until glBeginQuery uses one).
    pub fn gen_queries(&mut self, n: i32) -> GlResult<Vec<u32>> {
        if n < 0 {
            return Err(GlError::invalid_value(format!("glGenQueries({n})")));
        }
        let names = &mut self.queries.names;
        let mut out = Vec::new();
        let mut next = 1u32;
        while out.len() < n as usize {
            if let std::collections::hash_map::Entry::Vacant(e) = names.entry(next) {
                e.insert(None);
                out.push(next);
            }
            next = next.checked_add(1).ok_or_else(|| {
                GlError::new(crate::error::ErrorKind::OutOfMemory, "no query names left")
            })?;
        }
        Ok(out)
    }

    /// glDeleteQueries: unused names and 0 are ignored; the active query ends first.
    pub fn delete_queries(&mut self, ids: &[u32]) -> GlResult {
        for &id in ids {
            if self.queries.active.is_some_and(|(a, _)| a == id) {
                self.end_query(GL_SAMPLES_PASSED)?;
            }
            self.queries.names.remove(&id);
        }
        Ok(())
    }

    /// glIsQuery: a name glBeginQuery has made an object of.
    pub fn is_query(&self, id: u32) -> bool {
        matches!(self.queries.names.get(&id), Some(Some(_)))
    }

    pub fn begin_query(&mut self, target: u32, id: u32) -> GlResult {
        check_target("glBeginQuery", target)?;
        if id == 0 {
            return Err(GlError::invalid_operation("glBeginQuery: id 0"));
        }
        if let Some((a, _)) = self.queries.active {
            return Err(GlError::invalid_operation(format!(
                "glBeginQuery: query {a} is active already"
            )));
        }
        self.queries.names.insert(id, Some(QueryObject::default()));
        self.queries.active = Some((id, 0));
        self.fragment.count_samples = true;
        Ok(())
    }

    pub fn end_query(&mut self, target: u32) -> GlResult {
        check_target("glEndQuery", target)?;
        if !self.queries.is_active() {
            return Err(GlError::invalid_operation("glEndQuery: no query is active"));
        }
        // The draws of the query are rasterized (and counted) now.
        self.flush_raster();
        self.fragment.count_samples = false;
        if let Some((id, samples)) = self.queries.active.take() {
            self.queries.names.insert(
                id,
                Some(QueryObject {
                    samples,
                    available: true,
                }),
            );
        }
        Ok(())
    }

    /// glGetQueryiv.
    pub fn get_query(&self, target: u32, pname: u32) -> GlResult<i32> {
        check_target("glGetQueryiv", target)?;
        match pname {
            GL_CURRENT_QUERY => Ok(self.queries.active.map_or(0, |(id, _)| id as i32)),
            GL_QUERY_COUNTER_BITS => Ok(COUNTER_BITS),
            _ => Err(GlError::bad_enum("glGetQueryiv pname", pname)),
        }
    }

    /// glGetQueryObject{i,u}iv: the result (saturated to u32) or whether it is available.
    pub fn get_query_object(&self, id: u32, pname: u32) -> GlResult<u32> {
        let object = match self.queries.names.get(&id) {
            Some(Some(o)) if self.queries.active.is_none_or(|(a, _)| a != id) => *o,
            Some(Some(_)) => {
                return Err(GlError::invalid_operation(format!(
                    "glGetQueryObject: query {id} is active"
                )))
            }
            _ => {
                return Err(GlError::invalid_operation(format!(
                    "glGetQueryObject: {id} is not a query object"
                )))
            }
        };
        match pname {
            GL_QUERY_RESULT => Ok(object.samples.min(u32::MAX as u64) as u32),
            GL_QUERY_RESULT_AVAILABLE => Ok(object.available as u32),
            _ => Err(GlError::bad_enum("glGetQueryObject pname", pname)),
        }
    }
}
