//! The summary panel: the paper's measures of each run beside the paper's values (markdown).

use ecowalker_model::analysis::Summary;
use ecowalker_model::paper;
use rerun::RecordingStream;

use crate::{ViewerError, paths};

/// One run's line in the summary.
pub struct Line<'a> {
    pub run: &'a str,
    pub config: &'a str,
    pub summary: Option<&'a Summary>,
    pub note: Option<String>,
}

pub fn markdown(lines: &[Line]) -> String {
    let mut md = String::from(
        "# EcoWalker\n\n| run | speed [m/s] | CoT total | CoT net | ankle power amplification | power [W] | cycles |\n|---|---|---|---|---|---|---|\n",
    );
    for l in lines {
        match l.summary {
            Some(s) => md.push_str(&format!(
                "| {} | {:.3} | {:.2} | {:.2} | {:.2} | {:.1} | {} |\n",
                l.run, s.speed_mps, s.cot_total, s.cot_net, s.ankle_power_amplification, s.mean_power_w, s.cycles
            )),
            None => md.push_str(&format!("| {} | - | - | - | - | - | 0 |\n", l.run)),
        }
        if let Some(p) = paper::results(l.config) {
            md.push_str(&format!(
                "| *paper {}* | {:.2} | {:.2} | {:.2} | {:.2} | {:.0} | 100 |\n",
                l.config, p.speed_mps, p.cot_total, p.cot_net, p.ankle_power_amplification, p.total_power_w
            ));
        }
    }
    let human: Vec<_> = lines.iter().filter_map(|l| Some((l.run, l.summary?.human_likeness?))).collect();
    if !human.is_empty() {
        md.push_str(
            "\n## Beside the human reference (gray)\n\n| run | human-likeness error | hip / knee / ankle RMS [deg] | ankle power RMS [W/kg] | stance loop overlap |\n|---|---|---|---|---|\n",
        );
        for (run, h) in human {
            md.push_str(&format!(
                "| {run} | {:.3} | {:.1} / {:.1} / {:.1} | {:.2} | {:.2} |\n",
                h.error, h.hip_rms_deg, h.knee_rms_deg, h.ankle_rms_deg, h.ankle_power_rms_w_per_kg, h.phase_overlap
            ));
        }
    }
    for l in lines {
        if let Some(n) = &l.note {
            md.push_str(&format!("\n**{}**: {n}\n", l.run));
        }
    }
    md
}

pub fn log(rec: &RecordingStream, lines: &[Line]) -> Result<(), ViewerError> {
    rec.log_static(paths::SUMMARY, &rerun::TextDocument::from_markdown(markdown(lines)))?;
    Ok(())
}
