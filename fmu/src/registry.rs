//! The instances this library created and has not freed, by address. A component pointer is
//! looked up here before it is dereferenced, so a freed, foreign (another FMU's) or made-up
//! pointer is refused without reading the memory it points to. (An address freed and then reused
//! by a new instance of this library names that new instance: no pointer check can tell them
//! apart.) A set lookup cannot be optimised away the way a "freed" mark stored into memory about
//! to be released can.

use std::collections::BTreeSet;
use std::sync::{Mutex, MutexGuard};

// A BTreeSet rather than a HashSet: no hashing on every fmi2 call, and a master holds few instances.
static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

fn live() -> MutexGuard<'static, BTreeSet<usize>> {
    // A panic while the lock was held cannot leave the set half-updated (insert and remove are
    // single operations), so a poisoned lock is still usable.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

pub(crate) fn insert(address: usize) {
    live().insert(address);
}

pub(crate) fn contains(address: usize) -> bool {
    live().contains(&address)
}

/// Removes `address`; false if it was not a live instance.
pub(crate) fn remove(address: usize) -> bool {
    live().remove(&address)
}
