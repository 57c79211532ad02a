//! Step-convergence study: walks each configuration at several physics steps and prints speed, cost of
//! transport and their change from each step to the next finer one (`ecowalker figures --table step`
//! prints the README's table of the defaults; this takes other steps, configurations and overrides).
//!
//! cargo run --release -p ecowalker-sweep --example convergence -- \
//!     [STEPS_S=0.001,0.0005,0.00025,0.000125] [CONFIGS=gas-sol,sol,gas] [DURATION_S=120] [NAME=VALUE ...]
//!
//! Extra `NAME=VALUE` arguments are configuration overrides for every walk (as `simulate --set`).
//! The wall time of each walk is printed too (a loaded machine inflates it).
use ecowalker_sweep::convergence;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "-h" || a == "--help") {
        eprintln!("usage: convergence [STEPS_S] [CONFIGS] [DURATION_S] [NAME=VALUE ...]");
        return;
    }
    let list = |i: usize, default: &str| args.get(i).cloned().unwrap_or_else(|| default.to_string());
    let Ok(steps) =
        list(0, "0.001,0.0005,0.00025,0.000125").split(',').map(str::parse::<f64>).collect::<Result<Vec<_>, _>>()
    else {
        eprintln!("error: STEPS_S must be a comma-separated list of seconds");
        std::process::exit(2);
    };
    let configs: Vec<String> = list(1, "gas-sol,sol,gas").split(',').map(String::from).collect();
    let Ok(duration) = list(2, "120").parse::<f64>() else {
        eprintln!("error: DURATION_S must be a number of seconds");
        std::process::exit(2);
    };
    let extra: Vec<String> = args.iter().skip(3).cloned().collect();
    let rows = match convergence::study(&configs, &steps, duration, &extra, 0) {
        Ok(rows) => rows,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    println!("| config | step [ms] | outcome | speed [m/s] | CoT | change to step/2: speed, CoT | wall [s] |");
    println!("|---|---|---|---|---|---|---|");
    let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.4}"));
    for r in rows {
        let change = r.halving_change.map_or("-".into(), |(v, c)| format!("{:.2} %, {:.2} %", 100.0 * v, 100.0 * c));
        println!(
            "| {} | {:.4} | {} | {} | {} | {change} | {:.2} |",
            r.config,
            r.dt_s * 1e3,
            r.outcome,
            show(r.speed_mps),
            show(r.cot_total),
            r.wall_s
        );
    }
}
