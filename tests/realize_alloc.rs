//! `RoadSignal::sample` and `Playback::output` never allocate: counted by a global allocator.
//! (One test in this binary, so no other test thread allocates while counting.)

use kingpin::model::Params;
use kingpin::realize::{GeneratedRoad, Playback, Realization, RealizeOptions};
use kingpin::sim::RoadSignal;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn sampling_and_playback_do_not_allocate() {
    let r = Realization::new(&Params::default(), &RealizeOptions::default()).unwrap();
    let road: Box<dyn RoadSignal> = Box::new(GeneratedRoad::from_realization(&r).unwrap());
    let playback = Playback::from_realization(&r).unwrap();
    let mut out = vec![0.0; playback.len()];
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let mut acc = 0.0;
    for i in 0..10_000 {
        let t = i as f64 * 1.37e-3;
        for axle in 0..6 {
            let (z, dz) = road.sample(axle, t);
            acc += z + dz;
        }
        acc += playback.output(0, t);
        playback.outputs_into(t, &mut out);
        acc += out[5];
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(acc.is_finite());
    assert_eq!(after - before, 0, "{} allocations", after - before);
}
