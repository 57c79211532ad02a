//! The blueprint: what a user sees, in tabs, sent from Rust.

use ecowalker_model::conventions::{Joint, Side};
use rerun::RecordingStream;
use rerun::blueprint::{
    Blueprint, BlueprintActivation, ContainerLike, Grid, Horizontal, Spatial2DView, Tabs, TextDocumentView,
    TimeSeriesView, Vertical,
};

use crate::ViewerError;

fn series(name: &str, contents: &[String]) -> ContainerLike {
    TimeSeriesView::new(name).with_contents(contents.iter().map(|c| format!("+ {c}/**"))).into()
}

fn figure(name: &str, figure: &str) -> ContainerLike {
    Spatial2DView::new(name).with_origin(format!("/figures/{figure}")).into()
}

/// The tabs, in order; the first is the one the viewer opens with: the gait cycle, as the paper's
/// figures show a walk.
pub const TABS: [&str; 5] = ["Gait cycle", "Ankle power", "Joints", "Motors & forces", "Robot"];

/// The layout: Gait cycle (Figs. 2 and 4), Ankle power (Fig. 3), Joints, Motors & forces, Robot;
/// `first` (one of [`TABS`], case-insensitive) moves that tab to the front, where the viewer opens.
pub fn blueprint(first: Option<&str>) -> Blueprint {
    let mut joint_views = Vec::new();
    for joint in Joint::ALL {
        for side in Side::BOTH {
            let (s, j) = (side.name(), joint.name());
            let mut c = vec![format!("/{s}/{j}/angle_deg")];
            if matches!(joint, Joint::Hip | Joint::Knee) {
                c.push(format!("/{s}/{j}/reference_deg"));
            }
            joint_views.push(series(&format!("{s} {j} [deg] (CPG reference faint)"), &c));
        }
    }
    let joints = Grid::new(joint_views).with_grid_columns(2).with_name("Joints");
    let mut motor_views = Vec::new();
    for side in Side::BOTH {
        let s = side.name();
        motor_views.push(series(
            &format!("{s} motor currents [A]"),
            &[format!("/{s}/hip/current_a"), format!("/{s}/knee/current_a")],
        ));
    }
    motor_views.push(series(
        "electrical power [W]",
        &[
            "/power/total_w".into(),
            "/left/hip/power_w".into(),
            "/left/knee/power_w".into(),
            "/right/hip/power_w".into(),
            "/right/knee/power_w".into(),
        ],
    ));
    for side in Side::BOTH {
        let s = side.name();
        motor_views.push(series(&format!("{s} ground reaction force [N]"), &[format!("/{s}/grf")]));
        motor_views.push(series(&format!("{s} spring forces [N]"), &[format!("/{s}/springs")]));
    }
    let motors = Grid::new(motor_views).with_grid_columns(2).with_name("Motors & forces");
    let ankle = Vertical::new([
        Horizontal::new([
            series("left ankle power [W] (spring-torque definition faint)", &["/left/ankle_power".into()]),
            series("right ankle power [W]", &["/right/ankle_power".into()]),
        ])
        .into(),
        Horizontal::new([
            figure("ankle power over the gait cycle, mean ± SD, toe-off dashed (Fig. 3)", "ankle_power"),
            figure("knee vs ankle, touch-down ● to toe-off ▲ (Fig. 4)", "phase"),
        ])
        .into(),
    ])
    .with_name("Ankle power");
    let cycle = Grid::new([
        figure("hip angle over the gait cycle (Fig. 2)", "hip"),
        figure("knee angle over the gait cycle (Fig. 2)", "knee"),
        figure("ankle angle over the gait cycle (Fig. 2)", "ankle"),
        figure("knee vs ankle, touch-down ● to toe-off ▲ (Fig. 4)", "phase"),
    ])
    .with_grid_columns(2)
    .with_name("Gait cycle");
    let robot = Horizontal::new([
        Spatial2DView::new("robot (tendons blue slack to red loaded)").with_origin("/robot").into(),
        TextDocumentView::new("summary").with_origin("/summary").into(),
    ])
    .with_column_shares([3.0, 2.0])
    .with_name("Robot");
    let mut tabs: Vec<ContainerLike> = vec![cycle.into(), ankle.into(), joints.into(), motors.into(), robot.into()];
    if let Some(i) = first.and_then(|f| TABS.iter().position(|t| t.eq_ignore_ascii_case(f))) {
        let tab = tabs.remove(i);
        tabs.insert(0, tab);
    }
    Blueprint::new(Tabs::new(tabs))
}

/// Sends the blueprint, opening on tab `first` (default: the first of [`TABS`]).
pub fn send(rec: &RecordingStream, first: Option<&str>) -> Result<(), ViewerError> {
    if let Some(f) = first
        && !TABS.iter().any(|t| t.eq_ignore_ascii_case(f))
    {
        return Err(ViewerError::Input(format!("no tab `{f}` (tabs: {})", TABS.join(", "))));
    }
    blueprint(first).send(rec, BlueprintActivation::default())?;
    Ok(())
}
