use nalgebra::{Matrix3, Unit, Vector3};

use crate::error::Result;

pub use super::arm::NJ;

/// Number of generalized velocities of the arm this build is for: 6 of the floating base, then
/// the joints.
pub const NV: usize = 6 + NJ;

/// Rigid-body inertial parameters in the body's own frame. The rotational inertia is read through
/// an accessor: the body keeps, next to it, whether it is diagonal (forward kinematics then turns
/// it by a column scaling), and that must not go stale.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, body axes (kg·m²).
    inertia: Matrix3<f64>,
    /// Whether every off-diagonal element of `inertia` is zero.
    inertia_is_diagonal: bool,
}

impl Body {
    pub fn new(name: String, mass: f64, com: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        let inertia_is_diagonal = (0..3).all(|i| (0..3).all(|j| i == j || inertia[(i, j)] == 0.0));
        Self { name, mass, com, inertia, inertia_is_diagonal }
    }

    /// Rotational inertia about the centre of mass, body axes (kg·m²).
    pub fn inertia(&self) -> &Matrix3<f64> {
        &self.inertia
    }

    /// Whether the body axes are principal axes (the inertia is diagonal).
    pub fn inertia_is_diagonal(&self) -> bool {
        self.inertia_is_diagonal
    }
}

/// How a joint moves its child: turning about its axis (URDF `revolute` and `continuous`) or
/// sliding along it (`prismatic`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

/// A joint of the serial chain. The frame and the axis are read through accessors: the joint
/// keeps, next to them, what forward kinematics derives from them once (whether the origin
/// rotation is the identity, whether the axis is a coordinate axis), and that must not go stale.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: String,
    /// Revolute (q in rad, τ in N·m) or prismatic (q in m, τ in N).
    pub kind: JointKind,
    /// Orientation of the joint frame (= child link frame at q = 0) in the parent link frame.
    origin_rotation: Matrix3<f64>,
    /// Origin of the joint frame in the parent link frame (m).
    pub origin_translation: Vector3<f64>,
    /// Rotation or translation axis in the joint frame.
    axis: Unit<Vector3<f64>>,
    /// Position limits (rad or m); reported, never enforced by the dynamics.
    pub lower: f64,
    pub upper: f64,
    /// Effort limit (N·m or N) and velocity limit (rad/s or m/s) as written in the URDF (0 = not
    /// given).
    pub effort: f64,
    pub velocity: f64,
    /// The URDF's `<dynamics damping friction>` (N·m·s/rad and N·m, or N·s/m and N; 0 = not
    /// given): the defaults of the FMU's joint friction (`fmu-build`), never applied by the
    /// dynamics themselves.
    pub damping: f64,
    pub friction: f64,
    /// Derived from `origin_rotation` and `axis` by [`Joint::new`].
    origin_is_identity: bool,
    turn: Turn,
}

/// How a joint turns its frame: about ±e_k of the joint frame (k = 0, 1, 2: the rotation mixes
/// two columns only), or about a general axis (Rodrigues).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Turn {
    /// About `sign`·e_k; the rotation mixes the columns `others` = (k + 1, k + 2) mod 3.
    Coordinate {
        k: usize,
        others: (usize, usize),
        sign: f64,
    },
    General,
}

impl Joint {
    /// A revolute joint with origin `origin_rotation`, `origin_translation` in the parent link
    /// frame and rotation axis `axis` in the joint frame.
    pub fn new(
        name: String,
        origin_rotation: Matrix3<f64>,
        origin_translation: Vector3<f64>,
        axis: Unit<Vector3<f64>>,
        (lower, upper): (f64, f64),
        (effort, velocity): (f64, f64),
    ) -> Self {
        let a = axis.into_inner();
        let turn = (0..3)
            .find(|&k| a[k].abs() == 1.0 && a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0)
            .map_or(Turn::General, |k| Turn::Coordinate { k, others: ((k + 1) % 3, (k + 2) % 3), sign: a[k] });
        Self {
            name,
            kind: JointKind::Revolute,
            origin_is_identity: origin_rotation == Matrix3::identity(),
            origin_rotation,
            origin_translation,
            axis,
            lower,
            upper,
            effort,
            velocity,
            damping: 0.0,
            friction: 0.0,
            turn,
        }
    }

    /// The same joint sliding along its axis instead.
    pub fn prismatic(self) -> Self {
        Self { kind: JointKind::Prismatic, ..self }
    }

    /// Orientation of the joint frame (= child link frame at q = 0) in the parent link frame.
    pub fn origin_rotation(&self) -> &Matrix3<f64> {
        &self.origin_rotation
    }

    /// Whether the origin rotation is exactly the identity (forward kinematics skips the product).
    pub fn origin_is_identity(&self) -> bool {
        self.origin_is_identity
    }

