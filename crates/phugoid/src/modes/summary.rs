//! The eigenmotions of a condition as a parameter sweep tabulates them: per motion the four
//! eigenvalues λ = ξ + jη (1/s) and the named modes with their characteristics (P, ζ, ω0, T½,
//! T₂, τ, …), held inline, without the eigenvectors.
//!
//! [`condition_summary`] runs the same steps as [`super::condition_modes`] (the linear models'
//! A_nd, [`super::eigen::EigenDecomposition::new`], [`super::identify`],
//! [`super::characteristics::of_roots`]) and gives the same numbers; it only keeps less. A
//! [`super::ConditionModes`] holds every eigenpair (λ, λc or λb, and the eigenvector) and a
//! `Vec` of modes per motion, about 1 kB moved and two allocations per condition; a
//! [`ConditionSummary`] allocates nothing (unless identification has an ambiguity to explain)
//! and is what a sweep over 10⁵ conditions (`phugoid.modes_batch`) needs per row.

use super::characteristics::{self, Characteristics};
use super::identify::{Ambiguity, ModeName, NamedGroup};
use super::{C64, ModeRoots, ModesError, Motion};
use crate::aircraft::Condition;
use nalgebra::Matrix4;
use serde::{Serialize, Serializer};

/// The eigenvalues and named modes of one motion of a condition, without eigenvectors and
/// without the characteristics, which [`MotionSummary::characteristics`] computes on demand
/// (see the [module documentation](self)). The groups are those of
/// [`super::MotionModes::modes`], in the same order, as indices into
/// [`MotionSummary::eigenvalues`].
///
/// Serializes as `{motion, time_scale_s, eigenvalues, groups, ambiguity}`, each eigenvalue as
/// `{"re": ξ, "im": η}` and a group as `{name, indices}` (docs/conventions.md, "Library results
/// as JSON").
#[derive(Debug, Clone, PartialEq)]
pub struct MotionSummary {
    /// Which motion.
    pub motion: Motion,
    /// The time scale l/V, s (c̄/V or b/V): λc or λb = λ · l/V.
    pub time_scale_s: f64,
    /// All four eigenvalues λ of the state matrix, 1/s, in the order of
    /// [`super::MotionModes::eigenpairs`].
    pub eigenvalues: [C64; 4],
    groups: [NamedGroup; 4],
    len: u8,
    /// Why some eigenvalues could not be named; `None` when all were.
    pub ambiguity: Option<Ambiguity>,
}

impl MotionSummary {
    /// The named groups (a mode's name and the indices of its eigenvalues), in the notes'
    /// order; [`ModeName::Unidentified`] groups last.
    #[inline]
    pub fn groups(&self) -> &[NamedGroup] {
        &self.groups[..self.len as usize]
    }

    /// The group of that name, if identified.
    pub fn group(&self, name: ModeName) -> Option<&NamedGroup> {
        self.groups().iter().find(|g| g.name == name)
    }

    /// The eigenvalues λ of `group`, 1/s ([`super::Mode::eigenvalues`]).
    #[inline]
    pub fn eigenvalues_of(&self, group: &NamedGroup) -> ModeRoots<C64> {
        group.indices.map(|i| self.eigenvalues[i])
    }

    /// The characteristics of `group` from its eigenvalues in 1/s
    /// ([`characteristics::of_roots`], as [`super::Mode::characteristics`]).
    #[inline]
    pub fn characteristics(&self, group: &NamedGroup) -> Characteristics {
        characteristics::of_roots(&self.eigenvalues_of(group))
    }
}

/// The summaries of both motions of a condition; a motion whose derivatives the condition lacks
/// is `None`. Serializes as `{symmetric, asymmetric}` (`MotionSummary` or `null`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionSummary {
    /// Symmetric motion (short period, phugoid), if the condition has its derivatives.
    pub symmetric: Option<MotionSummary>,
    /// Asymmetric motion (aperiodic roll, Dutch roll, spiral), if the condition has its
    /// derivatives.
    pub asymmetric: Option<MotionSummary>,
}

impl Serialize for MotionSummary {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Json<'a> {
            motion: Motion,
            time_scale_s: f64,
            #[serde(serialize_with = "super::complex_json::list")]
            eigenvalues: &'a [C64],
            groups: &'a [NamedGroup],
            ambiguity: &'a Option<Ambiguity>,
        }
        Json {
            motion: self.motion,
            time_scale_s: self.time_scale_s,
            eigenvalues: &self.eigenvalues,
            groups: self.groups(),
            ambiguity: &self.ambiguity,
        }
        .serialize(s)
    }
}

