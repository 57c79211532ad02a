//! Profiling loop (temporary).
fn main() {
    let config = ecowalker_model::presets::preset("gas-sol").unwrap();
    let n: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(5);
    let d: f64 = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(120.0);
    let mut best = f64::INFINITY;
    for _ in 0..n {
        let t = std::time::Instant::now();
        let r = ecowalker_model::simulate::run(&config, d, false, &mut |_, _| {});
        let e = t.elapsed().as_secs_f64();
        best = best.min(e);
        std::hint::black_box(r);
    }
    println!("best {best:.4} s");
}
