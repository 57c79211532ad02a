//! Sweeps are deterministic, shard-independent and resumable; bad specs are refused by key.

use std::path::Path;

use ecowalker_sweep::parquet_table::{Cell, Table};
use ecowalker_sweep::runner::{RunOptions, run_shard};
use ecowalker_sweep::store::{self, WALL_TIME};
use ecowalker_sweep::{Shard, Spec, Sweep};

/// A 3 x 3 grid of short walks (12 s, the last 6 analysed, the 9.33 s start-up ramp they were written with): a few seconds in all.
const SPEC: &str = r#"{
    "name": "test grid",
    "config": "gas-sol",
    "set": { "protocol.duration_s": 12.0, "protocol.transient_s": 6.0, "controller.startup_ramp_s": 9.3293 },
    "grid": [
        { "parameter": "ankle.k_total_n_per_mm", "values": [2.0, 5.9, 9.0] },
        { "parameter": "ankle.sol_fraction", "from": 0.2, "to": 1.0, "steps": 3 }
    ]
}"#;

fn sweep() -> Sweep {
    Spec::parse(SPEC).unwrap().resolve(Path::new(".")).unwrap()
}

fn run(sweep: &Sweep, dir: &Path, shard: Shard, threads: usize) -> ecowalker_sweep::runner::Report {
    run_shard(sweep, dir, shard, &RunOptions::new(threads, "test"), &mut |_| {}).unwrap()
}

/// Every cell but the wall time, floats by their bits.
fn assert_same_results(a: &Table, b: &Table) {
    assert_eq!(a.columns, b.columns);
    assert_eq!(a.rows.len(), b.rows.len());
    let wall = a.column(WALL_TIME).unwrap();
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
            if k != wall {
                assert!(x.same_bits(y), "column {}: {x:?} vs {y:?}", a.columns[k].0);
            }
        }
    }
}

#[test]
fn same_spec_same_results_whatever_the_threads() {
    let s = sweep();
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let ra = run(&s, a.path(), Shard::ALL, 1);
    let rb = run(&s, b.path(), Shard::ALL, 2);
    assert_eq!((ra.progress.computed, rb.progress.computed), (9, 9));
    let (ta, tb) = (Table::read(&ra.file.unwrap()).unwrap(), Table::read(&rb.file.unwrap()).unwrap());
    assert_same_results(&ta, &tb);
    assert_eq!(ta.metadata, tb.metadata, "same spec hash, program, seed");
    assert_eq!(ta.meta("ecowalker.spec_hash"), Some(s.hash.as_str()));
    // Rows are sorted by id and the points vary: not nine copies of one walk.
    let ids: Vec<i64> = ta.rows.iter().map(|r| if let Cell::Int(i) = r[0] { i } else { -1 }).collect();
    assert_eq!(ids, (0..9).collect::<Vec<_>>());
    // Each point walked its own walk: nine different speeds (a copy of one walk would repeat one).
    let x = ta.column("speed_mps").unwrap();
    let mut values: Vec<u64> = ta.rows.iter().filter_map(|r| r[x].as_f64()).map(f64::to_bits).collect();
    values.sort_unstable();
    values.dedup();
    assert_eq!(values.len(), 9, "{} distinct results of {}", values.len(), ta.columns[x].0);
    let k_sol = ta.column("ankle.sol_fraction").unwrap();
    assert_eq!(ta.rows[4][k_sol].as_f64(), Some(0.6));
}

#[test]
fn sharded_equals_unsharded() {
    let s = sweep();
    let (whole, parts) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    run(&s, whole.path(), Shard::ALL, 2);
    for index in 0..4 {
        let r = run(&s, parts.path(), Shard { index, count: 4 }, 1);
        assert_eq!(r.progress.computed, Shard { index, count: 4 }.ids(9).count() as u64);
    }
    assert_eq!(std::fs::read_dir(parts.path()).unwrap().filter(|e| e.as_ref().unwrap().path().is_file()).count(), 4);
    assert_same_results(&store::read_all(whole.path(), &s).unwrap(), &store::read_all(parts.path(), &s).unwrap());
}

