//! The outputs at the FMI boundary, the same way for every model: the physics declares each
//! output once, as a variant of its model's output enum (length, values, finiteness check,
//! words), and the adapter has one [`OutputRow`] per variant (name, unit, description, direct
//! dependencies), from which the variables come and by which its errors are named
//! ([`output_name`]).

use crate::fmu::Var;

/// A model's output quantity, as its physics declares it (its words are its
/// [`crate::error::Quantity`]'s).
pub(crate) trait OutputQuantity: crate::error::Quantity + Copy + PartialEq {
    /// Number of elements (quaternions as w, x, y, z).
    fn len(self) -> usize;
}

impl OutputQuantity for crate::servicer::Output {
    fn len(self) -> usize {
        self.len()
    }
}

impl OutputQuantity for crate::facility::Output {
    fn len(self) -> usize {
        self.len()
    }
}

impl OutputQuantity for crate::attitude_control::Output {
    fn len(self) -> usize {
        self.len()
    }
}

impl OutputQuantity for crate::tumbling_target::Output {
    fn len(self) -> usize {
        self.len()
    }
}

/// An output at the FMI boundary: the model's quantity and its variable.
pub(crate) struct OutputRow<O> {
    pub(crate) output: O,
    pub(crate) name: &'static str,
    /// No unit, one for every element, or one per element (see [`super::joint_units`]).
    pub(crate) unit: &'static [&'static str],
    pub(crate) description: &'static str,
    /// The inputs it depends on directly (`<ModelStructure>`).
    pub(crate) depends_on: &'static [&'static str],
}

/// The variables of `rows`, in their order, element `i` of an output read by `get(model, output, i)`.
pub(crate) fn output_variables<M: 'static, O: OutputQuantity>(
    rows: &'static [OutputRow<O>],
    get: fn(&M, O, usize) -> f64,
) -> impl Iterator<Item = Var<M>> {
    rows.iter().map(move |row| {
        let output = row.output;
        let var = Var::real(row.name, move |m: &M, i| get(m, output, i));
        let var = if output.len() > 1 { var.array(output.len()) } else { var };
        var.units(row.unit).describe(row.description).output().depends_on(row.depends_on)
    })
}

/// The variable of `q` if it is an output of `rows`: the row's name.
pub(crate) fn output_name<O: OutputQuantity>(
    rows: &'static [OutputRow<O>],
    q: &dyn crate::error::Quantity,
) -> Option<&'static str> {
    let output = q.downcast::<O>()?;
    rows.iter().find(|row| row.output == output).map(|row| row.name)
}
