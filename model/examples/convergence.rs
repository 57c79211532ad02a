//! Step-convergence study: walks each configuration at several physics steps and prints speed, cost of
//! transport and their change from each step to the next finer one (the README's evidence for the step).
//!
//! cargo run --release -p ecowalker-model --example convergence -- \
//!     [STEPS_S=0.001,0.0005,0.00025,0.000125] [CONFIGS=gas-sol,sol,gas] [DURATION_S=120] [NAME=VALUE ...]
//!
//! Extra `NAME=VALUE` arguments are configuration overrides for every walk (as `simulate --set`).
//! The walks run on two threads; the wall time of each is printed too (a loaded machine inflates it).
use ecowalker_model::{Model, Recording, analysis, presets, simulate};

struct Row {
    name: String,
    dt: f64,
    outcome: &'static str,
    summary: Option<analysis::Summary>,
    wall_s: f64,
}

fn walk(name: &str, dt: f64, duration: f64, extra: &[String]) -> Result<Row, String> {
    let base = presets::preset(name).map_err(|e| e.to_string())?;
    let mut sets = vec![format!("protocol.physics_dt_s={dt}"), format!("protocol.duration_s={duration}")];
    sets.extend(extra.iter().cloned());
    let c = presets::apply_overrides(&base, &sets).map_err(|e| e.to_string())?;
    let t0 = std::time::Instant::now();
    let run = simulate::run_into(&c, duration, Recording::with_columns(analysis::read_columns()), &mut |_, _| {});
    let wall_s = t0.elapsed().as_secs_f64();
    let summary =
        analysis::analyze(&run.recording, &Model::from_config(&c), c.protocol.transient_s).ok().map(|a| a.summary);
    Ok(Row { name: name.to_string(), dt, outcome: run.outcome.name(), summary, wall_s })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "-h" || a == "--help") {
        eprintln!("usage: convergence [STEPS_S] [CONFIGS] [DURATION_S] [NAME=VALUE ...]");
        return;
    }
    let list = |i: usize, default: &str| args.get(i).cloned().unwrap_or_else(|| default.to_string());
    let steps: Result<Vec<f64>, _> =
        list(0, "0.001,0.0005,0.00025,0.000125").split(',').map(str::parse::<f64>).collect();
    let Ok(mut steps) = steps else {
        eprintln!("error: STEPS_S must be a comma-separated list of seconds");
        std::process::exit(2);
    };
    steps.sort_by(|a, b| b.total_cmp(a));
    let configs = list(1, "gas-sol,sol,gas");
    let Ok(duration) = list(2, "120").parse::<f64>() else {
        eprintln!("error: DURATION_S must be a number of seconds");
        std::process::exit(2);
    };
    let extra: Vec<String> = args.iter().skip(3).cloned().collect();
    let cases: Vec<(&str, f64)> = configs.split(',').flat_map(|n| steps.iter().map(move |&d| (n, d))).collect();
    let results: Vec<Result<Row, String>> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..2)
            .map(|w| {
                let (cases, extra) = (&cases, &extra);
                s.spawn(move || {
                    cases.iter().skip(w).step_by(2).map(|&(n, dt)| walk(n, dt, duration, extra)).collect::<Vec<_>>()
                })
            })
            .collect();
        workers.into_iter().flat_map(|h| h.join().expect("a walk panicked")).collect()
    });
    let mut rows = Vec::new();
    for r in results {
        match r {
            Ok(row) => rows.push(row),
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(2);
            }
        }
    }
    println!("| config | step [ms] | outcome | speed [m/s] | CoT | change to step/2: speed, CoT | wall [s] |");
    println!("|---|---|---|---|---|---|---|");
    for (n, _) in cases.iter().filter(|(_, d)| *d == steps[0]) {
        let mine: Vec<&Row> = steps.iter().filter_map(|&d| rows.iter().find(|r| r.name == *n && r.dt == d)).collect();
        for (k, r) in mine.iter().enumerate() {
            let (v, c) = r.summary.as_ref().map_or((f64::NAN, f64::NAN), |s| (s.speed_mps, s.cot_total));
            let change = match mine.get(k + 1).and_then(|f| f.summary.as_ref()) {
                Some(f) if r.summary.is_some() && mine[k + 1].dt * 2.0 == r.dt => {
                    format!(
                        "{:.2} %, {:.2} %",
                        100.0 * (v / f.speed_mps - 1.0).abs(),
                        100.0 * (c / f.cot_total - 1.0).abs()
                    )
                }
                _ => "-".into(),
            };
            println!("| {n} | {:.4} | {} | {v:.4} | {c:.4} | {change} | {:.2} |", r.dt * 1e3, r.outcome, r.wall_s);
        }
    }
}
