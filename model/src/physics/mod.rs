//! The physics of the planar robot, laid out as MuJoCo lays out its pipeline: a static model built
//! once ([`static_model::Model`], MuJoCo's `mjModel`), a state that changes ([`state::State`],
//! `mjData`), and one file per stage of a step, in the order a step runs them:
//!
//! 1. [`kinematics`]: segment positions, contact points and their Jacobians from `q`;
//! 2. [`passive`]: spring-tendons (SOL, GAS, VAS, toe spring and tendon) and joint friction;
//! 3. [`contact`]: ground and treadmill contact, normal force and regularised friction;
//! 4. [`actuation`]: motor torques from currents, with back-EMF and saturation;
//! 5. [`dynamics`]: the equations of motion `M(q) q'' = f(q, q') + tau`;
//! 6. [`integrator`]: the time step, solved with the block-arrow matrices of [`block_arrow`].
//!
//! [`plant::Plant`] holds model, state and inputs and is what every caller steps.

pub mod actuation;
pub mod block_arrow;
pub mod contact;
pub mod dynamics;
pub mod integrator;
pub mod kinematics;
pub mod passive;
pub mod plant;
pub mod state;
pub mod static_model;
