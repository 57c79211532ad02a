//! Random search over the *assumed* physical parameters (never the paper's values, never the CPG),
//! scoring how robustly all three configurations walk and how close their speeds are to the paper's.
//! This is how the assumed defaults in `configs/*.json` were chosen; see docs/calibration.md.
//!
//! cargo run --release -p ecowalker-model --example calibrate -- CANDIDATES SEED
use ecowalker_model::{Model, analysis, paper, presets, simulate};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

const DUR: f64 = 40.0;

/// Score of one parameter set (lower is better): falls dominate; then the paper's criteria.
fn evaluate(sets: &[String]) -> (f64, Vec<String>) {
    let names = ["gas-sol", "sol", "gas"];
    let cases: Vec<(usize, f64)> = (0..3).flat_map(|n| [0.001, 0.0005, 0.00025].map(|d| (n, d))).collect();
    let res: Vec<(usize, Option<[f64; 3]>, String)> = std::thread::scope(|s| {
        let hs: Vec<_> = cases
            .chunks(cases.len().div_ceil(2))
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .map(|&(n, dt)| {
                            let name = names[n];
                            let mut all = sets.to_vec();
                            all.push(format!("protocol.physics_dt_s={dt}"));
                            let Ok(c) = presets::apply_overrides(&presets::preset(name).unwrap(), &all) else {
                                return (n, None, "bad".into());
                            };
                            let run = simulate::run(&c, DUR, true, &mut |_, _| {});
                            match (run.outcome.fell(), analysis::analyze(&run.recording, &Model::from_config(&c), 20.0))
                            {
                                (false, Ok(a)) => {
                                    let m =
                                        [a.summary.speed_mps, a.summary.cot_total, a.summary.ankle_power_amplification];
                                    (
                                        n,
                                        Some(m),
                                        format!(
                                            "{name}@{dt}: v {:.3} cot {:.2} amp {:.2} Pm {:.1}",
                                            m[0], m[1], m[2], a.summary.mean_motor_power_w
                                        ),
                                    )
                                }
                                _ => (
                                    n,
                                    None,
                                    format!("{name}@{dt}: fell at {:.1}", run.recording.len() as f64 / 1000.0),
                                ),
                            }
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let mut score = 0.0;
    let mut mean = [[0.0; 3]; 3];
    for n in 0..3 {
        let ok: Vec<[f64; 3]> = res.iter().filter(|r| r.0 == n).filter_map(|r| r.1).collect();
        score += 5.0 * (3 - ok.len()) as f64;
        if ok.is_empty() {
            mean[n] = [0.0, 99.0, 1.0];
            continue;
        }
        for k in 0..3 {
            mean[n][k] = ok.iter().map(|m| m[k]).sum::<f64>() / ok.len() as f64;
        }
        let p = paper::results(names[n]).unwrap();
        let spread = ok.iter().map(|m| (m[0] - mean[n][0]).abs()).fold(0.0, f64::max) / mean[n][0].abs().max(0.05);
        score += (mean[n][0] / p.speed_mps - 1.0).abs()
            + 0.5 * (mean[n][1] / p.cot_total).abs().max(1e-3).ln().abs()
            + 5.0 * spread;
        let amp = mean[n][2];
        score += if n == 2 { (amp - 0.9).max(0.0) } else { (1.1 - amp).max(0.0) };
    }
    if !(mean[1][0] >= mean[0][0] && mean[0][0] > mean[2][0]) {
        score += 1.0;
    }
    if !(mean[2][1] > mean[0][1] && mean[2][1] > mean[1][1]) {
        score += 1.0;
    }
    (score, res.into_iter().map(|r| r.2).collect())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|v| v.parse().ok()).unwrap_or(50);
    let mut rng = Rng(args.get(1).and_then(|v| v.parse().ok()).unwrap_or(1));
    let base: Vec<String> = args.iter().skip(2).cloned().collect();
    let mut best = (f64::INFINITY, Vec::new());
    if !base.is_empty() {
        let (score, detail) = evaluate(&base);
        println!("base score {score:.3}\n  {}", detail.join("\n  "));
        best = (score, base.clone());
    }
    for i in 0..n {
        let sets: Vec<String> = if !base.is_empty() {
            // Local search: perturb the best so far by up to +-15 % (pitch by +-2 deg).
            best.1
                .iter()
                .map(|kv| {
                    let (k, v) = kv.split_once('=').unwrap();
                    let v: f64 = v.parse().unwrap();
                    let nv =
                        if k.ends_with("pitch_deg") { v + rng.range(-2.0, 2.0) } else { v * rng.range(0.85, 1.15) };
                    // Shortest exact form: a fixed number of decimals would round tiny values (a rotor inertia of 7e-6).
                    format!("{k}={nv}")
                })
                .collect()
        } else {
            vec![
                format!("body.trunk_pitch_deg={:.2}", rng.range(-5.0, 15.0)),
                format!("body.thigh_com_fraction={:.3}", rng.range(0.15, 0.5)),
                format!("contact.friction_coefficient={:.3}", rng.range(0.3, 1.0)),
                format!("contact.stiffness_n_per_m={:.0}", rng.range(1e4, 8e4)),
                format!("contact.damping_ns_per_m={:.1}", rng.range(50.0, 400.0)),
                format!("springs.toe_tendon_r_ankle_m={:.4}", rng.range(0.0, 0.015)),
                format!("body.boom_mass_x_kg={:.3}", rng.range(0.0, 1.5)),
                format!("body.boom_friction_x_ns_per_m={:.3}", rng.range(0.0, 3.0)),
                format!("controller.startup_ramp_s={:.2}", rng.range(2.0, 10.0)),
                format!("stops.actuated_joint_damping_nms_per_rad={:.4}", rng.range(0.0, 0.05)),
                format!("motor.rotor_inertia_kgm2={:.2e}", rng.range(3e-6, 2e-5)),
                format!("stops.stiffness_nm_per_rad={:.1}", rng.range(30.0, 300.0)),
                format!("body.toe_mass_fraction={:.3}", rng.range(0.1, 0.4)),
            ]
        };
        let (score, detail) = evaluate(&sets);
        if score < best.0 {
            println!("#{i} score {score:.3}\n  sets: {}\n  {}", sets.join(" "), detail.join("\n  "));
            best = (score, sets);
        } else {
            println!("#{i} score {score:.3}");
        }
    }
}
