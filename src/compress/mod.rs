//! Damage-preserving test compression (fatigue editing): the time history is cut into windows,
//! the windows that carry the least rainflow damage are removed, and the kept windows are
//! spliced in their order with a raised-cosine crossfade, as long as a fresh rainflow count of
//! the spliced result keeps at least `keep` of the reference damage Σ n·ΔF^k for every listed
//! exponent k and every criterion channel. Values in, values out; no files.
//!
//! # Method
//! 1. **Windows.** Nominal edges every `window` samples, each moved to the nearest upward mean
//!    crossing of the first criterion channel within half a window (a splice then joins two
//!    instants of equal value and slope sign on that channel), else to its nearest turning
//!    point, else left where it is. Every channel is cut at the same instants.
//! 2. **Damage shares.** One rainflow count of each criterion channel with the core's streaming
//!    ASTM counter ([`crate::fatigue::rainflow::RainflowCounter`]); the turning points are fed
//!    in order and a mirror of its residue stack holds their sample indices, so each cycle
//!    (residue half cycles included) is assigned to the window of its peak. The order of
//!    removal ranks a window by the largest share, over channels and k, of the cycles whose
//!    peak or valley it holds (a window holding the valley of a damaging cycle is not cheap).
//! 3. **Search.** The windows are removed in that order; the number removed is the largest
//!    for which a fresh count of the spliced output (splice samples, the cycles the splices
//!    create and the residue included) keeps ≥ `keep` everywhere: first the estimate from the
//!    shares, then bisection (propose, splice, recount, back off). The count is exact and fast:
//!    a kept stretch contributes only its first sample, its turning points and its last
//!    sample (the signal is monotone between them), each splice all of its samples.
//! 4. **Splices.** Two kept stretches meeting at original instants e₁ (end of the first) and e₂
//!    (start of the second) are joined over 2h samples, y[m] = (1 − w_m)·x[e₁+m] + w_m·x[e₂+m]
//!    for m = −h..h−1, w_m = (1 − cos(π(m + h + ½)/(2h)))/2, on every channel; the length of the
//!    output is that of the kept windows. A splice is safe when no |Δy| and no |Δ²y| in and
//!    around it exceeds the largest |Δx|, |Δ²x| of that channel's input; an unsafe splice is
//!    first given 2h and 4h (as the stretches allow), and if still unsafe, the removed window
//!    after it is restored (repeated until every splice is safe).
#![allow(non_snake_case)]

use crate::fatigue::pow_k;
use crate::fatigue::rainflow::{Cycle, RainflowCounter};
use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt;

/// The options of a compression, in samples.
#[derive(Debug, Clone, PartialEq)]
pub struct CompressOptions {
    /// Nominal window length in samples (≥ 16).
    pub window: usize,
    /// Crossfade length 2h in samples (≥ 2, ≤ window / 8).
    pub crossfade: usize,
    /// The exponents k of Σ n·ΔF^k (each finite, > 0).
    pub ks: Vec<f64>,
    /// The fraction of the reference damage to keep, in (0, 1].
    pub keep: f64,
}

/// Why a compression cannot be made: names the option or the channel and sample.
#[derive(Debug, Clone, PartialEq)]
pub enum CompressError {
    /// An option out of its range (`name` is the option).
    Option { name: &'static str, message: String },
    /// A sample that is NaN or infinite (0-based channel and sample index).
    NotFinite {
        channel: usize,
        index: usize,
        value: f64,
    },
    /// Fewer samples than two windows.
    TooShort { samples: usize, needed: usize },
}

impl fmt::Display for CompressError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CompressError::Option { name, message } => write!(f, "{name}: {message}"),
            CompressError::NotFinite {
                channel,
                index,
                value,
            } => {
                write!(
                    f,
                    "channel {channel}, sample {index}: {value} is not a finite number"
                )
            }
            CompressError::TooShort { samples, needed } => write!(
                f,
                "{samples} samples are too short to compress (at least two windows, {needed} samples)"
            ),
        }
    }
}

impl std::error::Error for CompressError {}

fn option<T>(name: &'static str, message: String) -> Result<T, CompressError> {
    Err(CompressError::Option { name, message })
}

