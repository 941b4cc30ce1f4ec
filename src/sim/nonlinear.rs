//! The nonlinear step (docs/nonlinear.md): an exponential integrator that keeps the
//! linear part exact and treats the residual forces of the characteristics as a further input.
//!
//! With the residual forces w = (r_1..r_6, τ_1..τ_6) of [`Characteristics`] (what bump stops,
//! asymmetric dampers, friction and lift-off add to the linear suspension and tire forces),
//! eq. (37) becomes ẋ = A·x + B·ζ + B_w·w(x, ζ, ζ̇), B_w = [0; M⁻¹·F_w], with the column of r_i
//! −∇u_i and that of τ_i e_i (the generalized forces of the Lagrange form). Over a step
//! h the road keeps its first-order hold and w is taken linear between its end values (the
//! exponential trapezoid rule):
//!
//!   x_{n+1} = Φ·x_n + Γ0·ζ_n + Γ1·ζ̇_n + G0·w_n + G1·(w_{n+1} − w_n)/h,
//!
//! with [G0 | G1] the exact FOH input matrices of (A, B_w): the same exponential as the linear
//! step ([`super::discretize::step_matrix`]), applied to B_w six columns at a time. The equation
//! is implicit in w_{n+1} = w(x_{n+1}, ζ_{n+1}, ζ̇): since w depends on x only through the 24
//! monitored quantities y = (u_i, u̇_i, u_1i, u̇_1i), linear in x, the unknown is w itself,
//! y(w) = y_base + Q·(w − w_n) with Q = C_y·G1/h, solved by Newton's method on the (at most)
//! 12 used channels with backtracking (semi-smooth for the piecewise-linear characteristics;
//! quadratic for the friction tanh, whose stiffness F_fr/v_fr the implicit solve absorbs).
//!
//! A step in which a characteristic changes branch (a bump stop is hit or left, a tire lifts
//! off or lands, a damper reverses with c_reb ≠ c) has a kink or a jump of w inside it, where
//! the trapezoid is only first-order accurate: such a step is redone as [`EVENT_SUBSTEPS`]
//! equal substeps. A step whose Newton iteration does not converge is halved, down to
//! 2^-[`MAX_HALVINGS`] of the step; a non-finite state ends in an error, never in NaN.
//!
//! The work of a communication step is counted in work units ([`NlStats::work`]): one per
//! evaluation of the characteristics, one per Jacobian factorization and [`EXPONENTIAL_WORK`]
//! per step-matrix exponential of a step size already stepped with (a substep size, or h
//! again after its slot was reused). With a budget ([`NlCore::set_budget`]) a step that would
//! exceed it stops before that unit and ends in an error naming `nonlinear_step_budget`.
//!
//! All step matrices live in preallocated slots, so a step never allocates: those of the
//! step sizes a nonlinear step of a known h can use ([`step_sizes`]) pinned before the run
//! ([`NlCore::pin`]), the others in LRU slots.
#![allow(non_snake_case)]
// The kernels index several fixed-size arrays by one channel/row index: a plain range reads
// closer to the formulas than zipped iterators.
#![allow(clippy::needless_range_loop)]

use super::basis::Basis;
use super::discretize::{self, StepCache, StepMatrix, Workspace, NW};
use super::SimError;
use crate::model::nonlinear::{Characteristics, Nonlinear, Residual, CHANNELS};
use crate::model::outputs::OutputRow;
use crate::model::state_space::StateSpace;
use crate::model::{Model, NQ, NX, NZETA};
use nalgebra::SVector;

/// Monitored quantities: 2 per channel (channel j: rows 2j, 2j + 1).
pub const MONITORED: usize = 2 * CHANNELS;
/// Substeps of a step in which a characteristic switches branch.
pub const EVENT_SUBSTEPS: usize = 4;
/// A step whose Newton iteration fails is halved at most this many times.
pub const MAX_HALVINGS: u32 = 6;
/// Newton iterations of one trial step at most.
pub const MAX_NEWTON: usize = 30;
/// Work units of one step-matrix exponential (Padé-13 expm of the 18-state system with 6 or 12
/// input columns, [`discretize::step_matrix`]), so that every unit stays within the measured
/// instructions of the costliest other unit (docs/nonlinear.md, "Work budget").
pub const EXPONENTIAL_WORK: u64 = 256;
/// Trial steps of one nonlinear step at most: one try, then (a branch switch) 4 event substeps,
/// each a binary tree of halvings of depth [`MAX_HALVINGS`] (2^7 − 1 trials).
pub const MAX_TRIALS: u64 = 1 + EVENT_SUBSTEPS as u64 * ((1 << (MAX_HALVINGS + 1)) - 1);
/// Work units of one nonlinear step (one road substep) at most, without exponentials: per
/// trial one evaluation at its start and per Newton iteration one evaluation and one
/// factorization, and one evaluation of the best iterate per trial at the smallest substep.
pub const MAX_STEP_WORK: u64 =
    MAX_TRIALS * (1 + 2 * MAX_NEWTON as u64) + EVENT_SUBSTEPS as u64 * (1 << MAX_HALVINGS);
