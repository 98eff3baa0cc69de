//! A table of object names (section 2.9's buffer names, like texture and query names): a name
//! glGen* hands out is reserved but names no object until the first bind creates one.

use std::collections::HashMap;

use crate::error::{try_vec, GlResult};

#[derive(Clone, Debug)]
pub struct NameTable<T> {
    /// Names in use; None: reserved by glGen*, no object yet.
    slots: HashMap<u32, Option<T>>,
    /// Where the search for unused names goes on from.
    next: u32,
}

impl<T> Default for NameTable<T> {
    fn default() -> Self {
        NameTable {
            slots: HashMap::new(),
            next: 1,
        }
    }
}

impl<T: Default> NameTable<T> {
    /// `n` names not in use, reserved (GL_OUT_OF_MEMORY for a count that cannot be held).
    pub fn gen(&mut self, n: usize, what: &str) -> GlResult<Vec<u32>> {
        let mut names = try_vec(n, 0, what)?;
        while names.len() < n {
            let name = self.next;
            self.next = self.next.wrapping_add(1).max(1);
            if let std::collections::hash_map::Entry::Vacant(e) = self.slots.entry(name) {
                e.insert(None);
                names.push(name);
            }
        }
        Ok(names)
    }

    /// The object `name` (not 0), created with its initial state if there is none yet —
    /// also for a name glGen* never gave (OpenGL 1.5 allows binding any unused name).
    pub fn create(&mut self, name: u32) -> &mut T {
        self.slots
            .entry(name)
            .or_insert(None)
            .get_or_insert_with(T::default)
    }

    /// Frees `name` and its object; unused names are ignored.
    pub fn delete(&mut self, name: u32) {
        self.slots.remove(&name);
    }

    /// The object `name`, if one has been created.
    pub fn get(&self, name: u32) -> Option<&T> {
        self.slots.get(&name).and_then(Option::as_ref)
    }

    pub fn get_mut(&mut self, name: u32) -> Option<&mut T> {
        self.slots.get_mut(&name).and_then(Option::as_mut)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_reserved_then_created_by_a_bind() {
        let mut t = NameTable::<u8>::default();
        assert_eq!(t.gen(3, "test").unwrap(), vec![1, 2, 3]);
        assert!(t.get(2).is_none(), "a generated name names no object yet");
        *t.create(2) = 7;
        assert_eq!(t.get(2), Some(&7));
        *t.create(40) = 1;
        assert_eq!(t.get(40), Some(&1), "any unused name can be bound");
        t.delete(2);
        assert!(t.get(2).is_none());
        assert_eq!(
            t.gen(2, "test").unwrap(),
            vec![4, 5],
            "names are not reused at once"
        );
        assert!(
            t.gen(usize::MAX, "test").is_err(),
            "a huge count is an error, not an abort"
        );
    }
}
