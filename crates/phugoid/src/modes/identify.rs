//! Naming the eigenmotions (notes §10-2 symmetric, §11-3 asymmetric) from the eigenvalues and
//! the eigenvector content, never from the order a solver returns them in.
//!
//! The eigenvalues are first grouped into *units*: a conjugate pair, or a single real root. Each
//! unit is then scored by what its eigenvector moves (components as moduli, in the motion's
//! state order):
//!
//! - symmetric: the **speed content** s = abs(û)/(abs(û) + abs(α)). The phugoid exchanges speed
//!   and height at almost constant α (s → 1); the short period is a fast pitching motion at
//!   almost constant speed (s → 0). An overdamped short period is two real roots, both with
//!   s → 0.
//! - asymmetric: the **sideslip content** b = abs(β)/(abs(β) + abs(φ)) separates the Dutch roll
//!   (β and r oscillate, b large) from the motions that are mostly bank angle: the aperiodic
//!   roll and the spiral (b small), and the oscillatory pair into which those two may merge
//!   (the *lateral phugoid*). The **roll-rate content** p = abs(pb/2V)/(abs(pb/2V) + abs(rb/2V))
//!   then separates the aperiodic roll (p large) from the spiral, a slow turn in which the yaw
//!   rate dominates (p small).
//!
//! The thresholds are named constants below, set with wide margins around the Ce500 values. A
//! score between the two thresholds of its test, or a grouping that does not give each mode
//! its two (symmetric) or one/two (asymmetric) eigenvalues, is not forced: the unit is
//! [`ModeName::Unidentified`] and [`Identification::ambiguity`] says why, as
//! [`AmbiguityReason`]s.
//!
//! One case is settled by elimination, since the asymmetric motion has only the notes' three
//! eigenmotions (or the lateral phugoid in place of the roll and the spiral): a single
//! conjugate pair beside two real roots of which neither is sideslip-dominated is the Dutch
//! roll when its sideslip content is above [`SIDESLIP_LOW`] (not bank-dominated), however much
//! it banks; and beside a Dutch roll pair, the real roots are the aperiodic roll and the spiral
//! whatever their sideslip content, told apart by their roll rate as usual. Large aircraft need
//! this: the Boeing 747 of Etkin & Reid at cruise (built-in `b747-etkin`) has a Dutch roll of
//! sideslip content 0.25 (it banks three times as much as it sideslips), the DHC-2 Beaver
//! linearized at 35 m/s a spiral of 0.22.

use super::ModeRoots;
use super::eigen::{C64, Eigenpair};
use nalgebra::Vector4;
use serde::{Serialize, Serializer};
use std::fmt;

/// Speed content at or below which a symmetric unit is short-period-like (Ce500: 0.04).
pub const SPEED_LOW: f64 = 0.3;
/// Speed content at or above which a symmetric unit is phugoid-like (Ce500: 0.88).
pub const SPEED_HIGH: f64 = 0.7;
/// Sideslip content at or below which an asymmetric unit is bank-angle dominated: aperiodic
/// roll, spiral or lateral phugoid (Ce500: roll 0.09, spiral 0.03).
pub const SIDESLIP_LOW: f64 = 0.2;
/// Sideslip content at or above which an asymmetric unit is Dutch-roll-like (Ce500: 0.51).
pub const SIDESLIP_HIGH: f64 = 0.3;
/// Roll-rate content at or below which a bank-angle real root is the spiral (Ce500: 0.32;
/// for a spiral, p/r ≈ 2μb·abs(λb)/CL is small).
pub const ROLL_RATE_LOW: f64 = 0.5;
/// Roll-rate content at or above which a bank-angle real root is the aperiodic roll
/// (Ce500: 0.99).
pub const ROLL_RATE_HIGH: f64 = 0.6;
/// Of two conjugate pairs, the Dutch roll has at least this many times the other's sideslip
/// content.
pub const PAIR_RATIO: f64 = 1.5;
/// Of two bank-angle real roots, the aperiodic roll has at least this much more roll-rate
/// content than the spiral (p = (λb/2)·φ: the faster root rolls more).
pub const ROLL_RATE_MARGIN: f64 = 0.1;

