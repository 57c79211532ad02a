use ecowalker_model::{presets, simulate};
fn main() {
    let name = std::env::args().nth(1).unwrap_or("gas-sol".into());
    let sets: Vec<String> = std::env::args().skip(2).collect();
    let c = presets::apply_overrides(&presets::preset(&name).unwrap(), &sets).unwrap();
    let t0 = std::time::Instant::now();
    let run = simulate::run(&c, c.protocol.duration_s, true, &mut |_| {});
    let el = t0.elapsed();
    let r = &run.recording;
    let t = r.get("time_s").unwrap(); let x = r.get("trunk_x_m").unwrap(); let z = r.get("trunk_z_m").unwrap();
    let la = r.get("left_ankle_angle_rad").unwrap(); let lk = r.get("left_knee_angle_rad").unwrap();
    let lh = r.get("left_hip_angle_rad").unwrap(); let lt = r.get("left_toe_angle_rad").unwrap();
    let gz = r.get("left_grf_z_n").unwrap(); let p = r.get("total_electrical_power_w").unwrap();
    println!("outcome {:?} wall {:?} rows {}", run.outcome, el, r.len());
    let n = r.len();
    let step = (n / 40).max(1);
    for i in (0..n).step_by(step) {
        println!("t {:6.2} x {:7.3} z {:6.3} hip {:6.1} knee {:6.1} ankle {:6.1} toe {:5.1} grfz {:6.1} P {:6.1}", t[i], x[i], z[i], lh[i].to_degrees(), lk[i].to_degrees(), la[i].to_degrees(), lt[i].to_degrees(), gz[i], p[i]);
    }
    if n > 2000 { let i0 = n - 1000; println!("speed last 1s {:.3}", (x[n-1]-x[i0])/(t[n-1]-t[i0])); }
}