/// LRU slots of the residual input's step matrices, besides the pinned ones.
const NL_SLOTS: usize = 4;
/// Step sizes of [`step_sizes`] at most: the halvings of the step and those of its event
/// substep (the two chains overlap when [`EVENT_SUBSTEPS`] is a power of 2).
pub const STEP_SIZES_MAX: usize = 2 * (MAX_HALVINGS as usize + 1);
/// The residual of a channel not yet evaluated.
const NO_RESIDUAL: Residual = Residual {
    value: 0.0,
    d_a: 0.0,
    d_b: 0.0,
    region: 0,
};

/// The monitored rows y = c·z + d·ζ + d_v·ζ̇ in the integrator's coordinates, the static tire
/// loads and F's direct term in w. Built for every simulator (also a linear one, which uses
/// them for the tire forces it reports).
#[derive(Clone)]
pub struct Contact {
    pub ch: Characteristics,
    pub rows: [[f64; NW]; MONITORED],
    /// F = F_lin + Σ_j d_F[j]·w_j.
    pub d_F: [f64; CHANNELS],
    /// B_w in x coordinates, column j.
    pub B_w: [[f64; NX]; CHANNELS],
}

impl Contact {
    pub fn new(model: &Model, nl: &Nonlinear, basis: Option<&Basis>) -> Contact {
        let ch = Characteristics::new(&model.params, nl, model.static_tire_loads());
        let kin = &model.kin;
        let zero = OutputRow {
            c_q: SVector::zeros(),
            c_v: SVector::zeros(),
            c_a: SVector::zeros(),
            d: SVector::zeros(),
            d_v: SVector::zeros(),
        };
        let mut rows = [[0.0; NW]; MONITORED];
        let mut put = |r: usize, row: OutputRow| {
            let so = model.ss.output(&row);
            let c = match basis {
                Some(b) => (so.c.transpose() * b.T).transpose(),
                None => so.c,
            };
            rows[r][..NX].copy_from_slice(c.as_slice());
            rows[r][NX..NX + NZETA].copy_from_slice(so.d.as_slice());
            rows[r][NX + NZETA..].copy_from_slice(so.d_v.as_slice());
        };
        for i in 0..NZETA {
            let u = kin.u_susp(i);
            put(2 * i, OutputRow { c_q: u, ..zero });
            put(2 * i + 1, OutputRow { c_v: u, ..zero });
            let e = kin.z_axle[i];
            let mut u1 = OutputRow { c_q: -e, ..zero };
            u1.d[i] = 1.0;
            put(2 * (NZETA + i), u1);
            let mut u1d = OutputRow { c_v: -e, ..zero };
            u1d.d_v[i] = 1.0;
            put(2 * (NZETA + i) + 1, u1d);
        }
        let m_inv = model.ss.M_inv();
        let mut B_w = [[0.0; NX]; CHANNELS];
        let mut d_F = [0.0; CHANNELS];
        for j in 0..CHANNELS {
            let f: SVector<f64, NQ> = if j < NZETA {
                -kin.u_susp(j)
            } else {
                kin.z_axle[j - NZETA]
            };
            let acc = m_inv * f;
            B_w[j][NQ..].copy_from_slice(acc.as_slice());
            d_F[j] = model.params.m_T * kin.z_T.dot(&acc) - if (3..NZETA).contains(&j) { 1.0 } else { 0.0 };
        }
        Contact { ch, rows, d_F, B_w }
    }

    #[inline]
    pub fn row(&self, r: usize, z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA]) -> f64 {
        dot_row(&self.rows[r], z, zeta, zd)
    }

    /// Every channel's residual at the state.
    pub fn residuals(&self, z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA]) -> [Residual; CHANNELS] {
        std::array::from_fn(|j| {
            if self.ch.channel_used(j) {
                self.ch
                    .channel(j, self.row(2 * j, z, zeta, zd), self.row(2 * j + 1, z, zeta, zd))
            } else {
                Residual {
                    value: 0.0,
                    d_a: 0.0,
                    d_b: 0.0,
                    region: 0,
                }
            }
        })
    }
}

