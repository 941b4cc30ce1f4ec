//! Streaming rainflow counting after ASTM E1049-85 (reapproved 2017), section 5.4.4, the
//! three-point method with the residue counted as half cycles.
//!
//! Samples are fed one at a time ([`RainflowCounter::push`]) or in chunks
//! ([`RainflowCounter::push_slice`]). The memory is the stack of turning points that are not
//! yet counted (the residue), never the signal: for a stationary random load the stack holds a
//! few dozen points after hours of data.
//!
//! # Turning points (peak–valley extraction)
//! The first sample is a turning point. A sample equal to the current candidate extreme is
//! skipped (plateaus collapse to one point); a sample continuing the current direction moves
//! the candidate; a sample reversing the direction makes the candidate a turning point. At
//! [`RainflowCounter::finish`] the candidate (the last sample of the last monotone run) is the
//! final turning point. A constant signal therefore has one turning point and no cycles.
//!
//! # Counting (ASTM E1049-85, 5.4.4)
//! With X the most recent range and Y the range before it, after each new turning point:
//! while there are ≥ 3 points and X ≥ Y: if Y contains the starting point (the stack has
//! exactly three points), Y counts as a half cycle and its first point is discarded; otherwise
//! Y counts as one cycle and its two points are discarded. At the end every range left in the
//! stack counts as a half cycle. A cycle's range is |a − b| and its mean (a + b)/2, with a the
//! earlier of its two turning points.

use super::{check_positive, FatigueError, SnOptions};

/// One counted cycle: count 1 (full) or 0.5 (half).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    pub range: f64,
    pub mean: f64,
    pub count: f64,
}

/// The CSV header of cycle rows and of the range–mean matrix, exactly.
pub const HEADER: &str = "range,mean,count";

impl Cycle {
    /// One CSV row `range,mean,count` in Rust's shortest round-trip format (exact).
    pub fn csv_row(&self) -> String {
        format!("{},{},{}", self.range, self.mean, self.count)
    }
}

/// The rainflow counting state: the turning-point extractor and the residue stack.
#[derive(Debug, Clone, Default)]
pub struct RainflowCounter {
    samples: u64,
    turning_points: u64,
    /// The candidate extreme of the current monotone run.
    cand: f64,
    /// +1 rising, −1 falling, 0 no movement yet.
    dir: i8,
    stack: Vec<f64>,
    max_stack: usize,
}

impl RainflowCounter {
    pub fn new() -> RainflowCounter {
        RainflowCounter {
            stack: Vec::with_capacity(64),
            ..Default::default()
        }
    }

    /// Samples fed so far.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Turning points found so far.
    pub fn turning_points(&self) -> u64 {
        self.turning_points
    }

    /// The residue: turning points not yet counted, oldest first.
    pub fn residue(&self) -> &[f64] {
        &self.stack
    }

    /// The largest residue seen (the counter's memory in points).
    pub fn max_residue(&self) -> usize {
        self.max_stack
    }

    /// Feeds one sample; every cycle it closes goes to `sink`. A NaN or infinite sample is an
    /// error naming its 0-based index (see [`Self::push_slice`]).
    #[inline]
    pub fn push(&mut self, x: f64, sink: &mut impl FnMut(Cycle)) -> Result<(), FatigueError> {
        self.push_slice(std::slice::from_ref(&x), sink)
    }