/// The name of an eigenmotion. Serializes as [`ModeName::as_str`] (`short_period`, …); displays
/// as [`ModeName::words`] (`short period`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeName {
    /// Symmetric, fast: pitching at nearly constant speed (α, q).
    ShortPeriod,
    /// Symmetric, slow: speed–height exchange at nearly constant α (û, θ).
    Phugoid,
    /// Asymmetric, fast, real root: rolling subsidence (p, φ).
    AperiodicRoll,
    /// Asymmetric, oscillatory: yawing and sideslipping with roll (β, r, φ).
    DutchRoll,
    /// Asymmetric, slow, real root: a spiral dive or recovery (φ, r).
    Spiral,
    /// Asymmetric, oscillatory, bank-angle dominated: the spiral and aperiodic roll roots merged
    /// into a conjugate pair.
    LateralPhugoid,
    /// Not identified: see [`Identification::ambiguity`].
    Unidentified,
}

impl ModeName {
    /// The snake_case name used in JSON and tables (`short_period`, `dutch_roll`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            ModeName::ShortPeriod => "short_period",
            ModeName::Phugoid => "phugoid",
            ModeName::AperiodicRoll => "aperiodic_roll",
            ModeName::DutchRoll => "dutch_roll",
            ModeName::Spiral => "spiral",
            ModeName::LateralPhugoid => "lateral_phugoid",
            ModeName::Unidentified => "unidentified",
        }
    }

    /// The name in words ("short period", "Dutch roll", …).
    pub fn words(self) -> &'static str {
        match self {
            ModeName::ShortPeriod => "short period",
            ModeName::Phugoid => "phugoid",
            ModeName::AperiodicRoll => "aperiodic roll",
            ModeName::DutchRoll => "Dutch roll",
            ModeName::Spiral => "spiral",
            ModeName::LateralPhugoid => "lateral phugoid",
            ModeName::Unidentified => "unidentified",
        }
    }
}

impl fmt::Display for ModeName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.words())
    }
}

/// One named group of eigenvalues: indices into the eigenpair array.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NamedGroup {
    /// The mode's name.
    pub name: ModeName,
    /// Indices of its eigenpairs (one real root, a conjugate pair, or two real roots).
    pub indices: ModeRoots<usize>,
}

/// The outcome of identification: named groups covering all four eigenvalues.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identification {
    /// The groups, in the order of the notes (short period, phugoid; aperiodic roll, Dutch
    /// roll, spiral), unidentified last.
    pub groups: Vec<NamedGroup>,
    /// Why some eigenvalues are [`ModeName::Unidentified`]; `None` when all are named.
    pub ambiguity: Option<Ambiguity>,
}

/// The content score an identification test compares with its two thresholds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContentTest {
    /// Symmetric speed content abs(û)/(abs(û) + abs(α)): short period ≤ [`SPEED_LOW`],
    /// phugoid ≥ [`SPEED_HIGH`].
    Speed,
    /// Asymmetric sideslip content abs(β)/(abs(β) + abs(φ)): bank-angle modes ≤
    /// [`SIDESLIP_LOW`], Dutch roll ≥ [`SIDESLIP_HIGH`].
    Sideslip,
    /// Asymmetric roll-rate content abs(p)/(abs(p) + abs(r)) of a bank-angle real root: spiral
    /// ≤ [`ROLL_RATE_LOW`], aperiodic roll ≥ [`ROLL_RATE_HIGH`].
    RollRate,
}

impl ContentTest {
    /// The thresholds (low, high) of the test.
    pub fn thresholds(self) -> (f64, f64) {
        match self {
            ContentTest::Speed => (SPEED_LOW, SPEED_HIGH),
            ContentTest::Sideslip => (SIDESLIP_LOW, SIDESLIP_HIGH),
            ContentTest::RollRate => (ROLL_RATE_LOW, ROLL_RATE_HIGH),
        }
    }
}