#[inline(always)]
fn dot_row(r: &[f64; NW], z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA]) -> f64 {
    let mut acc = [0.0; NZETA];
    for c in 0..NX / NZETA {
        for l in 0..NZETA {
            acc[l] += r[NZETA * c + l] * z[NZETA * c + l];
        }
    }
    for l in 0..NZETA {
        acc[l] += r[NX + l] * zeta[l] + r[NX + NZETA + l] * zd[l];
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + (acc[4] + acc[5])
}

#[derive(Clone)]
struct Slot {
    h_bits: u64,
    last_use: u64,
    /// Per used channel k: G0 column, G1/h column (integrator coordinates), Q column (y rows).
    g0: [[f64; NX]; CHANNELS],
    g1h: [[f64; NX]; CHANNELS],
    q: [[f64; MONITORED]; CHANNELS],
}

const EMPTY_SLOT: Slot = Slot {
    h_bits: 0,
    last_use: 0,
    g0: [[0.0; NX]; CHANNELS],
    g1h: [[0.0; NX]; CHANNELS],
    q: [[0.0; MONITORED]; CHANNELS],
};

/// The nonlinear part of a simulator: used channels, their step matrices per h, the Newton
/// workspace and the monitored values at the end of the last step.
pub struct NlCore {
    contact: Contact,
    /// Used channels (indices 0..12), compacted: k-th used channel is `chans[k]`.
    chans: [usize; CHANNELS],
    n: usize,
    /// State spaces with B replaced by B_w's channels 0..5 and 6..11 (compacted order).
    ss_w: [StateSpace; 2],
    ws: Workspace,
    /// The pinned sizes first (`slots[..pinned]`), then the [`NL_SLOTS`] LRU slots.
    slots: Box<[Slot]>,
    pinned: usize,
    clock: u64,
    tol: f64,
    /// Monitored values (compacted: 2k, 2k + 1) at the end of the last step, with the road
    /// value and slope they were computed with; valid until the state is set from outside.
    y_end: [f64; MONITORED],
    zeta_end: [f64; NZETA],
    s_end: [f64; NZETA],
    y_valid: bool,
    /// Compacted monitored rows that a used channel reads (a suspension with bump stops only
    /// needs u, one with friction or rebound damping only u̇); the others stay 0.
    need: [bool; MONITORED],
    /// The nonzero road coefficients of the needed rows: (row, axle, coefficient of ζ_axle),
    /// and of ζ̇_axle, for updating y when only the road changed.
    d_terms: Vec<(usize, usize, f64)>,
    dv_terms: Vec<(usize, usize, f64)>,
    pub stats: NlStats,
    /// Work units of a communication step at most (0: no budget).
    budget: u64,
    /// Work units of the current communication step so far.
    step_work: u64,
    /// Time at the start of the current communication step (for the budget's message).
    step_t: f64,
    /// The step size of the last nonlinear step (bits), and the size whose exponentials are
    /// free in the current one (a new step size: its first exponentials, as the linear step's).
    last_h: u64,
    free_h: u64,
}

/// Counters of the nonlinear step (diagnostics; not part of the FMU state).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NlStats {
    pub steps: u64,
    pub newton_iterations: u64,
    /// Steps redone as substeps because a characteristic switched branch.
    pub event_steps: u64,
    /// Step halvings after a Newton failure.
    pub halvings: u64,
    /// Steps accepted at the smallest substep without a converged Newton iteration (a jump of
    /// w, e.g. the tire damper at touchdown, may leave no exact fixed point).
    pub unconverged: u64,
    /// Trial steps (one try of a step or substep without further substeps).
    pub trials: u64,
    /// Evaluations of the characteristics (one at the start of each trial, one per Newton
    /// iteration, one for the best iterate of an unconverged trial).
    pub evaluations: u64,
    /// Jacobian factorizations (Newton steps that solved J·δ = −g).
    pub factorizations: u64,
    /// Step-matrix exponentials counted as work (not those of a new step size).
    pub exponentials: u64,
    /// Work units: evaluations + factorizations + EXPONENTIAL_WORK·exponentials.
    pub work: u64,
}

impl NlStats {
    /// The counts since `before` (an earlier reading of the same simulator).
    pub fn since(&self, before: &NlStats) -> NlStats {
        NlStats {
            steps: self.steps - before.steps,
            newton_iterations: self.newton_iterations - before.newton_iterations,
            event_steps: self.event_steps - before.event_steps,
            halvings: self.halvings - before.halvings,
            unconverged: self.unconverged - before.unconverged,
            trials: self.trials - before.trials,
            evaluations: self.evaluations - before.evaluations,
            factorizations: self.factorizations - before.factorizations,
            exponentials: self.exponentials - before.exponentials,
            work: self.work - before.work,
        }
    }
}

enum Outcome {
    Smooth,
    Switched,
    NotConverged,
}

/// The halvings so far and whether inside an event's substeps, at the top of a nonlinear step.
const TOP: (u32, bool) = (0, false);

/// How a trial step that did not end the (sub)step is redone: `parts` equal substeps of
/// [`part_length`], each with these halvings so far and event flag.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Split {
    parts: usize,
    halvings: u32,
    in_event: bool,
}

/// The rule of `step_rec`: a branch switch (not inside an event's substeps) redoes the step
/// as [`EVENT_SUBSTEPS`] substeps, a Newton failure as 2 halves; None: the step is done.
fn split(outcome: &Outcome, halvings: u32, in_event: bool) -> Option<Split> {
    match outcome {
        Outcome::Smooth => None,
        Outcome::Switched if in_event || EVENT_SUBSTEPS <= 1 => None,
        Outcome::Switched => Some(Split {
            parts: EVENT_SUBSTEPS,
            halvings,
            in_event: true,
        }),
        Outcome::NotConverged => Some(Split {
            parts: 2,
            halvings: halvings + 1,
            in_event: true,
        }),
    }
}

/// After `halvings` halvings a trial accepts its best iterate: it cannot end NotConverged.
fn accepts_unconverged(halvings: u32) -> bool {
    halvings >= MAX_HALVINGS
}

/// The length of each of `parts` substeps of h.
fn part_length(h: f64, parts: usize) -> f64 {
    h / parts as f64
}

