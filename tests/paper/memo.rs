//! The per-process memo of the mechanism's expensive results: what it
//! remembers, and one computation per key when threads outside rayon's
//! pool ask at once.

use std::sync::atomic::{AtomicUsize, Ordering};
use tetrapair::mechanism::memo::Memo;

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
    // What was computed is recalled; what failed or was never asked is not.
    assert_eq!(memo.recall::<String>(&1), Some("one".to_string()));
    assert_eq!(memo.recall::<String>(&3), None);
}

#[test]
fn threads_outside_the_pool_wait_for_one_computation() {
    let memo: Memo<u32> = Memo::new();
    let calls = AtomicUsize::new(0);
    let results: Vec<Result<u64, ()>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                s.spawn(|| {
                    memo.get_or_compute(9, || {
                        calls.fetch_add(1, Ordering::SeqCst);
                        std::thread::sleep(std::time::Duration::from_millis(50));
                        Ok(81)
                    })
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    assert_eq!(results, vec![Ok(81); 4]);
    assert_eq!(calls.load(Ordering::SeqCst), 1);
}