impl CompressOptions {
    pub fn validate(&self) -> Result<(), CompressError> {
        if self.window < 16 {
            return option(
                "window",
                format!("{} samples; at least 16 are needed", self.window),
            );
        }
        if self.crossfade < 2 || self.crossfade > self.window / 8 {
            return option(
                "crossfade",
                format!(
                    "{} samples must be within 2..{} (at most an eighth of the window)",
                    self.crossfade,
                    self.window / 8
                ),
            );
        }
        if self.ks.is_empty() {
            return option("k", "no exponent given".into());
        }
        for &k in &self.ks {
            if !(k.is_finite() && k > 0.0) {
                return option("k", format!("{k} must be a finite number > 0"));
            }
        }
        if !(self.keep.is_finite() && self.keep > 0.0 && self.keep <= 1.0) {
            return option("keep", format!("{} must be within (0, 1]", self.keep));
        }
        Ok(())
    }
}

/// Σ n·ΔF^k of one signal for each k, counted by the core's ASTM counter (residue as half
/// cycles), from the values in order.
#[derive(Debug, Clone)]
struct Sums {
    ks: Vec<f64>,
    sums: Vec<f64>,
}

impl Sums {
    fn new(ks: &[f64]) -> Sums {
        Sums {
            ks: ks.to_vec(),
            sums: vec![0.0; ks.len()],
        }
    }
    #[inline]
    fn add(&mut self, c: &Cycle) {
        for (s, &k) in self.sums.iter_mut().zip(&self.ks) {
            *s += c.count * pow_k(c.range, k);
        }
    }
}

/// The turning points of x as sample indices: the first sample, every reversal (the last
/// sample of a plateau) and the last sample when the signal moved since the last reversal.
/// Consecutive points alternate strictly in direction.
pub fn turning_points(x: &[f64]) -> Vec<u32> {
    let n = x.len();
    let mut tps = Vec::with_capacity(n / 8 + 2);
    if n == 0 {
        return tps;
    }
    tps.push(0u32);
    let mut cand = x[0];
    let mut ci = 0usize;
    let mut dir = 0i8;
    for (i, &v) in x.iter().enumerate().skip(1) {
        if dir > 0 {
            if v >= cand {
                cand = v;
                ci = i;
                continue;
            }
            tps.push(ci as u32);
            dir = -1;
        } else if dir < 0 {
            if v <= cand {
                cand = v;
                ci = i;
                continue;
            }
            tps.push(ci as u32);
            dir = 1;
        } else if v == cand {
            continue;
        } else {
            dir = if v > cand { 1 } else { -1 };
        }
        cand = v;
        ci = i;
    }
    if dir != 0 {
        tps.push(ci as u32);
    }
    tps
}

/// One splice of the output: original instants it joins and its half length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Splice {
    /// End (exclusive) of the stretch before, in input samples.
    pub from: usize,
    /// Start of the stretch after, in input samples.
    pub to: usize,
    /// Half length h of its crossfade in samples.
    pub half: usize,
    /// Whether its steps and second differences stay within the input's on every channel.
    pub safe: bool,
}

/// The input samples [start, end) of kept run `r` = `(a, b)` that the output copies as they
/// are: the run less the halves of the crossfades that join it to its neighbours.
fn stretch(runs: &[(usize, usize)], splices: &[Splice], r: usize, (a, b): (usize, usize)) -> (usize, usize) {
    let start = if r > 0 {
        splices[r - 1].to + splices[r - 1].half
    } else {
        a
    };
    let end = if r + 1 < runs.len() {
        splices[r].from - splices[r].half
    } else {
        b
    };
    (start, end)
}

/// What a compression gives.
#[derive(Debug, Clone)]
pub struct Compressed {
    /// Every channel of the output, in the input's order.
    pub channels: Vec<Vec<f64>>,
    /// The kept windows as input sample ranges [start, end), in order.
    pub kept: Vec<(usize, usize)>,
    /// Number of windows of the input.
    pub windows: usize,
    pub splices: Vec<Splice>,
    /// The reference Σ n·ΔF^k, [criterion][k].
    pub reference: Vec<Vec<f64>>,
    /// Σ n·ΔF^k of the output by a fresh count, [criterion][k].
    pub sums: Vec<Vec<f64>>,
    /// Per channel: the largest |Δy| within the splice regions of the output, and the largest
    /// |Δx| of the input.
    pub splice_step: Vec<f64>,
    pub input_step: Vec<f64>,
    /// Per channel: the largest |Δ²y| within the splice regions, and the largest |Δ²x| of the input.
    pub splice_step2: Vec<f64>,
    pub input_step2: Vec<f64>,
}

impl Compressed {
    /// Samples of the output.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, |c| c.len())
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The fraction of the reference damage kept, [criterion][k] (1 where the reference is 0).
    pub fn kept_fraction(&self) -> Vec<Vec<f64>> {
        fractions(&self.sums, &self.reference)
    }
}

