//! Threads and resources through the exported FMI functions: many instances stepped from many
//! threads give bit-identical results to one-at-a-time runs, and 10,000 instantiate-run-free
//! cycles in one process leave memory flat and nothing alive.

mod common;
use common::*;
use invsim::fmi2::abi::*;
use std::ffi::c_void;
use std::ptr;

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

#[test]
fn ten_thousand_cycles_keep_memory_flat() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // Warm up allocator pools and the lazily built model descriptions.
    for _ in 0..200 {
        cycle(Kind::Forward);
    }
    cycle(Kind::Popup);
    let mut rss = vec![rss_kib()];
    for k in 1..=10_000 {
        // Every 200th cycle is the inverse FMU (its set-up solves a trim: slower in debug builds).
        cycle(if k % 200 == 0 {
            Kind::Popup
        } else {
            Kind::Forward
        });
        if k % 2_000 == 0 {
            rss.push(rss_kib());
        }
    }
    eprintln!("RSS [KiB] at cycles 0, 2000, ..., 10000: {rss:?}");
    assert_eq!(live_instances(), 0, "every instance was freed");
    assert_eq!(live_states(), 0, "every FMU state was freed");
    let growth = rss.last().unwrap().saturating_sub(rss[0]);
    assert!(
        growth < 1024,
        "memory grew by {growth} KiB over 10,000 cycles: {rss:?}"
    );
}