#[test]
fn resume_recomputes_only_what_is_missing() {
    let s = sweep();
    let dir = tempfile::tempdir().unwrap();
    let shards: Vec<Shard> = (0..3).map(|index| Shard { index, count: 3 }).collect();
    let files: Vec<_> = shards.iter().map(|&sh| run(&s, dir.path(), sh, 2).file.unwrap()).collect();
    let before = store::read_all(dir.path(), &s).unwrap();
    let kept = std::fs::read(&files[0]).unwrap();

    std::fs::remove_file(&files[1]).unwrap();
    let contents = store::scan(dir.path(), &s).unwrap();
    assert_eq!(contents.done.len(), 6, "the deleted shard's three points are missing");
    for &sh in &shards {
        let r = run(&s, dir.path(), sh, 2);
        let expected = if sh.index == 1 { 3 } else { 0 };
        assert_eq!(r.progress.computed, expected, "shard {}", sh.index);
        assert_eq!(r.file.is_some(), sh.index == 1);
    }
    assert_eq!(std::fs::read(&files[0]).unwrap(), kept, "an untouched shard's file is not rewritten");
    assert_same_results(&before, &store::read_all(dir.path(), &s).unwrap());

    // Points of an interrupted shard left in progress files are kept: only the rest is computed.
    std::fs::remove_file(&files[2]).unwrap();
    let mut one = Table::new(store::columns(&s), store::metadata(&s, shards[2], "test"));
    one.rows.push(before.rows.iter().find(|r| r[0] == Cell::Int(2)).unwrap().clone());
    std::fs::create_dir_all(dir.path().join(store::PROGRESS_DIR)).unwrap();
    one.write(&store::chunk_path(dir.path(), shards[2], 2)).unwrap();
    let r = run(&s, dir.path(), shards[2], 2);
    assert_eq!((r.progress.already_done, r.progress.computed), (1, 2));
    assert_same_results(&before, &store::read_all(dir.path(), &s).unwrap());
}

#[test]
fn a_folder_of_another_spec_is_refused() {
    let s = sweep();
    let dir = tempfile::tempdir().unwrap();
    run(&s, dir.path(), Shard { index: 0, count: 9 }, 1);
    let other = Spec::parse(&SPEC.replace("9.0", "9.5")).unwrap().resolve(Path::new(".")).unwrap();
    assert_ne!(other.hash, s.hash);
    let e = store::scan(dir.path(), &other).unwrap_err().to_string();
    assert!(e.contains("another spec"), "{e}");
}

