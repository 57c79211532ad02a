//! The robustness set of a configuration: does it walk the paper's protocol (a) at every friction
//! coefficient from 0.5 to 1.2, (b) from seeded perturbed starts, (c) with each assumed parameter
//! moved by -10 % and +10 %, one at a time, (d) at 0.25 ms and 1 ms physics steps? Each case is one
//! walk of the configuration's protocol with a few overrides; a case *walks* when it does not fall,
//! shows a gait, moves forward, and its swing feet do not touch the ground.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use ecowalker_model::{Config, key_path, keys, presets};

use crate::evaluate::evaluate;

/// The assumed physical parameters: the keys of origin *assumed* or *calibrated*, without the start
/// state, which (b) perturbs, and without the PD gains, whose values are the paper's and only their
/// unit is assumed. In the configuration's order.
pub fn assumed_parameters() -> Vec<&'static str> {
    keys::all::<Config>()
        .iter()
        .filter(|k| k.origin.is_assumed())
        .map(|k| k.path)
        .filter(|k| !k.contains("initial_") && !k.contains("_kp_") && !k.contains("_kd_"))
        .collect()
}

/// Which part of the set a case belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    Friction,
    Start,
    Parameter,
    Step,
}

impl Family {
    pub const ALL: [Family; 4] = [Family::Friction, Family::Start, Family::Parameter, Family::Step];

    pub fn name(self) -> &'static str {
        match self {
            Family::Friction => "friction 0.5-1.2",
            Family::Start => "perturbed starts",
            Family::Parameter => "assumed parameters -10 %/+10 %",
            Family::Step => "physics steps 0.25 / 1 ms",
        }
    }
}

/// One walk of the set: the overrides that make it (`key=value`, as `simulate --set`).
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    pub family: Family,
    pub label: String,
    pub sets: Vec<String>,
}

/// How big a set to build.
#[derive(Debug, Clone, Copy)]
pub struct SetOptions {
    /// Perturbed starts.
    pub starts: usize,
    pub seed: u64,
    /// The subset a test runs in under a minute: three friction values, three starts, the two
    /// steps, and the parameters named in `quick_parameters`.
    pub quick: bool,
}

impl Default for SetOptions {
    fn default() -> Self {
        SetOptions { starts: 20, seed: 1, quick: false }
    }
}

fn number(x: f64) -> String {
    // Shortest representation that reads back as the same f64.
    format!("{x:?}")
}

/// Start `k` (from 0) of seed `seed` perturbed from `base`'s: both CPG phases by up to +-0.1 cycle,
/// a push of up to +-0.2 m/s, both ankles by up to +-5 deg (uniform), rounded so that the listed
/// start is the one walked. The overrides, as (key, value). `ecowalker tune` draws its perturbed
/// starts from here too, with its own seed.
pub fn perturbed_start(base: &Config, seed: u64, k: usize) -> [(&'static str, f64); 4] {
    let (c, p) = (&base.controller, &base.protocol);
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (0x9e37_79b9_7f4a_7c15u64.wrapping_mul(k as u64 + 1)));
    let left = c.left_initial_phase_cycles + rng.random_range(-0.1..0.1);
    let right = c.right_initial_phase_cycles + rng.random_range(-0.1..0.1);
    let speed = p.initial_speed_mps + rng.random_range(-0.2..0.2);
    let ankle = p.initial_ankle_deg + rng.random_range(-5.0..5.0);
    let r = |x: f64, d: i32| (x * 10f64.powi(d)).round() / 10f64.powi(d);
    [
        (key_path!(controller.left_initial_phase_cycles), r(left.rem_euclid(1.0), 4)),
        (key_path!(controller.right_initial_phase_cycles), r(right.rem_euclid(1.0), 4)),
        (key_path!(protocol.initial_speed_mps), r(speed, 4)),
        (key_path!(protocol.initial_ankle_deg), r(ankle, 3)),
    ]
}

/// The cases of `base`'s set. Parameters whose value is 0 are not moved (-10 % of 0 is 0).
pub fn cases(base: &Config, o: &SetOptions) -> Result<Vec<Case>, String> {
    let mut out = Vec::new();
    let frictions: Vec<f64> =
        if o.quick { vec![0.5, 0.8, 1.2] } else { (0..15).map(|k| (50 + 5 * k) as f64 / 100.0).collect() };
    for mu in frictions {
        out.push(Case {
            family: Family::Friction,
            label: format!("mu = {mu:.2}"),
            sets: vec![format!("contact.friction_coefficient={}", number(mu))],
        });
    }
    for k in 0..if o.quick { o.starts.min(3) } else { o.starts } {
        let start = perturbed_start(base, o.seed, k);
        let [(_, left), (_, right), (_, speed), (_, ankle)] = start;
        out.push(Case {
            family: Family::Start,
            label: format!("phases {left:.4}/{right:.4} cycles, push {speed:+.4} m/s, ankles {ankle:+.3} deg"),
            sets: start.iter().map(|(key, v)| format!("{key}={}", number(*v))).collect(),
        });
    }
    let assumed = assumed_parameters();
    let parameters: &[&str] = if o.quick { &QUICK_PARAMETERS } else { &assumed };
    for key in parameters {
        let value = keys::get(base, key).map_err(|e| e.to_string())?;
        if value == 0.0 {
            continue;
        }
        for (sign, factor) in [("-10 %", 0.9), ("+10 %", 1.1)] {
            out.push(Case {
                family: Family::Parameter,
                label: format!("{key} {sign} ({})", number(value * factor)),
                sets: vec![format!("{key}={}", number(value * factor))],
            });
        }
    }
    for dt in [0.00025, 0.001] {
        out.push(Case {
            family: Family::Step,
            label: format!("physics step {} ms", dt * 1e3),
            sets: vec![format!("protocol.physics_dt_s={dt}")],
        });
    }
    Ok(out)
}