    /// Feeds a chunk of samples. The hot loop scans each monotone run with one comparison per
    /// sample (a rising run continues while x ≥ the candidate, a falling one while x ≤ it);
    /// whatever ends a run is a reversal or a NaN. An infinity in the direction of its run
    /// continues the run, so the candidate is checked where a run ends; a NaN or an infinity
    /// is an error naming the index of the first such sample. After an error the counter must
    /// not be fed further (its state is that of a partly read chunk).
    pub fn push_slice(&mut self, xs: &[f64], sink: &mut impl FnMut(Cycle)) -> Result<(), FatigueError> {
        let n = xs.len();
        let mut i = 0;
        let base = self.samples;
        let bad = |i: usize, x: f64| FatigueError::BadSample {
            index: base + i as u64,
            value: x,
        };
        // The first non-finite sample up to index `end` (the slow path of an error).
        let first_bad = |end: usize| {
            let j = xs[..=end.min(n - 1)]
                .iter()
                .position(|x| !x.is_finite())
                .expect("a non-finite sample was seen");
            bad(j, xs[j])
        };
        if n == 0 {
            return Ok(());
        }
        if base == 0 {
            let x = xs[0];
            if !x.is_finite() {
                return Err(bad(0, x));
            }
            self.cand = x;
            self.turning_point(x, sink);
            i = 1;
        }
        let mut cand = self.cand;
        let mut dir = self.dir;
        let result = loop {
            if dir > 0 {
                while i < n && xs[i] >= cand {
                    cand = xs[i];
                    i += 1;
                }
            } else if dir < 0 {
                while i < n && xs[i] <= cand {
                    cand = xs[i];
                    i += 1;
                }
            } else {
                // No movement yet: skip the plateau of the first value.
                while i < n && xs[i] == cand {
                    i += 1;
                }
            }
            if !cand.is_finite() {
                break Err(first_bad(i));
            }
            if i == n {
                break Ok(());
            }
            let x = xs[i];
            if !x.is_finite() {
                break Err(first_bad(i));
            }
            // A reversal (or the first movement): the candidate is a turning point.
            if dir != 0 {
                self.turning_point(cand, sink);
            }
            dir = if x > cand { 1 } else { -1 };
            cand = x;
            i += 1;
        };
        self.cand = cand;
        self.dir = dir;
        self.samples = base + i as u64;
        result
    }

    #[inline]
    fn turning_point(&mut self, x: f64, sink: &mut impl FnMut(Cycle)) {
        self.turning_points += 1;
        self.stack.push(x);
        loop {
            let n = self.stack.len();
            if n < 3 {
                break;
            }
            let (a, b, c) = (self.stack[n - 3], self.stack[n - 2], self.stack[n - 1]);
            let x_range = (c - b).abs();
            let y_range = (b - a).abs();
            if x_range < y_range {
                break;
            }
            if n == 3 {
                sink(cycle(a, b, 0.5));
                self.stack.remove(0);
            } else {
                sink(cycle(a, b, 1.0));
                self.stack.truncate(n - 3);
                self.stack.push(c);
            }
        }
        self.max_stack = self.max_stack.max(self.stack.len());
    }

    /// Ends the signal: the last candidate becomes a turning point, and every range of the
    /// residue counts as a half cycle. The counts stay readable; feed no further samples.
    pub fn finish(&mut self, sink: &mut impl FnMut(Cycle)) {
        if self.dir != 0 {
            self.turning_point(self.cand, sink);
            self.dir = 0;
        }
        for w in self.stack.windows(2) {
            sink(cycle(w[0], w[1], 0.5));
        }
        self.stack.clear();
    }
}

#[inline]
fn cycle(a: f64, b: f64, count: f64) -> Cycle {
    Cycle {
        range: (a - b).abs(),
        mean: 0.5 * (a + b),
        count,
    }
}

/// Options of a rainflow count.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RainflowOptions {
    pub sn: SnOptions,
    /// B of a B×B range–mean matrix; None: one row per counted cycle.
    pub bins: Option<usize>,
}

impl RainflowOptions {
    pub fn validate(&self) -> Result<(), FatigueError> {
        self.sn.validate()?;
        if let Some(b) = self.bins {
            if b == 0 {
                return Err(FatigueError::NotPositive {
                    name: "bins",
                    value: 0.0,
                });
            }
        }
        Ok(())
    }
}