/// One reason why identification left eigenvalues [`ModeName::Unidentified`]. Displays as a
/// plain-words sentence (the text of `identification_ambiguity` in `phugoid modes --json`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum AmbiguityReason {
    /// A unit's content score lies between the two thresholds of its test.
    ContentBetweenThresholds {
        /// Which score.
        test: ContentTest,
        /// The unit's eigenvalue, non-dimensional (λc or λb; for a pair, either root).
        lambda_nondim: C64,
        /// Its score, 0…1.
        content: f64,
    },
    /// Symmetric: the units that look like one mode do not hold two eigenvalues (a pair or two
    /// real roots).
    WrongRootCount {
        /// The mode they look like.
        mode: ModeName,
        /// How many eigenvalues they hold.
        count: usize,
    },
    /// Asymmetric: two conjugate pairs whose sideslip contents are within [`PAIR_RATIO`].
    LikeSideslipPairs {
        /// Their sideslip contents, larger first.
        sideslip_contents: [f64; 2],
    },
    /// Asymmetric: real roots with Dutch-roll (sideslip) content, but not the two of an
    /// overdamped Dutch roll.
    RealDutchRollRootCount {
        /// How many.
        count: usize,
    },
    /// Asymmetric: two bank-angle real roots whose roll-rate contents are within
    /// [`ROLL_RATE_MARGIN`] (the roll and spiral roots merging?).
    LikeRollRateRoots {
        /// Their roll-rate contents, larger first.
        roll_rate_contents: [f64; 2],
    },
    /// Asymmetric: more than two bank-angle real roots.
    TooManyBankAngleRoots {
        /// How many.
        count: usize,
    },
    /// Asymmetric: more than one group qualifies for one name; all are left unidentified.
    SeveralCandidates {
        /// The name.
        mode: ModeName,
        /// How many groups qualified.
        count: usize,
    },
    /// Asymmetric: a lateral phugoid (the roll and spiral roots merged) beside a separate
    /// aperiodic roll or spiral.
    LateralPhugoidBesideRollOrSpiral,
    /// Asymmetric: two real roots with Dutch-roll (sideslip) content, one of them right of
    /// zero: a static directional divergence (the airframe turns away from the relative wind,
    /// typically Cnβ < 0), not an overdamped Dutch roll. Left unnamed rather than forced.
    DirectionalDivergence {
        /// The root right of zero, λb.
        lambda_nondim: f64,
    },
}

/// λ to six decimals, a pair as `ξ±ηj`.
struct LambdaText(C64);

impl fmt::Display for LambdaText {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let l = self.0;
        if l.im == 0.0 {
            write!(f, "{:.6}", l.re)
        } else {
            write!(f, "{:.6}±{:.6}j", l.re, l.im.abs())
        }
    }
}

impl fmt::Display for AmbiguityReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            AmbiguityReason::ContentBetweenThresholds { test, lambda_nondim, content } => {
                let (symbol, score, neither) = match test {
                    ContentTest::Speed => (
                        "λc",
                        "speed content abs(û)/(abs(û)+abs(α))",
                        "neither short period nor phugoid",
                    ),
                    ContentTest::Sideslip => (
                        "λb",
                        "sideslip content abs(β)/(abs(β)+abs(φ))",
                        "neither Dutch roll nor a bank-angle mode",
                    ),
                    ContentTest::RollRate => (
                        "λb",
                        "roll-rate content abs(p)/(abs(p)+abs(r))",
                        "neither aperiodic roll nor spiral",
                    ),
                };
                let (low, high) = test.thresholds();
                write!(
                    f,
                    "{symbol} = {}: {score} = {content:.2} is between {low} and {high} ({neither})",
                    LambdaText(lambda_nondim)
                )
            }
            AmbiguityReason::WrongRootCount { mode, count } => write!(
                f,
                "{count} eigenvalues look like the {mode} (one pair or two real roots expected)"
            ),
            AmbiguityReason::LikeSideslipPairs { sideslip_contents: [a, b] } => write!(
                f,
                "two oscillatory pairs with like sideslip content abs(β)/(abs(β)+abs(φ)) ({a:.2} and \
                 {b:.2}): cannot tell the Dutch roll from a lateral phugoid"
            ),
            AmbiguityReason::RealDutchRollRootCount { count } => write!(
                f,
                "{count} real root(s) with Dutch-roll (sideslip) content; an overdamped Dutch roll \
                 has two"
            ),
            AmbiguityReason::LikeRollRateRoots { roll_rate_contents: [a, b] } => write!(
                f,
                "two bank-angle real roots with like roll-rate content abs(p)/(abs(p)+abs(r)) \
                 ({a:.2} and {b:.2}): cannot tell the aperiodic roll from the spiral (merging?)"
            ),
            AmbiguityReason::TooManyBankAngleRoots { count } => write!(
                f,
                "{count} bank-angle real roots: at most two (aperiodic roll and spiral) are expected"
            ),
            AmbiguityReason::SeveralCandidates { mode, count } => {
                write!(f, "{count} candidates for the {mode}")
            }
            AmbiguityReason::LateralPhugoidBesideRollOrSpiral => {
                f.write_str("a lateral phugoid beside an aperiodic roll or spiral")
            }
            AmbiguityReason::DirectionalDivergence { lambda_nondim } => write!(
                f,
                "two real roots with Dutch-roll (sideslip) content, one right of zero (λb = \
                 {lambda_nondim:.6}): a static directional divergence (Cnβ < 0?), not an \
                 overdamped Dutch roll"
            ),
        }
    }
}

