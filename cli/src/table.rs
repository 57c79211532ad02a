//! The paper-style table and the machine-readable summary of a walk.

use ecowalker_model::analysis::{PowerSource, Summary};
use ecowalker_model::paper::{self, PaperResults};
use ecowalker_model::simulate::Outcome;
use ecowalker_model::{Config, Model, presets};

use crate::human_arg::Human;
use serde::Serialize;

/// The JSON summary written by `simulate` and `analyze`; metrics are null when no gait was found.
#[derive(Serialize)]
pub struct SummaryJson<'a> {
    pub config: &'a str,
    pub outcome: &'a str,
    pub fell: bool,
    pub fall_time_s: Option<f64>,
    pub duration_s: f64,
    pub speed_mps: Option<f64>,
    pub cot_total: Option<f64>,
    pub cot_net: Option<f64>,
    pub ankle_power_amplification: Option<f64>,
    pub mean_power_w: Option<f64>,
    pub cycles: usize,
    pub analysis: Option<&'a Summary>,
    pub analysis_error: Option<String>,
    pub paper: Option<PaperJson>,
}

#[derive(Serialize)]
pub struct PaperJson {
    pub speed_mps: f64,
    pub cot_total: f64,
    pub cot_net: f64,
    pub ankle_power_amplification: f64,
    pub total_power_w: f64,
    /// Every figure the paper states beside the walk's, each fitted or predicted.
    pub comparisons: Vec<Comparison>,
}

/// One of the paper's figures beside the walk's.
#[derive(Serialize)]
pub struct Comparison {
    pub figure: &'static str,
    pub paper: f64,
    pub simulated: Option<f64>,
    pub standing: paper::Standing,
}

impl PaperJson {
    fn new(p: PaperResults, summary: Option<&Summary>) -> Self {
        PaperJson {
            speed_mps: p.speed_mps,
            cot_total: p.cot_total,
            cot_net: p.cot_net,
            ankle_power_amplification: p.ankle_power_amplification,
            total_power_w: p.total_power_w,
            comparisons: paper::FIGURES
                .iter()
                .map(|f| Comparison {
                    figure: f.key,
                    paper: (f.paper)(&p),
                    simulated: summary.map(f.model),
                    standing: f.standing,
                })
                .collect(),
        }
    }
}

pub fn summary_json<'a>(
    config: &'a Config,
    outcome: &Outcome,
    duration_s: f64,
    summary: Option<&'a Summary>,
    error: Option<String>,
) -> SummaryJson<'a> {
    let fall_time_s = match *outcome {
        Outcome::Walked => None,
        Outcome::Fell { t, .. } | Outcome::Diverged { t, .. } => Some(t),
    };
    SummaryJson {
        config: &config.name,
        outcome: outcome.name(),
        fell: outcome.fell(),
        fall_time_s,
        duration_s,
        speed_mps: summary.map(|s| s.speed_mps),
        cot_total: summary.map(|s| s.cot_total),
        cot_net: summary.map(|s| s.cot_net),
        ankle_power_amplification: summary.map(|s| s.ankle_power_amplification),
        mean_power_w: summary.map(|s| s.mean_power_w),
        cycles: summary.map_or(0, |s| s.cycles),
        analysis: summary,
        analysis_error: error,
        paper: paper_for(config).map(|p| PaperJson::new(p, summary)),
    }
}

/// The paper's results for `config` only when it is the paper's configuration unchanged (but for
/// the walk's duration and transient): a modified, tuned or calibrated one is not what the paper
/// measured.
pub fn paper_for(config: &Config) -> Option<PaperResults> {
    let preset = presets::preset(&config.name).ok()?;
    // How long it walks and what is analysed do not change the robot.
    let mut same = config.clone();
    same.protocol.duration_s = preset.protocol.duration_s;
    same.protocol.transient_s = preset.protocol.transient_s;
    (same == preset).then(|| paper::results(&config.name)).flatten()
}

/// Prints the analysis beside the paper's Table IV values for `config`: the paper's figures from both
/// legs' cycles pooled, then each leg's and their symmetry index, then the swing clearance, then
/// the comparison with the human reference (or why there is none).
pub fn print(config: &Config, s: &Summary, human: &Human) -> std::io::Result<()> {
    print_robot(config, s)?;
    match (human, &s.human_likeness) {
        (Human::Loaded(h), Some(l)) => print_human(config, s, h, l),
        (Human::Missing(why), _) => {
            outln!()?;
            outln!("human-likeness: {why}")
        }
        _ => Ok(()),
    }
}

