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

/// A row of the table: one of the paper's figures (`paper::FIGURES`' key, its model and paper
/// values and digits from there) under the table's own name, or a figure of the model's alone.
enum Row {
    Paper(&'static str, &'static str),
    Model(&'static str, fn(&Summary) -> f64, usize),
}

/// The rows of the results table.
const ROWS: [Row; 12] = [
    Row::Paper("walking speed [m/s]", "speed_mps"),
    Row::Paper("total positive-power CoT", "cot_total"),
    Row::Paper("net positive-power CoT", "cot_net"),
    Row::Paper("ankle power amplification (push-off / storage)", "ankle_power_amplification"),
    Row::Paper("total power [W]", "mean_power_w"),
    Row::Paper("push-off ankle power peak [% cycle]", "positive_ankle_power_peak_percent"),
    Row::Paper("storage ankle power peak [% cycle]", "negative_ankle_power_peak_percent"),
    Row::Model("swing ankle power peak [W] (reported apart)", |s| s.swing_ankle_power_peak_w, 2),
    Row::Model("toe-off [% cycle]", |s| s.toe_off_percent, 0),
    Row::Paper("knee flexion at push-off start [deg]", "knee_at_push_off_start_deg"),
    Row::Paper("ankle DF as the knee starts flexing [deg]", "ankle_at_knee_flexion_start_deg"),
    Row::Model("stride time [s]", |s| s.stride_time_s, 3),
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
    for r in &ROWS {
        let (name, get, digits, stated) = match r {
            Row::Paper(name, key) => {
                let f = paper::figure(key).with_context(|| format!("no paper figure {key}"))?;
                (*name, f.model, f.model_digits, Some(f))
            }
            Row::Model(name, get, digits) => (*name, *get, *digits, None),
        };
        let mut cells = vec![name.to_string()];
        for (c, w) in CONFIGS.iter().zip(&walks) {
            cells.push(w.summary.as_ref().map_or("-".into(), |s| format!("{:.*}", digits, get(s))));
            let p = paper::results(c).zip(stated).map(|(p, f)| format!("{:.*}", f.digits, (f.paper)(&p)));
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
    let mut t = String::from(
        "| configuration | Table IV figure | model | paper | error | within 15 % |\n|---|---|---|---|---|---|\n",
    );
    let mut within = 0;
    for (c, w) in CONFIGS.iter().zip(&walks) {
        let p = paper::results(c).with_context(|| format!("the paper's results of {c}"))?;
        for f in &paper::FIGURES[..paper::TABLE_IV] {
            let (name, digits) = (f.label, f.model_digits);
            let (m, pv) = (w.summary.as_ref().map(f.model), (f.paper)(&p));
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