/// Why identification left some eigenvalues of a motion unnamed: one or more reasons, in the
/// order the tests ran. Displays (and serializes, as one string) as the reasons joined by `; `.
#[derive(Debug, Clone, PartialEq)]
pub struct Ambiguity {
    /// The reasons; never empty.
    pub reasons: Vec<AmbiguityReason>,
}

impl fmt::Display for Ambiguity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, reason) in self.reasons.iter().enumerate() {
            if k > 0 {
                f.write_str("; ")?;
            }
            write!(f, "{reason}")?;
        }
        Ok(())
    }
}

impl Serialize for Ambiguity {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

/// Room for one entry per root of a motion's quartic (four eigenvalues make at most four
/// groups), held inline: identification runs once per motion in the sweep, so its bookkeeping
/// allocates nothing unless it has to explain an ambiguity. The slots at and above `len` hold
/// [`Slot::EMPTY`] (no `Option` per slot to write and test).
#[derive(Debug, Clone, Copy)]
pub(crate) struct MotionRoots<T: Slot> {
    items: [T; 4],
    len: usize,
}

/// What a [`MotionRoots`] holds: a copyable value with a filler for its unused slots.
pub(crate) trait Slot: Copy {
    /// The value of an unused slot (never read as an entry).
    const EMPTY: Self;
}

impl Slot for usize {
    const EMPTY: Self = 0;
}

impl Slot for NamedGroup {
    const EMPTY: Self =
        NamedGroup { name: ModeName::Unidentified, indices: ModeRoots { items: [0; 2], len: 0 } };
}

impl<T: Slot> MotionRoots<T> {
    fn new() -> Self {
        Self { items: [T::EMPTY; 4], len: 0 }
    }

    fn push(&mut self, x: T) {
        self.items[self.len] = x;
        self.len += 1;
    }

    fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        Some(std::mem::replace(&mut self.items[self.len], T::EMPTY))
    }

    pub(crate) fn len(&self) -> usize {
        self.len
    }

    fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn get(&self, i: usize) -> T {
        assert!(i < self.len, "slot {i} of {}", self.len);
        self.items[i]
    }

    pub(crate) fn iter(&self) -> impl Iterator<Item = T> + '_ {
        self.items[..self.len].iter().copied()
    }

    fn extend(&mut self, other: &Self) {
        for x in other.iter() {
            self.push(x);
        }
    }

    /// Stable insertion sort (at most four items).
    fn sort_by(&mut self, mut less: impl FnMut(&T, &T) -> bool) {
        for i in 1..self.len {
            let mut j = i;
            while j > 0 && less(&self.get(j), &self.get(j - 1)) {
                self.items.swap(j, j - 1);
                j -= 1;
            }
        }
    }
}

/// A unit of identification: a conjugate pair (two indices) or a real root (one index).
#[derive(Debug, Clone, Copy)]
struct PairOrRoot {
    indices: ModeRoots<usize>,
    lambda: C64,
    oscillatory: bool,
}

