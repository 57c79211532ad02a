//! Colours: the paper's per configuration, and a force colour scale for the tendons.

/// The paper's colours: GAS+SOL forest green, SOL dark orchid, GAS dark orange.
pub const PAPER: [(&str, [u8; 3]); 3] = [("gas-sol", [34, 139, 34]), ("sol", [153, 50, 204]), ("gas", [255, 140, 0])];
const OTHERS: [[u8; 3]; 3] = [[30, 110, 200], [200, 40, 60], [90, 90, 90]];

/// The colour of run number `index` of configuration `config`: the paper's for its three, else a palette.
pub fn run_color(config: &str, index: usize) -> [u8; 3] {
    PAPER.iter().find(|(n, _)| *n == config).map_or(OTHERS[index % OTHERS.len()], |(_, c)| *c)
}

pub fn rgb(c: [u8; 3]) -> rerun::Color {
    rerun::Color::from_rgb(c[0], c[1], c[2])
}

/// The low-gain windows' points over the joint angles (cyan: far from every run's colour).
pub const LOW_GAIN: [u8; 3] = [0, 210, 210];

pub fn rgba(c: [u8; 3], alpha: u8) -> rerun::Color {
    rerun::Color::from_unmultiplied_rgba(c[0], c[1], c[2], alpha)
}

/// Blue (slack) to red (at `full` newtons) for a tendon force.
pub fn force_color(force: f64, full: f64) -> rerun::Color {
    let s = (force / full).clamp(0.0, 1.0);
    if force <= 0.0 {
        return rerun::Color::from_rgb(120, 140, 170);
    }
    rerun::Color::from_rgb((60.0 + 195.0 * s) as u8, (160.0 * (1.0 - s)) as u8, (220.0 * (1.0 - s)) as u8)
}
