//! Display lists (section 5.4): named sequences of commands, compiled by glNewList/glEndList
//! and replayed by glCallList(s).
//!
//! A compiled command is a closure over its decoded, dereferenced arguments (the C boundary
//! builds it: `ffi::entry::gl_record`), so replay is just calling the closures in order, and
//! each one's error is recorded under its own command name as it runs. Lists are `Rc<[_]>`:
//! replay holds its own reference, so a list may be replaced or deleted while it runs.

use std::collections::BTreeMap;
use std::rc::Rc;

use crate::error::{try_vec, ErrorKind, GlError, GlResult};
use crate::gl::*;
use crate::gl_enum::gl_enum;
use crate::state::get::GetValue;

/// How deeply glCallList may nest (GL_MAX_LIST_NESTING; the spec's minimum). The spec only
/// requires a limit; a call beyond it does nothing and raises no error, as in Mesa.
pub const MAX_LIST_NESTING: usize = 64;

/// The most names one glGenLists reserves; more is GL_OUT_OF_MEMORY (each name is a list).
pub const MAX_GEN_RANGE: u32 = 1 << 20;

gl_enum!(ListMode, "display list mode" {
    Compile = GL_COMPILE,
    CompileAndExecute = GL_COMPILE_AND_EXECUTE,
});

gl_enum!(
    /// How glCallLists' array holds its list names (offsets from the list base).
    NameType, "glCallLists type" {
        Byte = GL_BYTE,
        UnsignedByte = GL_UNSIGNED_BYTE,
        Short = GL_SHORT,
        UnsignedShort = GL_UNSIGNED_SHORT,
        Int = GL_INT,
        UnsignedInt = GL_UNSIGNED_INT,
        Float = GL_FLOAT,
        TwoBytes = GL_2_BYTES,
        ThreeBytes = GL_3_BYTES,
        FourBytes = GL_4_BYTES,
    }
);

impl NameType {
    /// Bytes per name.
    pub fn size(self) -> usize {
        match self {
            NameType::Byte | NameType::UnsignedByte => 1,
            NameType::Short | NameType::UnsignedShort | NameType::TwoBytes => 2,
            NameType::ThreeBytes => 3,
            NameType::Int | NameType::UnsignedInt | NameType::Float | NameType::FourBytes => 4,
        }
    }

    /// The offsets in `bytes`. Signed ones wrap when added to the base (so −1 is base − 1);
    /// floats are truncated; GL_2/3/4_BYTES are big-endian byte sequences, as the spec
    /// spells them out.
    pub fn decode(self, bytes: &[u8]) -> GlResult<Vec<u32>> {
        let mut names = try_vec(bytes.len() / self.size(), 0, "glCallLists")?;
        names.extend(bytes.chunks_exact(self.size()).map(|b| match self {
            NameType::Byte => b[0] as i8 as u32,
            NameType::UnsignedByte => b[0] as u32,
            NameType::Short => i16::from_ne_bytes([b[0], b[1]]) as u32,
            NameType::UnsignedShort => u16::from_ne_bytes([b[0], b[1]]) as u32,
            NameType::Int => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            NameType::UnsignedInt => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            NameType::Float => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
            NameType::TwoBytes | NameType::ThreeBytes | NameType::FourBytes => {
                b.iter().fold(0u32, |acc, &x| (acc << 8) | x as u32)
            }
        }));
        Ok(names)
    }
}

/// What a command does, given the context `C` it runs on (generic so that this module, which
/// the context holds, does not depend on the context's type: `crate::context::Context`).
pub type Run<C> = Rc<dyn Fn(&mut C) -> GlResult>;

/// One command of a list: its name (errors at replay are reported under it) and its action.
pub struct ListCommand<C> {
    pub name: &'static str,
    pub run: Run<C>,
}

impl<C> Clone for ListCommand<C> {
    fn clone(&self) -> Self {
        ListCommand {
            name: self.name,
            run: Rc::clone(&self.run),
        }
    }
}

/// The list between glNewList and glEndList.
pub(crate) struct Compiling<C> {
    pub(crate) name: u32,
    pub(crate) mode: ListMode,
    pub(crate) commands: Vec<ListCommand<C>>,
}

/// All display lists of a context, and the compilation/replay in progress.
pub struct DisplayLists<C> {
    pub(crate) lists: BTreeMap<u32, Rc<[ListCommand<C>]>>,
    pub(crate) compiling: Option<Compiling<C>>,
    /// GL_LIST_BASE: added to every name glCallLists is given.
    pub base: u32,
    /// How many glCallList are running, one inside the other.
    pub(crate) depth: usize,
}

