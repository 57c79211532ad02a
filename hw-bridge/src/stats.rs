//! Loop statistics: period between sensor packets, the bridge's own time per cycle, deadline misses,
//! lost packets in both directions.

use serde::Serialize;

/// Percentiles of a series of durations, microseconds.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Spread {
    pub median_us: f64,
    pub p99_us: f64,
    pub max_us: f64,
}

fn spread(v: &mut [f64]) -> Spread {
    if v.is_empty() {
        return Spread::default();
    }
    v.sort_by(f64::total_cmp);
    let at = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
    Spread { median_us: at(0.5), p99_us: at(0.99), max_us: v[v.len() - 1] }
}

/// Everything the loop measured.
#[derive(Debug, Clone, Default, Serialize)]
pub struct LoopStats {
    pub cycles: u64,
    /// Time between consecutive sensor packets.
    pub period: Spread,
    /// Jitter: |period − 1 ms|.
    pub jitter: Spread,
    /// From a sensor packet's arrival to the command sent (the bridge's own loop).
    pub compute: Spread,
    /// Cycles whose compute time exceeded 1 ms.
    pub deadline_misses: u64,
    /// Sensor packets missing by their index.
    pub sensor_packets_lost: u64,
    /// Commands the board reports it did not get (its packet_loss counter, last value).
    pub commands_lost_reported: u64,
    pub wrong_session_packets: u64,
    /// Rows the recorder's ring had no room for (the writer fell behind; never waited for).
    pub ring_overflow_rows: u64,
    /// Complete rows in the CSV file.
    pub rows_in_file: u64,
    /// Why the CSV file stopped taking rows, if it did.
    pub recording_error: Option<String>,
    /// How the run ended: `completed` or `safe stop: REASON`.
    pub ending: String,
}

/// Collects samples during the loop.
#[derive(Default)]
pub struct Collector {
    periods: Vec<f64>,
    computes: Vec<f64>,
    pub stats: LoopStats,
}

impl Collector {
    /// A collector with room for `cycles` samples (no allocation in the loop).
    pub fn with_capacity(cycles: usize) -> Self {
        Collector {
            periods: Vec::with_capacity(cycles),
            computes: Vec::with_capacity(cycles),
            stats: LoopStats::default(),
        }
    }

    pub fn cycle(&mut self, period_us: Option<f64>, compute_us: f64) {
        self.stats.cycles += 1;
        if let Some(p) = period_us {
            self.periods.push(p);
        }
        self.computes.push(compute_us);
        if compute_us > 1000.0 {
            self.stats.deadline_misses += 1;
        }
    }

    pub fn finish(mut self) -> LoopStats {
        let mut jitter: Vec<f64> = self.periods.iter().map(|p| (p - 1000.0).abs()).collect();
        self.stats.period = spread(&mut self.periods);
        self.stats.jitter = spread(&mut jitter);
        self.stats.compute = spread(&mut self.computes);
        self.stats
    }
}
