//! The paper's reported results (Table IV and text), for comparison tables, and which of them the
//! model's adopted defaults were fitted to (docs/calibration.md, the `rocker-sym` search) and which
//! it predicts.

use serde::Serialize;

use crate::analysis::Summary;

/// Table IV of the paper for one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperResults {
    pub ankle_power_amplification: f64,
    pub speed_mps: f64,
    pub cot_total: f64,
    pub cot_net: f64,
    pub total_power_w: f64,
    /// Positive ankle power peak, % of the gait cycle (text: 54-55 % in all three).
    pub positive_peak_percent: f64,
    /// Negative ankle power peak, % of the gait cycle (text: 50-51 %, SOL 40 %).
    pub negative_peak_percent: f64,
    /// Knee flexion at which the ankle push-off starts, deg (text: SOL 5, GAS+SOL 15, GAS 20).
    pub knee_at_push_off_start_deg: f64,
    /// Ankle dorsiflexion at which the knee starts flexing, deg (text: GAS 8, the others 18-20).
    pub ankle_at_knee_flexion_start_deg: f64,
    /// How much further the ankle dorsiflexes after the knee starts flexing, deg (text: in SOL the
    /// ankle plantarflexes as soon as the knee flexes, 0; GAS+SOL and GAS 5 and 10 more). It does not
    /// depend on where the ankle's zero is.
    pub ankle_dorsiflexion_after_knee_flexion_deg: f64,
}

/// The paper's results for a preset name, if it is one of the three.
pub fn results(name: &str) -> Option<PaperResults> {
    let r = |a, v, c, n, p, pp, np, kp, ak, after| PaperResults {
        ankle_power_amplification: a,
        speed_mps: v,
        cot_total: c,
        cot_net: n,
        total_power_w: p,
        positive_peak_percent: pp,
        negative_peak_percent: np,
        knee_at_push_off_start_deg: kp,
        ankle_at_knee_flexion_start_deg: ak,
        ankle_dorsiflexion_after_knee_flexion_deg: after,
    };
    match name {
        "gas-sol" => Some(r(2.73, 0.55, 1.50, 0.74, 18.0, 54.5, 50.5, 15.0, 19.0, 5.0)),
        "sol" => Some(r(5.16, 0.57, 1.47, 0.68, 17.0, 54.5, 40.0, 5.0, 19.0, 0.0)),
        "gas" => Some(r(0.50, 0.35, 2.93, 1.63, 20.0, 54.5, 50.5, 20.0, 8.0, 10.0)),
        _ => None,
    }
}

/// Whether the adopted defaults were fitted to a figure or the model predicts it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Standing {
    /// A target of the search that chose the assumed values' defaults (`rocker-sym`,
    /// `sweeps/calibration/twin-targets-rocker-sym.json`).
    Fitted,
    /// Never scored by that search: what the model predicts.
    Predicted,
}

impl Standing {
    pub fn name(self) -> &'static str {
        match self {
            Standing::Fitted => "fitted",
            Standing::Predicted => "predicted",
        }
    }
}

/// One of the paper's figures of a configuration's walk, beside the model's.
#[derive(Debug, Clone, Copy)]
pub struct Figure {
    /// What it is, with its unit.
    pub label: &'static str,
    /// The summary's (and the paper results') field.
    pub key: &'static str,
    /// Digits of the paper's value as the paper gives it, and of the model's in the tables.
    pub digits: usize,
    pub model_digits: usize,
    pub paper: fn(&PaperResults) -> f64,
    pub model: fn(&Summary) -> f64,
    pub standing: Standing,
}

const fn stated(
    (label, key): (&'static str, &'static str),
    (digits, model_digits): (usize, usize),
    paper: fn(&PaperResults) -> f64,
    model: fn(&Summary) -> f64,
    standing: Standing,
) -> Figure {
    Figure { label, key, digits, model_digits, paper, model, standing }
}

/// How many of [`FIGURES`], the first, are Table IV's.
pub const TABLE_IV: usize = 5;

/// Every figure the paper states for each configuration's walk: Table IV's five first, then the
/// text's. The stride time (1 s) is the CPG's frequency, set, not a result; the 1/3 of the body
/// weight the springs hold at 15 deg of dorsiflexion is a design value of the springs (docs/model.md).
pub const FIGURES: [Figure; 10] = [
    stated(("walking speed [m/s]", "speed_mps"), (2, 3), |p| p.speed_mps, |s| s.speed_mps, Standing::Fitted),
    stated(("total positive-power CoT", "cot_total"), (2, 2), |p| p.cot_total, |s| s.cot_total, Standing::Fitted),
    stated(("net positive-power CoT", "cot_net"), (2, 2), |p| p.cot_net, |s| s.cot_net, Standing::Fitted),
    stated(
        ("ankle power amplification", "ankle_power_amplification"),
        (2, 2),
        |p| p.ankle_power_amplification,
        |s| s.ankle_power_amplification,
        Standing::Fitted,
    ),
    stated(("total power [W]", "mean_power_w"), (0, 1), |p| p.total_power_w, |s| s.mean_power_w, Standing::Fitted),
    stated(
        ("push-off ankle power peak [% cycle]", "positive_ankle_power_peak_percent"),
        (1, 0),
        |p| p.positive_peak_percent,
        |s| s.positive_ankle_power_peak_percent,
        Standing::Fitted,
    ),
    stated(
        ("storage ankle power peak [% cycle]", "negative_ankle_power_peak_percent"),
        (1, 0),
        |p| p.negative_peak_percent,
        |s| s.negative_ankle_power_peak_percent,
        Standing::Predicted,
    ),
    stated(
        ("knee flexion at push-off start [deg]", "knee_at_push_off_start_deg"),
        (0, 1),
        |p| p.knee_at_push_off_start_deg,
        |s| s.knee_at_push_off_start_deg,
        Standing::Fitted,
    ),
    stated(
        ("ankle DF at knee flexion onset [deg]", "ankle_at_knee_flexion_start_deg"),
        (0, 1),
        |p| p.ankle_at_knee_flexion_start_deg,
        |s| s.ankle_at_knee_flexion_start_deg,
        Standing::Predicted,
    ),
    stated(
        ("further DF after knee flexion [deg]", "ankle_dorsiflexion_after_knee_flexion_deg"),
        (0, 1),
        |p| p.ankle_dorsiflexion_after_knee_flexion_deg,
        |s| s.ankle_dorsiflexion_after_knee_flexion_deg,
        Standing::Predicted,
    ),
];

/// The figure whose summary field is `key`.
pub fn figure(key: &str) -> Option<&'static Figure> {
    FIGURES.iter().find(|f| f.key == key)
}

/// The paper's one figure across configurations: in GAS the knee starts flexing at about 12 deg less
/// ankle dorsiflexion than in GAS+SOL and SOL (8 against about 20 deg), independent of the ankle's
/// zero; predicted. GAS's figure less the mean of the other two's, deg.
pub const GAS_KNEE_FLEXION_DF_DIFFERENCE_DEG: f64 = -12.0;
