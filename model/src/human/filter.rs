//! The low-pass filter and differentiator of the human reference's 2D inverse dynamics: a real-time
//! second-order Butterworth filter whose state equation is integrated by the midpoint (trapezoidal)
//! rule, run once backwards and once forwards in time (no lag), with Winter's correction of the
//! cut-off for a dual pass (0.802). It returns the filtered signal and its first and second
//! derivatives. This is GaitAnalysisToolKit's `myfiltfilt.m` / `rtfilter.m` (Winter 2005), rewritten
//! so that the toolkit's reference results can be matched to rounding (docs/human.md).

/// Winter's correction of the cut-off frequency for a second-order filter run twice.
pub const DUAL_PASS_CORRECTION: f64 = 0.802;

/// The filter's state between samples.
#[derive(Debug, Clone)]
struct Memory {
    t: f64,
    x: Vec<f64>,
    y: Vec<f64>,
    yd: Vec<f64>,
}

/// A real-time second-order Butterworth low-pass filter over several channels, one sample at a time.
#[derive(Debug, Clone)]
pub struct RealTimeFilter {
    cutoff_hz: f64,
    memory: Option<Memory>,
}

impl RealTimeFilter {
    pub fn new(cutoff_hz: f64) -> Self {
        RealTimeFilter { cutoff_hz, memory: None }
    }

    /// Filters the sample `x` at time `t_s`: (filtered, first derivative, second derivative). The
    /// filter starts afresh (output = input, derivatives 0) on its first sample and whenever time
    /// does not advance.
    pub fn step(&mut self, t_s: f64, x: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let out = match &self.memory {
            Some(m) if t_s > m.t => {
                let h = t_s - m.t;
                let w = std::f64::consts::TAU * self.cutoff_hz;
                let (a, b) = (w * w, std::f64::consts::SQRT_2 * w);
                let denom = 4.0 + 2.0 * h * b + h * h * a;
                let ca = (4.0 + 2.0 * h * b - h * h * a) / denom;
                let cb = 4.0 * h / denom;
                let cc = -4.0 * h * a / denom;
                let cd = (4.0 - 2.0 * h * b - h * h * a) / denom;
                let ce = 2.0 * h * h * a / denom;
                let cf = 4.0 * h * a / denom;
                let mut y = Vec::with_capacity(x.len());
                let mut yd = Vec::with_capacity(x.len());
                let mut ydd = Vec::with_capacity(x.len());
                for (i, xi) in x.iter().enumerate() {
                    let mid = (xi + m.x[i]) / 2.0;
                    let yi = ca * m.y[i] + cb * m.yd[i] + ce * mid;
                    let ydi = cc * m.y[i] + cd * m.yd[i] + cf * mid;
                    y.push(yi);
                    yd.push(ydi);
                    ydd.push((ydi - m.yd[i]) / h);
                }
                (y, yd, ydd)
            }
            _ => (x.to_vec(), vec![0.0; x.len()], vec![0.0; x.len()]),
        };
        self.memory = Some(Memory { t: t_s, x: x.to_vec(), y: out.0.clone(), yd: out.1.clone() });
        out
    }
}

/// Filtered samples of several channels and their derivatives, one row per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Filtered {
    pub value: Vec<Vec<f64>>,
    pub rate: Vec<Vec<f64>>,
    pub acceleration: Vec<Vec<f64>>,
}

/// Low-pass filters `rows` (one row per sample at `time_s`, one column per channel) at `cutoff_hz`
/// backwards and then forwards in time, and differentiates the result.
///
/// As in the toolkit, one filter runs both passes: the backward pass runs on the negated, reversed
/// times, and the forward pass continues from the backward pass's last state (at `-time_s[0]`), so
/// its first step spans `2 time_s[0]`. That first step acts as a start-up from the backward pass's
/// value and rate; it is kept so that the toolkit's reference results are matched (docs/human.md).
pub fn dual_pass(time_s: &[f64], rows: &[Vec<f64>], cutoff_hz: f64) -> Filtered {
    let mut filter = RealTimeFilter::new(cutoff_hz / DUAL_PASS_CORRECTION);
    let n = rows.len();
    let mut backward = vec![Vec::new(); n];
    for k in (0..n).rev() {
        backward[k] = filter.step(-time_s[k], &rows[k]).0;
    }
    let mut out =
        Filtered { value: Vec::with_capacity(n), rate: Vec::with_capacity(n), acceleration: Vec::with_capacity(n) };
    for k in 0..n {
        let (y, yd, ydd) = filter.step(time_s[k], &backward[k]);
        out.value.push(y);
        out.rate.push(yd);
        out.acceleration.push(ydd);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A slow sine well below the cut-off passes with its amplitude and its derivatives.
    #[test]
    fn a_slow_sine_passes_with_its_derivatives() {
        let f = 1.0;
        let w = std::f64::consts::TAU * f;
        let t: Vec<f64> = (0..1000).map(|k| 5.0 + k as f64 * 0.01).collect();
        let rows: Vec<Vec<f64>> = t.iter().map(|&t| vec![(w * t).sin()]).collect();
        let out = dual_pass(&t, &rows, 6.0);
        // Away from the ends (the filter's start-up), within 2 % of the amplitude of each derivative.
        for (k, &tk) in t.iter().enumerate().take(800).skip(200) {
            assert!((out.value[k][0] - (w * tk).sin()).abs() < 0.02, "value at {tk}");
            assert!((out.rate[k][0] - w * (w * tk).cos()).abs() < 0.02 * w, "rate at {tk}");
            assert!((out.acceleration[k][0] + w * w * (w * tk).sin()).abs() < 0.05 * w * w, "acceleration at {tk}");
        }
    }

    /// Noise well above the cut-off is removed.
    #[test]
    fn fast_noise_is_removed() {
        let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.01).collect();
        let rows: Vec<Vec<f64>> = (0..500).map(|k| vec![if k % 2 == 0 { 1.0 } else { -1.0 }]).collect();
        let out = dual_pass(&t, &rows, 6.0);
        for k in 100..400 {
            assert!(out.value[k][0].abs() < 0.05, "{} at {k}", out.value[k][0]);
        }
    }
}
