//! `load_curve_threaded` and `force_curve_threaded`: the same curve, bit for bit, for every
//! number of threads (and the same as `load_curve`, `force_curve`); the progress callback is
//! called once per point with the total.

use elastocap::physical::{
    force_curve, force_curve_threaded, load_curve, load_curve_threaded, CurveOptions,
    ForceCurveOptions, Indenter, Material, Options,
};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

fn material() -> Material {
    Material::new(1e-3, 1e4, 0.05, 0.002).unwrap()
}

/// Bit for bit: `Debug` prints every `f64` as its shortest round-trip form (`-0.0` and `0.0`
/// apart), so equal strings are equal bits (NaN aside, which `==` below also rejects).
fn same_bits<T: std::fmt::Debug + PartialEq>(a: &T, b: &T, what: &str) {
    assert_eq!(format!("{a:?}"), format!("{b:?}"), "{what}");
    assert!(a == b, "{what}");
}

/// Counts the calls of a progress callback and records the largest `done` and the totals.
struct Progress {
    calls: AtomicUsize,
    seen: Mutex<(usize, Vec<usize>)>,
}

impl Progress {
    fn new() -> Progress {
        Progress {
            calls: AtomicUsize::new(0),
            seen: Mutex::new((0, Vec::new())),
        }
    }

    fn call(&self, done: usize, total: usize) {
        self.calls.fetch_add(1, Ordering::Relaxed);
        let mut s = self.seen.lock().unwrap();
        s.0 = s.0.max(done);
        if !s.1.contains(&total) {
            s.1.push(total);
        }
    }

    /// `n` calls, the last `done` = `n`, one total equal to `n`.
    fn check(&self, n: usize) {
        assert_eq!(self.calls.load(Ordering::Relaxed), n);
        let s = self.seen.lock().unwrap();
        assert_eq!(s.0, n);
        assert_eq!(s.1, vec![n]);
    }
}

#[test]
fn load_curve_is_bit_identical_for_every_thread_count() {
    let m = material();
    let curve = CurveOptions {
        points: 9,
        ..CurveOptions::default()
    };
    let cases = [
        (Indenter::Sphere, Options::default()),
        (
            Indenter::Cylinder,
            Options {
                reference_length: Some(0.05),
                ..Options::default()
            },
        ),
    ];
    for (ind, o) in cases {
        let serial = load_curve(ind, &m, &curve, &o).unwrap();
        assert!(serial.points.len() >= 9);
        for threads in [1, 2, 3, 64] {
            let progress = Progress::new();
            let c = load_curve_threaded(ind, &m, &curve, &o, threads, &|d, t| progress.call(d, t))
                .unwrap();
            same_bits(&c, &serial, &format!("{ind:?}, {threads} threads"));
            progress.check(serial.points.len());
        }
    }
}

#[test]
fn load_curve_errors_are_the_same_for_every_thread_count() {
    let m = material();
    let curve = CurveOptions {
        points: 1,
        ..CurveOptions::default()
    };
    let o = Options::default();
    let serial = load_curve(Indenter::Sphere, &m, &curve, &o).unwrap_err();
    let threaded =
        load_curve_threaded(Indenter::Sphere, &m, &curve, &o, 3, &|_, _| {}).unwrap_err();
    assert_eq!(serial.to_string(), threaded.to_string());
}

#[test]
fn force_curve_is_bit_identical_for_every_thread_count() {
    let m = material();
    let curve = ForceCurveOptions {
        indentation_min: -1.8e-6,
        indentation_max: 2e-5,
        points: 9,
    };
    let o = Options::default();
    let serial = force_curve(Indenter::Sphere, &m, &curve, &o).unwrap();
    // δ = -1.8e-6 is carried by two contacts, on two segments
    assert_eq!(serial.points.len(), 10, "{:?}", serial.notes);
    assert!(serial.points.iter().any(|p| p.segment == 0));
    assert!(serial.points.iter().any(|p| p.segment == 1));
    for threads in [1, 2, 3, 64] {
        let progress = Progress::new();
        let c = force_curve_threaded(Indenter::Sphere, &m, &curve, &o, threads, &|d, t| {
            progress.call(d, t)
        })
        .unwrap();
        same_bits(&c, &serial, &format!("{threads} threads"));
        // every point and the jump-in under displacement control (δ = 0, not on this grid)
        let jump_extra =
            usize::from(c.mark("jump_in_displacement").is_some() && !c.indentations.contains(&0.0));
        progress.check(serial.points.len() + jump_extra);
    }
}