    /// Rotation or translation axis in the joint frame.
    pub fn axis(&self) -> &Unit<Vector3<f64>> {
        &self.axis
    }

    /// How the joint turns its frame.
    pub fn turn(&self) -> Turn {
        self.turn
    }
}

/// A free-floating base carrying a serial chain of N revolute or prismatic joints, ending in a
/// flange.
///
/// The base frame b is the root link's frame moved to its centre of mass: the base position of
/// the state is the base COM, the base attitude is that of the root link.
#[derive(Clone, Debug, PartialEq)]
pub struct Model<const N: usize = NJ> {
    pub name: String,
    /// Root link, with every link fixed to it lumped in. `com` is its COM in the root link frame.
    pub base: Body,
    /// Arm joints from the base outwards.
    pub joints: [Joint; N],
    /// Arm links (child of joint i), with fixed children lumped in.
    pub links: [Body; N],
    /// Flange frame orientation and origin in the frame of the last link.
    pub flange_rotation: Matrix3<f64>,
    pub flange_translation: Vector3<f64>,
    /// Name of the flange frame (link) in the URDF.
    pub flange_name: String,
    /// Non-fatal findings of the loader (e.g. an inertia violating the triangle inequality).
    pub warnings: Vec<String>,
}

impl<const N: usize> Model<N> {
    /// Loads a model from a URDF file. See [`Model::from_urdf_str`] for what is accepted.
    ///
    /// Only a regular file is read, without blocking and up to
    /// [`MAX_URDF_BYTES`](super::urdf::MAX_URDF_BYTES) (see [`super::urdf::read_urdf_file`]);
    /// which names may be given is decided by [`super::urdf::resolve_urdf_path`].
    pub fn from_urdf_file(path: &std::path::Path) -> Result<Self> {
        let (text, label) = read_labelled(path)?;
        Self::from_urdf_str(&text, &label)
    }

    /// Loads a model from URDF text; `file` names the source in error messages.
    ///
    /// The text is checked first by a bounded, non-recursive pass (size, nesting depth, element
    /// and attribute counts: [`super::urdf`]), so no input can exhaust the stack or take
    /// seconds and gigabytes.
    ///
    /// Accepted: a tree whose movable joints form one serial chain of N revolute, continuous
    /// or prismatic joints from a floating root link ([`super::urdf::Chain`] reads any number;
    /// this checks that there are N); fixed joints anywhere (their child links are lumped into
    /// the parent body); every movable body with positive mass and a symmetric
    /// positive-definite inertia. The flange is the link named `flange` if there is one in the
    /// last body, else the single leaf link fixed to the last link, else the last link frame.
    pub fn from_urdf_str(text: &str, file: &str) -> Result<Self> {
        super::urdf::Chain::from_urdf_str(text, file)?.into_model(file)
    }

    /// Total mass of the system (kg).
    pub fn total_mass(&self) -> f64 {
        self.base.mass + self.links.iter().map(|l| l.mass).sum::<f64>()
    }
}

impl Model {
    /// The model of the arm this build is for ([`super::arm::ARM`]; the shipped one is
    /// docs/model.md §1), from the URDF embedded at compile time.
    pub fn built_arm() -> Self {
        let arm = &super::arm::ARM;
        // The file was checked when the build was made (fmu-build, or the tests for the shipped
        // arm): it always loads.
        Self::from_arm_urdf(arm.urdf, arm.urdf_file).expect("the arm's URDF was checked when this build was made")
    }

    /// Loads URDF text as this build reads its arm: the chain to the build's end-effector link
    /// if it names one ([`super::urdf::Chain::to_end_effector`]), else the default flange rule.
    pub fn from_arm_urdf(text: &str, file: &str) -> Result<Self> {
        let chain = match super::arm::ARM.end_effector {
            "" => super::urdf::Chain::from_urdf_str(text, file)?,
            link => super::urdf::Chain::to_end_effector(text, file, link)?,
        };
        chain.into_model(file)
    }

    /// Loads a URDF file as this build reads its arm ([`Self::from_arm_urdf`]), with the bounded
    /// read of [`Self::from_urdf_file`].
    pub fn from_arm_urdf_file(path: &std::path::Path) -> Result<Self> {
        let (text, label) = read_labelled(path)?;
        Self::from_arm_urdf(&text, &label)
    }
}

/// The text of a URDF file (bounded read) and the label that names it in error messages.
fn read_labelled(path: &std::path::Path) -> Result<(String, String)> {
    let label = super::urdf::shown_path(&path.to_string_lossy());
    let text = super::urdf::read_urdf_file(path, &label)?;
    Ok((text, label))
}
