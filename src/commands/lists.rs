//! Display-list commands on the context (section 5.4): glNewList, glEndList, glCallList(s),
//! glGenLists, glDeleteLists, glIsList. The lists themselves are `crate::lists`.

use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::lists::*;

impl Context {
    /// glNewList. Commands go into the new list until glEndList; the list of that name (if
    /// any) stays as it was until then.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        if name == 0 {
            return Err(GlError::invalid_value(
                "glNewList: list 0 is not a valid name",
            ));
        }
        if let Some(c) = &self.lists.compiling {
            return Err(GlError::invalid_operation(format!(
                "glNewList({name}) while list {} is being compiled",
                c.name
            )));
        }
        self.lists.compiling = Some(Compiling {
            name,
            mode,
            commands: Vec::new(),
        });
        Ok(())
    }

    /// glEndList: the compiled list replaces any list of its name.
    pub fn end_list(&mut self) -> GlResult {
        let Some(c) = self.lists.compiling.take() else {
            return Err(GlError::invalid_operation("glEndList without glNewList"));
        };
        self.lists.lists.insert(c.name, c.commands.into());
        Ok(())
    }

    /// glCallList: runs the list's commands; an unknown name, or a call nested deeper than
    /// GL_MAX_LIST_NESTING, does nothing.
    pub fn call_list(&mut self, name: u32) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return;
        };
        self.lists.depth += 1;
        for cmd in list.iter() {
            if let Err(e) = (cmd.run)(self) {
                self.record_error(cmd.name, &e);
            }
        }
        self.lists.depth -= 1;
    }

    /// glCallLists: each offset plus the list base at the time of the call (wrapping, as
    /// unsigned arithmetic does).
    pub fn call_lists(&mut self, offsets: &[u32]) {
        for &off in offsets {
            let name = self.lists.base.wrapping_add(off);
            self.call_list(name);
        }
    }
}

#[cfg(test)]
mod tests {
    use std::rc::Rc;

    use super::*;
    use crate::gl::*;
    use crate::state::get::GetValue;

    #[test]
    fn compile_replay_and_nesting() {
        let mut ctx = Context::new();
        ctx.new_list(5, ListMode::Compile).unwrap();
        assert!(ctx.new_list(6, ListMode::Compile).is_err());
        let count: Run<Context> = Rc::new(|ctx: &mut Context| {
            ctx.current.index += 1.0;
            Ok(())
        });
        let recurse: Run<Context> = Rc::new(|ctx: &mut Context| {
            ctx.call_list(5);
            Ok(())
        });
        ctx.lists.append(ListCommand {
            name: "count",
            run: count,
        });
        ctx.lists.append(ListCommand {
            name: "recurse",
            run: recurse,
        });
        assert_eq!(ctx.get(GL_LIST_INDEX).unwrap(), GetValue::int(5));
        ctx.end_list().unwrap();
        assert!(ctx.end_list().is_err());
        ctx.current.index = 0.0;
        ctx.call_list(5);
        assert_eq!(ctx.current.index, MAX_LIST_NESTING as f32);
        assert_eq!(ctx.lists.depth, 0);
    }
}
