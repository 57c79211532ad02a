//! The README's Results table: the walks of the three paper configurations under the paper's
//! protocol beside the paper's Table IV. Each figure is printed to the digits the table shows, so a
//! committed table is stale exactly when a figure has moved by more than its last digit's rounding.

use anyhow::{Context, Result};
use ecowalker_model::analysis::Summary;
use ecowalker_model::{paper, presets};
use ecowalker_sweep::evaluate::{Evaluation, PointOutcome};

const CONFIGS: [&str; 3] = ["gas-sol", "sol", "gas"];

/// The three configurations' walks (each walked once per `figures` run, in parallel).
fn walks() -> Result<Vec<Evaluation>> {
    let walks: Vec<Result<Evaluation>> = std::thread::scope(|s| {
        CONFIGS
            .map(|c| s.spawn(move || super::paper_walks::preset(c)))
            .map(|h| h.join().expect("a walk panicked"))
            .into()
    });
    walks.into_iter().collect()
}

/// A row of the table: its name, the figure, its digits, and the paper's value with its digits.
type Figure = (&'static str, fn(&Summary) -> f64, usize, Option<(fn(&paper::PaperResults) -> f64, usize)>);

/// The figures of the results table, each with its digits and the paper's value where it has one.
const FIGURES: [Figure; 12] = [
    ("walking speed [m/s]", |s| s.speed_mps, 3, Some((|p| p.speed_mps, 2))),
    ("total positive-power CoT", |s| s.cot_total, 2, Some((|p| p.cot_total, 2))),
    ("net positive-power CoT", |s| s.cot_net, 2, Some((|p| p.cot_net, 2))),
    (
        "ankle power amplification (push-off / storage)",
        |s| s.ankle_power_amplification,
        2,
        Some((|p| p.ankle_power_amplification, 2)),
    ),
    ("total power [W]", |s| s.mean_power_w, 1, Some((|p| p.total_power_w, 0))),
    (
        "push-off ankle power peak [% cycle]",
        |s| s.positive_ankle_power_peak_percent,
        0,
        Some((|p| p.positive_peak_percent, 1)),
    ),
    (
        "storage ankle power peak [% cycle]",
        |s| s.negative_ankle_power_peak_percent,
        0,
        Some((|p| p.negative_peak_percent, 1)),
    ),
    ("swing ankle power peak [W] (reported apart)", |s| s.swing_ankle_power_peak_w, 2, None),
    ("toe-off [% cycle]", |s| s.toe_off_percent, 0, None),
    (
        "knee flexion at push-off start [deg]",
        |s| s.knee_at_push_off_start_deg,
        1,
        Some((|p| p.knee_at_push_off_start_deg, 0)),
    ),
    (
        "ankle DF as the knee starts flexing [deg]",
        |s| s.ankle_at_knee_flexion_start_deg,
        1,
        Some((|p| p.ankle_at_knee_flexion_start_deg, 0)),
    ),
    ("stride time [s]", |s| s.stride_time_s, 3, None),
];

/// The Markdown table: one row per figure, each configuration's value beside the paper's.
pub fn table() -> Result<String> {
    let walks = walks()?;
    let duration = presets::preset(CONFIGS[0])?.protocol.duration_s;
    let mut t = String::new();
    let mut row = |cells: Vec<String>| {
        t.push_str("| ");
        t.push_str(&cells.join(" | "));
        t.push_str(" |\n");
    };
    let mut head = vec![format!("{duration:.0} s walk, after the protocol's transient")];
    for c in CONFIGS {
        head.push(c.to_uppercase().replace('-', "+"));
        head.push("paper".into());
    }
    row(head);
    row(vec!["---".into(); 7]);
    let mut walked = vec![format!("walks {duration:.0} s")];
    for w in &walks {
        let t = w.fall_time_s.unwrap_or(f64::NAN);
        walked.push(match w.outcome {
            PointOutcome::Walked => "yes".into(),
            PointOutcome::Fell => format!("no: fell at {t:.1} s"),
            PointOutcome::Diverged => format!("no: diverged at {t:.1} s"),
            PointOutcome::NoGait => "yes, but no gait".into(),
        });
        walked.push(String::new());
    }
    row(walked);
    for (name, get, digits, paper_value) in FIGURES {
        let mut cells = vec![name.to_string()];
        for (c, w) in CONFIGS.iter().zip(&walks) {
            cells.push(w.summary.as_ref().map_or("-".into(), |s| format!("{:.*}", digits, get(s))));
            let p = paper::results(c).zip(paper_value).map(|(p, (f, d))| format!("{:.*}", d, f(&p)));
            cells.push(p.unwrap_or_default());
        }
        row(cells);
    }
    let mut contacts = vec!["swing-foot ground contacts / swings (both legs)".to_string()];
    let mut hips = vec!["hip motor power left / right [W]".to_string()];
    for w in &walks {
        let s = w.summary.as_ref();
        contacts.push(
            s.and_then(|s| s.swing_clearance.as_ref()).map_or("-".into(), |c| format!("{} / {}", c.contacts, c.swings)),
        );
        contacts.push(String::new());
        hips.push(s.map_or("-".into(), |s| {
            format!("{:.2} / {:.2}", s.legs[0].hip_motor_power_w, s.legs[1].hip_motor_power_w)
        }));
        hips.push(String::new());
    }
    row(contacts);
    row(hips);
    Ok(t)
}

/// The README's Table IV comparison: each of the table's 15 numbers (speed, total and net CoT,
/// amplification, total power of the three configurations) beside the paper's, with its error, the
/// count within 15 % (the twin issue's target: 12), and how far apart the CoTs of GAS+SOL and SOL are.
pub fn table_iv() -> Result<String> {
    let walks = walks()?;
    type Number = (&'static str, fn(&Summary) -> f64, fn(&paper::PaperResults) -> f64, usize);
    let numbers: [Number; 5] = [
        ("walking speed [m/s]", |s| s.speed_mps, |p| p.speed_mps, 3),
        ("total positive-power CoT", |s| s.cot_total, |p| p.cot_total, 2),
        ("net positive-power CoT", |s| s.cot_net, |p| p.cot_net, 2),
        ("ankle power amplification", |s| s.ankle_power_amplification, |p| p.ankle_power_amplification, 2),
        ("total power [W]", |s| s.mean_power_w, |p| p.total_power_w, 1),
    ];
    let mut t = String::from(
        "| configuration | Table IV figure | model | paper | error | within 15 % |\n|---|---|---|---|---|---|\n",
    );
    let mut within = 0;
    for (c, w) in CONFIGS.iter().zip(&walks) {
        let p = paper::results(c).with_context(|| format!("the paper's results of {c}"))?;
        for (name, model, paper_value, digits) in numbers {
            let (m, pv) = (w.summary.as_ref().map(model), paper_value(&p));
            let error = m.map(|m| 100.0 * (m - pv) / pv);
            let ok = error.is_some_and(|e| e.abs() <= 15.0);
            within += usize::from(ok);
            t.push_str(&format!(
                "| {} | {name} | {} | {pv} | {} | {} |\n",
                c.to_uppercase().replace('-', "+"),
                m.map_or("fell".into(), |m| format!("{m:.digits$}")),
                error.map_or("-".into(), |e| format!("{e:+.0} %")),
                if ok { "yes" } else { "no" },
            ));
        }
    }
    t.push_str(&format!("| all | within 15 % of the paper's | {within} of 15 | | | |\n"));
    let cot = |i: usize| walks[i].summary.as_ref().map(|s| s.cot_total);
    if let (Some(a), Some(b)) = (cot(0), cot(1)) {
        t.push_str(&format!(
            "| GAS+SOL, SOL | total CoT apart (paper: 2 %, target: within 5 %) | {:.0} % | | | {} |\n",
            100.0 * (a - b).abs() / a.min(b),
            if (a - b).abs() / a.min(b) <= 0.05 { "yes" } else { "no" }
        ));
    }
    Ok(t)
}
