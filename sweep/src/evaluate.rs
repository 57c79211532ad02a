//! One point of a sweep or one tuning evaluation: walk the configuration's protocol, analyse it, and
//! say how it ended.

use std::time::Instant;

use ecowalker_model::analysis::{self, Curves, Summary};
use ecowalker_model::human::{HumanReference, add_likeness};
use ecowalker_model::simulate::{self, Outcome, outcome_names};
use ecowalker_model::{Config, Model, Recording};

/// How a point ended. A fall or divergence is a result, never an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointOutcome {
    Walked,
    Fell,
    Diverged,
    /// Walked the whole protocol without falling, but the analysis found no gait (e.g. it stood still).
    NoGait,
}

impl PointOutcome {
    pub fn name(self) -> &'static str {
        match self {
            PointOutcome::Walked => outcome_names::WALKED,
            PointOutcome::Fell => outcome_names::FELL,
            PointOutcome::Diverged => outcome_names::DIVERGED,
            PointOutcome::NoGait => outcome_names::NO_GAIT,
        }
    }
}

/// The result of one walk.
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub outcome: PointOutcome,
    /// Time of the fall or divergence, s.
    pub fall_time_s: Option<f64>,
    /// Simulated time walked, s.
    pub simulated_s: f64,
    /// The analysis of a walk that did not fall.
    pub summary: Option<Summary>,
    pub analysis_error: Option<String>,
    pub wall_time_s: f64,
}

impl Evaluation {
    /// Walked the whole protocol with a gait, forwards (a walk backwards is not this robot's gait).
    pub fn walked_forwards(&self) -> bool {
        self.outcome == PointOutcome::Walked && self.summary.as_ref().is_some_and(|s| s.speed_mps > 0.0)
    }

    /// The summary of a walk forwards (`walked_forwards`), else none.
    pub fn forward_summary(&self) -> Option<&Summary> {
        self.summary.as_ref().filter(|_| self.walked_forwards())
    }
}

/// Reads one metric of a summary.
pub type Metric = fn(&Summary) -> f64;

/// Summary metrics recorded per point, by name (units in the names).
pub const METRICS: [(&str, Metric); 20] = [
    ("speed_mps", |s| s.speed_mps),
    ("cot_total", |s| s.cot_total),
    ("cot_net", |s| s.cot_net),
    ("ankle_power_amplification", |s| s.ankle_power_amplification),
    ("mean_power_w", |s| s.mean_power_w),
    ("mean_motor_power_w", |s| s.mean_motor_power_w),
    ("stride_time_s", |s| s.stride_time_s),
    ("stride_length_m", |s| s.stride_length_m),
    ("cadence_steps_per_min", |s| s.cadence_steps_per_min),
    ("toe_off_percent", |s| s.toe_off_percent),
    ("positive_ankle_power_peak_w", |s| s.positive_ankle_power_peak_w),
    ("positive_ankle_power_peak_percent", |s| s.positive_ankle_power_peak_percent),
    ("negative_ankle_power_peak_w", |s| s.negative_ankle_power_peak_w),
    ("negative_ankle_power_peak_percent", |s| s.negative_ankle_power_peak_percent),
    ("knee_at_push_off_start_deg", |s| s.knee_at_push_off_start_deg),
    ("ankle_at_knee_flexion_start_deg", |s| s.ankle_at_knee_flexion_start_deg),
    ("swing_ankle_power_peak_w", |s| s.swing_ankle_power_peak_w),
    ("swing_contacts", |s| s.swing_clearance.map_or(f64::NAN, |c| c.contacts as f64)),
    ("min_mid_swing_toe_height_mm", |s| {
        s.swing_clearance.and_then(|c| c.min_mid_swing_toe_height_mm).unwrap_or(f64::NAN)
    }),
    ("hip_power_symmetry_index_percent", |s| s.symmetry_index_percent.hip_motor_power),
];

/// Walks `config` for its protocol's duration and analyses the steady part.
pub fn evaluate(config: &Config) -> Evaluation {
    evaluate_against(config, None)
}

/// As [`evaluate`], and with a human reference the summary's `human_likeness` against it.
pub fn evaluate_against(config: &Config, human: Option<&HumanReference>) -> Evaluation {
    evaluate_with_curves(config, human).0
}

/// As [`evaluate_against`], with the walk's cycle-averaged curves (both legs pooled), which a
/// calibration compares with a recording's.
pub fn evaluate_with_curves(config: &Config, human: Option<&HumanReference>) -> (Evaluation, Option<Curves>) {
    let started = Instant::now();
    // One recording per worker thread, reused walk after walk (allocating and faulting in ~12 MB per
    // walk cost a sweep a tenth of its time, most of it in the kernel).
    thread_local! {
        static BUFFER: std::cell::RefCell<Recording> =
            std::cell::RefCell::new(Recording::with_columns(
                [analysis::read_columns(), analysis::momentum_columns()].concat()
            ));
    }
    let buffer = BUFFER.with(|b| b.take());
    let walk = simulate::run_into(config, config.protocol.duration_s, buffer, &mut |_, _| {});
    let (outcome, fall_time_s) = match walk.outcome {
        Outcome::Walked => (PointOutcome::Walked, None),
        Outcome::Fell { t, .. } => (PointOutcome::Fell, Some(t)),
        Outcome::Diverged { t, .. } => (PointOutcome::Diverged, Some(t)),
    };
    let (outcome, summary, curves, analysis_error) = if outcome == PointOutcome::Walked {
        let model = Model::from_config(config);
        match analysis::analyze(&walk.recording, &model, config.protocol.transient_s) {
            Ok(mut a) => {
                add_likeness(&mut a, &model, human);
                (outcome, Some(a.summary), Some(a.curves), None)
            }
            Err(e) => (PointOutcome::NoGait, None, None, Some(e.to_string())),
        }
    } else {
        (outcome, None, None, None)
    };
    BUFFER.with(|b| *b.borrow_mut() = walk.recording);
    let e = Evaluation {
        outcome,
        fall_time_s,
        simulated_s: walk.simulated_s,
        summary,
        analysis_error,
        wall_time_s: started.elapsed().as_secs_f64(),
    };
    (e, curves)
}