fn fractions(sums: &[Vec<f64>], reference: &[Vec<f64>]) -> Vec<Vec<f64>> {
    sums.iter()
        .zip(reference)
        .map(|(s, r)| {
            s.iter()
                .zip(r)
                .map(|(&s, &r)| if r > 0.0 { s / r } else { 1.0 })
                .collect()
        })
        .collect()
}

/// The input analysed once: windows, turning points, damage shares and the order of removal.
/// [`Analysis::compress`] can then be called for any `keep` (the `--curve`).
pub struct Analysis<'a> {
    channels: &'a [Vec<f64>],
    criteria: Vec<usize>,
    opts: CompressOptions,
    n: usize,
    /// Window edges, [0, e_1, ..., n].
    edges: Vec<usize>,
    /// Turning points of each criterion channel.
    tps: Vec<Vec<u32>>,
    /// Their values.
    tpv: Vec<Vec<f64>>,
    /// Σ n·ΔF^k of the input, [criterion][k].
    own: Vec<Vec<f64>>,
    /// Per window: damage of the cycles whose peak it holds, [window][criterion][k].
    peak_share: Vec<Vec<Vec<f64>>>,
    /// Windows in the order of removal (least damaging first).
    order: Vec<usize>,
    max_step: Vec<f64>,
    max_step2: Vec<f64>,
    /// The splices found so far, by (end of the stretch before, start of the one after, the
    /// room either side): the search meets the same joints again and again.
    cache: RefCell<HashMap<(usize, usize, usize, usize), Splice>>,
}

