//! What several test files share.

/// Overrides that turn off every one-sided element: the spring-tendons (SOL, GAS, VAS, toe spring,
/// toe tendon) and the joint stops. What is left is smooth (no switching).
pub const ONE_SIDED_ELEMENTS_OFF: [&str; 7] = [
    "springs.k_sol_n_per_mm=0",
    "springs.k_gas_n_per_mm=0",
    "springs.k_vas_n_per_mm=0",
    "springs.k_toe_nmm_per_deg=0",
    "springs.k_toe_tendon_n_per_mm=0",
    "stops.stiffness_nm_per_rad=0",
    "stops.damping_nms_per_rad=0",
];
