//! Results this process has already computed, by their inputs: the
//! analyses over Q(a) of the box family (B03 and `components --box "a, b,
//! c"` ask for the same ones; so do several tests of one test binary).
//!
//! A [`Memo`] answers a second request for the same key with a clone of
//! the first result, which is what a recomputation gives: the analyses
//! kept here are functions of their keys, and their canonical forms do not
//! depend on the number of threads. Only finished results are kept (an
//! error, which may come from a time budget, is never remembered), and no
//! lock is held while a result is computed: the analyses run on rayon's
//! pool, whose workers may start another one, so two requests at the same
//! moment may both compute it.

use std::any::Any;
use std::sync::{Arc, Mutex};

/// A process-wide table from keys `K` to results of any type.
pub struct Memo<K> {
    done: Mutex<Vec<(K, Arc<dyn Any + Send + Sync>)>>,
}

impl<K: PartialEq> Memo<K> {
    /// An empty table (for a `static`).
    pub const fn new() -> Memo<K> {
        Memo { done: Mutex::new(Vec::new()) }
    }

    /// A clone of the result remembered for `key`, if there is one of type `T`.
    pub fn recall<T: Any + Clone>(&self, key: &K) -> Option<T> {
        let done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        done.iter().find(|(k, _)| k == key).and_then(|(_, v)| v.downcast_ref::<T>().cloned())
    }

    /// Remember `value` as the result for `key` (the first one stays).
    pub fn remember<T: Any + Clone + Send + Sync>(&self, key: K, value: &T) {
        let mut done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        if !done.iter().any(|(k, _)| *k == key) {
            done.push((key, Arc::new(value.clone())));
        }
    }

    /// `compute()`, or the result remembered for `key`; a result is
    /// remembered only when `compute` succeeds.
    pub fn get_or_compute<T, E>(&self, key: K, compute: impl FnOnce() -> Result<T, E>) -> Result<T, E>
    where
        T: Any + Clone + Send + Sync,
    {
        if let Some(hit) = self.recall::<T>(&key) {
            return Ok(hit);
        }
        let value = compute()?;
        self.remember(key, &value);
        Ok(value)
    }
}

impl<K: PartialEq> Default for Memo<K> {
    fn default() -> Memo<K> {
        Memo::new()
    }
}

#[cfg(test)]
mod tests {
    use super::Memo;

    #[test]
    fn remembers_successes_only() {
        let memo: Memo<u32> = Memo::new();
        let mut calls = 0;
        let err: Result<String, ()> = memo.get_or_compute(1, || {
            calls += 1;
            Err(())
        });
        assert!(err.is_err());
        let a: Result<String, ()> = memo.get_or_compute(1, || {
            calls += 1;
            Ok("one".to_string())
        });
        let b: Result<String, ()> = memo.get_or_compute(1, || {
            calls += 1;
            Ok("other".to_string())
        });
        assert_eq!((a, b, calls), (Ok("one".to_string()), Ok("one".to_string()), 2));
        // Another key, and another type under the same key, are computed.
        let c: Result<String, ()> = memo.get_or_compute(2, || Ok("two".to_string()));
        let d: Result<u8, ()> = memo.get_or_compute(1, || Ok(7));
        assert_eq!((c, d), (Ok("two".to_string()), Ok(7)));
    }
}
