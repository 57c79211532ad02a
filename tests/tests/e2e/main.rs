//! End-to-end tests of the `ecowalker` program: one test binary, shared helpers in `util`.

mod calibrate;
mod cli;
mod dist;
mod fmu;
mod human;
mod install;
mod platforms;
mod stability;
mod sweep;
mod tutorial;
mod util;
mod viewer;