/// The parameters of the quick subset: the contact and foot values a gait is most sensitive to.
pub const QUICK_PARAMETERS: [&str; 3] =
    [key_path!(contact.stiffness_n_per_m), key_path!(springs.toe_tendon_r_ankle_m), key_path!(body.trunk_pitch_deg)];

/// What one case gave.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    pub case: Case,
    pub outcome: &'static str,
    pub fall_time_s: Option<f64>,
    pub speed_mps: Option<f64>,
    pub cot_total: Option<f64>,
    pub ankle_power_amplification: Option<f64>,
    pub swing_contacts: Option<usize>,
    /// The lowest toe in mid-swing (the middle half of each swing), mm.
    pub min_mid_swing_toe_height_mm: Option<f64>,
    /// Walked the protocol with a gait, forward, its swing feet clear of the ground.
    pub walks: bool,
    pub wall_time_s: f64,
}

/// Walks one case.
pub fn run_case(base: &Config, case: &Case) -> Result<CaseResult, String> {
    let config = presets::apply_overrides(base, &case.sets).map_err(|e| format!("{}: {e}", case.label))?;
    let e = evaluate(&config);
    let s = e.summary.as_ref();
    let clearance = s.and_then(|s| s.swing_clearance);
    let swing_contacts = clearance.map(|c| c.contacts);
    let walks = e.walked_forwards() && swing_contacts.is_none_or(|n| n == 0);
    Ok(CaseResult {
        case: case.clone(),
        outcome: e.outcome.name(),
        fall_time_s: e.fall_time_s,
        speed_mps: s.map(|s| s.speed_mps),
        cot_total: s.map(|s| s.cot_total),
        ankle_power_amplification: s.map(|s| s.ankle_power_amplification),
        swing_contacts,
        min_mid_swing_toe_height_mm: clearance.and_then(|c| c.min_mid_swing_toe_height_mm),
        walks,
        wall_time_s: e.wall_time_s,
    })
}

/// Walks every case on `threads` threads (0 = every core), calling `progress` with the count done.
pub fn run(
    base: &Config,
    cases: &[Case],
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<CaseResult>, String> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    pool.install(|| {
        cases
            .par_iter()
            .map(|case| {
                let r = run_case(base, case);
                progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
                r
            })
            .collect()
    })
}

/// Of a family's cases, how many walk.
pub fn tally(results: &[CaseResult], family: Family) -> (usize, usize) {
    let of: Vec<&CaseResult> = results.iter().filter(|r| r.case.family == family).collect();
    (of.iter().filter(|r| r.walks).count(), of.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 34 assumed values the document lists (docs/stability.md's robustness set).
    #[test]
    fn the_assumed_parameters_are_the_tables_assumed_values() {
        let listed = assumed_parameters();
        assert_eq!(listed.len(), 34, "{listed:?}");
        assert!(listed.contains(&"stops.knee_min_deg") && listed.contains(&"body.sole_radius_m"));
        assert!(!listed.contains(&"controller.hip_kp_a_per_rad") && !listed.contains(&"protocol.initial_speed_mps"));
    }

    #[test]
    fn the_set_is_seeded_complete_and_each_case_applies() {
        let base = presets::preset("gas-sol").unwrap();
        let a = cases(&base, &SetOptions::default()).unwrap();
        let b = cases(&base, &SetOptions::default()).unwrap();
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "seeded");
        let count = |f| a.iter().filter(|c| c.family == f).count();
        assert_eq!(count(Family::Friction), 15);
        assert_eq!(count(Family::Start), 20);
        assert_eq!(count(Family::Step), 2);
        for c in &a {
            presets::apply_overrides(&base, &c.sets).unwrap_or_else(|e| panic!("{}: {e}", c.label));
        }
        // Every assumed value of the list that is not 0, moved both ways.
        let moved = assumed_parameters().len() - 4;
        assert_eq!(count(Family::Parameter), 2 * moved);
        let other = cases(&base, &SetOptions { seed: 2, ..Default::default() }).unwrap();
        assert_ne!(format!("{a:?}"), format!("{other:?}"), "another seed, other starts");
    }
}
