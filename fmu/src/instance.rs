//! One FMU instance, whatever the standard: the FMI state machine (which call is allowed when), the
//! logger, saved states, and the component behind it ([`Core`]). The C ABI modules only convert
//! pointers and statuses; every rule lives here, once for FMI 2.0 and 3.0.

use crate::variables::{Causality, Component, VarType};

/// The FMI state machine, reduced to what both standards share.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
    /// After an error: only getters, saved-state restore, reset and free are allowed.
    Error,
}

/// Outcome of a call, before conversion to the standard's status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
}

/// What a component does; the instance calls it only when the state machine allows the call.
pub trait Core {
    fn component(&self) -> &Component;
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&mut self, vr: u32) -> Result<i32, String>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String>;
    /// Builds the model from the parameters; called on entering initialisation and, after further
    /// parameter changes, again on leaving it.
    fn initialize(&mut self, start_time: f64) -> Result<(), String>;
    /// What initialisation set up (the configuration, the parameters changed from it, the step),
    /// for the `logInitialization` category.
    fn setup(&self) -> String;
    fn time(&self) -> f64;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    fn reset(&mut self);
    fn serialize(&self) -> Vec<u8>;
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String>;
    fn clone_box(&self) -> Box<dyn Core>;
}

/// Where log messages go (set by the C ABI module from the importer's callbacks).
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

/// A saved state (`getFMUstate`): the component and the phase.
pub struct Snapshot {
    core: Box<dyn Core>,
    phase: Phase,
    start_time: f64,
}

/// A live instance.
pub struct Instance {
    pub name: String,
    core: Box<dyn Core>,
    phase: Phase,
    logging_on: bool,
    log: LogSink,
    start_time: f64,
    stop_time: Option<f64>,
}

/// Serialised saved states begin with this, then the phase byte.
const STATE_MAGIC: &[u8; 8] = b"EWFMUST2";

impl Instance {
    pub fn new(name: String, core: Box<dyn Core>, logging_on: bool, log: LogSink) -> Self {
        Instance { name, core, phase: Phase::Instantiated, logging_on, log, start_time: 0.0, stop_time: None }
    }

    pub fn component(&self) -> &Component {
        self.core.component()
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Logs an error (always: the importer must learn why a call failed) or, with logging on, anything else.
    pub fn log(&self, status: Status, message: &str) {
        let category = match status {
            Status::Error | Status::Discard => "logStatusError",
            Status::Warning => "logStatusWarning",
            Status::Ok => "logAll",
        };
        if self.logging_on || matches!(status, Status::Error | Status::Discard | Status::Warning) {
            (self.log)(status, category, message);
        }
    }

    /// Logs `message` as an error and returns the error status.
    pub fn fail(&mut self, function: &str, message: &str) -> Status {
        self.log(Status::Error, &format!("{function}: {message}"));
        Status::Error
    }

    /// Like [`fail`](Self::fail), and the instance can no longer step (FMI's error state).
    pub fn fail_hard(&mut self, function: &str, message: &str) -> Status {
        self.phase = Phase::Error;
        self.fail(function, message)
    }

    pub fn set_debug_logging(&mut self, on: bool) {
        self.logging_on = on;
    }

    fn require(&mut self, function: &str, allowed: &[Phase]) -> Result<(), Status> {
        if allowed.contains(&self.phase) {
            Ok(())
        } else {
            Err(self.fail(function, &format!("not allowed in phase {:?} (allowed: {allowed:?})", self.phase)))
        }
    }

    /// `setupExperiment` (FMI 2.0) / the experiment part of `enterInitializationMode` (FMI 3.0).
    pub fn setup_experiment(&mut self, function: &str, start: f64, stop: Option<f64>) -> Status {
        if let Err(s) = self.require(function, &[Phase::Instantiated]) {
            return s;
        }
        if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < start) {
            return self.fail(function, &format!("bad experiment: start {start}, stop {stop:?}"));
        }
        self.start_time = start;
        self.stop_time = stop;
        Status::Ok
    }

    pub fn enter_initialization(&mut self, function: &str) -> Status {
        if let Err(s) = self.require(function, &[Phase::Instantiated]) {
            return s;
        }
        if let Err(e) = self.core.initialize(self.start_time) {
            return self.fail(function, &e);
        }
        self.phase = Phase::Initialization;
        Status::Ok
    }