/// Every step size a nonlinear step of `base` can use, bit for bit as `step_rec` computes
/// them: `base` and its halvings, and the event substep base/[`EVENT_SUBSTEPS`] and its
/// halvings (each down to [`MAX_HALVINGS`]); distinct, `base` first. With 4 event substeps:
/// base·2⁻ᵏ, k = 0..=8 (`the_step_sizes_are_those_of_the_recursion` derives the set from the
/// recursion's rules).
pub fn step_sizes(base: f64) -> ([f64; STEP_SIZES_MAX], usize) {
    let mut out = [0.0; STEP_SIZES_MAX];
    let mut n = 0;
    let mut chain = |first: f64| {
        let mut h = first;
        for k in 0..=MAX_HALVINGS {
            if k > 0 {
                h = part_length(h, 2);
            }
            if !out[..n].iter().any(|v: &f64| v.to_bits() == h.to_bits()) {
                out[n] = h;
                n += 1;
            }
        }
    };
    chain(base);
    if EVENT_SUBSTEPS > 1 {
        chain(part_length(base, EVENT_SUBSTEPS));
    }
    (out, n)
}

impl NlCore {
    pub fn new(model: &Model, nl: &Nonlinear, basis: Option<&Basis>) -> NlCore {
        let contact = Contact::new(model, nl, basis);
        let mut chans = [0; CHANNELS];
        let mut n = 0;
        for j in 0..CHANNELS {
            if contact.ch.channel_used(j) {
                chans[n] = j;
                n += 1;
            }
        }
        let mut ss_w = [model.ss.clone(), model.ss.clone()];
        for (half, ss) in ss_w.iter_mut().enumerate() {
            ss.B.fill(0.0);
            for c in 0..NZETA {
                let k = half * NZETA + c;
                if k < n {
                    for i in 0..NX {
                        ss.B[(i, c)] = contact.B_w[chans[k]][i];
                    }
                }
            }
        }
        let scale = contact.ch.N0.iter().cloned().fold(1.0, f64::max);
        let mut need = [false; MONITORED];
        let (mut d_terms, mut dv_terms) = (Vec::new(), Vec::new());
        for k in 0..n {
            let j = chans[k];
            let ch = &contact.ch;
            let (a, b) = if j < NZETA {
                (
                    ch.gap_c[j] != f64::INFINITY || ch.gap_r[j] != f64::INFINITY,
                    ch.dc_reb[j] != 0.0 || ch.F_fr[j] != 0.0,
                )
            } else {
                (true, true)
            };
            need[2 * k] = a;
            need[2 * k + 1] = b;
            for r in 0..2 {
                if !need[2 * k + r] {
                    continue;
                }
                let row = &contact.rows[2 * j + r];
                for l in 0..NZETA {
                    if row[NX + l] != 0.0 {
                        d_terms.push((2 * k + r, l, row[NX + l]));
                    }
                    if row[NX + NZETA + l] != 0.0 {
                        dv_terms.push((2 * k + r, l, row[NX + NZETA + l]));
                    }
                }
            }
        }
        NlCore {
            need,
            d_terms,
            dv_terms,
            contact,
            chans,
            n,
            ss_w,
            ws: Workspace::default(),
            slots: vec![EMPTY_SLOT; NL_SLOTS].into_boxed_slice(),
            pinned: 0,
            clock: 0,
            tol: 1e-10 * scale,
            y_end: [0.0; MONITORED],
            zeta_end: [0.0; NZETA],
            s_end: [0.0; NZETA],
            y_valid: false,
            stats: NlStats::default(),
            budget: 0,
            step_work: 0,
            step_t: 0.0,
            last_h: 0,
            free_h: 0,
        }
    }

    /// Work units a communication step may take at most; 0: no budget.
    pub fn set_budget(&mut self, budget: u64) {
        self.budget = budget;
    }

    pub fn budget(&self) -> u64 {
        self.budget
    }

    /// A communication step from t begins: its work is counted from 0.
    pub fn begin_step(&mut self, t: f64) {
        self.step_work = 0;
        self.step_t = t;
    }

    /// Work units of the current (or last) communication step.
    pub fn step_work(&self) -> u64 {
        self.step_work
    }

    /// Work units left in the current communication step (u64::MAX without a budget).
    fn allowance(&self) -> u64 {
        if self.budget == 0 {
            u64::MAX
        } else {
            self.budget.saturating_sub(self.step_work)
        }
    }

    /// Counts `units` of work, or the budget's error if they would exceed it (nothing counted).
    fn charge(&mut self, units: u64) -> Result<(), SimError> {
        if units > self.allowance() {
            return Err(over_budget(self.budget, self.step_t));
        }
        self.step_work += units;
        self.stats.work += units;
        Ok(())
    }

    /// Charges the exponentials that a step of h is about to compute: the linear step's on a
    /// miss of `cache`, the residual input's (one per six used channels) on a miss of the
    /// slots. Free for the step size of a new step (`free_h`).
    fn charge_exponentials(&mut self, cache: &StepCache, h: f64) -> Result<(), SimError> {
        let bits = h.to_bits();
        if bits == self.free_h {
            return Ok(());
        }
        let mut count = 0;
        if !cache.contains(h) {
            count += 1;
        }
        if !self.slots.iter().any(|s| s.h_bits == bits) {
            count += self.n.div_ceil(NZETA) as u64;
        }
        if count > 0 {
            self.charge(count * EXPONENTIAL_WORK)?;
            self.stats.exponentials += count;
        }
        Ok(())
    }