/// Neumaier-compensated sum (Σ n·ΔF^k to ~1 ulp whatever the number of cycles).
#[derive(Debug, Clone, Copy, Default)]
struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    #[inline]
    fn add(&mut self, x: f64) {
        let t = self.s + x;
        if self.s.abs() >= x.abs() {
            self.c += (self.s - t) + x;
        } else {
            self.c += (x - t) + self.s;
        }
        self.s = t;
    }
    fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// The totals of a count: cycles, Σ n·ΔF^k, the largest range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RainflowSummary {
    pub sn: SnOptions,
    pub samples: u64,
    pub turning_points: u64,
    pub full_cycles: u64,
    pub half_cycles: u64,
    /// Σ n·ΔF^k over every counted cycle (half cycles with n = 0.5).
    pub sum_n_sk: f64,
    /// The largest counted range (0 without cycles).
    pub max_range: f64,
    /// The largest residue the counter held (its memory in turning points).
    pub max_residue: usize,
}

impl RainflowSummary {
    /// Full cycles + half cycles / 2.
    pub fn cycles(&self) -> f64 {
        self.full_cycles as f64 + 0.5 * self.half_cycles as f64
    }

    /// DEL = (Σ n·ΔF^k / N_ref)^(1/k); 0 when nothing was counted (see [`Self::note`]).
    pub fn del(&self) -> f64 {
        self.sn.del(self.sum_n_sk)
    }

    /// Miner damage for the S-N line N·ΔF^k = C.
    pub fn damage(&self, c: f64) -> Result<f64, FatigueError> {
        super::damage(self.sum_n_sk, c)
    }

    /// Why the DEL is 0, when it is.
    pub fn note(&self) -> Option<String> {
        (self.full_cycles + self.half_cycles == 0).then(|| {
            format!(
                "no cycles counted: the {} samples have no two distinct turning points (a constant signal, or none); DEL = 0",
                self.samples
            )
        })
    }
}

impl std::fmt::Display for RainflowSummary {
    /// The stderr summary: cycles, DEL at k and N_ref, the largest range.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "rainflow (ASTM E1049-85, residue as half cycles): {} samples, {} turning points, {} cycles ({} full, {} half); DEL = {:.6} (k = {}, N_ref = {}); largest range = {:.6}",
            self.samples,
            self.turning_points,
            self.cycles(),
            self.full_cycles,
            self.half_cycles,
            self.del(),
            self.sn.k,
            self.sn.n_ref,
            self.max_range
        )?;
        if let Some(n) = self.note() {
            write!(f, "\n{n}")?;
        }
        Ok(())
    }
}

/// A counter with the accumulators: Σ n·ΔF^k, cycle counts, the largest range, and an
/// optional range–mean matrix.
#[derive(Debug, Clone)]
pub struct Rainflow {
    counter: RainflowCounter,
    acc: Accumulator,
}

#[derive(Debug, Clone)]
struct Accumulator {
    sn: SnOptions,
    sum: Sum,
    full: u64,
    half: u64,
    max_range: f64,
    matrix: Option<RangeMeanMatrix>,
}

impl Accumulator {
    #[inline]
    fn add(&mut self, c: &Cycle) {
        self.sum.add(c.count * self.sn.pow(c.range));
        if c.count == 1.0 {
            self.full += 1;
        } else {
            self.half += 1;
        }
        if c.range > self.max_range {
            self.max_range = c.range;
        }
        if let Some(m) = &mut self.matrix {
            m.add(c);
        }
    }
}

impl Rainflow {
    /// `matrix`: bin every cycle into it as well (see [`RangeMeanMatrix::new`]).
    pub fn new(sn: SnOptions, matrix: Option<RangeMeanMatrix>) -> Result<Rainflow, FatigueError> {
        sn.validate()?;
        Ok(Rainflow {
            counter: RainflowCounter::new(),
            acc: Accumulator {
                sn,
                sum: Sum::default(),
                full: 0,
                half: 0,
                max_range: 0.0,
                matrix,
            },
        })
    }

    /// Feeds one sample; `each` sees every cycle it closes (after it was accumulated).
    #[inline]
    pub fn push(&mut self, x: f64, each: &mut impl FnMut(&Cycle)) -> Result<(), FatigueError> {
        self.push_slice(std::slice::from_ref(&x), each)
    }

