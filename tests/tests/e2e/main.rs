//! End-to-end tests of the `ecowalker` program: one test binary, shared helpers in `util`.

mod calibrate;
mod cli;
mod fmu;
mod human;
mod platforms;
mod stability;
mod sweep;
mod util;
mod viewer;