    pub fn exit_initialization(&mut self, function: &str) -> Status {
        if let Err(s) = self.require(function, &[Phase::Initialization]) {
            return s;
        }
        if let Err(e) = self.core.initialize(self.start_time) {
            return self.fail(function, &e);
        }
        self.phase = Phase::Stepping;
        if self.logging_on {
            let setup = format!(
                "{function}: instance `{}` starts at t = {} s: {}",
                self.name,
                self.start_time,
                self.core.setup()
            );
            (self.log)(Status::Ok, "logInitialization", &setup);
        }
        Status::Ok
    }

    pub fn terminate(&mut self, function: &str) -> Status {
        if let Err(s) = self.require(function, &[Phase::Initialization, Phase::Stepping, Phase::Error]) {
            return s;
        }
        self.phase = Phase::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        self.core.reset();
        self.phase = Phase::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        Status::Ok
    }

    pub fn do_step(&mut self, function: &str, t: f64, h: f64) -> Status {
        if let Err(s) = self.require(function, &[Phase::Stepping]) {
            return s;
        }
        if h.is_nan() || h <= 0.0 || !h.is_finite() || !t.is_finite() {
            return self
                .fail(function, &format!("communication step must be positive and finite, got t = {t}, h = {h}"));
        }
        let expected = self.core.time();
        if (t - expected).abs() > 1e-9 * (1.0 + expected.abs()) {
            return self.fail(
                function,
                &format!("communication point {t} s is not the instance's time {expected} s (restore a saved state to go back)"),
            );
        }
        if let Some(stop) = self.stop_time
            && t + h > stop * (1.0 + 1e-12) + 1e-12
        {
            return self.fail(function, &format!("step to {} s goes past the stop time {stop} s", t + h));
        }
        match self.core.do_step(t, h) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail_hard(function, &e),
        }
    }

    fn check_vr(&mut self, function: &str, vr: u32, ty: VarType) -> Result<Causality, Status> {
        match self.core.component().by_vr(vr) {
            Some(v) if v.ty == ty => Ok(v.causality),
            Some(v) => {
                let msg = format!("value reference {vr} ({}) is a {:?}, not a {ty:?}", v.name, v.ty);
                Err(self.fail(function, &msg))
            }
            None if vr == 0 && ty == VarType::Real => Ok(Causality::Output),
            None => Err(self.fail(function, &format!("unknown value reference {vr}"))),
        }
    }

    fn check_set(&mut self, function: &str, vr: u32, ty: VarType) -> Result<(), Status> {
        if self.phase == Phase::Error || self.phase == Phase::Terminated {
            return Err(self.fail(function, &format!("cannot set values in phase {:?}", self.phase)));
        }
        let causality = self.check_vr(function, vr, ty)?;
        let name = self.core.component().by_vr(vr).map_or("time".to_string(), |v| v.name.clone());
        match causality {
            Causality::Output => Err(self.fail(function, &format!("{name} is an output and cannot be set"))),
            Causality::Parameter if !matches!(self.phase, Phase::Instantiated | Phase::Initialization) => {
                Err(self.fail(function, &format!("{name} is a fixed parameter and cannot be set after initialisation")))
            }
            _ => Ok(()),
        }
    }

    fn check_get(&mut self, function: &str) -> Result<(), Status> {
        if self.phase == Phase::Instantiated {
            return Err(self.fail(function, "values can be read only after entering initialisation mode"));
        }
        Ok(())
    }

    /// Reads `vrs` of type `ty` into `out` with `read` (the component's getter of that type).
    fn get_values<T>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        read: fn(&mut dyn Core, u32) -> Result<T, String>,
    ) -> Status {
        if let Err(s) = self.check_get(function) {
            return s;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            if let Err(s) = self.check_vr(function, vr, ty) {
                return s;
            }
            match read(self.core.as_mut(), vr) {
                Ok(v) => *slot = v,
                Err(e) => return self.fail(function, &e),
            }
        }
        Status::Ok
    }

    /// Writes `values` to `vrs` of type `ty` with `write` (the component's setter of that type).
    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        write: fn(&mut dyn Core, u32, T) -> Result<(), String>,
    ) -> Status {
        for (&vr, &value) in vrs.iter().zip(values) {
            if let Err(s) = self.check_set(function, vr, ty) {
                return s;
            }
            if let Err(e) = write(self.core.as_mut(), vr, value) {
                return self.fail(function, &e);
            }
        }
        Status::Ok
    }

    pub fn get_real(&mut self, function: &str, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values(function, VarType::Real, vrs, out, |c, vr| c.get_real(vr))
    }

    pub fn set_real(&mut self, function: &str, vrs: &[u32], values: &[f64]) -> Status {
        self.set_values(function, VarType::Real, vrs, values, |c, vr, v| c.set_real(vr, v))
    }

    pub fn get_integer(&mut self, function: &str, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values(function, VarType::Integer, vrs, out, |c, vr| c.get_integer(vr))
    }

    pub fn set_integer(&mut self, function: &str, vrs: &[u32], values: &[i32]) -> Status {
        self.set_values(function, VarType::Integer, vrs, values, |c, vr, v| c.set_integer(vr, v))
    }

    pub fn get_boolean(&mut self, function: &str, vrs: &[u32], out: &mut [bool]) -> Status {
        self.get_values(function, VarType::Boolean, vrs, out, |c, vr| c.get_boolean(vr))
    }

    pub fn set_boolean(&mut self, function: &str, vrs: &[u32], values: &[bool]) -> Status {
        self.set_values(function, VarType::Boolean, vrs, values, |c, vr, v| c.set_boolean(vr, v))
    }

    /// `getFMUstate`.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot { core: self.core.clone_box(), phase: self.phase, start_time: self.start_time }
    }

    /// `setFMUstate`.
    pub fn restore(&mut self, snapshot: &Snapshot) {
        self.core = snapshot.core.clone_box();
        self.phase = snapshot.phase;
        self.start_time = snapshot.start_time;
    }

    /// `serializeFMUstate`: magic, the FMI major version, the component's model identifier, phase,
    /// start time, the component's bytes, and a CRC-32 of all of it.
    pub fn serialize(snapshot: &Snapshot, fmi_version: u8) -> Vec<u8> {
        let mut out = STATE_MAGIC.to_vec();
        out.push(fmi_version);
        let id = snapshot.core.component().model_identifier.as_bytes();
        out.push(id.len() as u8);
        out.extend(id);
        out.push(snapshot.phase as u8);
        out.extend(snapshot.start_time.to_le_bytes());
        out.extend(snapshot.core.serialize());
        let crc = crc32fast::hash(&out);
        out.extend(crc.to_le_bytes());
        out
    }

    /// `deSerializeFMUstate`: a saved state of this instance's component and FMI version, intact.
    pub fn deserialize(&self, bytes: &[u8], fmi_version: u8) -> Result<Snapshot, String> {
        let magic = STATE_MAGIC.len();
        if bytes.len() < magic + 4 || &bytes[..magic] != STATE_MAGIC {
            return Err("not an EcoWalker FMU state of this version (bad header)".into());
        }
        let (body, crc) = bytes.split_at(bytes.len() - 4);
        if crc32fast::hash(body).to_le_bytes() != crc {
            return Err("saved state is corrupt (its checksum does not match)".into());
        }
        let version = body[magic];
        if version != fmi_version {
            return Err(format!("an FMI {version}.0 state cannot be restored by an FMI {fmi_version}.0 instance"));
        }
        let id_len = usize::from(*body.get(magic + 1).ok_or("saved state is truncated")?);
        let id = body.get(magic + 2..magic + 2 + id_len).ok_or("saved state is truncated")?;
        let mine = self.core.component().model_identifier;
        if id != mine.as_bytes() {
            return Err(format!("a state of {}, not of {mine}", String::from_utf8_lossy(id)));
        }
        let at = magic + 2 + id_len;
        let head = at + 9;
        if body.len() < head {
            return Err("saved state is truncated".into());
        }
        let phase = match body[at] {
            0 => Phase::Instantiated,
            1 => Phase::Initialization,
            2 => Phase::Stepping,
            3 => Phase::Terminated,
            4 => Phase::Error,
            p => return Err(format!("saved state has an unknown phase {p}")),
        };
        let start_time = f64::from_le_bytes(body[at + 1..head].try_into().expect("8 bytes"));
        let mut core = self.core.clone_box();
        core.deserialize(&body[head..])?;
        Ok(Snapshot { core, phase, start_time })
    }
}