    pub fn contact(&self) -> &Contact {
        &self.contact
    }

    /// The state was set from outside (rest position, FMU-state restore).
    pub fn invalidate(&mut self) {
        self.y_valid = false;
    }

    /// The step matrices of the residual input for h, computed on a miss into the least
    /// recently used unpinned slot; None if they are not finite.
    fn slot(&mut self, h: f64, basis: Option<&Basis>) -> Option<usize> {
        self.clock += 1;
        let bits = h.to_bits();
        let idx = match self.slots.iter().position(|s| s.h_bits == bits) {
            Some(i) => i,
            None => {
                let i = (self.pinned..self.slots.len())
                    .min_by_key(|&i| self.slots[i].last_use)
                    .unwrap_or(self.pinned);
                self.fill(i, h, basis)?;
                i
            }
        };
        self.slots[idx].last_use = self.clock;
        Some(idx)
    }

    /// Slot i computed for h (empty, not a stale size, when an exponential is not finite).
    fn fill(&mut self, i: usize, h: f64, basis: Option<&Basis>) -> Option<()> {
        self.slots[i].h_bits = 0;
        for half in 0..2 {
            if half * NZETA >= self.n {
                break;
            }
            let g = discretize::step_matrix(&self.ss_w[half], basis, h, &mut self.ws)?;
            let s = &mut self.slots[i];
            for c in 0..NZETA.min(self.n - half * NZETA) {
                let k = half * NZETA + c;
                s.g0[k] = g[NX + c];
                s.g1h[k] = g[NX + NZETA + c].map(|v| v / h);
            }
        }
        let s = &mut self.slots[i];
        for k in 0..self.n {
            for m in 0..self.n {
                let j = self.chans[m];
                for r in 0..2 {
                    let row = &self.contact.rows[2 * j + r];
                    s.q[k][2 * m + r] = (0..NX).map(|l| row[l] * s.g1h[k][l]).sum();
                }
            }
        }
        s.h_bits = h.to_bits();
        Some(())
    }

    /// Computes the residual input's step matrices of `sizes` (> 0, finite, distinct) now and
    /// keeps them for good (never evicted; a step of one of them computes nothing). Replaces
    /// the sizes pinned before and empties the LRU slots. Allocates: for the preparation of a
    /// run, never in a step. None (nothing pinned) if an exponential is not finite.
    pub fn pin(&mut self, sizes: &[f64], basis: Option<&Basis>) -> Option<()> {
        let slots = vec![EMPTY_SLOT; sizes.len() + NL_SLOTS].into_boxed_slice();
        let old = std::mem::replace(&mut self.slots, slots);
        let pinned = self.pinned;
        self.pinned = 0;
        for (i, &h) in sizes.iter().enumerate() {
            if self.fill(i, h, basis).is_none() {
                (self.slots, self.pinned) = (old, pinned);
                return None;
            }
        }
        self.pinned = sizes.len();
        Some(())
    }

