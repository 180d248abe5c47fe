//! URDF → [`Chain`] → [`Model`]: one serial chain of revolute and prismatic joints on a floating
//! root, fixed links lumped. A [`Chain`] has as many joints as the file; [`Chain::into_model`]
//! checks that they are as many as the model is sized for.
//!
//! Reading is bounded before any recursive code runs: [`resolve_urdf_path`] decides which file
//! a `urdf` name may open, [`read_urdf_file`] reads only regular files without blocking and up
//! to [`MAX_URDF_BYTES`], and a streaming, non-recursive pass (`xml`) enforces the size, depth
//! and count limits and hands urdf-rs a canonical copy of exactly the tree it checked. Names
//! from the file that appear in error messages are sanitized and shortened ([`shown`]).

mod file;
mod xml;

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

use super::model::{Body, Joint, Model};
use crate::error::{Error, Result};

pub use file::{read_urdf_file, resolve_urdf_path, MAX_NAME_BYTES};
pub use xml::{MAX_ATTRIBUTES, MAX_ATTRIBUTE_BYTES, MAX_DEPTH, MAX_ELEMENTS, MAX_URDF_BYTES};

/// Longest name from a URDF quoted in a message (longer ones are cut, marked with `…`).
pub const MAX_SHOWN_CHARS: usize = 64;

/// A name read from a URDF, fit for a log message: control and other non-printing characters
/// escaped, at most [`MAX_SHOWN_CHARS`] characters.
pub fn shown(name: &str) -> String {
    cut(name, MAX_SHOWN_CHARS)
}

/// A file name given by the user, fit for a message (escaped, at most 256 characters).
pub(crate) fn shown_path(name: &str) -> String {
    cut(name, 256)
}

fn cut(s: &str, max: usize) -> String {
    let mut out = String::new();
    for (n, c) in s.chars().enumerate() {
        if n == max {
            out.push('…');
            break;
        }
        if c.is_control() || invisible(c) {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}

/// At most 8 names, each [`shown`], for a message listing several.
fn shown_list<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let mut v: Vec<String> = Vec::new();
    let mut more = 0usize;
    for n in names {
        if v.len() < 8 {
            v.push(format!("'{}'", shown(n)));
        } else {
            more += 1;
        }
    }
    if more > 0 {
        v.push(format!("and {more} more"));
    }
    format!("[{}]", v.join(", "))
}

/// Zero-width and bidirectional-control characters, which can make a message read differently.
fn invisible(c: char) -> bool {
    matches!(c, '\u{200b}'..='\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2060}'..='\u{206f}' | '\u{feff}')
}

fn link(name: &str) -> String {
    format!("link '{}'", shown(name))
}

fn joint(name: &str) -> String {
    format!("joint '{}'", shown(name))
}

fn pose(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let rot = UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]);
    Isometry3::from_parts(Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]), rot)
}

/// Inertial parameters of a link, expressed in a frame `frame_from_link` away from the link frame.
struct Lump {
    mass: f64,
    first_moment: Vector3<f64>,
    /// Rotational inertia about the frame origin.
    rotational: Matrix3<f64>,
}

impl Lump {
    fn zero() -> Self {
        Lump { mass: 0.0, first_moment: Vector3::zeros(), rotational: Matrix3::zeros() }
    }

    fn add(&mut self, mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) {
        let c = crate::spatial::skew(&com);
        self.mass += mass;
        self.first_moment += com * mass;
        self.rotational += inertia_com - c * c * mass;
    }

    fn into_body(self, name: String) -> Body {
        let (com, inertia) = if self.mass > 0.0 {
            let com = self.first_moment / self.mass;
            let c = crate::spatial::skew(&com);
            (com, self.rotational + c * c * self.mass)
        } else {
            (Vector3::zeros(), Matrix3::zeros())
        };
        Body::new(name, self.mass, com, inertia)
    }
}

fn check_finite(file: &str, element: &str, values: &[f64]) -> Result<()> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::urdf(file, element, format!("non-finite number in {values:?}")))
    }
}

