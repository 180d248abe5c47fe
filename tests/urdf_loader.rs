//! Test 10 of the dynamics core: every kind of unusable URDF gives an error that names the
//! file, the element and the reason — never a panic. And what is usable loads.

use free_floating_servicer::robot::Model;
use free_floating_servicer::Error;

const GOOD: &str = include_str!("../resources/servicer.urdf");

fn load(text: &str) -> Result<Model, Error> {
    Model::from_urdf_str(text, "test.urdf")
}

/// Asserts a URDF error whose element and reason contain the given fragments.
fn expect_error(text: &str, element: &str, reason: &str) {
    match load(text) {
        Err(Error::Urdf { file, element: e, reason: r }) => {
            assert_eq!(file, "test.urdf");
            assert!(e.contains(element), "element '{e}' should name '{element}' (reason: {r})");
            assert!(r.contains(reason), "reason '{r}' should say '{reason}'");
        }
        other => panic!("expected a URDF error about {element} / {reason}, got {other:?}"),
    }
}

#[test]
fn the_default_urdf_loads_with_the_triangle_inequality_warning() {
    let model = load(GOOD).unwrap();
    assert_eq!(model.joints.len(), 7);
    assert_eq!(model.flange_name, "flange");
    assert!((model.total_mass() - 167.43).abs() < 1e-12);
    assert!((model.base.mass - 150.0).abs() < 1e-12);
    assert_eq!(model.warnings.len(), 1, "{:?}", model.warnings);
    assert!(model.warnings[0].contains("link4") && model.warnings[0].contains("triangle"), "{}", model.warnings[0]);
    assert_eq!(model.joints[3].lower, -2.09);
}

#[test]
fn a_missing_file_is_named() {
    let err = Model::<7>::from_urdf_file(std::path::Path::new("/nonexistent/robot.urdf")).unwrap_err();
    assert!(err.to_string().contains("/nonexistent/robot.urdf") && err.to_string().contains("cannot be read"), "{err}");
}

#[test]
fn malformed_xml_is_an_error() {
    expect_error("<robot name=\"x\"><link name=\"a\">", "XML", "malformed");
    expect_error("not xml at all", "XML", "not a URDF");
    expect_error("", "XML", "not a URDF");
    expect_error("<robot><link name=\"a\"></robot>", "XML", "does not match");
}

#[test]
fn a_missing_link_is_named() {
    expect_error(
        &GOOD.replace("<parent link=\"link3\"/>", "<parent link=\"link_three\"/>"),
        "joint 'joint4'",
        "'link_three' is not defined",
    );
}

#[test]
fn unsupported_joint_types_are_named() {
    expect_error(
        &GOOD.replace("name=\"joint2\" type=\"revolute\"", "name=\"joint2\" type=\"floating\""),
        "joint 'joint2'",
        "not supported",
    );
}

#[test]
fn continuous_joints_are_revolute_without_limits() {
    let model =
        load(&GOOD.replace("name=\"joint7\" type=\"revolute\"", "name=\"joint7\" type=\"continuous\"")).unwrap();
    assert_eq!(model.joints[6].upper, f64::INFINITY);
}

#[test]
fn a_branching_tree_is_rejected() {
    let branch = GOOD.replace(
        "</robot>",
        r#"<link name="extra"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="extra_joint" type="revolute"><parent link="link3"/><child link="extra"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"#,
    );
    expect_error(&branch, "link 'link3'", "branching tree");
}

#[test]
fn a_fixed_side_branch_is_lumped_not_rejected() {
    let camera = GOOD.replace(
        "</robot>",
        r#"<link name="camera"><inertial><origin xyz="0.1 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="camera_joint" type="fixed"><parent link="link3"/><child link="camera"/><origin xyz="0 0.05 0.1"/></joint>
</robot>"#,
    );
    let model = load(&camera).unwrap();
    assert!((model.links[2].mass - 3.04).abs() < 1e-12, "camera mass lumped into link 3");
    assert!((model.total_mass() - 167.93).abs() < 1e-12);
}

#[test]
fn bad_inertias_are_named() {
    // Zero mass of a moving link.
    expect_error(
        &GOOD.replace("<mass value=\"1.3\"/>", "<mass value=\"0\"/>"),
        "link 'link5'",
        "mass must be positive",
    );
    // Not positive definite.
    expect_error(
        &GOOD.replace(
            "ixx=\"0.003\" ixy=\"0\" ixz=\"0\" iyy=\"0.003\"",
            "ixx=\"0.003\" ixy=\"0.01\" ixz=\"0\" iyy=\"0.003\"",
        ),
        "link 'link6'",
        "not positive definite",
    );
    expect_error(&GOOD.replace("<mass value=\"2.54\"/>", "<mass value=\"-2.54\"/>"), "link 'link3'", "negative mass");
    expect_error(&GOOD.replace("<mass value=\"2.54\"/>", "<mass value=\"NaN\"/>"), "link 'link3'", "non-finite");
}