    /// Monitored values of the used channels (compacted).
    fn monitor(&self, z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA], y: &mut [f64; MONITORED]) {
        for k in 0..self.n {
            let j = self.chans[k];
            for r in 0..2 {
                y[2 * k + r] = if self.need[2 * k + r] {
                    dot_row(&self.contact.rows[2 * j + r], z, zeta, zd)
                } else {
                    0.0
                };
            }
        }
    }

    /// The residual forces w (compacted) at the simulator's current state (z, ζ, ζ̇), from the
    /// end of the last step when it is valid (only the road terms are updated), else afresh.
    pub fn residuals_now(&self, z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA]) -> [f64; CHANNELS] {
        let mut y = [0.0; MONITORED];
        self.start_monitor(z, zeta, zd, &mut y);
        let mut w = [0.0; CHANNELS];
        for k in 0..self.n {
            w[k] = self
                .contact
                .ch
                .channel(self.chans[k], y[2 * k], y[2 * k + 1])
                .value;
        }
        w
    }

    /// F's direct term in w: Σ_k d_F[chans[k]]·w_k at the current state.
    pub fn f_term(&self, z: &[f64; NX], zeta: &[f64; NZETA], zd: &[f64; NZETA]) -> f64 {
        let w = self.residuals_now(z, zeta, zd);
        (0..self.n).map(|k| self.contact.d_F[self.chans[k]] * w[k]).sum()
    }

    /// The monitored values at the start of a step: the end values of the last step updated
    /// for a new road value/slope (linear in them), or computed afresh.
    fn start_monitor(&self, z: &[f64; NX], zeta: &[f64; NZETA], s: &[f64; NZETA], y: &mut [f64; MONITORED]) {
        if !self.y_valid {
            return self.monitor(z, zeta, s, y);
        }
        *y = self.y_end;
        if *zeta != self.zeta_end {
            for &(r, l, c) in &self.d_terms {
                y[r] += c * (zeta[l] - self.zeta_end[l]);
            }
        }
        if *s != self.s_end {
            for &(r, l, c) in &self.dv_terms {
                y[r] += c * (s[l] - self.s_end[l]);
            }
        }
    }

    /// One step of length h from z (the road held as ζ0 + s·τ), with event substeps and
    /// halvings. `cache` gives the linear step matrices. On error z may be partly advanced:
    /// the caller works on a copy.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        cache: &mut StepCache,
        ss: &StateSpace,
        basis: Option<&Basis>,
        h: f64,
        z: &mut [f64; NX],
        zeta0: &[f64; NZETA],
        s: &[f64; NZETA],
        t: f64,
    ) -> Result<(), SimError> {
        self.stats.steps += 1;
        let bits = h.to_bits();
        self.free_h = if bits != self.last_h { bits } else { 0 };
        self.last_h = bits;
        let span = Span {
            ss,
            basis,
            h,
            zeta0: *zeta0,
            s,
            t,
        };
        self.step_rec(cache, z, &span, TOP.0, TOP.1)
    }

    /// The step of `span`, redone as substeps (each again through here) when a characteristic
    /// switched branch (not inside an event's substeps) or Newton did not converge.
    fn step_rec(
        &mut self,
        cache: &mut StepCache,
        z: &mut [f64; NX],
        span: &Span,
        halvings: u32,
        in_event: bool,
    ) -> Result<(), SimError> {
        let saved = (*z, self.y_end, self.zeta_end, self.s_end, self.y_valid);
        let outcome = self.try_step(cache, z, span, accepts_unconverged(halvings))?;
        let Some(split) = split(&outcome, halvings, in_event) else {
            return Ok(());
        };
        match outcome {
            Outcome::Switched => self.stats.event_steps += 1,
            _ => self.stats.halvings += 1,
        }
        (*z, self.y_end, self.zeta_end, self.s_end, self.y_valid) = saved;
        let dt = part_length(span.h, split.parts);
        for p in 0..split.parts {
            let part = Span {
                h: dt,
                zeta0: std::array::from_fn(|l| span.zeta0[l] + span.s[l] * (p as f64 * dt)),
                t: span.t + p as f64 * dt,
                ..*span
            };
            self.step_rec(cache, z, &part, split.halvings, split.in_event)?;
        }
        Ok(())
    }

    /// One exponential-trapezoid step without substeps: w_n at the start, the predictor (the
    /// linear step with w held at w_n), Newton on w_{n+1}, the corrector G1·(w_{n+1} − w_n)/h.
    fn try_step(
        &mut self,
        cache: &mut StepCache,
        z: &mut [f64; NX],
        span: &Span,
        accept_unconverged: bool,
    ) -> Result<Outcome, SimError> {
        self.stats.trials += 1;
        self.charge(1)?;
        self.stats.evaluations += 1;
        let (w0, region0) = self.start_residuals(z, span);
        self.charge_exponentials(cache, span.h)?;
        let (si, zeta1, yb) = self.predict(cache, z, span, &w0)?;
        let newton = self.newton(&self.slots[si], &yb, &w0, self.allowance());
        self.stats.newton_iterations += newton.iterations;
        self.stats.evaluations += newton.iterations;
        self.stats.factorizations += newton.factorizations;
        let used = newton.iterations + newton.factorizations;
        self.step_work += used;
        self.stats.work += used;
        if newton.exhausted {
            return Err(over_budget(self.budget, self.step_t));
        }
        let (w, y, res) = if newton.converged {
            (newton.w, newton.y, newton.res)
        } else if !accept_unconverged || !newton.best_norm.is_finite() {
            if accept_unconverged {
                return Err(diverged(span.t));
            }
            return Ok(Outcome::NotConverged);
        } else {
            self.charge(1)?;
            self.stats.evaluations += 1;
            self.stats.unconverged += 1;
            self.at_best(&self.slots[si], &yb, &w0, &newton.best_w)
        };
        self.correct(si, z, &w, &w0, span.t)?;
        self.y_end = y;
        self.zeta_end = zeta1;
        self.s_end = *span.s;
        self.y_valid = true;
        let switched = (0..self.n).any(|k| res[k].region != region0[k]);
        Ok(if switched {
            Outcome::Switched
        } else {
            Outcome::Smooth
        })
    }

    /// w_n at the start of the step, with the new hold slope, and the branch of each channel.
    fn start_residuals(&self, z: &[f64; NX], span: &Span) -> ([f64; CHANNELS], [u8; CHANNELS]) {
        let ch = &self.contact.ch;
        let mut y0 = [0.0; MONITORED];
        self.start_monitor(z, &span.zeta0, span.s, &mut y0);
        let mut w0 = [0.0; CHANNELS];
        let mut region0 = [0u8; CHANNELS];
        for k in 0..self.n {
            let r = ch.channel(self.chans[k], y0[2 * k], y0[2 * k + 1]);
            w0[k] = r.value;
            region0[k] = r.region;
        }
        (w0, region0)
    }

    /// The predictor: z advanced by the linear step, then by G0·w_n (w held at w_n): z_base.
    /// Gives the slot of the step matrices of h, ζ_{n+1} and the monitored values y_base.
    fn predict(
        &mut self,
        cache: &mut StepCache,
        z: &mut [f64; NX],
        span: &Span,
        w0: &[f64; CHANNELS],
    ) -> Result<(usize, [f64; NZETA], [f64; MONITORED]), SimError> {
        let (h, s) = (span.h, span.s);
        let modal = span.basis.is_some();
        let Some(g) = cache.get(span.ss, span.basis, h) else {
            return Err(super::overflow(h));
        };
        let g: &StepMatrix = g;
        let foh = s.iter().any(|&v| v != 0.0);
        discretize::advance(g, z, &span.zeta0, s, foh, modal);
        let Some(si) = self.slot(h, span.basis) else {
            return Err(super::overflow(h));
        };
        let slot = &self.slots[si];
        if w0.iter().any(|&v| v != 0.0) {
            for k in 0..self.n {
                if w0[k] != 0.0 {
                    for i in 0..NX {
                        z[i] += slot.g0[k][i] * w0[k];
                    }
                }
            }
        }
        let zeta1: [f64; NZETA] = std::array::from_fn(|l| span.zeta0[l] + s[l] * h);
        let mut yb = [0.0; MONITORED];
        self.monitor(z, &zeta1, s, &mut yb);
        Ok((si, zeta1, yb))
    }

    /// Newton on g(w) = w − φ(y_base + Q·(w − w_n)), with backtracking along the last
    /// direction when the residual grows. Stops (`exhausted`) before an evaluation or a
    /// factorization beyond `allowance` work units.
    fn newton(&self, slot: &Slot, yb: &[f64; MONITORED], w0: &[f64; CHANNELS], allowance: u64) -> Newton {
        let (n, ch) = (self.n, &self.contact.ch);
        let mut it = Newton {
            w: *w0,
            y: *yb,
            res: [NO_RESIDUAL; CHANNELS],
            converged: false,
            best_w: *w0,
            best_norm: f64::INFINITY,
            iterations: 0,
            factorizations: 0,
            exhausted: false,
        };
        let w = &mut it.w;
        let mut gval = [0.0; CHANNELS];
        let (mut w_prev, mut delta) = ([0.0; CHANNELS], [0.0; CHANNELS]);
        let (mut prev_norm, mut lambda) = (f64::INFINITY, 1.0);
        for _ in 0..MAX_NEWTON {
            if it.iterations + it.factorizations >= allowance {
                it.exhausted = true;
                break;
            }
            it.iterations += 1;
            it.y = *yb;
            for k in 0..n {
                let dw = w[k] - w0[k];
                if dw != 0.0 {
                    for r in 0..2 * n {
                        it.y[r] += slot.q[k][r] * dw;
                    }
                }
            }
            let mut norm = 0.0f64;
            let mut wmax = 0.0f64;
            for k in 0..n {
                it.res[k] = ch.channel(self.chans[k], it.y[2 * k], it.y[2 * k + 1]);
                gval[k] = w[k] - it.res[k].value;
                norm = norm.max(gval[k].abs());
                wmax = wmax.max(w[k].abs());
            }
            if !norm.is_finite() {
                break;
            }
            if norm < it.best_norm {
                (it.best_w, it.best_norm) = (*w, norm);
            }
            if norm <= self.tol + 1e-12 * wmax {
                it.converged = true;
                break;
            }
            if norm > prev_norm && lambda > 1.0 / 32.0 {
                // Backtrack along the last Newton direction.
                lambda *= 0.5;
                for k in 0..n {
                    w[k] = w_prev[k] + lambda * delta[k];
                }
                continue;
            }
            if it.iterations + it.factorizations >= allowance {
                it.exhausted = true;
                break;
            }
            it.factorizations += 1;
            // J = I − (∂φ/∂y)·Q on the used channels; solve J·δ = −g.
            let mut jac = [[0.0; CHANNELS]; CHANNELS];
            for j in 0..n {
                for k in 0..n {
                    jac[j][k] = -(it.res[j].d_a * slot.q[k][2 * j] + it.res[j].d_b * slot.q[k][2 * j + 1]);
                }
                jac[j][j] += 1.0;
                delta[j] = -gval[j];
            }
            if !solve(&mut jac, &mut delta, n) {
                break;
            }
            w_prev = *w;
            prev_norm = norm;
            lambda = 1.0;
            for k in 0..n {
                w[k] += delta[k];
            }
        }
        it
    }

    /// The best iterate of an unconverged Newton iteration, with its monitored values and
    /// residuals (channel k's residual from the y of channels 0..=k, as it was accumulated).
    fn at_best(
        &self,
        slot: &Slot,
        yb: &[f64; MONITORED],
        w0: &[f64; CHANNELS],
        best_w: &[f64; CHANNELS],
    ) -> ([f64; CHANNELS], [f64; MONITORED], [Residual; CHANNELS]) {
        let (n, ch) = (self.n, &self.contact.ch);
        let w = *best_w;
        let mut y = *yb;
        let mut res = [NO_RESIDUAL; CHANNELS];
        for k in 0..n {
            let dw = w[k] - w0[k];
            for r in 0..2 * n {
                y[r] += slot.q[k][r] * dw;
            }
            res[k] = ch.channel(self.chans[k], y[2 * k], y[2 * k + 1]);
        }
        (w, y, res)
    }

    /// The corrector: z += G1·(w_{n+1} − w_n)/h; a state that is not finite is an error.
    fn correct(
        &self,
        si: usize,
        z: &mut [f64; NX],
        w: &[f64; CHANNELS],
        w0: &[f64; CHANNELS],
        t: f64,
    ) -> Result<(), SimError> {
        let slot = &self.slots[si];
        for k in 0..self.n {
            let dw = w[k] - w0[k];
            if dw != 0.0 {
                for i in 0..NX {
                    z[i] += slot.g1h[k][i] * dw;
                }
            }
        }
        if !z.iter().all(|v| v.is_finite()) {
            return Err(diverged(t));
        }
        Ok(())
    }
}

