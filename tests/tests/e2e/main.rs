//! End-to-end tests of the `ecowalker` program: one test binary; the helpers are the `ecowalker-tests` library's.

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
mod viewer;
