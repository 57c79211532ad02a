//! Exploration aid: walks each configuration at three physics steps and prints speed and motor power.
use ecowalker_model::{Model, analysis, presets, simulate};
fn main() {
    let sets: Vec<String> = std::env::args().skip(1).collect();
    let dur: f64 = std::env::var("DUR").ok().and_then(|v| v.parse().ok()).unwrap_or(60.0);
    let cases: Vec<(&str, f64)> =
        ["gas-sol", "sol", "gas"].iter().flat_map(|n| [0.001, 0.0005, 0.00025].map(|d| (*n, d))).collect();
    let results: Vec<String> = std::thread::scope(|s| {
        let hs: Vec<_> = cases.chunks(cases.len().div_ceil(2)).map(|chunk| { let sets = sets.clone(); s.spawn(move || chunk.iter().map(|(n, dt)| {
            let mut all = sets.clone(); all.push(format!("protocol.physics_dt_s={dt}"));
            let c = match presets::apply_overrides(&presets::preset(n).unwrap(), &all) { Ok(c) => c, Err(e) => return format!("{e}") };
            let run = simulate::run(&c, dur, true, &mut |_, _| {});
            let m = Model::from_config(&c);
            match analysis::analyze(&run.recording, &m, 20.0) {
                Ok(a) => format!("{n:8} dt {dt:.5} {:8} v {:.3} cot {:.2} amp {:.2} Pm {:.1} pk+ {:.0}% pk- {:.0}% to {:.0}%", run.outcome.name(), a.summary.speed_mps, a.summary.cot_total, a.summary.ankle_power_amplification, a.summary.mean_motor_power_w, a.summary.positive_ankle_power_peak_percent, a.summary.negative_ankle_power_peak_percent, a.summary.toe_off_percent),
                Err(e) => format!("{n:8} dt {dt:.5} {:8} t {:.1} {e}", run.outcome.name(), run.recording.len() as f64 / 1000.0),
            }
        }).collect::<Vec<_>>()) }).collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    for r in results {
        println!("{r}");
    }
}
