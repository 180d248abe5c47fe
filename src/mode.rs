//! Integer mode parameters (`controller`, `trajectory`, `integrator`, `baseMode`): each is an
//! enum whose items have the integer values 0, 1, … and a name (lowerCamelCase, e.g.
//! `jacobianTranspose`: the enumeration item an FMI 3.0 description will publish). The enum
//! is the one declaration of its values: `TryFrom<i32>` ([`from_value`]), the range an FMU
//! declares (0 ..= [`max_value`]) and the words of an error ([`choices`]) follow from
//! [`Mode::ALL`].

use core::fmt;

/// A mode: a field-less enum listed in [`Mode::ALL`] by integer value.
pub trait Mode: Copy + Eq + fmt::Debug + TryFrom<i32, Error = UnknownMode> + 'static {
    /// Every item, in the order of their integer values 0, 1, ….
    const ALL: &'static [Self];
    /// The item's name.
    fn name(self) -> &'static str;
    /// The item's integer value.
    fn value(self) -> i32;
}

/// Declares a field-less enum a [`Mode`] with the name of each item, and its `TryFrom<i32>`, in
/// one place: `mode_items!(BaseMode { FreeFloating => "freeFloating", Prescribed =>
/// "prescribed" })`, the items listed by integer value.
macro_rules! mode_items {
    ($ty:ident { $($item:ident => $name:literal),+ $(,)? }) => {
        impl $crate::mode::Mode for $ty {
            const ALL: &'static [$ty] = &[$($ty::$item),+];
            fn name(self) -> &'static str {
                match self {
                    $($ty::$item => $name),+
                }
            }
            fn value(self) -> i32 {
                self as i32
            }
        }

        impl TryFrom<i32> for $ty {
            type Error = $crate::mode::UnknownMode;
            fn try_from(value: i32) -> Result<Self, $crate::mode::UnknownMode> {
                $crate::mode::from_value(value)
            }
        }
    };
}
pub(crate) use mode_items;

/// An integer that is the value of no item of a mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownMode(pub i32);

/// The item of `M` whose integer value is `value`: the `TryFrom<i32>` of every mode.
pub fn from_value<M: Mode>(value: i32) -> Result<M, UnknownMode> {
    M::ALL.iter().copied().find(|m| m.value() == value).ok_or(UnknownMode(value))
}

/// The largest integer value of `M` (its smallest is 0).
pub fn max_value<M: Mode>() -> i32 {
    M::ALL.iter().map(|m| m.value()).max().unwrap_or(0)
}

/// The name of the mode's type (`ControllerKind`): the `<EnumerationType>` an FMI 3.0
/// description declares for it.
pub fn type_name<M: Mode>() -> &'static str {
    let full = std::any::type_name::<M>();
    full.rsplit("::").next().unwrap_or(full)
}

/// The items of `M` in words, as an error lists them: "0 (inputs) or 1 (builtIn)".
pub fn choices<M: Mode>() -> String {
    let items: Vec<String> = M::ALL.iter().map(|m| format!("{} ({})", m.value(), m.name())).collect();
    match items.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => items.concat(),
    }
}

/// Checks that `M`'s items are listed by value, 0, 1, …, with distinct names (for each mode's
/// tests).
#[cfg(test)]
pub(crate) fn assert_listed_by_value<M: Mode>() {
    for (i, m) in M::ALL.iter().enumerate() {
        assert_eq!(m.value(), i as i32, "{m:?}");
        assert_eq!(M::try_from(i as i32), Ok(*m));
        assert_eq!(M::ALL.iter().filter(|n| n.name() == m.name()).count(), 1, "{m:?}");
    }
    assert_eq!(M::try_from(M::ALL.len() as i32), Err(UnknownMode(M::ALL.len() as i32)));
    assert_eq!(M::try_from(-1), Err(UnknownMode(-1)));
    assert_eq!(max_value::<M>(), M::ALL.len() as i32 - 1);
}
