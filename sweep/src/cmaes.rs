//! CMA-ES (placeholder)