/// The units of a motion's four eigenpairs, in the order of their first eigenpair. The sets of
/// the identification below hold indices into them (a `MotionRoots<usize>` is 40 bytes to
/// copy, one of units 200).
type Units = MotionRoots<PairOrRoot>;

impl Slot for PairOrRoot {
    const EMPTY: Self = PairOrRoot {
        indices: ModeRoots { items: [0; 2], len: 0 },
        lambda: C64::ZERO,
        oscillatory: false,
    };
}

/// The [`Units`] of the eigenvalues `lambda_nondim`: each conjugate pair (η > 0 member first,
/// its partner the exact conjugate) and each real root.
fn units_of(lambda_nondim: &[C64; 4]) -> Units {
    let mut used = [false; 4];
    let mut out = Units::new();
    for i in 0..4 {
        if used[i] {
            continue;
        }
        used[i] = true;
        let l = lambda_nondim[i];
        let partner = if l.im != 0.0 {
            (i + 1..4).find(|&j| !used[j] && lambda_nondim[j] == l.conj())
        } else {
            None
        };
        out.push(match partner {
            Some(j) => {
                used[j] = true;
                PairOrRoot { indices: ModeRoots::two(i, j), lambda: l, oscillatory: true }
            }
            None => PairOrRoot { indices: ModeRoots::one(i), lambda: l, oscillatory: false },
        });
    }
    out
}

/// abs(v[a])/(abs(v[a]) + abs(v[b])), 0.5 when both vanish.
fn content(v: &Vector4<C64>, a: usize, b: usize) -> f64 {
    // Eigenvectors are scaled to a largest component of 1: no overflow, so no hypot needed.
    let (x, y) = (v[a].norm_sqr().sqrt(), v[b].norm_sqr().sqrt());
    if x + y == 0.0 { 0.5 } else { x / (x + y) }
}

/// Named groups in the notes' order with the unnamed units last, and the reasons.
pub(crate) type Groups = (MotionRoots<NamedGroup>, Option<Ambiguity>);

/// `groups` with the units `unnamed` (indices into `units`) added as unidentified, sorted into
/// the notes' order, and the reasons.
fn finish(
    mut groups: MotionRoots<NamedGroup>,
    units: &Units,
    unnamed: &MotionRoots<usize>,
    why: Vec<AmbiguityReason>,
) -> Groups {
    for k in unnamed.iter() {
        groups.push(NamedGroup { name: ModeName::Unidentified, indices: units.get(k).indices });
    }
    groups.sort_by(|a, b| a.name < b.name);
    let ambiguity = (!why.is_empty()).then_some(Ambiguity { reasons: why });
    (groups, ambiguity)
}

/// The eigenvalue indices of the units `set`, which hold two in all (one pair, or two real
/// roots), in the units' order.
fn two_indices(units: &Units, set: &MotionRoots<usize>) -> ModeRoots<usize> {
    let first = units.get(set.get(0)).indices;
    if first.len() == 2 {
        first
    } else {
        ModeRoots::two(first[0], units.get(set.get(1)).indices[0])
    }
}

fn to_identification((groups, ambiguity): Groups) -> Identification {
    Identification { groups: groups.iter().collect(), ambiguity }
}

/// Name the symmetric eigenmotions (state [û, α, θ, qc̄/V]): short period and phugoid.
pub fn symmetric(e: &[Eigenpair; 4]) -> Identification {
    to_identification(symmetric_groups(&e.map(|p| p.lambda_nondim), &e.map(|p| p.vector)))
}

