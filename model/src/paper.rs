//! The paper's reported results (Table IV and text), for comparison tables.

/// Table IV of the paper for one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperResults {
    pub ankle_power_amplification: f64,
    pub speed_mps: f64,
    pub cot_total: f64,
    pub cot_net: f64,
    pub total_power_w: f64,
    /// Positive ankle power peak, % of the gait cycle (text: 54-55 % in all three).
    pub positive_peak_percent: f64,
    /// Negative ankle power peak, % of the gait cycle (text: 50-51 %, SOL 40 %).
    pub negative_peak_percent: f64,
    /// Knee flexion at which the ankle push-off starts, deg (text: SOL 5, GAS+SOL 15, GAS 20).
    pub knee_at_push_off_start_deg: f64,
    /// Ankle dorsiflexion at which the knee starts flexing, deg (text: GAS 8, the others 18-20).
    pub ankle_at_knee_flexion_start_deg: f64,
}

/// The paper's results for a preset name, if it is one of the three.
pub fn results(name: &str) -> Option<PaperResults> {
    let r = |a, v, c, n, p, pp, np, kp, ak| PaperResults {
        ankle_power_amplification: a,
        speed_mps: v,
        cot_total: c,
        cot_net: n,
        total_power_w: p,
        positive_peak_percent: pp,
        negative_peak_percent: np,
        knee_at_push_off_start_deg: kp,
        ankle_at_knee_flexion_start_deg: ak,
    };
    match name {
        "gas-sol" => Some(r(2.73, 0.55, 1.50, 0.74, 18.0, 54.5, 50.5, 15.0, 19.0)),
        "sol" => Some(r(5.16, 0.57, 1.47, 0.68, 17.0, 54.5, 40.0, 5.0, 19.0)),
        "gas" => Some(r(0.50, 0.35, 2.93, 1.63, 20.0, 54.5, 50.5, 20.0, 8.0)),
        _ => None,
    }
}
