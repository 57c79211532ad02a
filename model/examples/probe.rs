use ecowalker_model::{presets, simulate};
fn main() {
    let name = std::env::args().nth(1).unwrap_or("gas-sol".into());
    let sets: Vec<String> = std::env::args().skip(2).collect();
    let c = presets::apply_overrides(&presets::preset(&name).unwrap(), &sets).unwrap();
    let t0 = std::time::Instant::now();
    let run = simulate::run(&c, c.protocol.duration_s, true, &mut |_, _| {});
    let el = t0.elapsed();
    let r = &run.recording;
    let t = r.get("time_s").unwrap();
    let x = r.get("trunk_x_m").unwrap();
    let z = r.get("trunk_z_m").unwrap();
    let la = r.get("left_ankle_angle_rad").unwrap();
    let lk = r.get("left_knee_angle_rad").unwrap();
    let lh = r.get("left_hip_angle_rad").unwrap();
    let lt = r.get("left_toe_angle_rad").unwrap();
    let gz = r.get("left_grf_z_n").unwrap();
    let hr = r.get("left_hip_reference_rad").unwrap();
    let kr = r.get("left_knee_reference_rad").unwrap();
    let hc = r.get("left_hip_current_a").unwrap();
    let kc = r.get("left_knee_current_a").unwrap();
    let gx = r.get("left_grf_x_n").unwrap();
    let p = r.get("total_electrical_power_w").unwrap();
    println!("outcome {:?} wall {:?} rows {}", run.outcome, el, r.len());
    let n = r.len();
    let step: usize = std::env::var("STEP").ok().and_then(|v| v.parse().ok()).unwrap_or((n / 40).max(1));
    for i in (0..n).step_by(step) {
        println!(
            "t {:6.2} x {:7.3} z {:6.3} hip {:6.1}/{:6.1} {:5.1}A knee {:6.1}/{:6.1} {:5.1}A ankle {:6.1} toe {:5.1} grf {:6.1} {:6.1} P {:6.1}",
            t[i],
            x[i],
            z[i],
            lh[i].to_degrees(),
            hr[i].to_degrees(),
            hc[i],
            lk[i].to_degrees(),
            kr[i].to_degrees(),
            kc[i],
            la[i].to_degrees(),
            lt[i].to_degrees(),
            gx[i],
            gz[i],
            p[i]
        );
    }
    if n > 2000 {
        let i0 = n - 1000;
        println!("speed last 1s {:.3}", (x[n - 1] - x[i0]) / (t[n - 1] - t[i0]));
    }
}
