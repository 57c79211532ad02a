//! EcoWalkerController: the paper's CPG and PD law as a co-simulation component, sampled at
//! `controller.rate_hz`. Inputs: the measured hip and knee angles; outputs: the four motor current
//! commands, the four reference angles, the two oscillator phases and the gain schedule's factors.
//!
//! Timing: samples fall at `start + k T`; a sample is taken when a measurement arrives, as on the
//! robot's computer. At a sample instant, once the angles have been set, the current commands are
//! that sample (direct feedthrough: set the angles, then read the currents, and the FMU loop equals
//! the native one sample for sample). Until new angles are set the commands hold the last sample
//! (so a Jacobi master, which reads right after the step, gets the last sample taken with the right
//! angles: one sample of latency, never a sample mixing new references with old angles). `doStep`
//! commits every sample inside the step with the inputs held.

use std::sync::Arc;

use ecowalker_model::controller::{Controller, ControllerOutput, ControllerSettings, quantise};
use ecowalker_model::conventions::{MOTORS, Side};
use ecowalker_model::recording::channels;

use crate::instance::Core;
use crate::parameters::{self, Param, ParamValues};
use crate::params_vars;
use crate::plant::current_command;
use crate::state_bytes::{Reader, Writer};
use crate::variables::{Causality, Component, Variable};

pub const MODEL_IDENTIFIER: &str = "EcoWalkerController";
const KIND: u8 = 2;
const FIRST_INPUT_VR: u32 = 10;
/// Value references of the fault-injection parameters (see [`FAULTS`]).
const FIRST_FAULT_VR: u32 = 90;
/// Fault injection, for testing a master's failure handling (a hardware bridge, a co-simulation
/// master): from the given time on, `doStep` fails, or the current commands are NaN. Negative
/// (the default) is never.
pub const FAULTS: [(&str, &str); 2] = [
    (
        "fault.step_error_at_s",
        "Test hook: doStep returns an error once the step reaches this time, s (negative = never). Source: test hook.",
    ),
    (
        "fault.non_finite_at_s",
        "Test hook: the current commands are NaN from this time on, s (negative = never). Source: test hook.",
    ),
];
const FIRST_OUTPUT_VR: u32 = 100;

/// The controller's variable table.
pub struct Table {
    pub component: Component,
    params: Vec<Param>,
}

impl Table {
    pub fn new() -> Self {
        let params = parameters::table(&["controller"], &[]);
        let mut variables = params_vars::rows(&params);
        for (m, &(side, joint)) in MOTORS.iter().enumerate() {
            variables.push(
                Variable::real(channels::angle(side, joint), FIRST_INPUT_VR + m as u32, Causality::Input, Some("rad"))
                    .describe(format!(
                        "{} {} joint angle as measured (quantised to the encoder's counts)",
                        side.name(),
                        joint.name()
                    ))
                    .start(0.0),
            );
        }
        for (k, (name, text)) in FAULTS.iter().enumerate() {
            variables.push(
                Variable::real(*name, FIRST_FAULT_VR + k as u32, Causality::Parameter, Some("s"))
                    .describe(*text)
                    .start(-1.0),
            );
        }
        let mut vr = FIRST_OUTPUT_VR;
        let mut out = |variables: &mut Vec<Variable>, v: Variable| {
            variables.push(Variable { vr, ..v });
            vr += 1;
        };
        for &(side, joint) in &MOTORS {
            let mut v = Variable::real(current_command(side, joint), 0, Causality::Output, Some("A"))
                .describe(format!("{} {} motor current command of the PD law", side.name(), joint.name()));
            v.depends_on = (0..4).map(|m| FIRST_INPUT_VR + m).collect();
            out(&mut variables, v);
        }
        // Setting the angles at a sample instant takes the sample: the references and phases change
        // to it (the oscillators step with their coupling), whatever the angles' values.
        let angles: Vec<u32> = (0..4).map(|m| FIRST_INPUT_VR + m).collect();
        for &(side, joint) in &MOTORS {
            let mut v = Variable::real(channels::reference(side, joint), 0, Causality::Output, Some("rad"))
                .describe(format!("{} {} reference angle of the CPG", side.name(), joint.name()));
            v.depends_on = angles.clone();
            out(&mut variables, v);
        }
        for side in Side::BOTH {
            let mut v = Variable::real(channels::cpg_phase(side), 0, Causality::Output, Some("rad"))
                .describe(format!("{} oscillator phase, in [0, 2 pi)", side.name()));
            v.depends_on = angles.clone();
            out(&mut variables, v);
        }
        for &(side, joint) in &MOTORS {
            for (name, gain) in [(channels::kp_factor(side, joint), "kp"), (channels::kd_factor(side, joint), "kd")] {
                let mut v = Variable::real(name, 0, Causality::Output, None).describe(format!(
                    "The gain schedule's factor on the {} {} motor's {gain} at this sample (1: the paper's gain)",
                    side.name(),
                    joint.name()
                ));
                v.depends_on = angles.clone();
                out(&mut variables, v);
            }
        }
        let component = Component::new(
            MODEL_IDENTIFIER,
            "EcoWalker's controller: two coupled phase oscillators (CPG) with the paper's piecewise hip and knee phase maps, and the PD law that turns angle error into motor current, sampled at controller.rate_hz",
            variables,
            1e-3,
        );
        Table { component, params }
    }
}

