//! The layout: what a user sees, in tabs (sent by [`crate::blueprint`]).

use ecowalker_model::conventions::{Joint, Side};
use rerun::RecordingStream;
use rerun::blueprint::components::ContainerKind;

use crate::ViewerError;
use crate::blueprint::Node;

/// The window a time series shows: the last few gait cycles before the time cursor (the paper's
/// gait runs at 1 Hz), so that each cycle's shape is seen, not 120 s of squeezed oscillation.
pub const SERIES_WINDOW_S: f64 = 5.0;

fn series(name: &str, contents: &[String]) -> Node {
    Node::View {
        class: "TimeSeries",
        name: name.to_string(),
        origin: "/".into(),
        contents: contents.iter().map(|c| format!("+ {c}/**")).collect(),
        window_s: Some(SERIES_WINDOW_S),
    }
}

fn spatial(name: &str, origin: String) -> Node {
    Node::View { class: "2D", name: name.to_string(), contents: vec!["$origin/**".into()], origin, window_s: None }
}

fn figure(name: &str, figure: &str) -> Node {
    spatial(name, format!("/figures/{figure}"))
}

fn grid(name: &str, children: Vec<Node>, columns: u32) -> Node {
    Node::Container {
        kind: ContainerKind::Grid,
        name: Some(name.to_string()),
        children,
        column_shares: None,
        grid_columns: Some(columns),
    }
}

fn horizontal(children: Vec<Node>) -> Node {
    Node::Container { kind: ContainerKind::Horizontal, name: None, children, column_shares: None, grid_columns: None }
}

/// The tabs, in order; the first is the one the viewer opens with: the gait cycle, as the paper's
/// figures show a walk.
pub const TABS: [&str; 5] = ["Gait cycle", "Ankle power", "Joints", "Motors & forces", "Robot"];

/// The layout: Gait cycle (Figs. 2 and 4), Ankle power (Fig. 3), Joints, Motors & forces, Robot;
/// `first` (one of [`TABS`], case-insensitive) moves that tab to the front, where the viewer opens.
// Long because: the blueprint is a declaration of every tab and view, in the order shown.
pub fn blueprint(first: Option<&str>) -> Node {
    let mut joint_views = Vec::new();
    for joint in Joint::ALL {
        for side in Side::BOTH {
            let (s, j) = (side.name(), joint.name());
            let mut c = vec![format!("/{s}/{j}/angle_deg")];
            let title = if matches!(joint, Joint::Hip | Joint::Knee) {
                c.push(format!("/{s}/{j}/reference_deg"));
                c.push(format!("/{s}/{j}/low_gain_deg"));
                format!("{s} {j} [deg] (CPG reference faint, low-gain window dotted)")
            } else {
                format!("{s} {j} [deg]")
            };
            joint_views.push(series(&title, &c));
        }
    }
    let joints = grid("Joints", joint_views, 2);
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
    let motors = grid("Motors & forces", motor_views, 2);
    let ankle = Node::container(
        ContainerKind::Vertical,
        "Ankle power",
        vec![
            horizontal(vec![
                series("left ankle power [W] (spring-torque definition faint)", &["/left/ankle_power".into()]),
                series("right ankle power [W]", &["/right/ankle_power".into()]),
            ]),
            horizontal(vec![
                figure("ankle power over the gait cycle, mean ± SD, toe-off dashed (Fig. 3)", "ankle_power"),
                figure("knee vs ankle, touch-down ● to toe-off ▲ (Fig. 4)", "phase"),
            ]),
        ],
    );
    let cycle = grid(
        "Gait cycle",
        vec![
            figure("hip angle over the gait cycle (Fig. 2)", "hip"),
            figure("knee angle over the gait cycle (Fig. 2)", "knee"),
            figure("ankle angle over the gait cycle (Fig. 2)", "ankle"),
            figure("knee vs ankle, touch-down ● to toe-off ▲ (Fig. 4)", "phase"),
        ],
        2,
    );
    let robot = Node::Container {
        kind: ContainerKind::Horizontal,
        name: Some("Robot".into()),
        children: vec![
            spatial("robot (tendons blue slack to red loaded)", "/robot".into()),
            Node::View {
                class: "TextDocument",
                name: "summary".into(),
                origin: "/summary".into(),
                contents: vec!["$origin/**".into()],
                window_s: None,
            },
        ],
        column_shares: Some(vec![3.0, 2.0]),
        grid_columns: None,
    };
    let mut tabs = vec![cycle, ankle, joints, motors, robot];
    if let Some(i) = first.and_then(|f| TABS.iter().position(|t| t.eq_ignore_ascii_case(f))) {
        let tab = tabs.remove(i);
        tabs.insert(0, tab);
    }
    Node::Container { kind: ContainerKind::Tabs, name: None, children: tabs, column_shares: None, grid_columns: None }
}

/// Sends the blueprint, opening on tab `first` (default: the first of [`TABS`]); with `views_only`
/// the viewer's panels hidden.
pub fn send(rec: &RecordingStream, first: Option<&str>, views_only: bool) -> Result<(), ViewerError> {
    if let Some(f) = first
        && !TABS.iter().any(|t| t.eq_ignore_ascii_case(f))
    {
        return Err(ViewerError::Input(format!("no tab `{f}` (tabs: {})", TABS.join(", "))));
    }
    crate::blueprint::send(rec, &blueprint(first), views_only)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The viewer opens on the gait cycle; every time series shows a window that follows the
    /// cursor, no figure or picture does; and the blueprint logs.
    #[test]
    fn the_gait_cycle_opens_and_time_series_follow_the_cursor() {
        let root = blueprint(None);
        let Node::Container { kind: ContainerKind::Tabs, children, .. } = &root else { panic!("tabs at the root") };
        let names: Vec<_> = children.iter().map(|c| c.name().unwrap()).collect();
        assert_eq!(names, TABS);
        assert_eq!(names[0], "Gait cycle");
        let views = root.views();
        let series: Vec<_> = views.iter().filter(|v| matches!(v, Node::View { class: "TimeSeries", .. })).collect();
        assert!(series.len() >= 12, "{} time series", series.len());
        for v in &views {
            let Node::View { class, window_s, name, .. } = v else { unreachable!() };
            // The classes' names in the viewer (those of the SDK's TimeSeriesView, Spatial2DView and
            // TextDocumentView): another name shows as an unknown view.
            assert!(["TimeSeries", "2D", "TextDocument"].contains(class), "{name}: class {class}");
            assert_eq!(window_s.is_some(), *class == "TimeSeries", "{name}");
        }
        assert!(series.iter().all(|v| matches!(v, Node::View { window_s: Some(w), .. } if *w == SERIES_WINDOW_S)));
        let moved = blueprint(Some("robot"));
        assert_eq!(moved.views()[0].name(), Some("robot (tendons blue slack to red loaded)"));
        assert!(crate::blueprint::messages(&root, false).unwrap().len() > 1);
    }
}