#[test]
fn wrong_number_of_joints_and_zero_axis() {
    // Make joint 7 fixed: 6 revolute joints remain.
    expect_error(
        &GOOD.replace("name=\"joint7\" type=\"revolute\"", "name=\"joint7\" type=\"fixed\""),
        "robot",
        "expected a chain of 7 movable joints (the size this model is built for), found 6",
    );
    expect_error(&GOOD.replacen("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 0 0\"/>", 1), "joint 'joint2'", "axis is zero");
}

#[test]
fn several_roots_or_two_parents_are_rejected() {
    let detached = GOOD.replace("</robot>", "<link name=\"floating_junk\"/></robot>");
    expect_error(&detached, "robot", "several root links");
    let two_parents = GOOD.replace(
        "</robot>",
        r#"<joint name="again" type="fixed"><parent link="base"/><child link="link2"/></joint></robot>"#,
    );
    expect_error(&two_parents, "joint", "two parent joints");
}

#[test]
fn arbitrary_garbage_never_panics() {
    // Truncations of the good file at many points: each must be Ok or an error, never a panic.
    for cut in (0..GOOD.len()).step_by(97) {
        let _ = load(&GOOD[..cut]);
    }
}

/// A chain to a named end effector: movable joints off it (a second arm here) are held at zero
/// and lumped, each named in a warning; the end effector's frame is the flange.
#[test]
fn a_branching_tree_gives_the_chain_to_a_named_end_effector() {
    use free_floating_servicer::robot::urdf::Chain;
    let branch = GOOD.replace(
        "</robot>",
        r#"<link name="extra"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="extra_joint" type="revolute"><parent link="link3"/><child link="extra"/><origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"#,
    );
    let chain = Chain::to_end_effector(&branch, "two.urdf", "flange").unwrap();
    assert_eq!(chain.dof(), 7);
    assert!((chain.links[2].mass - 3.54).abs() < 1e-12, "the second arm's link lumped into link 3");
    assert!(
        chain.warnings.iter().any(|w| w.contains("'extra_joint'") && w.contains("held at q = 0")),
        "{:?}",
        chain.warnings
    );
    // The same flange as the tree without the branch.
    let plain = Chain::from_urdf_str(GOOD, "one.urdf").unwrap();
    assert_eq!((chain.flange_translation, chain.flange_rotation), (plain.flange_translation, plain.flange_rotation));

    // A shorter chain: to link 5, whose frame is the flange; joints 6 and 7 are held.
    let short = Chain::to_end_effector(GOOD, "five.urdf", "link5").unwrap();
    assert_eq!(short.dof(), 5);
    assert_eq!(short.flange_name, "link5");
    assert_eq!(short.flange_translation, nalgebra::Vector3::zeros());
    assert_eq!(short.warnings.iter().filter(|w| w.contains("held at q = 0")).count(), 2);
    let model = short.into_model::<5>("five.urdf").unwrap();
    let lumped: f64 = model.links[4].mass;
    assert!((lumped - (1.3 + 1.57 + 4.1)).abs() < 1e-12, "links 5, 6 and 7 in one body: {lumped}");

    let e = Chain::to_end_effector(GOOD, "x.urdf", "nope").unwrap_err().to_string();
    assert!(e.contains("end-effector link 'nope' is not defined"), "{e}");
}

#[test]
fn a_massless_link_with_an_inertia_loses_the_inertia_with_a_warning() {
    // The iiwa of pybullet carries such a link 0; a massless body has no rotational inertia.
    let massless = r#"<link name="arm_mount"><inertial><mass value="0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/></inertial></link>"#;
    let text = GOOD.replace(r#"<link name="arm_mount"/>"#, massless);
    assert_ne!(text, GOOD);
    let (plain, turned) = (load(GOOD).unwrap(), load(&text).unwrap());
    assert_eq!(plain.base, turned.base);
    let warning = turned.warnings.iter().find(|w| w.contains("link 'arm_mount'")).expect("a warning");
    assert!(warning.contains("zero mass and a non-zero inertia: the inertia is ignored"), "{warning}");
    // A massless frame without an inertia is not worth a warning.
    assert_eq!(plain.warnings.len(), 1, "{:?}", plain.warnings);
}
