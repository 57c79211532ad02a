//! A sweep's map in Rerun: the PNG as drawn, and each metric as a grid of boxes (one per point,
//! coloured as in the PNG, labelled with its parameters and value) to hover over.

use std::path::Path;

use ecowalker_sweep::heatmap::{self, Map};
use rerun::{Boxes2D, EncodedImage, TextDocument};

use crate::ViewerError;
use crate::sink::{Destination, Output};

/// Writes `maps` (and the PNG drawn of them) to an `.rrd` file.
pub fn save(maps: &[Map], png: &[u8], title: &str, path: &Path) -> Result<(), ViewerError> {
    let out = Output::open(&Destination::Save(path.to_path_buf()))?;
    let rec = out.stream();
    rec.log_static("sweep/picture", &EncodedImage::from_file_contents(png.to_vec()))?;
    let mut legend = format!("# {title}\n\nBoxes: one per grid point, grey where the robot did not walk.\n");
    for map in maps {
        let range = heatmap::value_range(map);
        let cell_colors = map.colors();
        let mut centers = Vec::new();
        let mut colors = Vec::new();
        let mut labels = Vec::new();
        for (iy, row) in map.values.iter().enumerate() {
            for (ix, v) in row.iter().enumerate() {
                // Rerun's 2-D y axis points down: higher y values drawn higher.
                centers.push((ix as f32, -(iy as f32)));
                let [r, g, b] = cell_colors[iy][ix];
                colors.push(rerun::Color::from_rgb(r, g, b));
                let value = v.map_or(map.outcomes[iy][ix].clone(), |v| format!("{v:.4}"));
                labels.push(format!(
                    "{}={:.4}, {}={:.4}: {} {value}",
                    map.x_name, map.x[ix], map.y_name, map.y[iy], map.metric
                ));
            }
        }
        let boxes = Boxes2D::from_centers_and_half_sizes(centers, [(0.48, 0.48)])
            .with_colors(colors)
            .with_labels(labels)
            .with_show_labels(false);
        rec.log_static(format!("sweep/{}", map.metric), &boxes)?;
        if let Some((lo, hi)) = range {
            legend.push_str(&format!("\n- {}: {lo:.4} (dark) to {hi:.4} (yellow)", map.metric));
        }
    }
    if let Some(m) = maps.first() {
        legend.push_str(&format!(
            "\n\nx: {} from {} to {}; y: {} from {} to {} (upwards).",
            m.x_name,
            m.x[0],
            m.x[m.x.len() - 1],
            m.y_name,
            m.y[0],
            m.y[m.y.len() - 1]
        ));
    }
    rec.log_static("sweep/legend", &TextDocument::from_markdown(legend))?;
    out.finish()
}
