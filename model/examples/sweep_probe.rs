use ecowalker_model::{presets, simulate};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = &args[0];
    let key = &args[1];
    let vals: Vec<f64> = args[2].split(',').map(|v| v.parse().unwrap()).collect();
    let extra: Vec<String> = args[3..].to_vec();
    for v in vals {
        let mut sets = extra.clone();
        sets.push(format!("{key}={v}"));
        sets.push("protocol.duration_s=30".into());
        let c = presets::apply_overrides(&presets::preset(name).unwrap(), &sets).unwrap();
        let run = simulate::run(&c, 30.0, true, &mut |_, _| {});
        let r = &run.recording;
        let t = r.get("time_s").unwrap();
        let x = r.get("trunk_x_m").unwrap();
        let z = r.get("trunk_z_m").unwrap();
        let n = r.len();
        let i0 = n.saturating_sub(10000);
        let mut pm = 0.0;
        for m in ["left_hip", "left_knee", "right_hip", "right_knee"] {
            let p = r.get(&format!("{m}_electrical_power_w")).unwrap();
            pm += p[i0..].iter().map(|v| v.max(0.0)).sum::<f64>() / (n - i0) as f64;
        }
        let zmin = z[i0..].iter().cloned().fold(f64::MAX, f64::min);
        let speed = if n > 1 { (x[n - 1] - x[i0]) / (t[n - 1] - t[i0]) } else { f64::NAN };
        println!("{key}={v:7.3} {:9} speed {speed:6.3} motorP {pm:6.2} W zmin {zmin:.3}", run.outcome.name());
    }
}