impl<'a> Analysis<'a> {
    /// `channels`: every channel (equal lengths), `criteria`: the indices of the channels whose
    /// damage is kept (non-empty).
    pub fn new(
        channels: &'a [Vec<f64>],
        criteria: &[usize],
        opts: &CompressOptions,
    ) -> Result<Analysis<'a>, CompressError> {
        opts.validate()?;
        if channels.is_empty() {
            return option("channels", "no channel to compress".into());
        }
        if criteria.is_empty() {
            return option("channel", "no criterion channel".into());
        }
        let n = channels[0].len();
        for (c, x) in channels.iter().enumerate() {
            if x.len() != n {
                return option(
                    "channels",
                    format!("channel {c} has {} samples, channel 0 has {n}", x.len()),
                );
            }
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return Err(CompressError::NotFinite {
                    channel: c,
                    index: i,
                    value: x[i],
                });
            }
        }
        if n > u32::MAX as usize {
            return option("channels", format!("{n} samples are more than 2^32 - 1"));
        }
        for &c in criteria {
            if c >= channels.len() {
                return option("channel", format!("criterion {c} is not a channel"));
            }
        }
        if n < 2 * opts.window {
            return Err(CompressError::TooShort {
                samples: n,
                needed: 2 * opts.window,
            });
        }
        let tps: Vec<Vec<u32>> = criteria.iter().map(|&c| turning_points(&channels[c])).collect();
        let edges = window_edges(&channels[criteria[0]], &tps[0], opts.window);
        let nw = edges.len() - 1;
        let nk = opts.ks.len();
        let mut peak_share = vec![vec![vec![0.0; nk]; criteria.len()]; nw];
        let mut any_share = vec![vec![vec![0.0; nk]; criteria.len()]; nw];
        let mut own = vec![vec![0.0; nk]; criteria.len()];
        let window_of = |i: u32| edges.partition_point(|&e| e <= i as usize) - 1;
        for (ci, &c) in criteria.iter().enumerate() {
            let x = &channels[c];
            count_indexed(x, &tps[ci], &mut |cy, a, b| {
                let (pk, vl) = if x[a as usize] >= x[b as usize] {
                    (a, b)
                } else {
                    (b, a)
                };
                let (wp, wv) = (window_of(pk), window_of(vl));
                for (j, &k) in opts.ks.iter().enumerate() {
                    let d = cy.count * pow_k(cy.range, k);
                    own[ci][j] += d;
                    peak_share[wp][ci][j] += d;
                    any_share[wp][ci][j] += d;
                    if wv != wp {
                        any_share[wv][ci][j] += d;
                    }
                }
            });
        }
        let score: Vec<f64> = (0..nw)
            .map(|w| {
                let mut s: f64 = 0.0;
                for (ci, row) in any_share[w].iter().enumerate() {
                    for (j, &d) in row.iter().enumerate() {
                        if own[ci][j] > 0.0 {
                            s = s.max(d / own[ci][j]);
                        }
                    }
                }
                s
            })
            .collect();
        let mut order: Vec<usize> = (0..nw).collect();
        order.sort_by(|&a, &b| score[a].total_cmp(&score[b]).then(a.cmp(&b)));
        let (max_step, max_step2) = channels.iter().map(|x| steps(x)).unzip();
        Ok(Analysis {
            channels,
            criteria: criteria.to_vec(),
            opts: opts.clone(),
            n,
            edges,
            tpv: criteria
                .iter()
                .zip(&tps)
                .map(|(&c, t)| t.iter().map(|&i| channels[c][i as usize]).collect())
                .collect(),
            tps,
            own,
            peak_share,
            order,
            max_step,
            max_step2,
            cache: RefCell::new(HashMap::new()),
        })
    }

    /// Number of windows.
    pub fn windows(&self) -> usize {
        self.edges.len() - 1
    }

    /// The window edges in samples, [0, e_1, ..., n].
    pub fn edges(&self) -> &[usize] {
        &self.edges
    }

    /// Σ n·ΔF^k of the input, [criterion][k].
    pub fn own_sums(&self) -> &[Vec<f64>] {
        &self.own
    }

    /// Damage of the cycles whose peak each window holds, [window][criterion][k] (sums over
    /// windows to [`Self::own_sums`]).
    pub fn peak_shares(&self) -> &[Vec<Vec<f64>>] {
        &self.peak_share
    }

    /// Compresses to keep ≥ `keep` of `reference` ([criterion][k]; None: the input's own
    /// Σ n·ΔF^k). A reference that the input already misses removes nothing.
    pub fn compress(&self, keep: f64, reference: Option<&[Vec<f64>]>) -> Result<Compressed, CompressError> {
        if !(keep.is_finite() && keep > 0.0 && keep <= 1.0) {
            return option("keep", format!("{keep} must be within (0, 1]"));
        }
        let reference: Vec<Vec<f64>> = match reference {
            Some(r) => {
                if r.len() != self.criteria.len() || r.iter().any(|row| row.len() != self.opts.ks.len()) {
                    return option(
                        "reference",
                        "one value per criterion channel and k is needed".into(),
                    );
                }
                r.to_vec()
            }
            None => self.own.clone(),
        };
        let nw = self.windows();
        let passes = |sums: &[Vec<f64>]| {
            fractions(sums, &reference)
                .iter()
                .all(|row| row.iter().all(|&f| f >= keep))
        };
        let removed_first = |m: usize| {
            let mut kept = vec![true; nw];
            for &w in &self.order[..m] {
                kept[w] = false;
            }
            kept
        };
        let trial = |m: usize| -> bool {
            let kept = removed_first(m);
            let (sums, _) = self.evaluate(&kept);
            passes(&sums)
        };
        // The estimate from the shares: the most windows whose removal leaves ≥ keep.
        let mut est = 0usize;
        {
            let mut left = self.own.clone();
            for (m, &w) in self.order.iter().enumerate().take(nw - 1) {
                for (ci, row) in self.peak_share[w].iter().enumerate() {
                    for (j, &d) in row.iter().enumerate() {
                        left[ci][j] -= d;
                    }
                }
                if passes(&left) {
                    est = m + 1;
                } else {
                    break;
                }
            }
        }
        // A bracket around the estimate: it passes (then up to all windows), or steps back
        // from it in doubling steps until a number passes (0 always does: nothing removed).
        let (mut lo, mut hi) = if est == 0 {
            (0, 1)
        } else if trial(est) {
            (est, nw)
        } else {
            let mut step = (est / 32).max(1);
            let mut hi = est;
            loop {
                let m = est.saturating_sub(step);
                if m == 0 || trial(m) {
                    break (m, hi);
                }
                hi = m;
                step *= 2;
            }
        };
        // Bisection: `lo` passes (0 does: nothing removed), `hi` fails or removes everything.
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if trial(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let mut kept = removed_first(lo);
        // Unsafe splices: restore the removed window after the stretch before each of them,
        // all at once, until every splice is safe.
        let sums = loop {
            let (sums, splices) = self.evaluate(&kept);
            let mut restored = false;
            for s in splices.iter().filter(|s| !s.safe) {
                let w0 = self.edges.partition_point(|&e| e <= s.from).saturating_sub(1);
                if let Some(w) = (w0.saturating_sub(1)..nw).find(|&w| !kept[w]) {
                    kept[w] = true;
                    restored = true;
                }
            }
            if !restored {
                break sums;
            }
        };
        Ok(self.build(&kept, reference, sums))
    }

    /// The stretches of consecutive kept windows, as input sample ranges.
    fn runs(&self, kept: &[bool]) -> Vec<(usize, usize)> {
        let mut runs: Vec<(usize, usize)> = Vec::new();
        for (w, &k) in kept.iter().enumerate() {
            if !k {
                continue;
            }
            let (a, b) = (self.edges[w], self.edges[w + 1]);
            match runs.last_mut() {
                Some(r) if r.1 == a => r.1 = b,
                _ => runs.push((a, b)),
            }
        }
        runs
    }

    /// The splices between the runs: each with the first (half length h, shift δ) that makes
    /// it safe, h = crossfade/2, then 2h, 4h, and δ = 0, ±1, ±2, ±4, ... ±h for each (both cut
    /// instants move by δ, so the length stays), as the stretches allow; unsafe if none does.
    fn splices(&self, runs: &[(usize, usize)]) -> Vec<Splice> {
        let h0 = self.opts.crossfade / 2;
        let mut out: Vec<Splice> = Vec::with_capacity(runs.len().saturating_sub(1));
        for r in 0..runs.len().saturating_sub(1) {
            let (from, to) = (runs[r].1, runs[r + 1].0);
            // The run before starts where the splice before it ends; the splice leaves the
            // run after at least half of it for the next one.
            let core_start = out.last().map_or(runs[r].0, |s: &Splice| s.to + s.half);
            let after_end = runs[r + 1].1 - (runs[r + 1].1 - runs[r + 1].0) / 2;
            let fits = |d: isize, h: usize| {
                let f = from as isize + d;
                let t = to as isize + d;
                f - h as isize >= core_start as isize + 2
                    && t + h as isize <= after_end as isize
                    && h <= to - from
            };
            let key = (from, to, core_start, after_end);
            if let Some(s) = self.cache.borrow().get(&key) {
                out.push(*s);
                continue;
            }
            let mut chosen: Option<Splice> = None;
            'search: for mult in [1usize, 2, 4] {
                let h = h0 * mult;
                for d in shifts(h0) {
                    if !fits(d, h) {
                        continue;
                    }
                    let (f, t) = ((from as isize + d) as usize, (to as isize + d) as usize);
                    let s = Splice {
                        from: f,
                        to: t,
                        half: h,
                        safe: self.splice_safe(f, t, h),
                    };
                    if s.safe {
                        chosen = Some(s);
                        break 'search;
                    }
                    chosen.get_or_insert(s);
                }
            }
            let s = chosen.unwrap_or(Splice {
                from,
                to,
                half: 1,
                safe: false,
            });
            self.cache.borrow_mut().insert(key, s);
            out.push(s);
        }
        out
    }

    /// The splice's samples on channel `x`, with two input samples of context either side.
    fn splice_samples(x: &[f64], from: usize, to: usize, h: usize, buf: &mut Vec<f64>) {
        buf.clear();
        let n = x.len();
        for m in [2usize, 1] {
            if from >= h + m {
                buf.push(x[from - h - m]);
            }
        }
        for i in 0..2 * h {
            buf.push(blend(x, from, to, h, i));
        }
        for m in 0..2 {
            if to + h + m < n {
                buf.push(x[to + h + m]);
            }
        }
    }

    /// Whether the splice keeps |Δy| and |Δ²y| (two input samples of context either side)
    /// within the input's on every channel; stops at the first violation.
    fn splice_safe(&self, from: usize, to: usize, h: usize) -> bool {
        let w: Vec<f64> = (0..2 * h).map(|i| weight(h, i)).collect();
        let n = self.n;
        if from < h + 2 || to + h + 2 > n {
            return false;
        }
        self.channels.iter().enumerate().all(|(c, x)| {
            let (m1, m2) = (self.max_step[c], self.max_step2[c]);
            let at = |j: usize| -> f64 {
                // j = 0, 1: context before; 2..2h+2: the crossfade; then context after.
                if j < 2 {
                    x[from - h - 2 + j]
                } else if j < 2 * h + 2 {
                    let i = j - 2;
                    let (a, b) = (x[from - h + i], x[to - h + i]);
                    a + w[i] * (b - a)
                } else {
                    x[to + h + (j - 2 * h - 2)]
                }
            };
            let (mut p2, mut p1) = (at(0), at(1));
            if (p1 - p2).abs() > m1 {
                return false;
            }
            for j in 2..2 * h + 4 {
                let v = at(j);
                if (v - p1).abs() > m1 || ((v - p1) - (p1 - p2)).abs() > m2 {
                    return false;
                }
                p2 = p1;
                p1 = v;
            }
            true
        })
    }

    /// A fresh count of the spliced output of `kept`: Σ n·ΔF^k [criterion][k], and the splices.
    fn evaluate(&self, kept: &[bool]) -> (Vec<Vec<f64>>, Vec<Splice>) {
        let runs = self.runs(kept);
        let splices = self.splices(&runs);
        let mut buf = Vec::new();
        let sums = self
            .criteria
            .iter()
            .enumerate()
            .map(|(ci, &c)| {
                let x = &self.channels[c];
                let tps = &self.tps[ci];
                let tpv = &self.tpv[ci];
                let mut counter = RainflowCounter::new();
                let mut sums = Sums::new(&self.opts.ks);
                let mut sink = |cy: Cycle| sums.add(&cy);
                for (r, &(a, b)) in runs.iter().enumerate() {
                    let (start, end) = stretch(&runs, &splices, r, (a, b));
                    if end > start {
                        push_range(&mut counter, x, tps, tpv, start, end, &mut sink);
                    }
                    if r + 1 < runs.len() {
                        let s = splices[r];
                        buf.clear();
                        buf.extend((0..2 * s.half).map(|i| blend(x, s.from, s.to, s.half, i)));
                        counter
                            .push_slice(&buf, &mut sink)
                            .expect("finite samples stay finite");
                    }
                }
                counter.finish(&mut sink);
                sums.sums
            })
            .collect();
        (sums, splices)
    }

    fn build(&self, kept: &[bool], reference: Vec<Vec<f64>>, sums: Vec<Vec<f64>>) -> Compressed {
        let runs = self.runs(kept);
        let splices = self.splices(&runs);
        let total: usize = runs.iter().map(|r| r.1 - r.0).sum();
        let nc = self.channels.len();
        let mut channels = Vec::with_capacity(nc);
        let mut splice_step = vec![0.0f64; nc];
        let mut splice_step2 = vec![0.0f64; nc];
        let mut buf = Vec::new();
        for (c, x) in self.channels.iter().enumerate() {
            let mut y = Vec::with_capacity(total);
            for (r, &(a, b)) in runs.iter().enumerate() {
                let (start, end) = stretch(&runs, &splices, r, (a, b));
                if end > start {
                    y.extend_from_slice(&x[start..end]);
                }
                if r + 1 < runs.len() {
                    let s = splices[r];
                    y.extend((0..2 * s.half).map(|i| blend(x, s.from, s.to, s.half, i)));
                    Self::splice_samples(x, s.from, s.to, s.half, &mut buf);
                    let (s1, s2) = steps(&buf);
                    splice_step[c] = splice_step[c].max(s1);
                    splice_step2[c] = splice_step2[c].max(s2);
                }
            }
            debug_assert_eq!(y.len(), total);
            channels.push(y);
        }
        let kept_ranges = kept
            .iter()
            .enumerate()
            .filter(|(_, &k)| k)
            .map(|(w, _)| (self.edges[w], self.edges[w + 1]))
            .collect();
        Compressed {
            channels,
            kept: kept_ranges,
            windows: self.windows(),
            splices,
            reference,
            sums,
            splice_step,
            input_step: self.max_step.clone(),
            splice_step2,
            input_step2: self.max_step2.clone(),
        }
    }

    /// Samples of the input.
    pub fn len(&self) -> usize {
        self.n
    }
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

