//! Logs a real walk into Rerun's memory sink and checks what arrived: entities, timelines and
//! values against the recording and the analysis.

use ecowalker_model::analysis;
use ecowalker_model::conventions::{Joint, Side};
use ecowalker_model::recording::channels;
use ecowalker_model::{Model, presets, simulate};
use ecowalker_viewer::{RunView, paths};
use rerun::log::{Chunk, LogMsg};

fn chunks(msgs: Vec<LogMsg>) -> Vec<Chunk> {
    msgs.into_iter()
        .filter_map(|m| match m {
            LogMsg::ArrowMsg(_, arrow) => Some(Chunk::from_arrow_msg(&arrow).unwrap()),
            _ => None,
        })
        .collect()
}

/// Every scalar logged at `path`, in time order, with its times (timeline `timeline`).
fn scalars(chunks: &[Chunk], path: &str, timeline: &'static str) -> Vec<(i64, f64)> {
    let component = rerun::Scalars::descriptor_scalars().component;
    let mut out = Vec::new();
    for c in chunks.iter().filter(|c| c.entity_path().to_string() == path) {
        let name = rerun::TimelineName::from(timeline);
        let Some(times) = c.timelines().get(&name) else { continue };
        let values: Vec<f64> = c.iter_slices::<f64>(component).flat_map(|s| s.to_vec()).collect();
        out.extend(times.times_raw().iter().copied().zip(values));
    }
    out.sort_by_key(|p| p.0);
    out
}

#[test]
fn logged_series_and_curves_equal_the_recording_and_the_analysis() {
    let mut config = presets::preset("sol").unwrap();
    config.protocol.duration_s = 15.0;
    config.protocol.transient_s = 5.0;
    let run = simulate::run(&config, 15.0, true, &mut |_, _| {});
    let model = Model::from_config(&config);
    let a = analysis::analyze(&run.recording, &model, 5.0).unwrap();
    let (rec, storage) = rerun::RecordingStreamBuilder::new("test").memory().unwrap();
    let view = RunView {
        name: "sol".into(),
        config: "sol".into(),
        recording: &run.recording,
        model: &model,
        analysis: Some(&a),
        color: [153, 50, 204],
        note: None,
    };
    let options = ecowalker_viewer::Options { series_rate_hz: 1000.0, ..Default::default() };
    ecowalker_viewer::log_runs(&rec, &[view], &options).unwrap();
    rec.flush_blocking().unwrap();
    let chunks = chunks(storage.take());

    // The left knee angle, in degrees, on the `time` timeline, sample for sample.
    let knee = scalars(&chunks, &paths::angle(Side::Left, Joint::Knee, "sol"), paths::TIME);
    let csv = run.recording.get(&channels::angle(Side::Left, Joint::Knee)).unwrap();
    let t = run.recording.get(channels::TIME).unwrap();
    assert_eq!(knee.len(), csv.len());
    for (i, (time_ns, value)) in knee.iter().enumerate() {
        assert_eq!(*time_ns, (t[i] * 1e9).round() as i64);
        assert!((value - csv[i].to_degrees()).abs() < 1e-12, "row {i}");
    }
    // The averaged ankle power on the `gait_percent` timeline equals the analysis' mean curve.
    let power = scalars(&chunks, &paths::cycle("ankle_power_w", "sol", "mean"), paths::GAIT_PERCENT);
    assert_eq!(power.len(), 101);
    for (k, (pct, v)) in power.iter().enumerate() {
        assert_eq!(*pct, k as i64);
        assert_eq!(*v, a.curves.ankle_power_w.mean[k]);
    }
    // The figures, the robot and the summary are there.
    let entities: std::collections::BTreeSet<String> = chunks.iter().map(|c| c.entity_path().to_string()).collect();
    for e in [
        paths::figure("phase", "sol", "mean"),
        paths::figure("phase", "sol", "touch_down"),
        paths::figure("phase", "sol", "toe_off"),
        paths::figure("ankle_power", "sol", "toe_off"),
        paths::robot("sol", "body"),
        paths::robot("sol", "springs"),
        paths::SUMMARY.to_string(),
    ] {
        assert!(entities.contains(&e), "no entity {e}");
    }
}

/// A gain schedule's low-gain windows reach the viewer as points over the knee angle, at exactly
/// the samples whose recorded kp factor is 0, with the angle's value; the paper's controller logs
/// none.
#[test]
fn the_low_gain_windows_are_drawn_over_the_joint_angles() {
    let log = |name: &str| {
        let mut config = presets::preset(name).unwrap();
        config.protocol.duration_s = 6.0;
        config.protocol.transient_s = 2.0;
        let run = simulate::run(&config, 6.0, true, &mut |_, _| {});
        let model = Model::from_config(&config);
        let (rec, storage) = rerun::RecordingStreamBuilder::new("test").memory().unwrap();
        let view = RunView {
            name: "run".into(),
            config: name.into(),
            recording: &run.recording,
            model: &model,
            analysis: None,
            color: [153, 50, 204],
            note: None,
        };
        let options = ecowalker_viewer::Options { series_rate_hz: 1000.0, ..Default::default() };
        ecowalker_viewer::log_runs(&rec, &[view], &options).unwrap();
        rec.flush_blocking().unwrap();
        (run, chunks(storage.take()))
    };
    let (run, logged) = log("passive-knee-flexion");
    let points = scalars(&logged, &paths::low_gain(Side::Right, Joint::Knee, "run"), paths::TIME);
    let kp = run.recording.get(&channels::kp_factor(Side::Right, Joint::Knee)).unwrap();
    let angle = run.recording.get(&channels::angle(Side::Right, Joint::Knee)).unwrap();
    let t = run.recording.get(channels::TIME).unwrap();
    let inside: Vec<usize> = (0..kp.len()).filter(|&i| kp[i] == 0.0).collect();
    assert!(inside.len() > 800, "{} samples in the windows", inside.len());
    assert_eq!(points.len(), inside.len());
    for ((time_ns, value), &i) in points.iter().zip(&inside) {
        assert_eq!(*time_ns, (t[i] * 1e9).round() as i64);
        assert!((value - angle[i].to_degrees()).abs() < 1e-12, "row {i}");
    }
    let (_, plain) = log("gas-sol");
    assert!(scalars(&plain, &paths::low_gain(Side::Right, Joint::Knee, "run"), paths::TIME).is_empty());
    assert!(scalars(&plain, &paths::angle(Side::Right, Joint::Knee, "run"), paths::TIME).len() > 5000);
}