/// [`symmetric`] of the eigenpairs (λc, v) without the `Vec`, from the eigenvalues and the
/// eigenvectors as the decomposition holds them.
pub(crate) fn symmetric_groups(lambda_nondim: &[C64; 4], vectors: &[Vector4<C64>; 4]) -> Groups {
    let units = units_of(lambda_nondim);
    let mut low = MotionRoots::new();
    let mut high = MotionRoots::new();
    let mut unnamed = MotionRoots::new();
    let mut why = Vec::new();
    for k in 0..units.len() {
        let u = units.get(k);
        let s = content(&vectors[u.indices[0]], 0, 1);
        if s <= SPEED_LOW {
            low.push(k);
        } else if s >= SPEED_HIGH {
            high.push(k);
        } else {
            why.push(AmbiguityReason::ContentBetweenThresholds {
                test: ContentTest::Speed,
                lambda_nondim: u.lambda,
                content: s,
            });
            unnamed.push(k);
        }
    }
    let mut groups = MotionRoots::new();
    for (set, name) in [(&low, ModeName::ShortPeriod), (&high, ModeName::Phugoid)] {
        let n: usize = set.iter().map(|k| units.get(k).indices.len()).sum();
        if n == 2 {
            let indices = two_indices(&units, set);
            groups.push(NamedGroup { name, indices });
        } else if !set.is_empty() {
            why.push(AmbiguityReason::WrongRootCount { mode: name, count: n });
            unnamed.extend(set);
        }
    }
    finish(groups, &units, &unnamed, why)
}

/// Name the asymmetric eigenmotions (state [β, φ, pb/2V, rb/2V]): aperiodic roll, Dutch roll,
/// spiral, or a lateral phugoid.
///
/// Two conjugate pairs are told apart by sideslip content (the Dutch roll has at least
/// [`PAIR_RATIO`] times the other's); two bank-angle real roots by roll-rate content (the
/// aperiodic roll has at least [`ROLL_RATE_MARGIN`] more). A lone unit must pass the absolute
/// thresholds.
pub fn asymmetric(e: &[Eigenpair; 4]) -> Identification {
    to_identification(asymmetric_groups(&e.map(|p| p.lambda_nondim), &e.map(|p| p.vector)))
}