/// Sample i (0..2h) of the crossfade joining x up to `from` with x from `to`.
#[inline]
fn blend(x: &[f64], from: usize, to: usize, h: usize, i: usize) -> f64 {
    let w = weight(h, i);
    let a = x[from - h + i];
    let b = x[to - h + i];
    a + w * (b - a)
}

/// The shifts δ a splice tries, nearest first: 0, ±1, ±2, ±4, ... up to ±h.
fn shifts(h: usize) -> Vec<isize> {
    let mut v = vec![0isize];
    let mut d = 1usize;
    while d <= h.max(1) {
        v.push(d as isize);
        v.push(-(d as isize));
        d *= 2;
    }
    v
}

/// The raised-cosine weight of sample i (0..2h) of a crossfade of 2h samples.
#[inline]
fn weight(h: usize, i: usize) -> f64 {
    0.5 - 0.5 * (std::f64::consts::PI * (i as f64 + 0.5) / (2 * h) as f64).cos()
}

/// The largest |Δx| and |Δ²x| of a series.
pub fn steps(x: &[f64]) -> (f64, f64) {
    let mut s1: f64 = 0.0;
    let mut s2: f64 = 0.0;
    if let [a, b, ..] = x {
        s1 = (b - a).abs();
    }
    for w in x.windows(3) {
        let d = w[2] - w[1];
        s1 = s1.max(d.abs());
        s2 = s2.max((d - (w[1] - w[0])).abs());
    }
    (s1, s2)
}

