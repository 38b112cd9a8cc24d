//! Every number of the REMUS 100 model (docs/remus100.md): its dimensions, fins, damping,
//! propeller and actuator limits, each a setting with its default, unit and rule. The mass,
//! inertia and added mass are not settings: they follow from the dimensions (a spheroid of
//! length L and diameter diam, neutrally buoyant).

use crate::model::params::coefficients;

coefficients! {
    /// The REMUS 100's parameters.
    struct RemusCoeffs; table REMUS_INFO;
    // Constants and dimensions.
    rho = 1026.0, "kg/m3", Positive, "Water density";
    g = 9.81, "m/s2", Positive, "Acceleration of gravity";
    L = 1.6, "m", Positive, "Hull length (a spheroid: semi-axis a = L/2; > diam)";
    diam = 0.19, "m", Positive, "Hull diameter (semi-axis b = diam/2)";
    xg = 0.0, "m", Finite, "Centre of gravity from the body origin, x";
    yg = 0.0, "m", Finite, "Centre of gravity from the body origin, y";
    zg = 0.02, "m", Finite, "Centre of gravity from the body origin, z (positive down; > zb)";
    xb = 0.0, "m", Finite, "Centre of buoyancy from the body origin, x";
    yb = 0.0, "m", Finite, "Centre of buoyancy from the body origin, y";
    zb = 0.0, "m", Finite, "Centre of buoyancy from the body origin, z";
    Cd = 0.42, "1", NonNegative, "Hull drag coefficient on the frontal area (Allen et al.)";
    // Fins.
    S_fin = 0.00665, "m2", Positive, "Area of one fin";
    CL_delta_r = 0.5, "1/rad", Finite, "Rudder lift coefficient";
    CL_delta_s = 0.7, "1/rad", Finite, "Stern-plane lift coefficient";
    // Linear damping.
    T_surge = 20.0, "s", Positive, "Time constant of the linear surge damping";
    T_sway = 20.0, "s", Positive, "Time constant of the linear sway damping";
    T_heave = 20.0, "s", Positive, "Time constant of the linear heave damping";
    zeta_roll = 0.3, "1", NonNegative, "Relative damping of the roll mode";
    zeta_pitch = 0.8, "1", NonNegative, "Relative damping of the pitch mode";
    T_yaw = 1.0, "s", Positive, "Time constant of the linear yaw damping";
    // Actuators: the limits of the applied positions (the actuator states) and their lags.
    delta_r_max = 15.0 * std::f64::consts::PI / 180.0, "rad", Positive, "Rudder limit";
    delta_s_max = 15.0 * std::f64::consts::PI / 180.0, "rad", Positive, "Stern-plane limit";
    n_max = 1525.0 * std::f64::consts::PI / 30.0, "rad/s", Positive, "Propeller speed limit";
    T_delta = 0.1, "s", Positive, "Time constant of the fins' servos";
    T_n = 1.0, "s", Positive, "Time constant of the propeller's motor";
    // Propeller (Allen, Vorus and Prestero).
    D_prop = 0.14, "m", Positive, "Propeller diameter";
    t_prop = 0.1, "1", Finite, "Thrust deduction";
    wake = 0.944, "1", NonNegative, "Advance speed over vehicle speed: Va = wake U";
    Ja_max = 0.6632, "1", Positive, "Advance ratio where thrust vanishes";
    KT_0 = 0.4566, "1", Finite, "Thrust coefficient at advance ratio 0";
    KQ_0 = 0.0700, "1", Finite, "Torque coefficient at advance ratio 0";
    KT_max = 0.1798, "1", Finite, "Thrust coefficient at the largest advance ratio";
    KQ_max = 0.0312, "1", Finite, "Torque coefficient at the largest advance ratio";
    // The ocean current.
    current_speed = 0.0, "m/s", Current, "Ocean current speed (0 to 3 m/s)";
    current_direction = 0.0, "rad", Finite, "Direction the current flows towards, from north, clockwise";
}

/// The static description of REMUS 100 parameter `name`.
pub fn remus_info(name: &str) -> Option<&'static crate::model::params::ParamInfo> {
    REMUS_INFO.iter().find(|p| p.name == name)
}