/// Decompose and identify one motion from its A_nd into `out`, keeping the summary.
#[inline]
fn motion_summary(
    motion: Motion,
    a_nd: &Matrix4<f64>,
    time_scale_s: f64,
    out: &mut Option<MotionSummary>,
) -> Result<(), ModesError> {
    super::decompose_and_identify(motion, a_nd, |d, (groups, ambiguity)| {
        let out = out.insert(MotionSummary {
            motion,
            time_scale_s,
            eigenvalues: d.eigenvalues_per_second(time_scale_s),
            groups: [NamedGroup { name: ModeName::Unidentified, indices: ModeRoots::default() }; 4],
            len: 0,
            ambiguity,
        });
        for (slot, g) in out.groups.iter_mut().zip(groups.iter()) {
            *slot = g;
        }
        out.len = groups.len() as u8;
    })
}

/// Both motions of `condition` as [`super::condition_modes`] computes them (linear models,
/// eigen-decomposition, identification, characteristics), kept without eigenvectors: the row of
/// a parameter sweep. The errors are those of [`super::condition_modes`].
pub fn condition_summary(condition: &Condition) -> Result<ConditionSummary, ModesError> {
    let mut out = ConditionSummary { symmetric: None, asymmetric: None };
    out.compute(condition)?;
    Ok(out)
}

