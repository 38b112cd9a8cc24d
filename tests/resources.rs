//! Threads and resources through the exported FMI functions: many instances stepped from many
//! threads give bit-identical results to one-at-a-time runs, and 2,000 instantiate-run-free
//! cycles in one process leave no allocation, instance or state alive (counted by this test's
//! allocator) and the resident memory flat.

mod common;
use common::*;
use invsim::fmi2::abi::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::c_void;
use std::ptr;
use std::sync::atomic::{AtomicIsize, Ordering};

/// A run of NpsAuvInverse (its default case, the 5.1a pop-up) with the pitch peak `peak_deg`:
/// every output at every communication point, as bits.
fn inverse_run(f: &Fmu, peak_deg: f64, steps: usize) -> Vec<u64> {
    assert_eq!(f.set_real("loop3_peak", peak_deg.to_radians()), OK);
    f.init();
    assert_eq!(f.exit(), OK);
    let outs = f.kind.outputs();
    let mut v = vec![0.0; outs.len()];
    let mut bits = Vec::new();
    for k in 0..steps {
        assert_eq!(f.step(k as f64 * 0.1, 0.1), OK);
        let s = unsafe { fmi2GetReal(f.c, outs.as_ptr(), outs.len(), v.as_mut_ptr()) };
        assert_eq!(s, OK);
        bits.extend(v.iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn sixty_four_instances_on_eight_threads_match_sequential_runs() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    const STEPS: usize = 50;
    let peak = |k: usize| 10.0 + 5.0 * (k % 8) as f64;
    let sequential: Vec<Vec<u64>> = (0..8)
        .map(|k| inverse_run(&Fmu::new(Kind::Popup), peak(k), STEPS))
        .collect();
    // 64 instances, 8 per thread, stepped in turns so that all are alive and interleaved.
    let results: Vec<(usize, Vec<u64>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|t| {
                s.spawn(move || {
                    let ids: Vec<usize> = (0..8).map(|j| t * 8 + j).collect();
                    let fmus: Vec<Fmu> = ids.iter().map(|_| Fmu::new(Kind::Popup)).collect();
                    let outs = Kind::Popup.outputs();
                    let mut bits = vec![Vec::new(); fmus.len()];
                    for (f, &id) in fmus.iter().zip(&ids) {
                        assert_eq!(f.set_real("loop3_peak", peak(id).to_radians()), OK);
                        f.init();
                        assert_eq!(f.exit(), OK);
                    }
                    let mut v = vec![0.0; outs.len()];
                    for k in 0..STEPS {
                        for (f, b) in fmus.iter().zip(bits.iter_mut()) {
                            assert_eq!(f.step(k as f64 * 0.1, 0.1), OK);
                            let st = unsafe {
                                fmi2GetReal(f.c, outs.as_ptr(), outs.len(), v.as_mut_ptr())
                            };
                            assert_eq!(st, OK);
                            b.extend(v.iter().map(|x| x.to_bits()));
                        }
                    }
                    ids.into_iter().zip(bits).collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(results.len(), 64);
    for (id, bits) in results {
        assert!(
            bits == sequential[id % 8],
            "instance {id} differs from its sequential run"
        );
    }
    // Different peaks really give different histories (the comparison can fail).
    assert_ne!(sequential[0], sequential[1]);
}

#[path = "common/rss.rs"]
mod rss;
use rss::rss_kib;

/// One full life of an instance: instantiate, initialise, step, save and restore an FMU state,
/// terminate, free.
fn cycle(kind: Kind) {
    let f = Fmu::new(kind);
    f.init();
    assert_eq!(f.exit(), OK);
    assert_eq!(f.step(0.0, 0.1), OK);
    unsafe {
        let mut st: *mut c_void = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(f.c, &mut st), OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(f.c, st, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!(fmi2SerializeFMUstate(f.c, st, b.as_mut_ptr(), n), OK);
        assert_eq!(fmi2DeSerializeFMUstate(f.c, b.as_ptr(), n, &mut st), OK);
        assert_eq!(fmi2SetFMUstate(f.c, st), OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut st), OK);
        assert_eq!(fmi2Terminate(f.c), OK);
    }
}

/// The test process's allocator, counting: the bytes and blocks alive at any moment. The FMU
/// code is linked into this process, so every allocation it makes or leaks is counted exactly.
struct Counting;
static LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);
static LIVE_BLOCKS: AtomicIsize = AtomicIsize::new(0);

// SAFETY: the system allocator's calls, passed through unchanged; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(l) };
        if !p.is_null() {
            LIVE_BYTES.fetch_add(l.size() as isize, Ordering::Relaxed);
            LIVE_BLOCKS.fetch_add(1, Ordering::Relaxed);
        }
        p
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) };
        LIVE_BYTES.fetch_sub(l.size() as isize, Ordering::Relaxed);
        LIVE_BLOCKS.fetch_sub(1, Ordering::Relaxed);
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, size: usize) -> *mut u8 {
        let q = unsafe { System.realloc(p, l, size) };
        if !q.is_null() {
            LIVE_BYTES.fetch_add(size as isize - l.size() as isize, Ordering::Relaxed);
        }
        q
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn live() -> (isize, isize) {
    (
        LIVE_BYTES.load(Ordering::SeqCst),
        LIVE_BLOCKS.load(Ordering::SeqCst),
    )
}

#[test]
fn two_thousand_cycles_leave_no_allocation_alive() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // Warm up the lazily built model descriptions and the thread's caches.
    for _ in 0..50 {
        cycle(Kind::Forward);
    }
    cycle(Kind::Popup);
    let rss0 = rss_kib();
    let (bytes0, blocks0) = live();
    const CYCLES: isize = 2_000;
    for k in 1..=CYCLES {
        // Every 50th cycle is the inverse FMU (its set-up solves a trim: slower in debug builds).
        cycle(if k % 50 == 0 {
            Kind::Popup
        } else {
            Kind::Forward
        });
    }
    let (bytes, blocks) = live();
    let rss = rss_kib();
    eprintln!(
        "{CYCLES} cycles: {} bytes in {} blocks more alive, RSS {rss0} -> {rss} KiB",
        bytes - bytes0,
        blocks - blocks0
    );
    assert_eq!(live_instances(), 0, "every instance was freed");
    assert_eq!(live_states(), 0, "every FMU state was freed");
    // One block lost per cycle would be 2,000 blocks; the slack is for the test harness's own
    // bookkeeping on its main thread.
    assert!(
        blocks - blocks0 < 16 && bytes - bytes0 < 4096,
        "{} bytes in {} blocks more alive after {CYCLES} cycles",
        bytes - bytes0,
        blocks - blocks0
    );
    assert!(
        rss.saturating_sub(rss0) < 1024,
        "RSS grew from {rss0} to {rss} KiB over {CYCLES} cycles"
    );
}
