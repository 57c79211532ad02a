//! Swing clearance: does the swing foot touch the ground, and how high do its heel and toe pass?
//!
//! A swing runs from the moment the foot leaves the ground (the end of the contact that holds
//! toe-off) to the moment it lands (the first contact after the knee's swing peak that carries a
//! landing's force). Any contact between the two is a contact of the swing foot (a scuff).

use serde::{Deserialize, Serialize};

/// The swing clearance of one leg over the analysed cycles.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SwingClearance {
    /// Swings examined.
    pub swings: usize,
    /// Ground contacts of the swing foot (runs of a positive vertical force), over all swings.
    pub contacts: usize,
    /// Times a landed foot left the ground again before its stance began, over all landings.
    pub landing_bounces: usize,
    /// The largest vertical force on the swing foot, N (0 without contact).
    pub max_force_n: f64,
    /// The lowest height of each contact point in swing over all swings, mm (heel, toe joint, toe
    /// tip; `None` when the recording has no foot heights).
    pub min_heel_height_mm: Option<f64>,
    pub min_toe_joint_height_mm: Option<f64>,
    pub min_toe_tip_height_mm: Option<f64>,
    /// The lowest toe (toe joint or tip) over the middle half of each swing (25-75 % of its
    /// duration), over all swings, mm: the minimum toe clearance of mid-swing, away from the
    /// moments the toe leaves the ground and the foot lands.
    pub min_mid_swing_toe_height_mm: Option<f64>,
}

impl SwingClearance {
    /// The lower of the toe joint's and the toe tip's lowest heights, mm.
    pub fn min_toe_height_mm(&self) -> Option<f64> {
        Some(self.min_toe_joint_height_mm?.min(self.min_toe_tip_height_mm?))
    }

    /// Both legs' clearance together.
    pub fn combine(a: &SwingClearance, b: &SwingClearance) -> SwingClearance {
        let min = |x: Option<f64>, y: Option<f64>| Some(x?.min(y?));
        SwingClearance {
            swings: a.swings + b.swings,
            contacts: a.contacts + b.contacts,
            landing_bounces: a.landing_bounces + b.landing_bounces,
            max_force_n: a.max_force_n.max(b.max_force_n),
            min_heel_height_mm: min(a.min_heel_height_mm, b.min_heel_height_mm),
            min_toe_joint_height_mm: min(a.min_toe_joint_height_mm, b.min_toe_joint_height_mm),
            min_toe_tip_height_mm: min(a.min_toe_tip_height_mm, b.min_toe_tip_height_mm),
            min_mid_swing_toe_height_mm: min(a.min_mid_swing_toe_height_mm, b.min_mid_swing_toe_height_mm),
        }
    }
}

/// The swing `(lift, land)` of the cycle whose toe-off is `toe_off` and whose next touch-down is
/// `next_td`, with the knee's swing peak at `knee_peak` between them: the foot is off the ground
/// (force 0) at `lift`, and lands at `land`, the first contact after the knee's peak from which the
/// force reaches `landing_force` within `within` samples (a scuff is light; a landing's first sample
/// may be light too, a strike caught at its start). A landing may bounce (the foot strikes, leaves
/// the ground and strikes again before the ankle starts to dorsiflex): those contacts belong to the
/// landing and are counted apart ([`landing_bounces`]).
pub fn swing_window(
    grf_z: &[f64],
    toe_off: usize,
    knee_peak: usize,
    next_td: usize,
    landing_force: f64,
    within: usize,
) -> (usize, usize) {
    let mut lift = toe_off;
    while lift < next_td && grf_z[lift] > 0.0 {
        lift += 1;
    }
    let lands =
        |i: usize| grf_z[i] > 0.0 && grf_z[i..(i + within).min(grf_z.len())].iter().any(|&f| f >= landing_force);
    let mut land = (knee_peak.max(lift)..next_td).find(|&i| lands(i)).unwrap_or(next_td);
    while land > lift && grf_z[land - 1] > 0.0 {
        land -= 1;
    }
    (lift, land)
}

/// Times the landing foot leaves the ground again between `land` and the touch-down `next_td`.
pub fn landing_bounces(grf_z: &[f64], land: usize, next_td: usize) -> usize {
    (land + 1..=next_td).filter(|&i| grf_z[i] > 0.0 && grf_z[i - 1] <= 0.0).count()
}

