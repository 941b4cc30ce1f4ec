//! Rainflow streams: counting 3.6·10⁶ samples (one hour of F at 1 kHz) fed in chunks, and a
//! 10⁶-line CSV read through a generator that never holds the file, allocate nothing beyond
//! the counter's residue stack, and the same hour as an RPC III file is read one group at a
//! time. Counted by a global allocator (one test in this binary, so no
//! other test thread allocates while counting).

use kingpin::fatigue::rainflow::Rainflow;
use kingpin::fatigue::{RainflowOptions, SnOptions};
use kingpin::io::column::{rainflow_file, rainflow_reader};
use kingpin::io::rpc3::{write_file, ChannelInfo, DataType, WriteOptions};
use kingpin::model::F_INDEX;
use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Read;
use std::sync::atomic::{AtomicUsize, Ordering};
#[path = "case_support/mod.rs"]
mod case_support;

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
    let f = case_support::road_c_hour(3)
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

    // The hour of F as a 2-channel RPC III file (29 MB of FLOATING_POINT data), counted on its
    // channel F, against its first 36 s (1/100 of it): the reader holds one group (1024
    // points), so both allocate the same (the header's), whatever the length of the file.
    let rpc = |n: usize| {
        let path =
            std::env::temp_dir().join(format!("kingpin-rainflow-alloc-{}-{n}.rsp", std::process::id()));
        let info = [ChannelInfo::new("zeta_1", "m"), ChannelInfo::new("F", "N")];
        let wopts = WriteOptions {
            data_type: DataType::FloatingPoint,
            ..WriteOptions::default()
        };
        let fill = |j: u64, row: &mut [f64]| {
            row[0] = 0.0;
            row[1] = f[j as usize];
        };
        write_file(&path, 1e-3, &info, n as u64, &wopts, fill, |_, _| {}).unwrap();
        let (a0, b0) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
        let s = rainflow_file(&path, "F", &RainflowOptions::default(), None).unwrap();
        let (a1, b1) = (ALLOCATIONS.load(Ordering::SeqCst), BYTES.load(Ordering::SeqCst));
        std::fs::remove_file(&path).unwrap();
        assert_eq!(s.samples, n as u64);
        (a1 - a0, b1 - b0)
    };
    let (long, short) = (rpc(3_600_000), rpc(36_000));
    println!("RPC III, 1 h: {long:?} (allocations, bytes); 36 s: {short:?}");
    assert_eq!(long.0, short.0, "allocations: 1 h {long:?}, 36 s {short:?}");
    assert!(
        long.1.abs_diff(short.1) < 64,
        "bytes: 1 h {long:?}, 36 s {short:?}"
    );
    assert!(long.1 < 256 * 1024, "{long:?}");
}