/// Checks positive mass and a symmetric positive-definite inertia; returns a warning when the
/// principal moments violate the triangle inequality (positive definite but not realizable).
fn check_body(file: &str, body: &Body) -> Result<Option<String>> {
    let element = link(&body.name);
    if !(body.mass > 0.0) {
        return Err(Error::urdf(file, element, format!("mass must be positive for a moving body, got {}", body.mass)));
    }
    let eig = body.inertia().symmetric_eigenvalues();
    let min = eig.min();
    if !(min > 0.0) {
        return Err(Error::urdf(
            file,
            element,
            format!(
                "inertia is not positive definite (principal moments {:.6e}, {:.6e}, {:.6e} kg·m²)",
                eig[0], eig[1], eig[2]
            ),
        ));
    }
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    let tol = 1e-12 * (a + b + c);
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Ok(Some(format!(
            "{}: inertia violates the triangle inequality (principal moments {a}, {b}, {c} kg·m²): \
             positive definite but not physically realizable; kept as given",
            link(&body.name)
        )));
    }
    Ok(None)
}

/// The floating base and the serial chain read from a URDF, of any length: what
/// [`Chain::into_model`] turns into a [`Model`] of a given size.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    pub name: String,
    /// Root link, with every link fixed to it lumped in.
    pub base: Body,
    /// Movable joints from the base outwards.
    pub joints: Vec<Joint>,
    /// The link of each joint, with its fixed children lumped in.
    pub links: Vec<Body>,
    /// Flange frame orientation and origin in the frame of the last link, and its URDF name.
    pub flange_rotation: Matrix3<f64>,
    pub flange_translation: Vector3<f64>,
    pub flange_name: String,
    /// Non-fatal findings (e.g. an inertia violating the triangle inequality).
    pub warnings: Vec<String>,
}

impl Chain {
    /// Reads the chain of URDF text (what is accepted: [`Model::from_urdf_str`]); `file` names
    /// the source in error messages.
    pub fn from_urdf_str(text: &str, file: &str) -> Result<Self> {
        build(text, file, None)
    }

    /// Reads the chain from the root link to the link `end_effector`, whose frame is the flange.
    /// Movable joints off that path (a gripper's fingers, a second arm) are held at q = 0 and
    /// lumped into the body they hang from, each with a warning, so a tree that branches can
    /// give one of its chains.
    pub fn to_end_effector(text: &str, file: &str, end_effector: &str) -> Result<Self> {
        build(text, file, Some(end_effector))
    }

    /// Number of movable joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The model of this chain, if it has N joints.
    pub fn into_model<const N: usize>(self, file: &str) -> Result<Model<N>> {
        let found = self.joints.len();
        let wrong = || {
            Error::urdf(
                file,
                "robot",
                format!("expected a chain of {N} movable joints (the size this model is built for), found {found}"),
            )
        };
        let joints: [Joint; N] = self.joints.try_into().map_err(|_| wrong())?;
        let links: [Body; N] = self.links.try_into().map_err(|_| wrong())?;
        Ok(Model {
            name: self.name,
            base: self.base,
            joints,
            links,
            flange_rotation: self.flange_rotation,
            flange_translation: self.flange_translation,
            flange_name: self.flange_name,
            warnings: self.warnings,
        })
    }
}