impl<C> Default for DisplayLists<C> {
    fn default() -> Self {
        DisplayLists {
            lists: BTreeMap::new(),
            compiling: None,
            base: 0,
            depth: 0,
        }
    }
}

impl<C> DisplayLists<C> {
    /// While a list is being compiled: its mode.
    pub fn compile_mode(&self) -> Option<ListMode> {
        self.compiling.as_ref().map(|c| c.mode)
    }

    /// Appends a command to the list being compiled (nothing if none is).
    pub fn append(&mut self, cmd: ListCommand<C>) {
        if let Some(c) = &mut self.compiling {
            c.commands.push(cmd);
        }
    }

    /// glIsList: names from glGenLists count (they are empty lists), 0 never does.
    pub fn is_list(&self, name: u32) -> bool {
        self.lists.contains_key(&name)
    }

    /// glGenLists: the first of `range` consecutive unused names, each made an empty list;
    /// 0 for a range of 0 (or when no such run of names is left).
    pub fn gen(&mut self, range: i32) -> GlResult<u32> {
        let Ok(range) = u32::try_from(range) else {
            return Err(GlError::invalid_value(format!(
                "glGenLists: negative range {range}"
            )));
        };
        if range == 0 {
            return Ok(0);
        }
        if range > MAX_GEN_RANGE {
            return Err(GlError::new(
                ErrorKind::OutOfMemory,
                format!("glGenLists: {range} names at once is more than softgl reserves"),
            ));
        }
        // First fit: walk the used names in order, looking for a gap of `range`.
        let mut start: u64 = 1;
        for &used in self.lists.keys() {
            if u64::from(used) >= start + u64::from(range) {
                break;
            }
            if u64::from(used) >= start {
                start = u64::from(used) + 1;
            }
        }
        if start + u64::from(range) - 1 > u64::from(u32::MAX) {
            return Ok(0);
        }
        let empty: Rc<[ListCommand<C>]> = Rc::from(Vec::new());
        let first = start as u32;
        for name in first..=first + (range - 1) {
            self.lists.insert(name, empty.clone());
        }
        Ok(first)
    }

    /// glDeleteLists: names that are not lists are ignored.
    pub fn delete(&mut self, first: u32, range: i32) -> GlResult {
        let Ok(range) = u32::try_from(range) else {
            return Err(GlError::invalid_value(format!(
                "glDeleteLists: negative range {range}"
            )));
        };
        if range == 0 {
            return Ok(());
        }
        let last = first.saturating_add(range - 1);
        let doomed: Vec<u32> = self.lists.range(first..=last).map(|(&n, _)| n).collect();
        for n in doomed {
            self.lists.remove(&n);
        }
        Ok(())
    }

    /// glGet* of list state; None for other pnames.
    pub fn get(&self, pname: u32) -> Option<GetValue> {
        Some(match pname {
            GL_LIST_INDEX => GetValue::int(self.compiling.as_ref().map_or(0, |c| c.name) as i64),
            GL_LIST_MODE => {
                GetValue::enumerant(self.compiling.as_ref().map_or(0, |c| c.mode.to_gl()))
            }
            GL_LIST_BASE => GetValue::int(self.base as i64),
            GL_MAX_LIST_NESTING => GetValue::int(MAX_LIST_NESTING as i64),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gen_finds_gaps_and_delete_frees_them() {
        let mut l: DisplayLists<()> = DisplayLists::default();
        assert_eq!(l.gen(3).unwrap(), 1);
        assert_eq!(l.gen(2).unwrap(), 4);
        l.delete(2, 1).unwrap();
        assert_eq!(l.gen(2).unwrap(), 6, "the one-name gap at 2 is too small");
        assert_eq!(l.gen(1).unwrap(), 2);
        assert!(l.is_list(7) && !l.is_list(8) && !l.is_list(0));
        assert_eq!(l.gen(0).unwrap(), 0);
        assert!(l.gen(-1).is_err());
        assert!(l.delete(1, -1).is_err());
        l.delete(0, i32::MAX).unwrap();
        assert!(!l.is_list(1));
    }

    #[test]
    fn call_lists_names_decode_per_type() {
        assert_eq!(NameType::Byte.decode(&[0xff, 2]), Ok(vec![u32::MAX, 2]));
        assert_eq!(NameType::ThreeBytes.decode(&[1, 2, 3]), Ok(vec![0x010203]));
        let f: Vec<u8> = [2.9f32, 7.0].iter().flat_map(|x| x.to_ne_bytes()).collect();
        assert_eq!(NameType::Float.decode(&f), Ok(vec![2, 7]));
        assert_eq!(
            1u32.wrapping_add(NameType::Byte.decode(&[0xff]).unwrap()[0]),
            0
        );
    }
}