    /// Feeds a chunk of samples.
    pub fn push_slice(&mut self, xs: &[f64], each: &mut impl FnMut(&Cycle)) -> Result<(), FatigueError> {
        let acc = &mut self.acc;
        self.counter.push_slice(xs, &mut |c| {
            acc.add(&c);
            each(&c);
        })
    }

    /// Ends the signal (the residue as half cycles): the totals and the matrix, if any.
    pub fn finish(mut self, each: &mut impl FnMut(&Cycle)) -> (RainflowSummary, Option<RangeMeanMatrix>) {
        let acc = &mut self.acc;
        self.counter.finish(&mut |c| {
            acc.add(&c);
            each(&c);
        });
        let acc = self.acc;
        let summary = RainflowSummary {
            sn: acc.sn,
            samples: self.counter.samples(),
            turning_points: self.counter.turning_points(),
            full_cycles: acc.full,
            half_cycles: acc.half,
            sum_n_sk: acc.sum.value(),
            max_range: acc.max_range,
            max_residue: self.counter.max_residue(),
        };
        (summary, acc.matrix)
    }
}

/// Counts an in-memory series: every cycle in counting order, and the totals.
pub fn count(xs: &[f64], sn: SnOptions) -> Result<(Vec<Cycle>, RainflowSummary), FatigueError> {
    let mut rf = Rainflow::new(sn, None)?;
    let mut cycles = Vec::new();
    rf.push_slice(xs, &mut |c| cycles.push(*c))?;
    let (s, _) = rf.finish(&mut |c| cycles.push(*c));
    Ok((cycles, s))
}

/// A B×B range–mean matrix: ranges binned over [0, range_max], means over
/// [mean_min, mean_max] (for a signal within [lo, hi]: range_max = hi − lo, means in [lo, hi]).
/// Values on the upper edge go to the last bin. Rows give each bin's centres and its total
/// count (full cycles 1, half cycles 0.5).
#[derive(Debug, Clone, PartialEq)]
pub struct RangeMeanMatrix {
    bins: usize,
    range_max: f64,
    mean_min: f64,
    mean_max: f64,
    counts: Vec<f64>,
}

impl RangeMeanMatrix {
    /// The matrix for a signal whose samples lie in [lo, hi].
    pub fn for_signal(bins: usize, lo: f64, hi: f64) -> Result<RangeMeanMatrix, FatigueError> {
        check_positive("bins", bins as f64)?;
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return Err(FatigueError::Invalid {
                name: "signal limits",
                message: format!("signal limits [{lo}, {hi}] are not a finite interval"),
            });
        }
        Ok(RangeMeanMatrix {
            bins,
            range_max: hi - lo,
            mean_min: lo,
            mean_max: hi,
            counts: vec![0.0; bins * bins],
        })
    }

    fn index(x: f64, lo: f64, hi: f64, bins: usize) -> usize {
        if hi > lo {
            (((x - lo) / (hi - lo) * bins as f64) as usize).min(bins - 1)
        } else {
            0
        }
    }

    #[inline]
    pub fn add(&mut self, c: &Cycle) {
        let i = Self::index(c.range, 0.0, self.range_max, self.bins);
        let j = Self::index(c.mean, self.mean_min, self.mean_max, self.bins);
        self.counts[i * self.bins + j] += c.count;
    }

    fn centre(i: usize, lo: f64, hi: f64, bins: usize) -> f64 {
        lo + (i as f64 + 0.5) * (hi - lo) / bins as f64
    }

    /// B² rows (range centre, mean centre, count), ranges outer, means inner, zero bins too.
    pub fn rows(&self) -> Vec<Cycle> {
        let b = self.bins;
        (0..b * b)
            .map(|ij| Cycle {
                range: Self::centre(ij / b, 0.0, self.range_max, b),
                mean: Self::centre(ij % b, self.mean_min, self.mean_max, b),
                count: self.counts[ij],
            })
            .collect()
    }

    /// Total count in the matrix.
    pub fn total(&self) -> f64 {
        self.counts.iter().sum()
    }
}
