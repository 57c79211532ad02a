//! Maps of a metric over the two axes of a grid sweep, and their PNG (plotters): one panel per
//! metric, cells coloured by value (viridis), walks that did not walk drawn grey with a cross.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::Error;
use crate::evaluate::{METRICS, PointOutcome};
use crate::parquet_table::{Cell, Table};
use crate::store::{OUTCOME, POINT_ID};
use crate::sweep_spec::{Design, Sweep};

/// One metric over a two-axis grid: `values[iy][ix]` (None where the robot did not walk).
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    pub metric: String,
    pub x_name: String,
    pub y_name: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub values: Vec<Vec<Option<f64>>>,
    /// Outcome per cell (`walked`, `fell`, ..., or `missing` when the folder lacks the point).
    pub outcomes: Vec<Vec<String>>,
}

/// The maps of `metrics` from a grid sweep's rows (x = the grid's second axis, y = its first).
pub fn maps(sweep: &Sweep, table: &Table, metrics: &[String]) -> Result<Vec<Map>, Error> {
    let Design::Grid(axes) = &sweep.design else {
        return Err(Error::Input("a map needs a grid sweep (this spec is a sample)".into()));
    };
    if axes.len() != 2 {
        return Err(Error::Input(format!("a map needs a grid of two parameters, this one has {}", axes.len())));
    }
    let (ny, nx) = (axes[0].len(), axes[1].len());
    let id_col = table.column(POINT_ID).ok_or_else(|| Error::Other("no point_id column".into()))?;
    let outcome_col = table.column(OUTCOME).ok_or_else(|| Error::Other("no outcome column".into()))?;
    let mut out = Vec::new();
    for metric in metrics {
        if !METRICS.iter().any(|(m, _)| m == metric) {
            let known: Vec<&str> = METRICS.iter().map(|(m, _)| *m).collect();
            return Err(Error::Input(format!("unknown metric `{metric}`; known: {}", known.join(", "))));
        }
        let col = table.column(metric).ok_or_else(|| Error::Other(format!("no column {metric}")))?;
        let mut values = vec![vec![None; nx]; ny];
        let mut outcomes = vec![vec!["missing".to_string(); nx]; ny];
        for row in &table.rows {
            let Cell::Int(id) = row[id_col] else { continue };
            let (iy, ix) = (id as usize / nx, id as usize % nx);
            if iy >= ny {
                continue;
            }
            values[iy][ix] = row[col].as_f64();
            outcomes[iy][ix] = row[outcome_col].as_str().unwrap_or("missing").to_string();
        }
        out.push(Map {
            metric: metric.clone(),
            x_name: sweep.parameters[1].clone(),
            y_name: sweep.parameters[0].clone(),
            x: axes[1].clone(),
            y: axes[0].clone(),
            values,
            outcomes,
        });
    }
    Ok(out)
}

/// Lowest and highest finite value of a map.
pub fn value_range(map: &Map) -> Option<(f64, f64)> {
    let mut it = map.values.iter().flatten().flatten().copied().filter(|v| v.is_finite());
    let first = it.next()?;
    Some(it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v))))
}

/// Grey: a cell where the robot did not walk.
pub const NOT_WALKED: [u8; 3] = [170, 170, 170];

impl Map {
    /// Whether the robot walked at cell (`iy`, `ix`).
    pub fn walked(&self, iy: usize, ix: usize) -> bool {
        self.outcomes[iy][ix] == PointOutcome::Walked.name()
    }

    /// Each cell's colour, RGB: viridis over the map's range where the robot walked and the metric is
    /// a number, else grey (an amplification without a negative peak is not a number).
    pub fn colors(&self) -> Vec<Vec<[u8; 3]>> {
        let range = value_range(self);
        (0..self.y.len())
            .map(|iy| {
                (0..self.x.len())
                    .map(|ix| match (self.values[iy][ix], range) {
                        (Some(v), Some((lo, hi))) if v.is_finite() && self.walked(iy, ix) => {
                            let c = ViridisRGB::get_color(if hi > lo { (v - lo) / (hi - lo) } else { 0.5 });
                            [c.0, c.1, c.2]
                        }
                        _ => NOT_WALKED,
                    })
                    .collect()
            })
            .collect()
    }
}