fn build(text: &str, file: &str, end_effector: Option<&str>) -> Result<Chain> {
    let canonical = xml::canonical(text, file)?;
    let robot = urdf_rs::read_from_string(&canonical)
        .map_err(|e| Error::urdf(file, "XML", format!("malformed URDF: {}", cut(&e.to_string(), 200))))?;
    if robot.links.is_empty() {
        return Err(Error::urdf(file, "robot", "no <link> element"));
    }
    let links: HashMap<&str, &urdf_rs::Link> = robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    if links.len() != robot.links.len() {
        return Err(Error::urdf(file, "robot", "two links share a name"));
    }

    // Tree structure: every joint names existing links, every link has at most one parent.
    let mut parent_of: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    for j in &robot.joints {
        let element = joint(&j.name);
        for (role, name) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if !links.contains_key(name.as_str()) {
                return Err(Error::urdf(file, element.clone(), format!("{role} {} is not defined", link(name))));
            }
        }
        if parent_of.insert(j.child.link.as_str(), j).is_some() {
            return Err(Error::urdf(file, element, format!("{} has two parent joints", link(&j.child.link))));
        }
        children.entry(j.parent.link.as_str()).or_default().push(j);
    }
    let roots: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).filter(|n| !parent_of.contains_key(n)).collect();
    let root = match roots.as_slice() {
        [r] => *r,
        [] => return Err(Error::urdf(file, "robot", "no root link (the joints form a cycle)")),
        many => {
            return Err(Error::urdf(
                file,
                "robot",
                format!("several root links {}: not one tree", shown_list(many.iter().copied())),
            ))
        }
    };

    // The links from the end effector up to the root, if one is named: the chain to follow.
    let path: Option<std::collections::HashSet<&str>> = match end_effector {
        None => None,
        Some(e) => {
            let Some((&e, _)) = links.get_key_value(e) else {
                return Err(Error::urdf(file, "robot", format!("end-effector {} is not defined", link(e))));
            };
            let mut path = std::collections::HashSet::from([e]);
            let mut at = e;
            while let Some(j) = parent_of.get(at) {
                at = j.parent.link.as_str();
                if !path.insert(at) {
                    return Err(Error::urdf(file, link(e), "the joints above the end effector form a cycle"));
                }
            }
            if at != root {
                return Err(Error::urdf(
                    file,
                    link(e),
                    format!("the end effector is not below the root '{}'", shown(root)),
                ));
            }
            Some(path)
        }
    };

    // Walk the chain body by body. A body is a link plus everything fixed to it.
    let mut bodies: Vec<Body> = Vec::new();
    let mut joints: Vec<Joint> = Vec::new();
    let mut warnings = Vec::new();
    let mut body_link = root;
    let mut incoming: Option<(&urdf_rs::Joint, Isometry3<f64>)> = None;
    let flange: (Isometry3<f64>, String);
    let mut end_effector_pose: Option<Isometry3<f64>> = None;
    let mut visited = 0usize;
    loop {
        // Collect the fixed subtree of `body_link`: (link name, pose in body frame).
        let mut lump = Lump::zero();
        let mut stack = vec![(body_link, Isometry3::<f64>::identity())];
        let mut movable: Vec<(&urdf_rs::Joint, Isometry3<f64>)> = Vec::new();
        let mut leaves: Vec<(String, Isometry3<f64>)> = Vec::new();
        while let Some((name, pose_in_body)) = stack.pop() {
            visited += 1;
            if visited > robot.links.len() {
                return Err(Error::urdf(file, link(name), "the joints form a cycle"));
            }
            let inertial = &links[name].inertial;
            let i = &inertial.inertia;
            check_finite(
                file,
                &format!("{} <inertial>", link(name)),
                &[inertial.mass.value, i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz],
            )?;
            if inertial.mass.value < 0.0 {
                return Err(Error::urdf(file, link(name), format!("negative mass {}", inertial.mass.value)));
            }
            if inertial.mass.value > 0.0 {
                let origin = pose(&inertial.origin);
                let inertia_frame = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
                let to_body = pose_in_body * origin;
                let r = to_body.rotation.to_rotation_matrix();
                lump.add(inertial.mass.value, to_body.translation.vector, r * inertia_frame * r.transpose());
            } else if [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz].iter().any(|&x| x != 0.0) {
                // A massless body has no rotational inertia (each moment is bounded by m r²):
                // the URDF contradicts itself, and the mass wins. Pinocchio keeps the inertia.
                warnings.push(format!(
                    "{} has zero mass and a non-zero inertia: the inertia is ignored (a massless body has none)",
                    link(name)
                ));
            }
            let kids = children.get(name).map(Vec::as_slice).unwrap_or(&[]);
            if name != body_link && kids.is_empty() {
                leaves.push((name.to_string(), pose_in_body));
            }
            if Some(name) == end_effector {
                end_effector_pose = Some(pose_in_body);
            }
            for j in kids {
                let element = joint(&j.name);
                check_finite(
                    file,
                    &element,
                    &[
                        j.origin.xyz[0],
                        j.origin.xyz[1],
                        j.origin.xyz[2],
                        j.origin.rpy[0],
                        j.origin.rpy[1],
                        j.origin.rpy[2],
                    ],
                )?;
                let off_path = path.as_ref().is_some_and(|p| !p.contains(j.child.link.as_str()));
                match j.joint_type {
                    urdf_rs::JointType::Fixed => stack.push((j.child.link.as_str(), pose_in_body * pose(&j.origin))),
                    urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous | urdf_rs::JointType::Prismatic
                        if off_path =>
                    {
                        warnings.push(format!(
                            "{} is off the chain to the end effector: held at q = 0 and lumped into {}",
                            joint(&j.name),
                            link(body_link)
                        ));
                        stack.push((j.child.link.as_str(), pose_in_body * pose(&j.origin)))
                    }
                    urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous | urdf_rs::JointType::Prismatic => {
                        movable.push((j, pose_in_body * pose(&j.origin)))
                    }
                    ref other => {
                        return Err(Error::urdf(
                            file,
                            element,
                            format!(
                                "joint type {other:?} is not supported (only revolute, continuous, prismatic and fixed)"
                            ),
                        ))
                    }
                }
            }
        }
        let body_name = body_link.to_string();
        let body = lump.into_body(body_name.clone());
        if let Some(w) = check_body(file, &body)? {
            warnings.push(w);
        }
        bodies.push(body);
        if let Some((j, origin)) = incoming {
            let element = joint(&j.name);
            let axis = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
            check_finite(file, &element, axis.as_slice())?;
            let axis =
                Unit::try_new(axis, 1e-9).ok_or_else(|| Error::urdf(file, element.clone(), "joint axis is zero"))?;
            let (lower, upper) = if j.joint_type == urdf_rs::JointType::Continuous {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                (j.limit.lower, j.limit.upper)
            };
            let mut joint = Joint::new(
                j.name.clone(),
                origin.rotation.to_rotation_matrix().into_inner(),
                origin.translation.vector,
                axis,
                (lower, upper),
                (j.limit.effort, j.limit.velocity),
            );
            if let Some(d) = &j.dynamics {
                if !(d.damping.is_finite() && d.damping >= 0.0 && d.friction.is_finite() && d.friction >= 0.0) {
                    return Err(Error::urdf(
                        file,
                        element,
                        format!(
                            "<dynamics damping=\"{}\" friction=\"{}\">: both must be finite and non-negative",
                            d.damping, d.friction
                        ),
                    ));
                }
                (joint.damping, joint.friction) = (d.damping, d.friction);
            }
            joints.push(match j.joint_type {
                urdf_rs::JointType::Prismatic => joint.prismatic(),
                _ => joint,
            });
        }
        match movable.as_slice() {
            [] => {
                flange = if let (Some(e), Some(p)) = (end_effector, end_effector_pose) {
                    (p, e.to_string())
                } else if let Some((_, p)) = leaves.iter().find(|(n, _)| n == "flange") {
                    (*p, "flange".to_string())
                } else {
                    match leaves.as_slice() {
                        [] => (Isometry3::identity(), body_name),
                        [(n, p)] => (*p, n.clone()),
                        many => {
                            return Err(Error::urdf(
                                file,
                                link(&body_name),
                                format!(
                                "ambiguous flange: several leaf links {} are fixed to the last link; name one 'flange'",
                                shown_list(many.iter().map(|(n, _)| n.as_str()))
                            ),
                            ))
                        }
                    }
                };
                break;
            }
            [(j, origin_in_body)] => {
                // `origin_in_body`: the joint frame's pose in this body's link frame.
                incoming = Some((*j, *origin_in_body));
                body_link = j.child.link.as_str();
            }
            many => {
                return Err(Error::urdf(
                    file,
                    link(&body_name),
                    format!(
                        "branching tree: the serial chain splits into movable joints {}",
                        shown_list(many.iter().map(|(j, _)| j.name.as_str()))
                    ),
                ))
            }
        }
    }
    if visited < robot.links.len() {
        return Err(Error::urdf(
            file,
            "robot",
            format!(
                "{} of {} links are not connected to the root '{}' (a cycle or a detached part)",
                robot.links.len() - visited,
                robot.links.len(),
                shown(root)
            ),
        ));
    }
    let base = bodies.remove(0);
    Ok(Chain {
        name: robot.name.clone(),
        base,
        joints,
        links: bodies,
        flange_rotation: flange.0.rotation.to_rotation_matrix().into_inner(),
        flange_translation: flange.0.translation.vector,
        flange_name: flange.1,
        warnings,
    })
}
