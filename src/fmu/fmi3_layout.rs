//! The FMI 3.0 view of a variable table: which scalars FMI 3.0 publishes as one array variable,
//! the value reference of each variable, and the FMI 3.0 modelDescription.xml with its
//! instantiation token. Computed from the same [`TableMeta`] as the FMI 2.0 description (no
//! second table), once per library load (`crate::fmu::registry::fmi3_of`).
//!
//! The rules (docs/interface.md, "FMI 3.0"):
//! - a variable declared as an array whose elements share one unit is one FMI 3.0 array
//!   variable with `<Dimension start="n"/>`, named without `[i]`;
//! - an array with mixed units (the joint arrays of an arm with a prismatic joint: q, tau,
//!   motor.inertia, …) stays scalars named as in FMI 2.0 (`q[1]`), since an FMI 3.0 array has
//!   one unit;
//! - the value reference of an array is the FMI 2.0 value reference of its first element; a
//!   scalar keeps its FMI 2.0 value reference; the independent variable `time` has [`TIME_VR`].

use std::ops::Range;

use super::model_description;
use super::variables::{Group, ScalarVariable, TableMeta};

/// The value reference of `time`, the independent variable FMI 3.0 requires: the largest `i32`,
/// far above any table's scalars (so that adding variables never moves it) and representable by
/// importers that keep value references in signed integers.
pub const TIME_VR: u32 = 0x7fff_ffff;

/// One FMI 3.0 variable: an array of `scalars` (with `dimension`) or one scalar.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fmi3Variable {
    pub vr: u32,
    /// `tau` for an array, `q[1]` or `controller` for a scalar.
    pub name: String,
    /// The scalars of the table it stands for (their FMI 2.0 value references).
    pub scalars: Range<usize>,
    /// `Some(n)`: an array of `n` elements (`<Dimension start="n"/>`).
    pub dimension: Option<usize>,
}

/// What an FMI 3.0 value reference names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3Ref<'a> {
    /// The independent variable.
    Time,
    Variable(&'a Fmi3Variable),
}

/// The FMI 3.0 variables of a table, in table order, and the lookup by value reference.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fmi3Layout {
    pub variables: Vec<Fmi3Variable>,
    /// Per scalar: the index in `variables` of the variable it belongs to.
    of_scalar: Vec<usize>,
    /// Per FMI 2.0 value reference: 1 + the index of the variable whose value reference it is, or
    /// 0 (the second element of an array has no FMI 3.0 value reference of its own).
    by_vr: Vec<usize>,
}

impl Fmi3Layout {
    pub fn new(variables: &[ScalarVariable], groups: &[Group]) -> Self {
        let mut out = Vec::with_capacity(groups.len());
        for g in groups {
            let scalars = &variables[g.scalars()];
            let one_unit = scalars.windows(2).all(|w| w[0].unit == w[1].unit);
            if g.array && one_unit {
                out.push(Fmi3Variable {
                    vr: g.first as u32,
                    name: g.name.to_string(),
                    scalars: g.scalars(),
                    dimension: Some(g.len),
                });
            } else {
                for (k, s) in scalars.iter().enumerate() {
                    let i = g.first + k;
                    out.push(Fmi3Variable { vr: s.vr, name: s.name.clone(), scalars: i..i + 1, dimension: None });
                }
            }
        }
        let mut of_scalar = vec![0; variables.len()];
        let mut by_vr = vec![0; variables.len()];
        for (k, f) in out.iter().enumerate() {
            for i in f.scalars.clone() {
                of_scalar[i] = k;
            }
            by_vr[f.vr as usize] = k + 1;
        }
        Fmi3Layout { variables: out, of_scalar, by_vr }
    }

    /// What the FMI 3.0 value reference `vr` names, if anything.
    pub fn lookup(&self, vr: u32) -> Option<Fmi3Ref<'_>> {
        if vr == TIME_VR {
            return Some(Fmi3Ref::Time);
        }
        let k = *self.by_vr.get(vr as usize)?;
        Some(Fmi3Ref::Variable(self.variables.get(k.checked_sub(1)?)?))
    }

    /// The FMI 3.0 value reference of the variable scalar `i` belongs to.
    pub fn vr_of_scalar(&self, i: usize) -> u32 {
        self.of_scalar.get(i).and_then(|&k| self.variables.get(k)).map_or(u32::MAX, |f| f.vr)
    }
}

/// The FMI 3.0 description of a model: its layout, modelDescription.xml and instantiation token.
#[derive(Debug)]
pub struct Fmi3Description {
    pub layout: Fmi3Layout,
    pub model_description: String,
    pub token: String,
}

impl Fmi3Description {
    pub fn new(meta: &TableMeta) -> Self {
        let layout = Fmi3Layout::new(&meta.variables, &meta.groups);
        let (model_description, token) = model_description::generate_fmi3(&meta.info, &meta.variables, &layout);
        Fmi3Description { layout, model_description, token }
    }
}