/// Edges of the cells around grid values (midpoints; the ends half a spacing out).
fn edges(v: &[f64]) -> Vec<f64> {
    if v.len() == 1 {
        return vec![v[0] - 0.5, v[0] + 0.5];
    }
    let mut e = Vec::with_capacity(v.len() + 1);
    e.push(v[0] - (v[1] - v[0]) / 2.0);
    e.extend(v.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    e.push(v[v.len() - 1] + (v[v.len() - 1] - v[v.len() - 2]) / 2.0);
    e
}

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

fn register_font() -> Result<(), Error> {
    static ONCE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *ONCE.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok { Ok(()) } else { Err(Error::Other("the bundled font does not load".into())) }
}

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

/// Draws the maps side by side into a PNG.
pub fn draw_png(maps: &[Map], title: &str, path: &Path) -> Result<(), Error> {
    if maps.is_empty() {
        return Err(Error::Input("no metric to draw".into()));
    }
    register_font()?;
    draw(maps, title, path).map_err(|e| Error::Other(e.to_string()))
}

fn draw(maps: &[Map], title: &str, path: &Path) -> DrawResult<()> {
    const PANEL: (u32, u32) = (560, 500);
    let root = BitMapBackend::new(path, (PANEL.0 * maps.len() as u32, PANEL.1 + 40)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(40);
    top.draw_text(title, &("sans-serif", 22).into_font().color(&BLACK), (12, 10))?;
    for (panel, map) in body.split_evenly((1, maps.len())).iter().zip(maps) {
        draw_panel(panel, map)?;
    }
    root.present()?;
    Ok(())
}

fn draw_panel(area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>, map: &Map) -> DrawResult<()> {
    let (plot, bar) = area.split_horizontally(area.dim_in_pixel().0 - 110);
    let (xe, ye) = (edges(&map.x), edges(&map.y));
    let range = value_range(map);
    let mut chart = ChartBuilder::on(&plot)
        .caption(&map.metric, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(map.x_name.as_str())
        .y_desc(map.y_name.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .draw()?;
    for (iy, row) in map.colors().iter().enumerate() {
        for (ix, &[r, g, b]) in row.iter().enumerate() {
            let cell = [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])];
            chart.draw_series(std::iter::once(Rectangle::new(cell, RGBColor(r, g, b).filled())))?;
            if !map.walked(iy, ix) {
                let (cx, cy) = ((xe[ix] + xe[ix + 1]) / 2.0, (ye[iy] + ye[iy + 1]) / 2.0);
                chart.draw_series(std::iter::once(Cross::new((cx, cy), 4, BLACK.stroke_width(1))))?;
            }
        }
    }
    // Colour bar with its range.
    if let Some((lo, hi)) = range {
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(36)
            .margin_bottom(52)
            .margin_left(8)
            .margin_right(8)
            .right_y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, lo..if hi > lo { hi } else { lo + 1.0 })?;
        cb.configure_mesh().disable_mesh().disable_x_axis().label_style(("sans-serif", 12)).draw()?;
        let steps = 64;
        let top = if hi > lo { hi } else { lo + 1.0 };
        for k in 0..steps {
            let a = lo + (top - lo) * k as f64 / steps as f64;
            let b = lo + (top - lo) * (k + 1) as f64 / steps as f64;
            let color = ViridisRGB::get_color((k as f64 + 0.5) / steps as f64);
            cb.draw_series(std::iter::once(Rectangle::new([(0.0, a), (1.0, b)], color.filled())))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_edges_surround_the_values() {
        assert_eq!(edges(&[0.0, 1.0, 2.0]), vec![-0.5, 0.5, 1.5, 2.5]);
        assert_eq!(edges(&[3.0]), vec![2.5, 3.5]);
    }

    #[test]
    fn draws_a_png() {
        let map = Map {
            metric: "speed_mps".into(),
            x_name: "ankle.sol_fraction".into(),
            y_name: "ankle.k_total_n_per_mm".into(),
            x: vec![0.0, 0.5, 1.0],
            y: vec![2.0, 4.0],
            values: vec![vec![Some(0.3), None, Some(0.5)], vec![Some(0.4), Some(0.45), Some(0.55)]],
            outcomes: vec![
                vec!["walked".into(), "fell".into(), "walked".into()],
                vec!["walked".into(), "walked".into(), "walked".into()],
            ],
        };
        assert_eq!(value_range(&map), Some((0.3, 0.55)));
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.png");
        draw_png(&[map.clone(), map], "test", &path).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        assert!(bytes.len() > 5000, "a drawn picture, not an empty one: {} bytes", bytes.len());
    }

    #[test]
    fn a_walk_whose_metric_is_not_a_number_is_grey() {
        let map = Map {
            metric: "ankle_power_amplification".into(),
            x_name: "ankle.sol_fraction".into(),
            y_name: "ankle.k_total_n_per_mm".into(),
            x: vec![0.0, 1.0],
            y: vec![2.0],
            values: vec![vec![Some(f64::NAN), Some(2.0)]],
            outcomes: vec![vec!["walked".into(), "walked".into()]],
        };
        let colors = map.colors();
        assert_eq!(colors[0][0], NOT_WALKED);
        assert_ne!(colors[0][1], NOT_WALKED);
    }
}
