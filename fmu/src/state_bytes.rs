//! A small little-endian byte format for serialised FMU states: exact (f64 bits), versioned by the
//! instance's header, and checked on reading (a short or foreign buffer is an error, never a panic).

use ecowalker_model::State;

use crate::parameters::ParamValues;

#[derive(Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub fn f64(&mut self, x: f64) -> &mut Self {
        self.0.extend(x.to_le_bytes());
        self
    }
    pub fn f64s(&mut self, xs: &[f64]) -> &mut Self {
        xs.iter().for_each(|&x| {
            self.f64(x);
        });
        self
    }
    pub fn u64(&mut self, x: u64) -> &mut Self {
        self.0.extend(x.to_le_bytes());
        self
    }
    pub fn u8(&mut self, x: u8) -> &mut Self {
        self.0.push(x);
        self
    }
    pub fn str(&mut self, s: &str) -> &mut Self {
        self.u64(s.len() as u64);
        self.0.extend(s.as_bytes());
        self
    }
    /// The plant's state, in the model's own layout ([`State::write_bytes`]).
    pub fn state(&mut self, s: &State) -> &mut Self {
        s.write_bytes(&mut self.0);
        self
    }
    /// The component kind tag and the parameter values.
    pub fn params(&mut self, kind: u8, p: &ParamValues) -> &mut Self {
        self.u8(kind).u64(p.configuration() as u64);
        let overrides: Vec<_> = p.overrides().collect();
        self.u64(overrides.len() as u64);
        for (key, value, boolean) in overrides {
            self.str(key).f64(value).u8(u8::from(boolean));
        }
        self
    }
}

pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.bytes.len() < n {
            return Err("saved state is truncated".into());
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for x in &mut out {
            *x = self.f64()?;
        }
        Ok(out)
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn str(&mut self) -> Result<String, String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| "saved state is corrupt".to_string())?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| "saved state has a non-UTF-8 key".into())
    }
    /// The kind tag (checked against `kind`) and the parameter values.
    pub fn params(&mut self, kind: u8) -> Result<ParamValues, String> {
        let found = self.u8()?;
        if found != kind {
            return Err(format!("saved state belongs to another component (kind {found}, expected {kind})"));
        }
        let configuration = self.u64()? as i32;
        let n = self.u64()?;
        if n > 10_000 {
            return Err("saved state is corrupt (too many parameters)".into());
        }
        let mut overrides = Vec::new();
        for _ in 0..n {
            overrides.push((self.str()?, self.f64()?, self.u8()? != 0));
        }
        ParamValues::from_parts(configuration, overrides)
    }
    /// A plant state written by [`Writer::state`].
    pub fn state(&mut self) -> Result<State, String> {
        let (state, n) = State::read_bytes(self.bytes).map_err(|e| e.to_string())?;
        self.bytes = &self.bytes[n..];
        Ok(state)
    }
    pub fn finish(&self) -> Result<(), String> {
        if self.bytes.is_empty() { Ok(()) } else { Err("saved state has trailing bytes".into()) }
    }
}
