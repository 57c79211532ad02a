//! The gait's stability (docs/stability.md) for the paper's configurations: the multipliers do not
//! hang on the section or the step, and the basin's test tells a returned gait from a fallen one.

use ecowalker_model::presets::preset;
use ecowalker_model::stability::basin::{Perturbation, fate};
use ecowalker_model::stability::{self, Options, linearisable, walk_to_gait};

fn largest(name: &str, section: f64) -> (f64, f64) {
    let config = linearisable(&preset(name).unwrap());
    let o = Options { section_phase_cycles: section, ..Options::default() };
    let gait = walk_to_gait(&config, &o).unwrap();
    let s = stability::analyse(&gait, &o).unwrap();
    let f = s.floquet.unwrap_or_else(|| panic!("{name}: not periodic (spread {:e})", s.spread));
    (f.largest_modulus, f.halving_change)
}

/// Floquet multipliers are the orbit's, not the section's: on the sections at the left
/// oscillator's phase 0 and 0.5 (the right leg's phase 0, where the eigenvector is the mirror
/// image) the largest moduli agree to 1 %, the bound of the step check, which each passes.
#[test]
fn the_multipliers_do_not_depend_on_the_section() {
    for name in ["sol", "gas"] {
        let (a, ha) = largest(name, 0.0);
        let (b, hb) = largest(name, 0.5);
        assert!(ha < 0.01 && hb < 0.01, "{name}: halving the step changes the largest modulus by {ha} / {hb}");
        assert!((a - b).abs() / a < 0.01, "{name}: largest modulus {a} on one section, {b} on the other");
        assert!(a < 1.0, "{name}: the paper's gait is unstable: {a}");
    }
}

/// A small push returns to the gait; a large one does not (the robot falls or walks off elsewhere).
#[test]
fn a_small_push_returns_and_a_large_one_does_not() {
    let config = preset("sol").unwrap();
    let o = Options::default();
    let gait = walk_to_gait(&config, &o).unwrap();
    let small = Perturbation { push_mps: 0.05, phase_cycles: 0.0, ankle_deg: 0.0 };
    let f = fate(&gait.fixed.state, &gait.samples, 0.0, &small, 30, 0.02);
    assert!(f.returned(), "{f:?}");
    let large = Perturbation { push_mps: -2.0, phase_cycles: 0.0, ankle_deg: 0.0 };
    let f = fate(&gait.fixed.state, &gait.samples, 0.0, &large, 30, 0.02);
    assert!(!f.returned(), "{f:?}");
}
