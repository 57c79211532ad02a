//! EcoWalker's files, in one place for every part that writes or reads them: recordings as CSV
//! ([`recording_csv`]: simulate's, the bridge's and the virtual robot's, read back by `analyze`,
//! `view` and the tests) files that appear whole or not at all ([`atomic`]), and the human reference walk's raw data
//! ([`human_data`]) with where it lives and how it is fetched ([`human_fetch`]).

pub mod atomic;
pub mod human_data;
pub mod human_fetch;
pub mod recording_csv;
