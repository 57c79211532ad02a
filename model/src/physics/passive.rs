//! Passive joint torques of one leg (stage 2): the spring-tendons, and the joint stops' law (the
//! joints' viscous friction is the model's `viscous_friction`, applied in `dynamics`).
//!
//! Each tendon is a linear spring on a stretch that is linear in the joint angles,
//! `s = g . q + s0`, one-sided: force `F = k s` for `s > 0`, else slack. Its joint torques are
//! `tau = -F g` and its stiffness `dtau/dq = -k g g^T`, which the integrator treats implicitly.
//! Each source writes its own buffer so that it can be recorded and tested alone.

use nalgebra::Matrix4;

use crate::physics::static_model::Model;

/// Forces of the elastic elements of one leg (N; the toe spring's in N m).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SpringForces {
    pub sol: f64,
    pub gas: f64,
    pub vas: f64,
    pub toe_spring_torque: f64,
    pub toe_tendon: f64,
}

/// The springs' torques on one leg's (hip, knee, ankle, toe), with their derivative.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PassiveLeg {
    pub tau_springs: [f64; 4],
    /// d tau / d q of the springs, N m/rad (the stops, one-sided, are the integrator's: `integrator`).
    pub stiffness: Matrix4<f64>,
    pub forces: SpringForces,
    /// Stored energy: SOL, GAS, VAS, toe spring, toe tendon, J.
    pub energy: [f64; 5],
    /// Ankle torque of SOL and GAS together (dorsiflexion positive), N m.
    pub ankle_spring_torque: f64,
}

/// One joint stop's law at angle `q` and rate `v`: the torque `k (q_min - q) - c q'` of the lower stop
/// or `-k (q - q_max) - c q'` of the upper one, and whether it acts (the joint is past the stop and the
/// torque pushes it back: the damper never pulls). The integrator applies it at the end of its step,
/// and at the start of a step to find which stops push.
#[inline(always)]
pub fn stop(model: &Model, joint: usize, lower: bool, q: f64, v: f64) -> (f64, bool) {
    if lower {
        let below = model.joint_min[joint] - q;
        let t = model.stop_stiffness * below - model.stop_damping * v;
        (t, below > 0.0 && t > 0.0)
    } else {
        let above = q - model.joint_max[joint];
        let t = -model.stop_stiffness * above - model.stop_damping * v;
        (t, above > 0.0 && t < 0.0)
    }
}

/// One-sided linear tendon on the joints `joints` (indices into hip, knee, ankle, toe) with the
/// stretch's gradient `grad` on them; returns (force, energy) and adds its torques and stiffness.
#[inline(always)]
fn tendon<const N: usize>(
    k: f64,
    stretch: f64,
    joints: [usize; N],
    grad: [f64; N],
    tau: &mut [f64; 4],
    stiff: &mut Matrix4<f64>,
) -> (f64, f64) {
    if stretch <= 0.0 || k == 0.0 {
        return (0.0, 0.0);
    }
    let f = k * stretch;
    for i in 0..N {
        tau[joints[i]] -= f * grad[i];
        let kg = k * grad[i];
        for j in 0..N {
            stiff[(joints[i], joints[j])] -= kg * grad[j];
        }
    }
    (f, 0.5 * k * stretch * stretch)
}

/// The springs' torques on one leg at joint angles `q` (hip, knee, ankle, toe), into `out`.
#[inline(always)]
pub fn leg_into(model: &Model, q: [f64; 4], out: &mut PassiveLeg) {
    let s = &model.springs;
    let (knee, ankle, toe) = (q[1], q[2], q[3]);
    let mut tau = [0.0; 4];
    let stiff = &mut out.stiffness;
    *stiff = Matrix4::zeros();
    const KNEE: usize = 1;
    const ANKLE: usize = 2;
    const TOE: usize = 3;

    let (sol, e_sol) = tendon(s.k_sol, s.r_sol * (ankle - s.sol_rest_ankle), [ANKLE], [s.r_sol], &mut tau, stiff);
    let (gas, e_gas) = tendon(
        s.k_gas,
        s.r_gas_ankle * (ankle - s.gas_rest_ankle) - s.r_gas_knee * (knee - s.gas_rest_knee),
        [KNEE, ANKLE],
        [-s.r_gas_knee, s.r_gas_ankle],
        &mut tau,
        stiff,
    );
    out.ankle_spring_torque = tau[ANKLE];
    let (vas, e_vas) = tendon(s.k_vas, s.r_vas * (knee - s.vas_rest_knee), [KNEE], [s.r_vas], &mut tau, stiff);
    // A rotational spring is a tendon of unit radius on the angle.
    let (toe_spring_torque, e_toe) = tendon(s.k_toe, toe - s.toe_rest, [TOE], [1.0], &mut tau, stiff);
    let (toe_tendon, e_tt) = tendon(
        s.k_toe_tendon,
        s.toe_tendon_r_knee * (knee - s.toe_tendon_slack_knee)
            - s.toe_tendon_r_ankle * ankle
            // Mounted with the toe on its lower stop, where it rests in swing.
            - s.toe_tendon_r_toe * (toe - model.joint_min[TOE]),
        [KNEE, ANKLE, TOE],
        [s.toe_tendon_r_knee, -s.toe_tendon_r_ankle, -s.toe_tendon_r_toe],
        &mut tau,
        stiff,
    );
    out.tau_springs = tau;
    out.forces = SpringForces { sol, gas, vas, toe_spring_torque, toe_tendon };
    out.energy = [e_sol, e_gas, e_vas, e_toe, e_tt];
}

/// [`leg_into`] as a value.
pub fn leg(model: &Model, q: [f64; 4]) -> PassiveLeg {
    let mut out = PassiveLeg::default();
    leg_into(model, q, &mut out);
    out
}

/// Ankle power by the paper's formula (Methods), W, positive when the springs deliver power (push-off).
///
/// `P_A = w_A (k_SOL r_SOL^2 a_A + k_GAS r_GAS^2 (a_A - a_K))` if `a_A >= a_K`, else `w_A k_SOL r_SOL^2 a_A`,
/// with `a_A`, `a_K` measured from the springs' rest angles and `w_A` the plantarflexion velocity.
/// The paper uses one GAS radius; the ankle's is taken.
pub fn ankle_power_paper(model: &Model, knee: f64, ankle: f64, ankle_rate: f64) -> f64 {
    let s = &model.springs;
    let a_a = ankle - s.sol_rest_ankle;
    let a_ag = ankle - s.gas_rest_ankle;
    let a_k = knee - s.gas_rest_knee;
    let w_pf = -ankle_rate;
    let sol = s.k_sol * s.r_sol * s.r_sol * a_a;
    if a_ag >= a_k { w_pf * (sol + s.k_gas * s.r_gas_ankle * s.r_gas_ankle * (a_ag - a_k)) } else { w_pf * sol }
}
