// The shipped arm: the paper's 7-dof arm on its satellite (docs/model.md §1). Not a module of its
// own: build.rs copies this file into `$OUT_DIR/arm.rs` unless FFS_ARM names another arm file
// (src/robot/arm.rs). Joint stiffness, damping and motor inertia are assumed values (the paper
// gives none); the gains and the manoeuvre are the paper's (§4, its tables).

/// Number of joints of the arm this build is for.
pub const NJ: usize = 7;

/// The arm this build is for.
pub const ARM: Arm = Arm {
    model_name: "FreeFloatingServicer",
    description: "Free-floating servicer satellite with a 7-dof torque-controlled arm (flexible joints) and a Cartesian impedance controller, after De Stefano et al. (DLR)",
    urdf_file: "servicer.urdf",
    urdf: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/servicer.urdf")),
    end_effector: "",
    prismatic: [false; NJ],
    stiffness: [15000.0, 15000.0, 10000.0, 10000.0, 5000.0, 5000.0, 5000.0],
    damping: [15.0, 15.0, 10.0, 10.0, 5.0, 5.0, 5.0],
    motor_inertia: [0.4, 0.4, 0.3, 0.3, 0.1, 0.1, 0.1],
    q0: [0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0],
    coulomb: [0.0; NJ],
    viscous: [0.0; NJ],
    jt_kp: [1000.0, 1000.0, 1000.0, 200.0, 200.0, 200.0],
    jt_kd: [25.0, 25.0, 25.0, 4.0, 4.0, 4.0],
    id_kp: [40.0; 6],
    id_kd: [13.0; 6],
    id_m: [1.0; 6],
    null_space_damping: 1.0,
    maneuver_displacement: [0.15, 0.10, -0.10],
    maneuver_rotation: 0.349,
    maneuver_start: 1.0,
    maneuver_duration: 8.0,
    // The highest joint mode is 141 Hz: ω h = 0.89 at 1 ms (docs/model.md §3).
    joint_mode_step: 1e-3,
    // The joint torque controller is off (the paper's runs); its values are the rule of
    // docs/arms.md on the joints above (build/src/rules.rs, test
    // `the_shipped_torque_controller_follows_the_rule`).
    torque_control: false,
    shaped_inertia: [0.08, 0.08, 0.06, 0.06, 0.0201, 0.0204, 0.02],
    torque_damping: [27.0, 33.0, 23.3, 23.4, 6.01, 3.50, 5.34],
    torque_control_step: 5e-4,
};