/// What a step works over: the linear system and its basis, the length h, the road held as
/// ζ0 + s·τ, and the time at its start (for errors).
#[derive(Clone, Copy)]
struct Span<'a> {
    ss: &'a StateSpace,
    basis: Option<&'a Basis>,
    h: f64,
    zeta0: [f64; NZETA],
    s: &'a [f64; NZETA],
    t: f64,
}

/// The end of a Newton iteration: the last iterate w with its monitored values y and
/// residuals, whether it converged, the iterate of the smallest residual, the iterations.
struct Newton {
    w: [f64; CHANNELS],
    y: [f64; MONITORED],
    res: [Residual; CHANNELS],
    converged: bool,
    best_w: [f64; CHANNELS],
    best_norm: f64,
    iterations: u64,
    factorizations: u64,
    /// Stopped at the budget.
    exhausted: bool,
}

fn diverged(t: f64) -> SimError {
    SimError::Unsupported(format!(
        "the nonlinear step diverged at t = {t} s (state not finite): check the nonlinear parameters (k_bs, F_fr/v_fr) and the road"
    ))
}

/// The step would take more than the budget's work units: it stops before the unit beyond it.
#[cold]
fn over_budget(budget: u64, t: f64) -> SimError {
    SimError::Unsupported(format!(
        "the nonlinear step from t = {t} s needs more than nonlinear_step_budget = {budget} work units (evaluations of the characteristics, Jacobian factorizations, {EXPONENTIAL_WORK} per exponential; docs/nonlinear.md): the step was not taken (raise the budget, or 0 for none)"
    ))
}