/// The clearance of one leg over the swings `windows` (`[lift, land)` each, with the landing's
/// bounces), from its vertical force and, when present, its contact points' heights (heel, toe
/// joint, toe tip; m).
pub fn swing_clearance(
    grf_z: &[f64],
    heights: Option<[&[f64]; 3]>,
    windows: &[(usize, usize)],
    landing_bounces: usize,
) -> SwingClearance {
    let mut c = SwingClearance { swings: windows.len(), landing_bounces, ..Default::default() };
    let mut lowest = [f64::INFINITY; 3];
    let mut mid = f64::INFINITY;
    for &(lift, land) in windows {
        if let Some(h) = heights {
            let quarter = (land - lift) / 4;
            let middle = lift + quarter..land - quarter;
            for (joint, tip) in h[1][middle.clone()].iter().zip(&h[2][middle]) {
                mid = mid.min(*joint).min(*tip);
            }
        }
        let mut touching = false;
        for i in lift..land {
            let f = grf_z[i];
            if f > 0.0 && !touching {
                c.contacts += 1;
            }
            touching = f > 0.0;
            c.max_force_n = c.max_force_n.max(f);
            if let Some(h) = heights {
                for (low, z) in lowest.iter_mut().zip(h) {
                    *low = low.min(z[i]);
                }
            }
        }
    }
    if heights.is_some() && lowest.iter().all(|z| z.is_finite()) {
        let mm = lowest.map(|z| 1000.0 * z);
        (c.min_heel_height_mm, c.min_toe_joint_height_mm, c.min_toe_tip_height_mm) =
            (Some(mm[0]), Some(mm[1]), Some(mm[2]));
        c.min_mid_swing_toe_height_mm = mid.is_finite().then_some(1000.0 * mid);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scuff_in_swing_is_counted_and_the_stance_contacts_are_not() {
        // Stance 0..40, toe-off detected at 35 (the force still positive until 40), a light scuff
        // at 60..63, the knee's peak at 70, landing at 90 (the next touch-down detected at 95).
        let mut grf = vec![0.0; 100];
        for (i, f) in grf.iter_mut().enumerate() {
            if i < 40 || (60..63).contains(&i) || i >= 90 {
                *f = if (60..63).contains(&i) { 1.5 } else { 20.0 };
            }
        }
        let (lift, land) = swing_window(&grf, 35, 70, 95, 5.0, 10);
        assert_eq!((lift, land), (40, 90));
        let z: Vec<f64> = (0..100).map(|i| if (60..63).contains(&i) { -0.0001 } else { 0.01 }).collect();
        let c = swing_clearance(&grf, Some([&z, &z, &z]), &[(lift, land)], 0);
        assert_eq!((c.swings, c.contacts, c.max_force_n), (1, 1, 1.5));
        assert_eq!(c.min_toe_height_mm(), Some(-0.1));
        // The scuff at 60..63 lies in the swing's middle half (40 + 12 .. 90 - 12).
        assert_eq!(c.min_mid_swing_toe_height_mm, Some(-0.1));
        let clean: Vec<f64> =
            grf.iter().enumerate().map(|(i, &f)| if (60..63).contains(&i) { 0.0 } else { f }).collect();
        let c = swing_clearance(&clean, None, &[(lift, land)], 0);
        assert_eq!((c.contacts, c.max_force_n, c.min_heel_height_mm), (0, 0.0, None));
    }

    #[test]
    fn a_bouncing_landing_is_the_landing_not_a_scuff() {
        // Off the ground 40..80; a strike of 80 N at 80..83, off 83..86, the stance from 86.
        let grf: Vec<f64> =
            (0..100).map(|i| if i < 40 || (80..83).contains(&i) || i >= 86 { 80.0 } else { 0.0 }).collect();
        let (lift, land) = swing_window(&grf, 35, 60, 95, 5.0, 10);
        assert_eq!((lift, land), (40, 80));
        // A strike whose first sample is light still lands.
        let mut light = grf.clone();
        light[79] = 2.0;
        assert_eq!(swing_window(&light, 35, 60, 95, 5.0, 10), (40, 79));
        // A light touch long before the heavy one is a scuff.
        light[70] = 2.0;
        assert_eq!(swing_window(&light, 35, 60, 95, 5.0, 5), (40, 79));
        assert_eq!(landing_bounces(&grf, land, 95), 1);
        assert_eq!(swing_clearance(&grf, None, &[(lift, land)], 1).contacts, 0);
    }
}