impl Default for Table {
    fn default() -> Self {
        Self::new()
    }
}

/// The controller built from its parameters, with the encoder resolution it quantises by.
#[derive(Clone)]
struct Built {
    controller: Controller,
    params: ParamValues,
    counts: f64,
}

/// One controller instance's data.
#[derive(Clone)]
pub struct ControllerCore {
    table: Arc<Table>,
    params: ParamValues,
    /// Measured angles, motor order, rad.
    measured: [f64; 4],
    built: Option<Built>,
    start_time: f64,
    time: f64,
    /// The last committed sample's output (held between samples).
    held: Option<ControllerOutput>,
    /// The sample at the current instant for the current inputs (cache).
    live: Option<ControllerOutput>,
    /// Inputs set since the last step (a measurement arrived at this instant).
    measured_now: bool,
    /// The fault-injection times of [`FAULTS`], s (negative = never).
    faults: [f64; 2],
}

impl ControllerCore {
    pub fn new(table: Arc<Table>) -> Self {
        ControllerCore {
            table,
            params: ParamValues::default(),
            measured: [0.0; 4],
            built: None,
            start_time: 0.0,
            time: 0.0,
            held: None,
            live: None,
            measured_now: false,
            faults: [-1.0; 2],
        }
    }

    fn quantised(&self, b: &Built) -> [f64; 4] {
        self.measured.map(|a| quantise(a, b.counts))
    }

    fn sample_time(b: &Built, start: f64, k: u64) -> f64 {
        start + k as f64 * b.controller.settings.period
    }

    fn output(&mut self) -> Result<ControllerOutput, String> {
        let b = self.built.as_ref().ok_or("the controller is built on entering initialisation mode")?;
        let period = b.controller.settings.period;
        let at_sample =
            (self.time - Self::sample_time(b, self.start_time, b.controller.state.ticks)).abs() <= 1e-6 * period;
        if (!at_sample || !self.measured_now)
            && let Some(held) = self.held
        {
            return Ok(held);
        }
        if self.live.is_none() {
            let mut sample = b.controller.sample(self.quantised(b)).0;
            if self.faults[1] >= 0.0 && self.time >= self.faults[1] - 1e-6 * period {
                sample.currents = [f64::NAN; 4];
            }
            self.live = Some(sample);
        }
        Ok(self.live.expect("just computed"))
    }
}

