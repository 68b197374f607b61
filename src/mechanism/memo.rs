//! Results this process has already computed, by their inputs: the
//! analyses over Q(a) of the box family (B03 and `components --box "a, b,
//! c"` ask for the same ones; so do several tests of one test binary).
//!
//! A [`Memo`] answers a second request for the same key with a clone of
//! the first result, which is what a recomputation gives: the analyses
//! kept here are functions of their keys, and their canonical forms do not
//! depend on the number of threads. Only finished results are kept (an
//! error, which may come from a time budget, is never remembered).
//!
//! Two requests for one key at the same moment: a thread outside rayon's
//! pool (a test thread, the main thread) waits while another computes that
//! key, then takes its result; a worker of the pool never waits, it
//! computes. **Invariant:** only threads outside the pool wait, and a
//! computing thread waits only on the pool's jobs, so no cycle of waits can
//! form (the analyses run on the pool, whose workers may start another
//! one while a job of theirs is pending).

use std::any::Any;
use std::sync::{Arc, Mutex};

/// A process-wide table from keys `K` to results of any type.
pub struct Memo<K> {
    done: Mutex<Vec<(K, Arc<dyn Any + Send + Sync>)>>,
    /// A gate per key being computed, for the threads that wait.
    gates: Mutex<Vec<(K, Arc<Mutex<()>>)>>,
}

impl<K: PartialEq + Clone> Memo<K> {
    /// An empty table (for a `static`).
    pub const fn new() -> Memo<K> {
        Memo { done: Mutex::new(Vec::new()), gates: Mutex::new(Vec::new()) }
    }

    /// The gate of `key` (made on first use).
    fn gate(&self, key: &K) -> Arc<Mutex<()>> {
        let mut gates = self.gates.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((_, g)) = gates.iter().find(|(k, _)| k == key) {
            return g.clone();
        }
        let g = Arc::new(Mutex::new(()));
        gates.push((key.clone(), g.clone()));
        g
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
        if rayon::current_thread_index().is_some() {
            let value = compute()?;
            self.remember(key, &value);
            return Ok(value);
        }
        // Outside the pool: one computes, the others wait at the gate and
        // then find its result (or, after an error, compute in turn).
        let gate = self.gate(&key);
        let _turn = gate.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(hit) = self.recall::<T>(&key) {
            return Ok(hit);
        }
        let value = compute()?;
        self.remember(key, &value);
        Ok(value)
    }
}

impl<K: PartialEq + Clone> Default for Memo<K> {
    fn default() -> Memo<K> {
        Memo::new()
    }
}