/// Feeds x[start..end) to the counter as its first sample, its turning points and its last
/// sample (the same count as every sample: x is monotone between them).
fn push_range(
    counter: &mut RainflowCounter,
    x: &[f64],
    tps: &[u32],
    tpv: &[f64],
    start: usize,
    end: usize,
    sink: &mut impl FnMut(Cycle),
) {
    let ok = "finite samples stay finite";
    counter.push(x[start], sink).expect(ok);
    let i0 = tps.partition_point(|&t| (t as usize) <= start);
    let i1 = tps.partition_point(|&t| (t as usize) < end - 1).max(i0);
    counter.push_slice(&tpv[i0..i1], sink).expect(ok);
    if end - 1 > start {
        counter.push(x[end - 1], sink).expect(ok);
    }
}

/// Rainflow of x with the core's counter, fed its turning points `tps` (from
/// [`turning_points`]); `each(cycle, i, j)` gets every cycle with the sample indices of its
/// two turning points. A mirror of the counter's residue stack holds the indices: the
/// counter's rule (ASTM E1049-85 5.4.4, src/fatigue/rainflow.rs) is that a half cycle
/// discards the oldest point and a full cycle the two points before the newest; the residue's
/// half cycles at the end come oldest first.
pub fn count_indexed(x: &[f64], tps: &[u32], each: &mut impl FnMut(&Cycle, u32, u32)) {
    let mut counter = RainflowCounter::new();
    let mut mirror: Vec<u32> = Vec::with_capacity(64);
    let mut sink = |mirror: &mut Vec<u32>, c: Cycle| {
        if c.count == 1.0 {
            let n = mirror.len();
            let (a, b) = (mirror[n - 3], mirror[n - 2]);
            each(&c, a, b);
            mirror.drain(n - 3..n - 1);
        } else {
            let (a, b) = (mirror[0], mirror[1]);
            each(&c, a, b);
            mirror.remove(0);
        }
    };
    let ok = "finite samples stay finite";
    for (j, &t) in tps.iter().enumerate() {
        // Point j registers point j − 1 (point 0 itself; point 1 only sets the direction).
        if j == 0 {
            mirror.push(t);
        } else if j >= 2 {
            mirror.push(tps[j - 1]);
        }
        counter
            .push(x[t as usize], &mut |c| sink(&mut mirror, c))
            .expect(ok);
        debug_assert!(mirror
            .iter()
            .map(|&i| x[i as usize])
            .eq(counter.residue().iter().copied()));
    }
    if tps.len() >= 2 {
        mirror.push(tps[tps.len() - 1]);
    }
    counter.finish(&mut |c| sink(&mut mirror, c));
}

