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
}

/// The paper's results for a preset name, if it is one of the three.
pub fn results(name: &str) -> Option<PaperResults> {
    let r = |a, v, c, n, p, pp, np| PaperResults {
        ankle_power_amplification: a,
        speed_mps: v,
        cot_total: c,
        cot_net: n,
        total_power_w: p,
        positive_peak_percent: pp,
        negative_peak_percent: np,
    };
    match name {
        "gas-sol" => Some(r(2.73, 0.55, 1.50, 0.74, 18.0, 54.5, 50.5)),
        "sol" => Some(r(5.16, 0.57, 1.47, 0.68, 17.0, 54.5, 40.0)),
        "gas" => Some(r(0.50, 0.35, 2.93, 1.63, 20.0, 54.5, 50.5)),
        _ => None,
    }
}