fn refused(spec: &str) -> String {
    match Spec::parse(spec).and_then(|s| s.resolve(Path::new("."))) {
        Ok(_) => panic!("accepted: {spec}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn malformed_or_contradictory_specs_name_the_key() {
    let grid = |axes: &str| format!(r#"{{ "name": "x", "grid": [{axes}] }}"#);
    let cases: Vec<(String, &str)> = vec![
        (r#"{ "name": "x", "grid": [], "colour": 1 }"#.into(), "colour"),
        (r#"{ "name": "x" }"#.into(), "grid"),
        (grid(r#"{ "parameter": "springs.k_sol_n_per_mm", "from": 1, "to": 2 }"#), "grid[0].values"),
        (grid(r#"{ "parameter": "springs.k_sol_n_per_mm", "values": [1], "steps": 2 }"#), "grid[0].values"),
        (grid(r#"{ "parameter": "springs.k_sol_n_per_mm", "from": 1, "to": 2, "steps": 0 }"#), "grid[0].steps"),
        (grid(r#"{ "parameter": "springs.k_sool_n_per_mm", "values": [1] }"#), "springs.k_sool_n_per_mm"),
        (grid(r#"{ "parameter": "springs.k_sol_n_per_mm", "values": [-1] }"#), "springs.k_sol_n_per_mm"),
        (grid(r#"{ "parameter": "springs", "values": [1] }"#), "springs"),
        (
            grid(
                r#"{ "parameter": "springs.k_sol_n_per_mm", "values": [1] },
                   { "parameter": "springs.k_sol_n_per_mm", "values": [2] }"#,
            ),
            "swept twice",
        ),
        (
            grid(
                r#"{ "parameter": "ankle.sol_fraction", "values": [0.5] },
                   { "parameter": "springs.k_gas_n_per_mm", "values": [2] }"#,
            ),
            "springs.k_gas_n_per_mm",
        ),
        (grid(r#"{ "parameter": "ankle.sol_fraction", "values": [1.5] }"#), "ankle.sol_fraction"),
        (
            r#"{ "name": "x", "set": { "springs.k_sol_n_per_mm": 3 },
                 "grid": [{ "parameter": "springs.k_sol_n_per_mm", "values": [1] }] }"#
                .into(),
            "both swept and fixed",
        ),
        (
            r#"{ "name": "x", "set": { "springs.k_sol_n_per_mm": 3 },
                 "grid": [{ "parameter": "ankle.k_total_n_per_mm", "values": [1] }] }"#
                .into(),
            "springs.k_sol_n_per_mm",
        ),
        (
            r#"{ "name": "x", "sample": { "method": "sobol", "points": 4,
                 "parameters": [{ "parameter": "springs.k_sol_n_per_mm", "from": 3, "to": 1 }] } }"#
                .into(),
            "sample.parameters[0]",
        ),
        (r#"{ "name": "x", "sample": { "method": "halton", "points": 4, "parameters": [] } }"#.into(), "sample.method"),
        (r#"{ "name": "x", "config": "gaz", "grid": [] }"#.into(), "gaz"),
        (r#"{ "name": "x", "set": { "protocol.duration_s": -1 }, "grid": [] }"#.into(), "protocol.duration_s"),
    ];
    for (spec, key) in cases {
        let e = refused(&spec);
        assert!(e.contains(key), "expected `{key}` in: {e}\n(spec {spec})");
    }
}

#[test]
fn samples_are_seeded_and_fill_their_box() {
    let spec = |method: &str, seed: u32| {
        format!(
            r#"{{ "name": "s", "sample": {{ "method": "{method}", "points": 16, "seed": {seed},
                 "parameters": [
                    {{ "parameter": "springs.sol_rest_ankle_deg", "from": -30, "to": -10 }},
                    {{ "parameter": "springs.gas_rest_ankle_deg", "from": -30, "to": -10 }} ] }} }}"#
        )
    };
    for method in ["sobol", "latin-hypercube"] {
        let a = Spec::parse(&spec(method, 1)).unwrap().resolve(Path::new(".")).unwrap();
        let b = Spec::parse(&spec(method, 1)).unwrap().resolve(Path::new(".")).unwrap();
        let c = Spec::parse(&spec(method, 2)).unwrap().resolve(Path::new(".")).unwrap();
        assert_eq!(a.len(), 16);
        assert_eq!(a.hash, b.hash);
        assert_ne!(a.hash, c.hash);
        assert_eq!(a.values(7), b.values(7));
        assert_ne!(a.values(7), c.values(7));
        for id in 0..16 {
            let cfg = a.config(id).unwrap();
            assert!((-30.0..=-10.0).contains(&cfg.springs.sol_rest_ankle_deg));
            assert_eq!(cfg.springs.sol_rest_ankle_deg, a.values(id)[0]);
        }
    }
}

#[test]
fn the_derived_split_sets_both_springs() {
    let s = sweep();
    let c = s.config(5).unwrap(); // k_total 5.9, sol_fraction 1.0
    assert_eq!(s.values(5), &[5.9, 1.0]);
    assert!((c.springs.k_sol_n_per_mm - 5.9).abs() < 1e-12);
    assert_eq!(c.springs.k_gas_n_per_mm, 0.0);
    let c = s.config(0).unwrap(); // 2.0, 0.2
    assert!((c.springs.k_sol_n_per_mm - 0.4).abs() < 1e-12 && (c.springs.k_gas_n_per_mm - 1.6).abs() < 1e-12);
}
