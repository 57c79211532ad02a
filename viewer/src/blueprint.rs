//! A blueprint tree and how it is sent to the viewer. The SDK's builder (`rerun::blueprint`) cannot
//! set a view's properties from Rust in 0.36, and a time series needs one: the visible time range,
//! a window that follows the time cursor instead of the whole walk squeezed into the view. So the
//! blueprint is logged here archetype by archetype, the way the SDK and the Python API log theirs
//! (`container/{id}`, `view/{id}`, `view/{id}/ViewContents`, `view/{id}/VisibleTimeRanges`,
//! `viewport`), into a blueprint store sent and activated as `Blueprint::send` does.

use rerun::blueprint::components::{
    ActiveTab, ColumnShare, ContainerKind, GridColumns, IncludedContent, QueryExpression, RootContainer, ViewClass,
    VisibleTimeRange,
};
use rerun::datatypes::{TimeInt, TimeRange, TimeRangeBoundary};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, RecordingId};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, PanelBlueprint, TimePanelBlueprint, ViewBlueprint, ViewContents, ViewportBlueprint,
    VisibleTimeRanges,
};
use rerun::external::re_sdk_types::blueprint::components::PanelState;
use rerun::{RecordingStream, RecordingStreamBuilder};

use crate::ViewerError;

/// A container or a view of the layout.
#[derive(Debug, Clone)]
pub enum Node {
    Container {
        kind: ContainerKind,
        name: Option<String>,
        children: Vec<Node>,
        column_shares: Option<Vec<f32>>,
        grid_columns: Option<u32>,
    },
    View {
        /// The view class as the viewer names it: `TimeSeries`, `2D`, `TextDocument`.
        class: &'static str,
        name: String,
        origin: String,
        contents: Vec<String>,
        /// A time series' window on the `time` timeline: from this long before the cursor to the
        /// cursor, s (None: the whole recording).
        window_s: Option<f64>,
    },
}

impl Node {
    pub fn container(kind: ContainerKind, name: &str, children: Vec<Node>) -> Node {
        Node::Container { kind, name: Some(name.to_string()), children, column_shares: None, grid_columns: None }
    }

    /// The view's or container's name, as the viewer shows it.
    pub fn name(&self) -> Option<&str> {
        match self {
            Node::Container { name, .. } => name.as_deref(),
            Node::View { name, .. } => Some(name),
        }
    }

    /// The views under this node, depth first.
    pub fn views(&self) -> Vec<&Node> {
        match self {
            Node::Container { children, .. } => children.iter().flat_map(Node::views).collect(),
            view => vec![view],
        }
    }
}

/// Logs `node` and its children; returns its blueprint path and id.
fn log(stream: &RecordingStream, node: &Node) -> Result<(String, uuid::Uuid), ViewerError> {
    let id = uuid::Uuid::new_v4();
    match node {
        Node::Container { kind, name, children, column_shares, grid_columns } => {
            let paths = children.iter().map(|c| log(stream, c).map(|(p, _)| p)).collect::<Result<Vec<_>, _>>()?;
            let mut arch =
                ContainerBlueprint::new(*kind).with_contents(paths.iter().map(|p| IncludedContent(p.as_str().into())));
            if let Some(name) = name {
                arch = arch.with_display_name(name.as_str());
            }
            if let Some(shares) = column_shares {
                arch = arch.with_col_shares(shares.iter().map(|&s| ColumnShare(s.into())));
            }
            if let Some(columns) = grid_columns {
                arch = arch.with_grid_columns(GridColumns((*columns).into()));
            }
            if *kind == ContainerKind::Tabs
                && let Some(first) = paths.first()
            {
                arch = arch.with_active_tab(ActiveTab(first.as_str().into()));
            }
            let path = format!("container/{id}");
            stream.log(path.as_str(), &arch)?;
            Ok((path, id))
        }
        Node::View { class, name, origin, contents, window_s } => {
            let path = format!("view/{id}");
            stream.log(
                format!("{path}/ViewContents"),
                &ViewContents::new(contents.iter().map(|q| QueryExpression(q.as_str().into()))),
            )?;
            let arch = ViewBlueprint::new(ViewClass((*class).into()))
                .with_display_name(name.as_str())
                .with_space_origin(origin.as_str());
            stream.log(path.as_str(), &arch)?;
            if let Some(window) = window_s {
                let nanos = |s: f64| TimeInt((s * 1e9).round() as i64);
                let range = VisibleTimeRange(rerun::datatypes::VisibleTimeRange {
                    timeline: crate::paths::TIME.into(),
                    range: TimeRange {
                        start: TimeRangeBoundary::CursorRelative(nanos(-window)),
                        end: TimeRangeBoundary::CursorRelative(nanos(0.0)),
                    },
                });
                stream.log(format!("{path}/VisibleTimeRanges"), &VisibleTimeRanges::new([range]))?;
            }
            Ok((path, id))
        }
    }
}

/// The blueprint of `root` as the messages of a blueprint store of its own; with `views_only`, the
/// viewer's panels (top bar, blueprint, selection, time) hidden, so that only the views show.
pub fn messages(root: &Node, views_only: bool) -> Result<Vec<LogMsg>, ViewerError> {
    let (stream, storage) =
        RecordingStreamBuilder::new(crate::sink::APP_ID).recording_id(RecordingId::random()).blueprint().memory()?;
    // The viewer tells blueprint data by this timeline.
    stream.set_time_sequence("blueprint", 0);
    let (_, root_id) = log(&stream, root)?;
    stream.log("viewport", &ViewportBlueprint::new().with_root_container(RootContainer(root_id.into())))?;
    if views_only {
        // The panels' entity paths are the viewer's own (the Python SDK's TopPanel, BlueprintPanel,
        // SelectionPanel and TimePanel log there).
        for panel in ["top_panel", "blueprint_panel", "selection_panel"] {
            stream.log(panel, &PanelBlueprint::new().with_state(PanelState::Hidden))?;
        }
        stream.log("time_panel", &TimePanelBlueprint::new().with_state(PanelState::Hidden))?;
    }
    stream.flush_blocking().map_err(|e| ViewerError::Io(format!("the blueprint: {e}")))?;
    Ok(storage.take())
}

/// Sends `root` to `rec`'s viewer and makes it the active and default blueprint.
pub fn send(rec: &RecordingStream, root: &Node, views_only: bool) -> Result<(), ViewerError> {
    let msgs = messages(root, views_only)?;
    let blueprint_id = msgs
        .iter()
        .find_map(|m| match m {
            LogMsg::SetStoreInfo(info) => Some(info.info.store_id.clone()),
            _ => None,
        })
        .ok_or_else(|| ViewerError::Io("the blueprint has no store".into()))?;
    rec.send_blueprint(msgs, BlueprintActivationCommand { blueprint_id, make_active: true, make_default: true });
    Ok(())
}
