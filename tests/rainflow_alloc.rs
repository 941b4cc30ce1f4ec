//! Rainflow streams: counting 3.6·10⁶ samples (one hour of F at 1 kHz) fed in chunks, and a
//! 10⁶-line CSV read through a generator that never holds the file, allocate nothing beyond
//! the counter's residue stack. Counted by a global allocator (one test in this binary, so no
//! other test thread allocates while counting).

use kingpin::fatigue::csv::rainflow_reader;
use kingpin::fatigue::rainflow::Rainflow;
use kingpin::fatigue::{RainflowOptions, SnOptions};
use kingpin::model::{Params, F_INDEX};
use kingpin::realize::{Realization, RealizeOptions};
use kingpin::road::IsoClass;
use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Read;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static BYTES: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        BYTES.fetch_add(layout.size(), Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        BYTES.fetch_add(new_size, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A CSV `t,F` of `rows` lines of a sine plus a slower sine, produced on the fly.
struct Generated {
    row: usize,
    rows: usize,
    line: Vec<u8>,
    pos: usize,
}

impl Read for Generated {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if self.pos == self.line.len() {
            if self.row > self.rows {
                return Ok(0);
            }
            self.line.clear();
            if self.row == 0 {
                self.line.extend_from_slice(b"t,F\n");
            } else {
                let t = self.row as f64 * 1e-3;
                let f = 1e4 * (11.0 * t).sin() + 3e4 * (1.3 * t).sin();
                use std::io::Write;
                writeln!(self.line, "{t},{f}").unwrap();
            }
            self.row += 1;
            self.pos = 0;
        }
        let n = buf.len().min(self.line.len() - self.pos);
        buf[..n].copy_from_slice(&self.line[self.pos..self.pos + n]);
        self.pos += n;
        Ok(n)
    }
}

#[test]
fn streaming_allocates_only_the_residue() {
    let p = Params {
        road: IsoClass::from_letter("C").unwrap().road(),
        v: 20.0,
        ..Params::default()
    };
    let opts = RealizeOptions {
        df: 1.0 / 3600.0,
        seed: 3,
        ..Default::default()
    };
    let f = Realization::new(&p, &opts)
        .unwrap()
        .output_values(F_INDEX, 3_600_000)
        .unwrap();
    let mut rf = Rainflow::new(SnOptions::default(), None).unwrap();
    let (a0, b0) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
    let mut cycles = 0u64;
    for chunk in f.chunks(4096) {
        rf.push_slice(chunk, &mut |_| cycles += 1).unwrap();
    }
    let (s, _) = rf.finish(&mut |_| cycles += 1);
    let (a1, b1) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
    assert!(
        cycles > 40_000 && s.max_residue < 64,
        "{cycles} {}",
        s.max_residue
    );
    // The stack starts with room for 64 turning points: one hour needs no allocation at all.
    assert_eq!(a1 - a0, 0, "{} allocations, {} bytes", a1 - a0, b1 - b0);

    // 10⁶ CSV lines (~35 MB of text) through a line buffer: a handful of allocations (the
    // header, the reader's buffer, the line buffer growing once or twice), independent of the
    // file's length.
    let gen = Generated {
        row: 0,
        rows: 1_000_000,
        line: Vec::with_capacity(64),
        pos: 0,
    };
    let reader = std::io::BufReader::new(gen);
    let (a0, b0) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
    let (s, _) = rainflow_reader(reader, "F", &RainflowOptions::default(), None, None).unwrap();
    let (a1, b1) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
    assert_eq!(s.samples, 1_000_000);
    assert!(s.cycles() > 1000.0);
    assert!(
        a1 - a0 < 20 && b1 - b0 < 16 * 1024,
        "{} allocations, {} bytes",
        a1 - a0,
        b1 - b0
    );
}
