//! What one load of the library computes once and every instance shares: the variable table of
//! each model (its scalars, modelDescription.xml and GUID, facts of the build) and the parsed
//! built-in URDF. Each value is keyed by its type and a name, so that another FMI version can
//! add its own document or token of the same model beside it.
//!
//! The values are reference-counted: an instance holds its own reference, and [`clear`] only
//! drops the cache's. The FMI ABI calls [`clear`] when the library is unloaded (`crate::fmi2`),
//! so that nothing allocated here outlives the library; a later call computes the value anew.

use std::any::{Any, TypeId};
use std::sync::{Arc, Mutex, PoisonError};

type Slot = ((TypeId, &'static str), Arc<dyn Any + Send + Sync>);

/// Few entries (one table per model and the built-in arm): a vector searched in order.
static CACHE: Mutex<Vec<Slot>> = Mutex::new(Vec::new());

/// The cached value of type `T` named `name`, computed by `init` on first use. `init` runs
/// without the lock held (it may use the cache itself); if two threads compute the same value at
/// once, the first one stored wins and both get it.
pub fn get_or_init<T: Any + Send + Sync>(name: &'static str, init: impl FnOnce() -> T) -> Arc<T> {
    let key = (TypeId::of::<T>(), name);
    if let Some(v) = lookup::<T>(key) {
        return v;
    }
    let value = Arc::new(init());
    let mut cache = CACHE.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(v) = find::<T>(&cache, key) {
        return v;
    }
    cache.push((key, Arc::clone(&value) as Arc<dyn Any + Send + Sync>));
    value
}

fn lookup<T: Any + Send + Sync>(key: (TypeId, &'static str)) -> Option<Arc<T>> {
    find(&CACHE.lock().unwrap_or_else(PoisonError::into_inner), key)
}

fn find<T: Any + Send + Sync>(cache: &[Slot], key: (TypeId, &'static str)) -> Option<Arc<T>> {
    let (_, v) = cache.iter().find(|(k, _)| *k == key)?;
    Arc::clone(v).downcast::<T>().ok()
}

/// Drops the cache's references (at library unload; instances still alive keep theirs).
pub fn clear() {
    let taken = std::mem::take(&mut *CACHE.lock().unwrap_or_else(PoisonError::into_inner));
    drop(taken);
}

/// How many values are cached (for the tests).
pub fn len() -> usize {
    CACHE.lock().unwrap_or_else(PoisonError::into_inner).len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn computes_once_per_key_and_type() {
        let mut calls = 0;
        let a = get_or_init("cache test", || {
            calls += 1;
            41_u64
        });
        let b = get_or_init("cache test", || 0_u64);
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!((*a, calls), (41, 1));
        // same name, another type: another value
        assert_eq!(*get_or_init("cache test", || 7_u32), 7);
    }
}
