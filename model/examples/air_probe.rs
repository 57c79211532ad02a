use ecowalker_model::{conventions::Z, presets, simulate::Simulation};
fn main() {
    let sets: Vec<String> = std::env::args().skip(1).collect();
    let c = presets::apply_overrides(&presets::preset("gas-sol").unwrap(), &sets).unwrap();
    let mut sim = Simulation::new(&c);
    sim.plant.model.mass_x += 1e6;
    sim.plant.model.mass_z += 1e6;
    sim.plant.model.trunk_mass = 0.0;
    let mut s = sim.plant.state().clone();
    s.q[Z] = 1.0;
    sim.plant.set_state(s);
    for n in 0..3000 {
        let (o, k) = sim.tick(true).unwrap().unwrap();
        if n % 50 == 0 && n >= 2000 {
            println!(
                "t {:5.2} hip {:6.1}/{:6.1} {:5.1}A knee {:6.1}/{:6.1} {:5.1}A ankle {:6.1} toe {:5.1}",
                o.t,
                o.angles[0][0].to_degrees(),
                k.references[0].to_degrees(),
                o.currents[0],
                o.angles[0][1].to_degrees(),
                k.references[1].to_degrees(),
                o.currents[1],
                o.angles[0][2].to_degrees(),
                o.angles[0][3].to_degrees()
            );
        }
    }
}
