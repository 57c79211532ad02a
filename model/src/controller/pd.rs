//! The PD law that turns angle error into motor current (eq. 7): `i = k_p e + k_d de/dt`,
//! `e = theta_ref - theta`, with `de/dt` the backward difference of the sampled error.

/// Gains of one joint: A/rad and A s/rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PdGains {
    pub kp: f64,
    pub kd: f64,
}

/// Current for the error `error` given the previous sample's error (`None` on the first sample), A.
pub fn current(gains: PdGains, error: f64, previous: Option<f64>, period: f64) -> f64 {
    let rate = previous.map_or(0.0, |p| (error - p) / period);
    gains.kp * error + gains.kd * rate
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proportional_and_derivative_terms() {
        let g = PdGains { kp: 30.0, kd: 0.2 };
        assert_eq!(current(g, 0.1, None, 1e-3), 3.0);
        let i = current(g, 0.1, Some(0.099), 1e-3);
        assert!((i - (3.0 + 0.2 * 1.0)).abs() < 1e-9, "{i}");
    }
}
