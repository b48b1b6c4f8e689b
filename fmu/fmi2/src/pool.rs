//! The FMU states (`fmi2FMUstate`) an instance has handed out.
//!
//! The instance owns every state it allocates: a pointer the importer passes
//! back is looked up here before it is used (so a stale, foreign or made-up
//! pointer is an fmi2Error, not a wild read), and whatever the importer did
//! not free goes with the instance in fmi2FreeInstance.

use std::ffi::c_void;

/// Boxed states, addressed by the pointer handed out.
pub struct StatePool<T> {
    states: Vec<Box<T>>,
}

impl<T> Default for StatePool<T> {
    fn default() -> Self {
        StatePool { states: Vec::new() }
    }
}

impl<T> StatePool<T> {
    fn position(&self, p: *const c_void) -> Option<usize> {
        self.states
            .iter()
            .position(|s| std::ptr::eq(&**s as *const T as *const c_void, p))
    }

    /// Keep `state`; the pointer to hand out.
    pub fn insert(&mut self, state: T) -> *mut c_void {
        let mut boxed = Box::new(state);
        let p = &mut *boxed as *mut T as *mut c_void;
        self.states.push(boxed);
        p
    }

    /// The state behind `p`, if this pool handed it out and it is not freed.
    pub fn get(&self, p: *const c_void) -> Option<&T> {
        self.position(p).map(|i| &*self.states[i])
    }

    pub fn get_mut(&mut self, p: *const c_void) -> Option<&mut T> {
        self.position(p).map(|i| &mut *self.states[i])
    }

    /// Free the state behind `p`; false if it is not one of ours.
    pub fn remove(&mut self, p: *const c_void) -> bool {
        match self.position(p) {
            Some(i) => {
                self.states.swap_remove(i);
                true
            }
            None => false,
        }
    }

    /// States held (for tests of the no-leak rule).
    pub fn len(&self) -> usize {
        self.states.len()
    }

    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_pointers_handed_out_are_found_and_each_is_freed_once() {
        let mut pool = StatePool::default();
        let a = pool.insert(1);
        let b = pool.insert(2);
        assert_eq!(pool.get(a), Some(&1));
        *pool.get_mut(b).unwrap() = 3;
        assert_eq!(pool.get(b), Some(&3));
        let foreign = &5 as *const i32 as *const c_void;
        assert_eq!(pool.get(foreign), None);
        assert!(pool.remove(a));
        assert!(!pool.remove(a), "a freed state is not freed twice");
        assert_eq!(pool.get(a), None);
        assert_eq!(pool.len(), 1);
    }
}
