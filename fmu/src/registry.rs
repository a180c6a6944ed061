//! The instances this library created and has not freed, by address. A component pointer is
//! looked up here before it is dereferenced, so a freed, foreign (another FMU's) or made-up
//! pointer is refused without reading the memory it points to. (An address freed and then reused
//! by a new instance of this library names that new instance: no pointer check can tell them
//! apart.) A set lookup cannot be optimised away the way a "freed" mark stored into memory about
//! to be released can.

use std::collections::HashSet;
use std::sync::{Mutex, MutexGuard};

static LIVE: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

fn live() -> MutexGuard<'static, Option<HashSet<usize>>> {
    // A panic while the lock was held cannot leave the set half-updated (insert and remove are
    // single operations), so a poisoned lock is still usable.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

pub(crate) fn insert(address: usize) {
    live().get_or_insert_with(HashSet::new).insert(address);
}

pub(crate) fn contains(address: usize) -> bool {
    live().as_ref().is_some_and(|s| s.contains(&address))
}

/// Removes `address`; false if it was not a live instance.
pub(crate) fn remove(address: usize) -> bool {
    live().as_mut().is_some_and(|s| s.remove(&address))
}
