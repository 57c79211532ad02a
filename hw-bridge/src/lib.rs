//! The hardware bridge: EcoWalker's controller FMU on the real robot, through the ODRI master board
//! (protocol v4 over raw Ethernet), and a virtual robot that speaks the same protocol over the plant
//! model. The bridge sees the controller only as an FMU file.
//!
//! Files: [`protocol`] (payload layouts and fixed-point scalings), [`frame`] (Ethernet framing),
//! [`link`] (the raw socket: the crate's only `unsafe`, with [`signals`] and [`realtime`]), [`robot`] (robot.json: wiring,
//! calibration, limits), [`bridge`] (handshake, control loop, latching safety, the safe mode on every
//! way out), [`recorder`] (the lock-free ring and the writer thread off the real-time loop),
//! [`stats`] (loop statistics), [`virtual_robot`] (the board's state machine over the plant).

pub mod bridge;
pub mod frame;
pub mod link;
pub mod protocol;
pub mod realtime;
pub mod recorder;
pub mod robot;
pub mod signals;
pub mod stats;
pub mod virtual_robot;