/// The robot beside the human reference, per kg of each one's body mass, and the human-likeness.
fn print_human(
    config: &Config,
    s: &Summary,
    h: &ecowalker_model::human::HumanReference,
    l: &ecowalker_model::human::HumanLikeness,
) -> std::io::Result<()> {
    let mass = Model::from_config(config).total_mass_kg();
    let f = &h.figures;
    outln!()?;
    outln!("{:<38} {:>10} {:>10}", "beside a human (docs/human.md)", "robot", "human")?;
    outln!("{:-<60}", "")?;
    let row = |name: &str, a: f64, b: f64, digits: usize| outln!("{name:<38} {a:>10.digits$} {b:>10.digits$}");
    row(
        "push-off ankle power peak [W/kg]",
        s.positive_ankle_power_peak_w / mass,
        f.positive_ankle_power_peak_w_per_kg,
        2,
    )?;
    row(
        "storage ankle power peak [W/kg]",
        s.negative_ankle_power_peak_w / mass,
        f.negative_ankle_power_peak_w_per_kg,
        2,
    )?;
    row("ankle power amplification [-]", s.ankle_power_amplification, f.ankle_power_amplification, 2)?;
    row(
        "push-off ankle power peak [% cycle]",
        s.positive_ankle_power_peak_percent,
        f.positive_ankle_power_peak_percent,
        0,
    )?;
    row("toe-off [% cycle]", s.toe_off_percent, h.toe_off_percent, 1)?;
    row("knee flexion at push-off start [deg]", s.knee_at_push_off_start_deg, f.knee_at_push_off_start_deg, 1)?;
    outln!("human-likeness (robot against human over the cycle)")?;
    let one = |name: &str, v: f64, digits: usize| outln!("  {name:<36} {v:>10.digits$}");
    one("hip angle RMS difference [deg]", l.hip_rms_deg, 1)?;
    one("knee angle RMS difference [deg]", l.knee_rms_deg, 1)?;
    one("ankle angle RMS difference [deg]", l.ankle_rms_deg, 1)?;
    one("ankle power RMS difference [W/kg]", l.ankle_power_rms_w_per_kg, 2)?;
    one("knee-ankle stance loop overlap [-]", l.phase_overlap, 2)?;
    one("human-likeness error [-] (0: human)", l.error, 3)?;
    outln!("  (one person's {} cycles: a thin reference)", h.cycles)
}

/// The walk's figures beside the paper's (Table IV and the text), then each leg's.
fn print_robot(config: &Config, s: &Summary) -> std::io::Result<()> {
    let p = paper_for(config);
    let modified = p.is_none() && paper::results(&config.name).is_some();
    let config = config.name.as_str();
    let title = if modified { format!("EcoWalker {config} (modified)") } else { format!("EcoWalker {config}") };
    let (paper_head, fit_head) = if p.is_some() { ("paper", "defaults") } else { ("", "") };
    outln!("{title:<38} {:>10} {paper_head:>10} {fit_head:>10}", "simulated")?;
    if modified {
        outln!("(not the paper's {config} as it is: its Table IV values are not comparable and not shown)")?;
    }
    outln!("{:-<71}", "")?;
    let row = |name: &str, v: f64, digits: usize, pv: String| outln!("{name:<38} {v:>10.digits$} {pv:>10}");
    // A figure the paper states: its value, and whether the defaults were fitted to it or the model
    // predicts it (docs/results.md#what-the-model-predicts).
    let stated = |key: &str| {
        let f = paper::figure(key).expect("a figure of paper::FIGURES");
        let (v, digits) = ((f.model)(s), f.model_digits);
        match &p {
            Some(p) => outln!(
                "{:<38} {v:>10.digits$} {:>10} {:>10}",
                f.label,
                format!("{:.*}", f.digits, (f.paper)(p)),
                f.standing.name()
            ),
            None => outln!("{:<38} {v:>10.digits$} {:>10}", f.label, "-"),
        }
    };
    stated("ankle_power_amplification")?;
    stated("speed_mps")?;
    stated("cot_total")?;
    stated("cot_net")?;
    stated("mean_power_w")?;
    row("motor power [W]", s.mean_motor_power_w, 1, "-".into())?;
    if s.power_source == PowerSource::Bus {
        // The headline figures above are the power board's; the motor equation's beside them.
        let m = &s.motor_equation;
        outln!("  (CoT and total power above: the measured bus power)")?;
        row("total CoT, motor equation [-]", m.cot_total, 2, "-".into())?;
        row("net CoT, motor equation [-]", m.cot_net, 2, "-".into())?;
        row("total power, motor equation [W]", m.mean_power_w, 1, "-".into())?;
    }
    stated("positive_ankle_power_peak_percent")?;
    stated("negative_ankle_power_peak_percent")?;
    row("push-off ankle power peak [W]", s.positive_ankle_power_peak_w, 2, "-".into())?;
    row("storage ankle power peak [W]", s.negative_ankle_power_peak_w, 2, "-".into())?;
    row("swing ankle power peak [W] (apart)", s.swing_ankle_power_peak_w, 2, "-".into())?;
    row("toe-off [% cycle]", s.toe_off_percent, 1, "-".into())?;
    stated("knee_at_push_off_start_deg")?;
    stated("ankle_at_knee_flexion_start_deg")?;
    stated("ankle_dorsiflexion_after_knee_flexion_deg")?;
    row("ankle plantarflexion onset [% cycle]", s.ankle_plantarflexion_onset_percent, 0, "-".into())?;
    row("knee flexion onset [% cycle]", s.knee_flexion_onset_percent, 0, "-".into())?;
    row("other foot's touch-down [% cycle]", s.other_touch_down_percent, 1, "-".into())?;
    if let Some(t) = &s.step_transition {
        row("double support [% cycle] (< 0: none)", t.double_support_percent, 1, "-".into())?;
        row("trailing leg momentum change [kg m/s]", t.trailing_leg_momentum_change_kg_mps, 3, "-".into())?;
        row("robot momentum change [kg m/s]", t.com_momentum_change_kg_mps, 3, "-".into())?;
    }
    row("stride time [s]", s.stride_time_s, 3, "1.00".into())?;
    row("stride length [m]", s.stride_length_m, 3, "-".into())?;
    row("cadence [steps/min]", s.cadence_steps_per_min, 1, "120.0".into())?;
    outln!("{:<38} {:>10}", "cycles analysed", s.cycles)?;
    outln!("{:<38} {:>10}", "window [s]", format!("{:.1}-{:.1}", s.window_s[0], s.window_s[1]))?;
    print_legs(s)
}

