//! Helpers that the workspace's end-to-end tests share (the tests themselves are in tests/tests/).

pub mod source_layout;
