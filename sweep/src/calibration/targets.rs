//! A candidate's figures against the calibration's targets: one *term* per summary target, four
//! per recording (the RMS over the cycle of the hip, knee and ankle angles and of the ankle
//! power), one for the human reference; each term's residual is `(value - target) / tolerance`
//! and the score is the mean of their squares.

use std::path::PathBuf;

use serde::Serialize;

use ecowalker_model::analysis::Curves;
use ecowalker_model::human::HumanReference;
use ecowalker_model::human::likeness::rms;
use ecowalker_model::{Model, analysis};
use sha2::{Digest, Sha256};

use super::spec::{Calibration, HumanTarget, RecordingTarget};
use crate::evaluate::{Evaluation, METRICS};

/// The calibration's data, loaded once: each recording's curves (and the SHA-256 of its bytes, for
/// the log's hash), the human reference, and the score's terms.
#[derive(Debug, Clone)]
pub struct Loaded {
    pub recordings: Vec<(RecordingTarget, Curves)>,
    pub recording_sha256: Vec<[u8; 32]>,
    pub human: Option<(HumanTarget, HumanReference)>,
    pub terms: Vec<Term>,
}

/// Reads the recordings (analysed as `analyze` does, with their base configuration's model) and
/// the human reference (`default_human`: where the fetched data lie, for a target naming none).
pub fn load(cal: &Calibration, default_human: Option<PathBuf>) -> Result<Loaded, String> {
    let mut recordings = Vec::new();
    let mut recording_sha256 = Vec::new();
    for r in &cal.spec.targets.recordings {
        let path = cal.dir.join(&r.file);
        let bytes = std::fs::read(&path).map_err(|e| format!("target recording {}: {e}", path.display()))?;
        recording_sha256.push(Sha256::digest(&bytes).into());
        let rec = ecowalker_io::recording_csv::read_from(bytes.as_slice(), &path)
            .map_err(|e| format!("target recording: {e}"))?;
        let model = Model::from_config(&cal.bases[cal.base_index(&r.config)]);
        let a = analysis::analyze(&rec, &model, r.transient_s)
            .map_err(|e| format!("target recording {}: {e}", path.display()))?;
        recordings.push((r.clone(), a.curves));
    }
    let human = match &cal.spec.targets.human {
        None => None,
        Some(h) => {
            let path = match (&h.data, &default_human) {
                (Some(d), _) => cal.dir.join(d),
                (None, Some(p)) => p.clone(),
                (None, None) => return Err("the human target names no data file and there is no default".into()),
            };
            let reference = ecowalker_io::human_data::load_reference(
                &path,
                ecowalker_io::human_data::TOOLKIT_SUBJECT_MASS_KG,
                ecowalker_model::human::CUTOFF_HZ,
            )
            .map_err(|e| format!("the human target: {e}"))?;
            Some((h.clone(), reference))
        }
    };
    let mut loaded = Loaded { recordings, recording_sha256, human, terms: Vec::new() };
    loaded.terms = terms(cal, &loaded);
    Ok(loaded)
}

/// One term of the score.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Term {
    pub name: String,
    pub target: f64,
    pub tolerance: f64,
}

/// The terms, in the order of the residuals (`Loaded::terms` holds them).
fn terms(cal: &Calibration, loaded: &Loaded) -> Vec<Term> {
    let mut t: Vec<Term> = cal
        .summary
        .iter()
        .map(|s| Term { name: format!("{} {}", s.config, s.figure), target: s.value, tolerance: s.tolerance })
        .collect();
    for (r, _) in &loaded.recordings {
        for (what, tolerance) in [
            ("hip angle RMS [deg]", r.angle_tolerance_deg),
            ("knee angle RMS [deg]", r.angle_tolerance_deg),
            ("ankle angle RMS [deg]", r.angle_tolerance_deg),
            ("ankle power RMS [W]", r.power_tolerance_w),
        ] {
            t.push(Term { name: format!("{} {what} vs {}", r.config, r.file), target: 0.0, tolerance });
        }
    }
    if let Some((h, _)) = &loaded.human {
        t.push(Term { name: format!("{} human-likeness error", h.config), target: 0.0, tolerance: h.tolerance });
    }
    t
}

/// Each term's value for the walks `walks` (one per base configuration, with its curves); `None`
/// where the walk has no such figure (it fell, or a figure is not a number).
pub fn values(cal: &Calibration, loaded: &Loaded, walks: &[(Evaluation, Option<Curves>)]) -> Vec<Option<f64>> {
    let mut v = Vec::new();
    for s in &cal.summary {
        let (e, _) = &walks[cal.base_index(&s.config)];
        let metric = METRICS.iter().find(|(m, _)| *m == s.figure).map(|(_, f)| *f).expect("checked in parse");
        v.push(e.forward_summary().map(metric).filter(|x| x.is_finite()));
    }
    for (r, target) in &loaded.recordings {
        let (e, curves) = &walks[cal.base_index(&r.config)];
        let c = curves.as_ref().filter(|_| e.walked_forwards());
        v.push(c.map(|c| rms(&c.hip_deg.mean, &target.hip_deg.mean)));
        v.push(c.map(|c| rms(&c.knee_deg.mean, &target.knee_deg.mean)));
        v.push(c.map(|c| rms(&c.ankle_deg.mean, &target.ankle_deg.mean)));
        v.push(c.map(|c| rms(&c.ankle_power_w.mean, &target.ankle_power_w.mean)));
    }
    if let Some((h, _)) = &loaded.human {
        let (e, _) = &walks[cal.base_index(&h.config)];
        v.push(e.forward_summary().and_then(|s| s.human_likeness).map(|l| l.error));
    }
    v
}

/// The residuals `(value - target) / tolerance`.
pub fn residuals(terms: &[Term], values: &[Option<f64>]) -> Vec<Option<f64>> {
    terms.iter().zip(values).map(|(t, v)| v.map(|v| (v - t.target) / t.tolerance)).collect()
}

/// The score of a candidate whose every term has a value: the mean squared residual.
pub fn score(terms: &[Term], values: &[Option<f64>]) -> Option<f64> {
    let r = residuals(terms, values);
    let mut sum = 0.0;
    for x in &r {
        sum += x.as_ref()?.powi(2);
    }
    Some(sum / r.len().max(1) as f64)
}
