//! Entity paths and timelines, designed once (documented in the README): quantity first, run last,
//! so that one view overlays every run's copy of a quantity (`/left/knee/angle_deg/**`).

use ecowalker_model::conventions::{Joint, Side};

/// The simulation or robot time, s (duration timeline).
pub const TIME: &str = "time";
/// Percent of the gait cycle from touch-down, 0-100 (sequence timeline), for the averaged curves.
pub const GAIT_PERCENT: &str = "gait_percent";

pub fn angle(side: Side, joint: Joint, run: &str) -> String {
    format!("/{}/{}/angle_deg/{run}", side.name(), joint.name())
}
pub fn reference(side: Side, joint: Joint, run: &str) -> String {
    format!("/{}/{}/reference_deg/{run}", side.name(), joint.name())
}
/// The joint's angle at the samples where the gain schedule lowers its gains (points over the angle).
pub fn low_gain(side: Side, joint: Joint, run: &str) -> String {
    format!("/{}/{}/low_gain_deg/{run}", side.name(), joint.name())
}
pub fn current(side: Side, joint: Joint, run: &str) -> String {
    format!("/{}/{}/current_a/{run}", side.name(), joint.name())
}
pub fn motor_power(side: Side, joint: Joint, run: &str) -> String {
    format!("/{}/{}/power_w/{run}", side.name(), joint.name())
}
pub fn total_power(run: &str) -> String {
    format!("/power/total_w/{run}")
}
pub fn grf(side: Side, axis: &str, run: &str) -> String {
    format!("/{}/grf/{axis}_n/{run}", side.name())
}
pub fn spring(side: Side, spring: &str, run: &str) -> String {
    format!("/{}/springs/{spring}/{run}", side.name())
}
/// Ankle power by `definition`: `paper_w` (the paper's formula) or `spring_w` (spring torque x velocity).
pub fn ankle_power(side: Side, definition: &str, run: &str) -> String {
    format!("/{}/ankle_power/{definition}/{run}", side.name())
}
/// Cycle-averaged curve of `quantity` (`hip_deg`, `knee_deg`, `ankle_deg`, `ankle_power_w`) on `gait_percent`.
pub fn cycle(quantity: &str, run: &str, part: &str) -> String {
    format!("/cycle/{quantity}/{run}/{part}")
}
/// A figure drawn in a 2D view (`ankle_power`, `hip`, `knee`, `ankle`, `phase`).
pub fn figure(figure: &str, run: &str, part: &str) -> String {
    format!("/figures/{figure}/{run}/{part}")
}
pub fn figure_axes(figure: &str) -> String {
    format!("/figures/{figure}/axes")
}
pub fn robot(run: &str, part: &str) -> String {
    format!("/robot/{run}/{part}")
}
pub const SUMMARY: &str = "/summary";

/// A name usable in an entity path: `/` and spaces replaced.
pub fn path_safe(name: &str) -> String {
    name.chars().map(|c| if c == '/' || c.is_whitespace() { '_' } else { c }).collect()
}
