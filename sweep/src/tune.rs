//! Tuning (placeholder)
