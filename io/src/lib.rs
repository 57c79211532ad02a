//! EcoWalker's files, in one place for every part that writes or reads them: recordings as CSV
//! ([`recording_csv`]: simulate's, the bridge's and the virtual robot's, read back by `analyze`,
//! `view` and the tests) and files that appear whole or not at all ([`atomic`]).

pub mod atomic;
pub mod recording_csv;