/// The window edges: nominal multiples of `window`, each moved to the nearest upward mean
/// crossing of `x` within half a window, else its nearest turning point there, else left;
/// an edge closer than half a window to the one before (or to the end) is dropped.
fn window_edges(x: &[f64], tps: &[u32], window: usize) -> Vec<usize> {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    // Upward crossings: i with x[i-1] < mean <= x[i].
    let ups: Vec<usize> = (1..n).filter(|&i| x[i - 1] < mean && x[i] >= mean).collect();
    let half = window / 2;
    let nearest = |list: &mut dyn Iterator<Item = usize>, e: usize| -> Option<usize> {
        list.filter(|&i| i.abs_diff(e) <= half)
            .min_by_key(|&i| i.abs_diff(e))
    };
    let mut edges = vec![0usize];
    let mut e = window;
    while e + half <= n {
        let lo = ups.partition_point(|&i| i + half < e);
        let hi = ups.partition_point(|&i| i <= e + half);
        let moved = nearest(&mut ups[lo..hi].iter().copied(), e).or_else(|| {
            let lo = tps.partition_point(|&i| (i as usize) + half < e);
            let hi = tps.partition_point(|&i| (i as usize) <= e + half);
            nearest(&mut tps[lo..hi].iter().map(|&i| i as usize), e)
        });
        let edge = moved.unwrap_or(e);
        let last = *edges.last().expect("edges start with 0");
        if edge >= last + half && edge + half <= n {
            edges.push(edge);
        }
        e += window;
    }
    edges.push(n);
    edges
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fatigue::rainflow::count;
    use crate::fatigue::SnOptions;

    fn noise(n: usize, seed: u64) -> Vec<f64> {
        // A smooth random signal: a sum of sines with pseudo-random phases.
        let mut s = seed;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let comps: Vec<(f64, f64, f64)> = (0..12)
            .map(|i| {
                (
                    1.0 + 4.0 * rnd(),
                    1.0 / (1.0 + 0.3 * i as f64),
                    std::f64::consts::TAU * rnd(),
                )
            })
            .collect();
        (0..n)
            .map(|j| {
                let t = j as f64 * 0.01;
                comps
                    .iter()
                    .map(|(f, a, p)| a * (std::f64::consts::TAU * f * t + p).sin())
                    .sum()
            })
            .collect()
    }

    fn sum_k(x: &[f64], k: f64) -> f64 {
        count(x, SnOptions { k, n_ref: 1.0 }).unwrap().1.sum_n_sk
    }

    #[test]
    fn indexed_count_matches_the_core_count_and_indices_hold_the_values() {
        let x = noise(20_000, 3);
        let tps = turning_points(&x);
        let mut s = 0.0;
        count_indexed(&x, &tps, &mut |c, a, b| {
            let (va, vb) = (x[a as usize], x[b as usize]);
            assert_eq!(c.range, (va - vb).abs());
            s += c.count * c.range.powi(3);
        });
        let r = sum_k(&x, 3.0);
        assert!((s / r - 1.0).abs() < 1e-12, "{s} {r}");
    }

    #[test]
    fn a_reduced_range_counts_as_every_sample() {
        let x = noise(5_000, 5);
        let tps = turning_points(&x);
        let (a, b) = (123, 4_321);
        let mut rc = RainflowCounter::new();
        let mut s = 0.0;
        let mut sink = |c: Cycle| s += c.count * c.range.powi(5);
        let tpv: Vec<f64> = tps.iter().map(|&t| x[t as usize]).collect();
        push_range(&mut rc, &x, &tps, &tpv, a, b, &mut sink);
        rc.finish(&mut sink);
        let r = sum_k(&x[a..b], 5.0);
        assert!((s / r - 1.0).abs() < 1e-12, "{s} {r}");
    }

    #[test]
    fn the_fresh_count_of_the_output_keeps_what_it_reports() {
        // A quiet half and a loud half: the quiet one goes.
        let mut x = noise(40_000, 7);
        for v in &mut x[..20_000] {
            *v *= 0.2;
        }
        let y = noise(40_000, 11);
        let chans = vec![x, y];
        let opts = CompressOptions {
            window: 100,
            crossfade: 6,
            ks: vec![3.0, 5.0],
            keep: 0.95,
        };
        let a = Analysis::new(&chans, &[0], &opts).unwrap();
        let c = a.compress(0.95, None).unwrap();
        assert!(c.len() < 30_000, "{}", c.len());
        for (j, &k) in opts.ks.iter().enumerate() {
            let d = sum_k(&c.channels[0], k) / sum_k(&chans[0], k);
            assert!(d >= 0.95 && (d - c.kept_fraction()[0][j]).abs() < 1e-9, "{d}");
        }
        for (ch, (out, inp)) in c.channels.iter().zip(&chans).enumerate() {
            let (s1, s2) = steps(out);
            let (i1, i2) = steps(inp);
            assert!(s1 <= i1 && s2 <= i2, "{ch}: {s1} {i1} {s2} {i2}");
        }
    }

    #[test]
    fn bad_options_and_samples_are_named() {
        let x = vec![vec![0.0; 100]];
        let mut o = CompressOptions {
            window: 16,
            crossfade: 2,
            ks: vec![3.0],
            keep: 1.5,
        };
        assert!(matches!(
            Analysis::new(&x, &[0], &o),
            Err(CompressError::Option { name: "keep", .. })
        ));
        o.keep = 0.9;
        let mut y = x.clone();
        y[0][7] = f64::NAN;
        assert!(matches!(
            Analysis::new(&y, &[0], &o),
            Err(CompressError::NotFinite {
                channel: 0,
                index: 7,
                ..
            })
        ));
        o.window = 60;
        o.crossfade = 4;
        assert!(matches!(
            Analysis::new(&x, &[0], &o),
            Err(CompressError::TooShort { .. })
        ));
    }
}