/// Gaussian elimination with partial pivoting on the leading n×n block; false if singular.
fn solve(a: &mut [[f64; CHANNELS]; CHANNELS], b: &mut [f64; CHANNELS], n: usize) -> bool {
    for k in 0..n {
        let mut piv = k;
        for i in k + 1..n {
            if a[i][k].abs() > a[piv][k].abs() {
                piv = i;
            }
        }
        if !(a[piv][k].abs() > 0.0 && a[piv][k].is_finite()) {
            return false;
        }
        a.swap(k, piv);
        b.swap(k, piv);
        for i in k + 1..n {
            let f = a[i][k] / a[k][k];
            if f != 0.0 {
                for j in k..n {
                    a[i][j] -= f * a[k][j];
                }
                b[i] -= f * b[k];
            }
        }
    }
    for k in (0..n).rev() {
        let mut acc = b[k];
        for j in k + 1..n {
            acc -= a[k][j] * b[j];
        }
        b[k] = acc / a[k][k];
    }
    b[..n].iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step sizes of one nonlinear step, derived by walking `step_rec`'s recursion through
    /// its own rules (`split`, `accepts_unconverged`, `part_length`) over every outcome a
    /// trial can have, against [`step_sizes`]; and, for the constants of today, the closed form
    /// base·2⁻ᵏ, k = 0..=8 (docs/nonlinear.md).
    #[test]
    fn the_step_sizes_are_those_of_the_recursion() {
        fn walk(h: f64, halvings: u32, in_event: bool, seen: &mut Vec<u64>) {
            if !seen.contains(&h.to_bits()) {
                seen.push(h.to_bits());
            }
            let mut outcomes = vec![Outcome::Smooth, Outcome::Switched];
            if !accepts_unconverged(halvings) {
                outcomes.push(Outcome::NotConverged);
            }
            for o in &outcomes {
                if let Some(s) = split(o, halvings, in_event) {
                    let dt = part_length(h, s.parts);
                    // The parts are equal: one walk covers their sizes.
                    walk(dt, s.halvings, s.in_event, seen);
                }
            }
        }
        for base in [1e-3, 1e-3 / 3.0, 0.02 / 7.0, 5e-4, 1.0, 3.3e-7] {
            let mut seen = Vec::new();
            walk(base, TOP.0, TOP.1, &mut seen);
            let (sizes, n) = step_sizes(base);
            let mut got: Vec<u64> = sizes[..n].iter().map(|v| v.to_bits()).collect();
            assert_eq!(got[0], base.to_bits(), "base first");
            got.sort_unstable();
            seen.sort_unstable();
            assert_eq!(got, seen, "base {base}");
            let closed: Vec<u64> = (0..=8).map(|k| (base * 0.5f64.powi(k)).to_bits()).collect();
            let mut closed_sorted = closed.clone();
            closed_sorted.sort_unstable();
            assert_eq!(got, closed_sorted, "base {base}: base·2^-k, k = 0..=8");
        }
    }
}
