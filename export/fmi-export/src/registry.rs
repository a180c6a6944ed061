//! The instances this library created and has not freed, by address. A component pointer is
//! looked up here before it is dereferenced, so a freed, foreign (another FMU's) or made-up
//! pointer is refused without reading the memory it points to. (An address freed and then reused
//! by a new instance of this library names that new instance: no pointer check can tell them
//! apart.) A set lookup cannot be optimised away the way a "freed" mark stored into memory about
//! to be released can.

use std::collections::BTreeSet;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

// A BTreeSet rather than a HashSet: no hashing on every fmi2 call, and a master holds few instances.
static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

/// The address last found live (0: none), so that the usual master, which calls one instance of
/// a library many times in a row, pays one atomic load per call instead of a lock and a search.
/// It is written only with the lock held and cleared when that address is removed, so it always
/// names a member of `LIVE`.
static LAST_FOUND: AtomicUsize = AtomicUsize::new(0);

fn live() -> MutexGuard<'static, BTreeSet<usize>> {
    // A panic while the lock was held cannot leave the set half-updated (insert and remove are
    // single operations), so a poisoned lock is still usable.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

pub(crate) fn insert(address: usize) {
    live().insert(address);
}

#[inline]
pub(crate) fn contains(address: usize) -> bool {
    (address != 0 && LAST_FOUND.load(Ordering::Acquire) == address) || search(address)
}

#[inline(never)]
fn search(address: usize) -> bool {
    let set = live();
    let found = set.contains(&address);
    if found {
        LAST_FOUND.store(address, Ordering::Release);
    }
    found
}

/// Removes `address`; false if it was not a live instance.
pub(crate) fn remove(address: usize) -> bool {
    let mut set = live();
    let _ = LAST_FOUND.compare_exchange(address, 0, Ordering::AcqRel, Ordering::Acquire);
    set.remove(&address)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_removed_address_is_not_found_even_right_after_a_hit() {
        // Addresses no allocation of this test process hands out (odd, tiny).
        let (a, b) = (0x11, 0x13);
        insert(a);
        insert(b);
        assert!(contains(a) && contains(a));
        assert!(remove(a));
        assert!(
            !contains(a),
            "the last address found must not outlive its removal"
        );
        assert!(
            !remove(a),
            "a second removal of the same address is refused"
        );
        assert!(contains(b));
        assert!(remove(b) && !contains(b));
        assert!(!contains(0));
    }
}