/// [`asymmetric`] of the eigenpairs (λb, v) without the `Vec`, from the eigenvalues and the
/// eigenvectors as the decomposition holds them.
pub(crate) fn asymmetric_groups(lambda_nondim: &[C64; 4], vectors: &[Vector4<C64>; 4]) -> Groups {
    let units = units_of(lambda_nondim);
    let mut groups = MotionRoots::new();
    let mut unnamed = MotionRoots::new();
    let mut why = Vec::new();
    // Per unit: sideslip content b and roll-rate content p.
    let (mut b, mut p) = ([0.0; 4], [0.0; 4]);
    let mut osc = MotionRoots::new();
    let mut real = MotionRoots::new();
    for k in 0..units.len() {
        let u = units.get(k);
        let first = &vectors[u.indices[0]];
        (b[k], p[k]) = (content(first, 0, 1), content(first, 2, 3));
        if u.oscillatory { osc.push(k) } else { real.push(k) }
    }
    // One pair beside two real roots neither of which is sideslip-dominated: the roots are the
    // aperiodic roll and the spiral, the pair the Dutch roll, whatever its bank content.
    let dutch_roll_by_elimination =
        osc.len() == 1 && real.len() == 2 && real.iter().all(|k| b[k] < SIDESLIP_HIGH);
    // Conjugate pairs: Dutch roll and/or lateral phugoid (most sideslip first).
    osc.sort_by(|x, y| b[*x] > b[*y]);
    match osc.len() {
        2 if b[osc.get(0)] >= PAIR_RATIO * b[osc.get(1)] => {
            let (lo, hi) = (osc.pop().unwrap(), osc.pop().unwrap());
            groups.push(NamedGroup { name: ModeName::DutchRoll, indices: units.get(hi).indices });
            groups.push(NamedGroup {
                name: ModeName::LateralPhugoid,
                indices: units.get(lo).indices,
            });
        }
        2 => {
            why.push(AmbiguityReason::LikeSideslipPairs {
                sideslip_contents: [b[osc.get(0)], b[osc.get(1)]],
            });
            unnamed.extend(&osc);
        }
        1 => {
            let k = osc.pop().unwrap();
            let u = units.get(k);
            if b[k] >= SIDESLIP_HIGH || (b[k] > SIDESLIP_LOW && dutch_roll_by_elimination) {
                groups.push(NamedGroup { name: ModeName::DutchRoll, indices: u.indices });
            } else if b[k] <= SIDESLIP_LOW {
                groups.push(NamedGroup { name: ModeName::LateralPhugoid, indices: u.indices });
            } else {
                why.push(AmbiguityReason::ContentBetweenThresholds {
                    test: ContentTest::Sideslip,
                    lambda_nondim: u.lambda,
                    content: b[k],
                });
                unnamed.push(k);
            }
        }
        _ => {}
    }
    // Real roots: sideslip-dominated ones form an overdamped Dutch roll; bank-angle ones are
    // the aperiodic roll and the spiral.
    let mut dutch_real = MotionRoots::new();
    let mut bank = MotionRoots::new();
    let dutch_roll_pair = groups.iter().any(|g| g.name == ModeName::DutchRoll);
    for k in real.iter() {
        if b[k] >= SIDESLIP_HIGH {
            dutch_real.push(k);
        } else if b[k] <= SIDESLIP_LOW || dutch_roll_pair {
            // Beside a Dutch roll pair a real root can only be the roll or the spiral.
            bank.push(k);
        } else {
            why.push(AmbiguityReason::ContentBetweenThresholds {
                test: ContentTest::Sideslip,
                lambda_nondim: units.get(k).lambda,
                content: b[k],
            });
            unnamed.push(k);
        }
    }
    let diverging =
        dutch_real.iter().map(|k| units.get(k).lambda.re).fold(f64::NEG_INFINITY, f64::max);
    if dutch_real.len() == 2 && diverging > 0.0 {
        why.push(AmbiguityReason::DirectionalDivergence { lambda_nondim: diverging });
        unnamed.extend(&dutch_real);
    } else if dutch_real.len() == 2 {
        let indices = two_indices(&units, &dutch_real);
        groups.push(NamedGroup { name: ModeName::DutchRoll, indices });
    } else if !dutch_real.is_empty() {
        why.push(AmbiguityReason::RealDutchRollRootCount { count: dutch_real.len() });
        unnamed.extend(&dutch_real);
    }
    // Most roll rate first.
    bank.sort_by(|x, y| p[*x] > p[*y]);
    match bank.len() {
        2 if p[bank.get(0)] - p[bank.get(1)] >= ROLL_RATE_MARGIN => {
            let (spiral, roll) = (bank.pop().unwrap(), bank.pop().unwrap());
            groups.push(NamedGroup {
                name: ModeName::AperiodicRoll,
                indices: units.get(roll).indices,
            });
            groups.push(NamedGroup { name: ModeName::Spiral, indices: units.get(spiral).indices });
        }
        2 => {
            why.push(AmbiguityReason::LikeRollRateRoots {
                roll_rate_contents: [p[bank.get(0)], p[bank.get(1)]],
            });
            unnamed.extend(&bank);
        }
        1 => {
            let k = bank.pop().unwrap();
            let u = units.get(k);
            if p[k] >= ROLL_RATE_HIGH {
                groups.push(NamedGroup { name: ModeName::AperiodicRoll, indices: u.indices });
            } else if p[k] <= ROLL_RATE_LOW {
                groups.push(NamedGroup { name: ModeName::Spiral, indices: u.indices });
            } else {
                why.push(AmbiguityReason::ContentBetweenThresholds {
                    test: ContentTest::RollRate,
                    lambda_nondim: u.lambda,
                    content: p[k],
                });
                unnamed.push(k);
            }
        }
        0 => {}
        n => {
            why.push(AmbiguityReason::TooManyBankAngleRoots { count: n });
            unnamed.extend(&bank);
        }
    }
    // Each name at most once; a lateral phugoid replaces both the roll and the spiral.
    for name in
        [ModeName::AperiodicRoll, ModeName::DutchRoll, ModeName::Spiral, ModeName::LateralPhugoid]
    {
        let count = groups.iter().filter(|g| g.name == name).count();
        if count > 1 {
            why.push(AmbiguityReason::SeveralCandidates { mode: name, count });
            rename(&mut groups, |g| g.name == name);
        }
    }
    let lateral = groups.iter().any(|g| g.name == ModeName::LateralPhugoid);
    let roll_or_spiral =
        groups.iter().any(|g| matches!(g.name, ModeName::AperiodicRoll | ModeName::Spiral));
    if lateral && roll_or_spiral {
        why.push(AmbiguityReason::LateralPhugoidBesideRollOrSpiral);
        rename(&mut groups, |g| g.name != ModeName::DutchRoll);
    }
    finish(groups, &units, &unnamed, why)
}

