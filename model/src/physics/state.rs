//! The plant's state: exactly what an FMU saves and restores (MuJoCo's `mjtState`).

use serde::{Deserialize, Serialize};

use crate::conventions::{Side, VecN};
use crate::error::StateBytesError;

/// Bits of [`Previous::active`] in use: the 6 contact points, then the 16 joint stops.
pub const ACTIVE_BITS: u32 = 22;

/// Time, generalised positions and velocities (see [`crate::conventions`] for their order and signs),
/// and the step that led here (the two-step integrator's memory).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub t: f64,
    pub q: VecN,
    pub v: VecN,
    /// The previous step's start and length; `None` at a start (the next step is then implicit Euler).
    #[serde(default)]
    pub previous: Option<Previous>,
}

/// Positions and velocities at the start of the last step, its length, and which one-sided elements
/// pushed at its end (the next step's first guess; bits 0-5 contact points, 6-21 joint stops).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Previous {
    pub q: VecN,
    pub v: VecN,
    pub h: f64,
    pub active: u32,
}

impl State {
    pub fn zeros() -> Self {
        State { t: 0.0, q: VecN::zeros(), v: VecN::zeros(), previous: None }
    }

    /// The joint angles (hip, knee, ankle, toe) of one leg, rad.
    pub fn leg_angles(&self, side: Side) -> [f64; 4] {
        let o = 2 + 4 * side.index();
        [self.q[o], self.q[o + 1], self.q[o + 2], self.q[o + 3]]
    }

    /// The joint rates (hip, knee, ankle, toe) of one leg, rad/s.
    pub fn leg_rates(&self, side: Side) -> [f64; 4] {
        let o = 2 + 4 * side.index();
        [self.v[o], self.v[o + 1], self.v[o + 2], self.v[o + 3]]
    }

    /// Appends the state's bytes, little-endian, in the one order [`State::read_bytes`] reads: `t`,
    /// `q`, `v`, then 1 and the previous step's `q`, `v`, `h` and active set (as a u64), or 0.
    pub fn write_bytes(&self, out: &mut Vec<u8>) {
        let f64s = |out: &mut Vec<u8>, xs: &[f64]| xs.iter().for_each(|x| out.extend(x.to_le_bytes()));
        f64s(out, &[self.t]);
        f64s(out, self.q.as_slice());
        f64s(out, self.v.as_slice());
        match &self.previous {
            Some(p) => {
                out.push(1);
                f64s(out, p.q.as_slice());
                f64s(out, p.v.as_slice());
                f64s(out, &[p.h]);
                out.extend(u64::from(p.active).to_le_bytes());
            }
            None => out.push(0),
        }
    }

    /// A state from the front of `bytes` as [`State::write_bytes`] wrote it, bit for bit, and the
    /// number of bytes it took; a short, non-finite or inconsistent one is an error.
    pub fn read_bytes(bytes: &[u8]) -> Result<(State, usize), StateBytesError> {
        let mut r = Cursor { bytes, at: 0 };
        let (t, q, v) = (r.f64()?, r.vec()?, r.vec()?);
        let previous = match r.take(1)?[0] {
            0 => None,
            1 => {
                let (pq, pv, h) = (r.vec()?, r.vec()?, r.f64()?);
                let active = u64::from_le_bytes(r.take(8)?.try_into().expect("8 bytes"));
                let active =
                    u32::try_from(active).ok().filter(|a| a >> ACTIVE_BITS == 0).ok_or(StateBytesError::ActiveSet)?;
                Some(Previous { q: pq, v: pv, h, active })
            }
            _ => return Err(StateBytesError::Flag),
        };
        let state = State { t, q, v, previous };
        if !state.is_finite() {
            return Err(StateBytesError::NonFinite);
        }
        Ok((state, r.at))
    }

    /// True when every number of the state is finite.
    pub fn is_finite(&self) -> bool {
        self.t.is_finite()
            && all_finite(&self.q, &self.v)
            && self.previous.as_ref().is_none_or(|p| p.h.is_finite() && all_finite(&p.q, &p.v))
    }
}

/// Reads little-endian numbers from the front of a byte slice.
struct Cursor<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Cursor<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], StateBytesError> {
        let b = self.bytes.get(self.at..self.at + n).ok_or(StateBytesError::Truncated)?;
        self.at += n;
        Ok(b)
    }
    fn f64(&mut self) -> Result<f64, StateBytesError> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn vec(&mut self) -> Result<VecN, StateBytesError> {
        let mut v = VecN::zeros();
        for x in v.iter_mut() {
            *x = self.f64()?;
        }
        Ok(v)
    }
}

/// True when every number of `q` and `v` is finite (the physics step's check, once a step).
#[inline]
pub fn all_finite(q: &VecN, v: &VecN) -> bool {
    // x * 0 is 0 for every finite x, NaN otherwise.
    (q * 0.0).sum() + (v * 0.0).sum() == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state read back from its bytes is the same bit for bit; every shorter prefix is refused.
    #[test]
    fn a_state_reads_back_from_its_bytes_exactly() {
        let mut s = State::zeros();
        s.t = 1.25;
        s.q[3] = -0.1 + f64::EPSILON;
        s.v[9] = 7.0e-300;
        for previous in [None, Some(Previous { q: s.v, v: s.q, h: 5e-4, active: 0b11 << 20 })] {
            s.previous = previous;
            let mut bytes = Vec::new();
            s.write_bytes(&mut bytes);
            bytes.push(0xAB);
            let (back, n) = State::read_bytes(&bytes).unwrap();
            assert_eq!(n, bytes.len() - 1, "the bytes after the state are not taken");
            let mut again = Vec::new();
            back.write_bytes(&mut again);
            assert_eq!(again, bytes[..n], "bit for bit");
            for k in 0..n {
                assert_eq!(State::read_bytes(&bytes[..k]).unwrap_err(), StateBytesError::Truncated, "prefix {k}");
            }
        }
        let mut bytes = Vec::new();
        State { previous: Some(Previous { q: s.q, v: s.v, h: 1e-3, active: 1 << ACTIVE_BITS }), ..s.clone() }
            .write_bytes(&mut bytes);
        assert_eq!(State::read_bytes(&bytes).unwrap_err(), StateBytesError::ActiveSet);
    }
}