impl ConditionSummary {
    /// [`condition_summary`] of `condition` written into `self` (both motions replaced, a
    /// motion the condition lacks set to `None`): the same numbers and errors, for a sweep that
    /// keeps one summary per row in place instead of moving a new one (464 bytes) out of each
    /// call. After an error `self` is partly overwritten (a motion may hold the previous
    /// condition's numbers or `None`): read it only after `Ok`.
    pub fn compute(&mut self, condition: &Condition) -> Result<(), ModesError> {
        let [symmetric, asymmetric] = super::nondimensional_state_matrices(condition)?;
        for (m, out) in [(symmetric, &mut self.symmetric), (asymmetric, &mut self.asymmetric)] {
            *out = None;
            if let Some((motion, a, time_scale_s)) = m {
                motion_summary(motion, &a, time_scale_s, out)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aircraft::database;
    use crate::modes::{MotionModes, condition_modes};

    /// A summary must hold exactly the numbers of the full route: every λ in 1/s, the groups
    /// with their names and indices, each mode's eigenvalues and characteristics (computed from
    /// the same roots by the same function, so equal to the last bit), and the ambiguity.
    fn assert_same(full: &MotionModes, summary: &MotionSummary) {
        assert_eq!(summary.motion, full.motion);
        assert_eq!(summary.time_scale_s, full.time_scale_s);
        assert_eq!(summary.eigenvalues, full.eigenpairs.map(|e| e.lambda));
        assert_eq!(summary.groups().len(), full.modes.len());
        for (g, mode) in summary.groups().iter().zip(&full.modes) {
            assert_eq!((g.name, g.indices), (mode.name, mode.indices));
            assert_eq!(summary.eigenvalues_of(g), mode.eigenvalues);
            assert_eq!(summary.characteristics(g), mode.characteristics);
            if g.name != ModeName::Unidentified {
                assert_eq!(summary.group(g.name), Some(g));
            }
        }
        assert_eq!(summary.ambiguity, full.ambiguity);
    }

    fn check(condition: &Condition) {
        match (condition_modes(condition), condition_summary(condition)) {
            (Ok(full), Ok(summary)) => {
                for (f, s) in
                    [(&full.symmetric, &summary.symmetric), (&full.asymmetric, &summary.asymmetric)]
                {
                    assert_eq!(f.is_some(), s.is_some(), "{}", condition.name);
                    if let (Some(f), Some(s)) = (f, s) {
                        assert_same(f, s);
                    }
                }
            }
            (Err(a), Err(b)) => assert_eq!(a, b),
            (a, b) => panic!("{}: condition_modes {a:?}, condition_summary {b:?}", condition.name),
        }
    }

    #[test]
    fn the_summary_holds_the_numbers_of_condition_modes() {
        // Every built-in condition (some with one motion only), and a mass × cg sweep of the
        // Ce500 cruise as the Python batch runs it (μc, μb, CL re-derived; Cmα moved by the cg).
        let mut count = 0;
        for name in database::names() {
            for c in &database::builtin(name).unwrap().conditions {
                check(c);
                count += 1;
            }
        }
        assert!(count >= 8, "{count} built-in conditions");
        let cruise = database::builtin("citation-500").unwrap().conditions[0].clone();
        for mass in [2000.0, 3500.0, 4547.8, 6500.0, 12_000.0] {
            for dx in [-0.3, -0.1, 0.0, 0.1, 0.25] {
                let mut c =
                    cruise.to_builder().mass_kg(mass).without_given_values().build().unwrap();
                let s = c.symmetric.as_mut().unwrap();
                s.cm_alpha += -s.cz_alpha * dx;
                check(&c);
            }
        }
        // An ambiguity (a static directional divergence, Cnβ < 0: two real sideslip roots, one
        // right of zero, left unnamed with a reason) and a symmetric-only condition.
        let mut diverging = cruise.clone();
        diverging.asymmetric.as_mut().unwrap().cn_beta = -0.1;
        let full = condition_modes(&diverging).unwrap();
        assert!(full.asymmetric.as_ref().unwrap().ambiguity.is_some(), "{full:?}");
        check(&diverging);
        let symmetric_only = cruise.to_builder().asymmetric(None).build().unwrap();
        assert!(condition_summary(&symmetric_only).unwrap().asymmetric.is_none());
        check(&symmetric_only);
    }

    #[test]
    fn compute_replaces_both_motions_of_a_reused_summary() {
        // One summary reused row after row (as modes_batch does): a symmetric-only condition
        // after a full one must leave no asymmetric motion behind, and a full one after it
        // must hold its own numbers, those of a fresh condition_summary.
        let cruise = database::builtin("citation-500").unwrap().conditions[0].clone();
        let symmetric_only = cruise.to_builder().asymmetric(None).build().unwrap();
        let heavy = cruise.to_builder().mass_kg(6000.0).without_given_values().build().unwrap();
        let mut s = condition_summary(&cruise).unwrap();
        s.compute(&symmetric_only).unwrap();
        assert!(s.asymmetric.is_none());
        assert_eq!(s, condition_summary(&symmetric_only).unwrap());
        s.compute(&heavy).unwrap();
        assert_eq!(s, condition_summary(&heavy).unwrap());
        assert_ne!(s, condition_summary(&cruise).unwrap());
    }

    #[test]
    fn the_summary_serializes_as_condition_modes_does_its_shared_keys() {
        // motion, time_scale_s and the λ (as eigenpairs[k].lambda), the groups' names and
        // indices as the modes', the ambiguity: the same JSON values as the full route's.
        let mut c = database::builtin("citation-500").unwrap().conditions[0].clone();
        c.asymmetric.as_mut().unwrap().cn_beta = -0.1; // an ambiguity to serialize
        let full = serde_json::to_value(condition_modes(&c).unwrap()).unwrap();
        let summary = serde_json::to_value(condition_summary(&c).unwrap()).unwrap();
        for motion in ["symmetric", "asymmetric"] {
            let (f, s) = (&full[motion], &summary[motion]);
            for key in ["motion", "time_scale_s", "ambiguity"] {
                assert_eq!(s[key], f[key], "{motion} {key}");
            }
            let lambdas: Vec<_> =
                f["eigenpairs"].as_array().unwrap().iter().map(|e| &e["lambda"]).collect();
            let eigenvalues: Vec<_> = s["eigenvalues"].as_array().unwrap().iter().collect();
            assert_eq!(eigenvalues, lambdas, "{motion}");
            let modes = f["modes"].as_array().unwrap();
            let groups = s["groups"].as_array().unwrap();
            assert_eq!(groups.len(), modes.len());
            for (g, m) in groups.iter().zip(modes) {
                assert_eq!((&g["name"], &g["indices"]), (&m["name"], &m["indices"]), "{motion}");
            }
        }
        assert!(summary["asymmetric"]["ambiguity"].is_string());
    }

    #[test]
    fn the_summary_names_the_ce500_modes_as_the_notes() {
        // validation/delft-ce500: the cruise's short period λc = −0.0391608 ± 0.0379406j and
        // spiral λb = +0.0170318 (unstable), here from the summary's λ in 1/s times l/V.
        let cruise = database::builtin("citation-500").unwrap().conditions[0].clone();
        let s = condition_summary(&cruise).unwrap();
        let sym = s.symmetric.as_ref().unwrap();
        let sp = sym.group(ModeName::ShortPeriod).unwrap();
        let l = sym.eigenvalues_of(sp)[0] * sym.time_scale_s;
        assert!((l - C64::new(-0.0391608, 0.0379406)).norm() < 1e-6, "{l}");
        let asym = s.asymmetric.as_ref().unwrap();
        let spiral = asym.group(ModeName::Spiral).unwrap();
        assert!((asym.eigenvalues_of(spiral)[0].re * asym.time_scale_s - 0.0170318).abs() < 1e-6);
        assert!(!asym.characteristics(spiral).stable);
    }
}