/// Each leg's figures side by side, with their symmetry indices and the swing's clearance.
fn print_legs(s: &Summary) -> std::io::Result<()> {
    let [l, r] = &s.legs;
    let y = &s.symmetry_index_percent;
    outln!()?;
    outln!("{:<38} {:>10} {:>10} {:>10}", "each leg", "left", "right", "SI [%]")?;
    outln!("{:-<71}", "")?;
    let leg = |name: &str, a: f64, b: f64, digits: usize, si: Option<f64>| {
        let si = si.map_or("-".to_string(), |v| format!("{v:+.1}"));
        outln!("{name:<38} {a:>10.digits$} {b:>10.digits$} {si:>10}")
    };
    leg("hip motor power [W]", l.hip_motor_power_w, r.hip_motor_power_w, 2, Some(y.hip_motor_power))?;
    leg("knee motor power [W]", l.knee_motor_power_w, r.knee_motor_power_w, 2, Some(y.knee_motor_power))?;
    leg(
        "ankle power amplification [-]",
        l.figures.ankle_power_amplification,
        r.figures.ankle_power_amplification,
        2,
        Some(y.ankle_power_amplification),
    )?;
    leg(
        "push-off ankle power peak [W]",
        l.figures.positive_ankle_power_peak_w,
        r.figures.positive_ankle_power_peak_w,
        2,
        Some(y.positive_ankle_power_peak),
    )?;
    leg(
        "storage ankle power peak [W]",
        l.figures.negative_ankle_power_peak_w,
        r.figures.negative_ankle_power_peak_w,
        2,
        None,
    )?;
    leg("swing ankle power peak [W]", l.figures.swing_ankle_power_peak_w, r.figures.swing_ankle_power_peak_w, 2, None)?;
    leg("toe-off [% cycle]", l.toe_off_percent, r.toe_off_percent, 1, Some(y.toe_off))?;
    leg("stride time [s]", l.stride_time_s, r.stride_time_s, 3, Some(y.stride_time))?;
    leg(
        "knee flexion at push-off start [deg]",
        l.figures.knee_at_push_off_start_deg,
        r.figures.knee_at_push_off_start_deg,
        1,
        None,
    )?;
    if let (Some(a), Some(b)) = (&l.swing_clearance, &r.swing_clearance) {
        let count = |name: &str, x: usize, y: usize| outln!("{name:<38} {x:>10} {y:>10}");
        count("swing-foot ground contacts", a.contacts, b.contacts)?;
        leg("largest swing-foot force [N]", a.max_force_n, b.max_force_n, 2, None)?;
        count("landing bounces", a.landing_bounces, b.landing_bounces)?;
        if let (Some(at), Some(bt), Some(ah), Some(bh)) =
            (a.min_toe_height_mm(), b.min_toe_height_mm(), a.min_heel_height_mm, b.min_heel_height_mm)
        {
            leg("lowest toe in swing [mm]", at, bt, 2, None)?;
            leg("lowest heel in swing [mm]", ah, bh, 2, None)?;
        }
        if let (Some(a), Some(b)) = (a.min_mid_swing_toe_height_mm, b.min_mid_swing_toe_height_mm) {
            leg("lowest toe in mid-swing [mm]", a, b, 1, None)?;
        }
    }
    Ok(())
}