/// Mark the groups that match as unidentified.
fn rename(groups: &mut MotionRoots<NamedGroup>, matches: impl Fn(&NamedGroup) -> bool) {
    for g in &mut groups.items[..groups.len] {
        if matches(g) {
            g.name = ModeName::Unidentified;
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Each named asymmetric mode of `condition` is, of the four eigenvalues, the one nearest
    /// to the notes' approximation of that mode (§11-5: `aperiodic_roll`, `dutch_roll_two_dof`,
    /// `spiral`), a second derivation of the names; and all three are named.
    pub(crate) fn asymmetric_names_match_the_approximations(
        condition: &crate::aircraft::Condition,
        what: &str,
    ) {
        let modes = crate::modes::condition_modes(condition).unwrap();
        let asym = modes.asymmetric.as_ref().unwrap();
        assert!(asym.ambiguity.is_none(), "{what}: {:?}", asym.ambiguity);
        let all = asym.eigenvalues_nondim();
        let approximations = crate::modes::approximations::asymmetric(
            condition.mu_b(),
            condition.lift_coefficient(),
            condition.asymmetric.as_ref().unwrap(),
        );
        for (name, approximation) in [
            (ModeName::AperiodicRoll, "aperiodic_roll"),
            (ModeName::DutchRoll, "dutch_roll_two_dof"),
            (ModeName::Spiral, "spiral"),
        ] {
            let mode = asym.mode(name).unwrap_or_else(|| panic!("{what}: no {name}"));
            let a = approximations.iter().find(|a| a.name == approximation).unwrap();
            let target = a.eigenvalues_nondim[0];
            let nearest = all
                .iter()
                .min_by(|x, y| (*x - target).norm().total_cmp(&(*y - target).norm()))
                .unwrap();
            let named = mode.eigenvalues_nondim[0];
            assert!(
                (nearest - named).norm() < 1e-12 || (nearest.conj() - named).norm() < 1e-12,
                "{what}: {name} is λb = {named}, but {approximation} ({target}) is nearest {nearest}"
            );
        }
    }

    /// The Boeing 747 of Etkin & Reid at cruise: its Dutch roll banks three times as much as it
    /// sideslips (sideslip content 0.25, between the thresholds) and is named by elimination.
    #[test]
    fn the_747_dutch_roll_is_named_by_elimination() {
        let c = crate::aircraft::database::builtin("b747-etkin").unwrap().conditions[0].clone();
        asymmetric_names_match_the_approximations(&c, "b747-etkin");
    }

    /// The derived serialization and the JSON names of `as_str` (the `modes --json` contract)
    /// are two spellings of one list: they must agree for every mode, including those the
    /// shipped data never produce.
    #[test]
    fn mode_names_serialize_as_their_json_names() {
        use ModeName::*;
        for name in
            [ShortPeriod, Phugoid, AperiodicRoll, DutchRoll, Spiral, LateralPhugoid, Unidentified]
        {
            assert_eq!(serde_json::to_value(name).unwrap(), name.as_str());
        }
    }

    /// Several reasons read as one sentence list, in order, joined by "; ".
    #[test]
    fn an_ambiguity_joins_its_reasons() {
        let ambiguity = Ambiguity {
            reasons: vec![
                AmbiguityReason::WrongRootCount { mode: ModeName::ShortPeriod, count: 1 },
                AmbiguityReason::LateralPhugoidBesideRollOrSpiral,
            ],
        };
        assert_eq!(
            ambiguity.to_string(),
            "1 eigenvalues look like the short period (one pair or two real roots expected); \
             a lateral phugoid beside an aperiodic roll or spiral"
        );
        assert_eq!(serde_json::to_value(&ambiguity).unwrap(), ambiguity.to_string());
    }
}
