//! Sine and cosine for the kinematics and the CPG, inlined.
//!
//! A physics step takes eight (four segment directions per leg); as calls, the system's or `libm`'s,
//! they cost about a tenth of the step. This is `libm`'s method (fdlibm's) without its general
//! argument reduction: `x = n pi/2 + r` with pi/2 in two parts (the first with 33 bits, so `n pi/2`
//! is exact for the angles of a leg, checked below 1e6 rad; larger or non-finite `x` go to
//! `libm::sincos`), then fdlibm's minimax kernels on `|r| <= pi/4` (the coefficients of its
//! `__kernel_sin` and `__kernel_cos`, Sun Microsystems, freely redistributable, as in the `libm`
//! crate; given here by their bits). Plain arithmetic: the same bits on every platform (the platform's
//! libm differs in last bits between glibc and Windows' C runtime, which the FMUs' binaries for
//! both must not).

const INV_PIO2: f64 = f64::from_bits(0x3FE45F306DC9C883); // 0.6366197723675814
const PIO2_1: f64 = f64::from_bits(0x3FF921FB54400000); // 1.5707963267341256
/// pi/2 - PIO2_1.
const PIO2_1T: f64 = f64::from_bits(0x3DD0B4611A626331); // 6.077100506506192e-11
/// Adding and subtracting 1.5 * 2^52 rounds to the nearest integer.
const TO_INT: f64 = 1.5 / f64::EPSILON;

const S1: f64 = f64::from_bits(0xBFC5555555555549); // -0.16666666666666632
const S2: f64 = f64::from_bits(0x3F8111111110F8A6); // 0.00833333333332249
const S3: f64 = f64::from_bits(0xBF2A01A019C161D5); // -0.0001984126982985795
const S4: f64 = f64::from_bits(0x3EC71DE357B1FE7D); // 2.7557313707070068e-06
const S5: f64 = f64::from_bits(0xBE5AE5E68A2B9CEB); // -2.5050760253406863e-08
const S6: f64 = f64::from_bits(0x3DE5D93A5ACFD57C); // 1.58969099521155e-10
const C1: f64 = f64::from_bits(0x3FA555555555554C); // 0.0416666666666666
const C2: f64 = f64::from_bits(0xBF56C16C16C15177); // -0.001388888888887411
const C3: f64 = f64::from_bits(0x3EFA01A019CB1590); // 2.480158728947673e-05
const C4: f64 = f64::from_bits(0xBE927E4F809C52AD); // -2.7557314351390663e-07
const C5: f64 = f64::from_bits(0x3E21EE9EBDB4B1C4); // 2.087572321298175e-09
const C6: f64 = f64::from_bits(0xBDA8FAE9BE8838D4); // -1.1359647557788195e-11

/// `(sin x, cos x)`, within about one unit in the last place.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // Also every NaN and infinity.
    if x.is_nan() || x.abs() >= 1e6 {
        return libm::sincos(x);
    }
    let (n, r, z, w) = reduce(x);
    let (s, c) = (sin_kernel(r, z, w), cos_kernel(z, w));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `sin x`, the same bits as `sin_cos(x).0` (one kernel instead of two: the CPG needs only one).
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 1e6 {
        return libm::sincos(x).0;
    }
    let (n, r, z, w) = reduce(x);
    sin_in_quadrant(n, r, z, w)
}

/// `cos x`, the same bits as `sin_cos(x).1`: `cos(n pi/2 + r)` is `sin((n + 1) pi/2 + r)`.
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 1e6 {
        return libm::sincos(x).1;
    }
    let (n, r, z, w) = reduce(x);
    sin_in_quadrant(n + 1, r, z, w)
}

/// `sin(n pi/2 + r)` from the kernels of `r` (`z = r^2`, `w = r^4`).
#[inline(always)]
fn sin_in_quadrant(n: i64, r: f64, z: f64, w: f64) -> f64 {
    match n & 3 {
        0 => sin_kernel(r, z, w),
        1 => cos_kernel(z, w),
        2 => -sin_kernel(r, z, w),
        _ => -cos_kernel(z, w),
    }
}

/// `x = n pi/2 + r`: the quadrant `n`, `r`, `r^2` and `r^4`.
#[inline(always)]
fn reduce(x: f64) -> (i64, f64, f64, f64) {
    let n = (x * INV_PIO2 + TO_INT) - TO_INT;
    let r = (x - n * PIO2_1) - n * PIO2_1T;
    let z = r * r;
    (n as i64, r, z, z * z)
}

#[inline(always)]
fn sin_kernel(r: f64, z: f64, w: f64) -> f64 {
    let sr = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    r + z * r * (S1 + z * sr)
}

#[inline(always)]
fn cos_kernel(z: f64, w: f64) -> f64 {
    let cr = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let c1 = 1.0 - hz;
    c1 + (((1.0 - c1) - hz) + z * cr)
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    #[test]
    fn agrees_with_the_system_library_to_an_ulp() {
        let mut worst: f64 = 0.0;
        for i in -200_000..=200_000 {
            // Through every quadrant of +-4 turns, and close to the multiples of pi/2.
            let x = i as f64 * 1.2566e-4 + 1e-9 * (i % 7) as f64;
            let (s, c) = sin_cos(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        assert!(worst <= 2.3e-16, "largest difference {worst:e}");
        for x in [0.0, -0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::PI, 1e-300, 7.5e5] {
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() <= 2.3e-16 && (c - x.cos()).abs() <= 2.3e-16, "at {x}: {s} {c}");
        }
        for i in -20_000..=20_000 {
            let x = i as f64 * 1.2566e-3 + 1e-9 * (i % 7) as f64;
            let (s, c) = sin_cos(x);
            assert_eq!((super::sin(x).to_bits(), super::cos(x).to_bits()), (s.to_bits(), c.to_bits()), "at {x}");
        }
        let (s, c) = sin_cos(1e7);
        assert_eq!((s, c), libm::sincos(1e7));
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }
}
