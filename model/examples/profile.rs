//! The closed loop of the paper's protocol without a recording, for profilers: the bench's "closed
//! loop" alone, in a small binary.
//!
//! cargo build --release -p ecowalker-model --example profile
//! valgrind --tool=callgrind target/release/examples/profile 1 10     # REPEATS DURATION_S [CONFIG]
//! perf record target/release/examples/profile 5

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize, default: f64| -> Result<f64, String> {
        args.get(i).map_or(Ok(default), |s| s.parse().map_err(|_| format!("not a number: {s}")))
    };
    let repeats = number(0, 5.0)?.max(1.0) as usize;
    let duration = number(1, 120.0)?;
    let name = args.get(2).map_or("gas-sol", String::as_str);
    let config = ecowalker_model::presets::preset(name).map_err(|e| e.to_string())?;
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let t = std::time::Instant::now();
        let walk = ecowalker_model::simulate::run(&config, duration, false, &mut |_, _| {});
        best = best.min(t.elapsed().as_secs_f64());
        std::hint::black_box(walk);
    }
    println!("{name}: {duration} s walked in {best:.4} s wall (best of {repeats})");
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("profile: {e}");
        std::process::exit(2);
    }
}