impl Core for ControllerCore {
    fn component(&self) -> &Component {
        &self.table.component
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        if vr == 0 {
            return Ok(self.time);
        }
        if let Some(p) = params_vars::param(&self.table.params, vr) {
            return Ok(self.params.value(p));
        }
        if let Some(m @ 0..4) = vr.checked_sub(FIRST_INPUT_VR) {
            return Ok(self.measured[m as usize]);
        }
        if let Some(k @ 0..2) = vr.checked_sub(FIRST_FAULT_VR) {
            return Ok(self.faults[k as usize]);
        }
        let out = self.output()?;
        match vr.checked_sub(FIRST_OUTPUT_VR) {
            Some(i @ 0..4) => Ok(out.currents[i as usize]),
            Some(i @ 4..8) => Ok(out.references[i as usize - 4]),
            Some(i @ 8..10) => Ok(out.phases[i as usize - 8]),
            Some(i @ 10..18) => {
                let (m, k) = ((i as usize - 10) / 2, i % 2);
                Ok(if k == 0 { out.kp_factors[m] } else { out.kd_factors[m] })
            }
            _ => Err(format!("unknown value reference {vr}")),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if let Some(p) = params_vars::param(&self.table.params, vr) {
            let p = p.clone();
            return self.params.set(&p, value);
        }
        if let Some(k @ 0..2) = vr.checked_sub(FIRST_FAULT_VR) {
            if value.is_nan() {
                return Err(format!("{} must be a number of seconds, got NaN", FAULTS[k as usize].0));
            }
            self.faults[k as usize] = value;
            self.live = None;
            return Ok(());
        }
        let Some(m @ 0..4) = vr.checked_sub(FIRST_INPUT_VR) else {
            return Err(format!("value reference {vr} cannot be set"));
        };
        if !value.is_finite() {
            let name = &self.table.component.variables.iter().find(|v| v.vr == vr).expect("input").name;
            return Err(format!("input {name} must be finite, got {value}"));
        }
        self.measured[m as usize] = value;
        self.measured_now = true;
        self.live = None;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        params_vars::get_integer(&self.params, vr)
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        params_vars::set_integer(&mut self.params, vr, value)
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        params_vars::get_boolean(&self.table.params, &self.params, vr)
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        params_vars::set_boolean(&self.table.params, &mut self.params, vr, value)
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        let same = self.built.as_ref().is_some_and(|b| b.params == self.params) && self.start_time == start_time;
        if !same {
            let config = self.params.config().map_err(|e| e.to_string())?;
            let controller = Controller::new(ControllerSettings::from_config(&config.controller));
            let counts = config.controller.encoder_counts_per_joint_rev;
            self.built = Some(Built { controller, params: self.params.clone(), counts });
            self.start_time = start_time;
            self.time = start_time;
            self.held = None;
            self.live = None;
            self.measured_now = false;
        }
        Ok(())
    }

    fn setup(&self) -> String {
        let rate = self.params.current().controller.rate_hz;
        let faults: Vec<String> = FAULTS
            .iter()
            .zip(self.faults)
            .filter(|(_, t)| *t >= 0.0)
            .map(|((name, _), t)| format!("{name} = {t} s"))
            .collect();
        let faults =
            if faults.is_empty() { String::new() } else { format!("; fault injection on: {}", faults.join(", ")) };
        format!("{}; samples every {} s ({rate} Hz){faults}", self.params.describe(), 1.0 / rate)
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let end = t + h;
        let fail_at = self.faults[0];
        if fail_at >= 0.0 && end >= fail_at {
            return Err(format!("fault injected: fault.step_error_at_s = {fail_at} s, and this step ends at {end} s"));
        }
        let measured = {
            let b = self.built.as_ref().ok_or("not initialised")?;
            self.quantised(b)
        };
        let start = self.start_time;
        let b = self.built.as_mut().ok_or("not initialised")?;
        let period = b.controller.settings.period;
        while Self::sample_time(b, start, b.controller.state.ticks) < end - 1e-6 * period {
            self.held = Some(b.controller.step(measured));
        }
        self.time = end;
        self.live = None;
        self.measured_now = false;
        Ok(())
    }

    fn reset(&mut self) {
        *self = ControllerCore::new(self.table.clone());
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.params(KIND, &self.params)
            .f64(self.start_time)
            .f64(self.time)
            .f64s(&self.measured)
            .u8(u8::from(self.measured_now))
            .f64s(&self.faults);
        match &self.held {
            Some(o) => {
                w.u8(1).f64s(&o.currents).f64s(&o.references).f64s(&o.phases).f64s(&o.kp_factors).f64s(&o.kd_factors)
            }
            None => w.u8(0),
        };
        match &self.built {
            Some(b) => {
                let s = &b.controller.state;
                w.u8(1).params(KIND, &b.params).f64s(&s.phase).u64(s.ticks);
                match s.previous_error {
                    Some(e) => w.u8(1).f64s(&e),
                    None => w.u8(0),
                };
            }
            None => {
                w.u8(0);
            }
        }
        w.0
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = Reader::new(bytes);
        let params = r.params(KIND)?;
        let (start_time, time) = (r.f64()?, r.f64()?);
        let measured = r.f64s::<4>()?;
        let measured_now = r.u8()? != 0;
        let faults = r.f64s::<2>()?;
        let held = if r.u8()? == 1 {
            Some(ControllerOutput {
                currents: r.f64s::<4>()?,
                references: r.f64s::<4>()?,
                phases: r.f64s::<2>()?,
                kp_factors: r.f64s::<4>()?,
                kd_factors: r.f64s::<4>()?,
            })
        } else {
            None
        };
        let built = if r.u8()? == 1 {
            let bparams = r.params(KIND)?;
            let config = bparams.config().map_err(|e| e.to_string())?;
            let mut controller = Controller::new(ControllerSettings::from_config(&config.controller));
            controller.state.phase = r.f64s::<2>()?;
            controller.state.ticks = r.u64()?;
            controller.state.previous_error = if r.u8()? == 1 { Some(r.f64s::<4>()?) } else { None };
            Some(Built { controller, params: bparams, counts: config.controller.encoder_counts_per_joint_rev })
        } else {
            None
        };
        r.finish()?;
        *self = ControllerCore {
            table: self.table.clone(),
            params,
            measured,
            built,
            start_time,
            time,
            held,
            live: None,
            measured_now,
            faults,
        };
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Core> {
        Box::new(self.clone())
    }
}
