//! Memory per FMU instance with the internal road: bounded (≤ 8 MB for the streaming
//! road) and independent of the run length. A global allocator in this test binary keeps the
//! live heap bytes of this thread; the test runs on one thread.
use kingpin::fmi::fmi2::exports::*;
use kingpin::fmi::vr;
#[path = "fmu_harness/mod.rs"]
mod fmu_harness;
use fmu_harness::{initialized_handle, Fmi2};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Live;

thread_local! {
    static LIVE: Cell<i64> = const { Cell::new(0) };
}

fn add(bytes: i64) {
    let _ = LIVE.try_with(|c| c.set(c.get() + bytes));
}

unsafe impl GlobalAlloc for Live {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        add(layout.size() as i64);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add(-(layout.size() as i64));
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        add(new_size as i64 - layout.size() as i64);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Live = Live;

fn live() -> i64 {
    LIVE.with(|c| c.get())
}

/// Live bytes of an initialized instance (road_source 3, mode 1, road_generator `generator`,
/// v), and after `seconds` of steps of 10 ms.
fn instance_bytes(generator: i32, v: f64, seconds: f64) -> (i64, i64) {
    let before = live();
    let c = initialized_handle::<Fmi2>(
        "memory",
        None,
        &[
            (vr::KINGPIN_VR_road_source, 3),
            (vr::KINGPIN_VR_road_generator, generator),
        ],
        &[(vr::KINGPIN_VR_v, v)],
        &[],
    );
    unsafe {
        let initialized = live() - before;
        let h = 0.01;
        for n in 0..(seconds / h) as usize {
            let s = fmi2DoStep(c, n as f64 * h, h, 1);
            assert!(s == fmi2OK || s == fmi2Warning);
        }
        let after = live() - before;
        fmi2FreeInstance(c);
        assert_eq!(live(), before, "fmi2FreeInstance returned every byte");
        (initialized, after)
    }
}

#[test]
fn streaming_road_memory_is_bounded_and_does_not_grow_with_the_run() {
    for v in [5.0, 20.0, 30.0] {
        let (init, after) = instance_bytes(1, v, 1500.0);
        println!(
            "road_generator 1, v = {v} m/s: {:.2} MB per instance after initialization, {:.2} MB after 1500 s",
            init as f64 / 1e6,
            after as f64 / 1e6
        );
        assert!(init <= 8_000_000, "{init} bytes");
        assert_eq!(after, init, "memory grew during the run");
    }
    let (periodic, _) = instance_bytes(2, 20.0, 1.0);
    println!(
        "road_generator 2 (periodic, df = 20/1025 Hz), v = 20 m/s: {:.2} MB per instance",
        periodic as f64 / 1e6
    );
}
