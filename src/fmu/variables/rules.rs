//! The FMI 2.0 rules that a declaration, the names of a table or a value can break.

use super::table::ScalarVariable;
use super::types::{Causality, Initial, Value, VarType, Variability};
use super::var::Var;

/// Checks a value against a variable's declaration: its type, finiteness (Real) and its range
/// (Real and Integer). `name` is the flattened name used in the message.
pub fn check_value(name: &str, ty: VarType, min: Option<f64>, max: Option<f64>, value: &Value) -> Result<(), String> {
    let x = match value {
        v if v.var_type() != ty => {
            return Err(format!("`{name}` is a {}, received a {} value", ty.as_str(), v.var_type().as_str()));
        }
        Value::Real(x) if !x.is_finite() => return Err(format!("`{name}` must be finite, received {x}")),
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        Value::Boolean(_) | Value::String(_) => return Ok(()),
    };
    let below = min.is_some_and(|lo| x < lo);
    let above = max.is_some_and(|hi| x > hi);
    if below || above {
        let lo = min.map_or("-inf".to_string(), |v| v.to_string());
        let hi = max.map_or("inf".to_string(), |v| v.to_string());
        return Err(format!("`{name}` must be in [{lo}, {hi}], received {x}"));
    }
    Ok(())
}

/// FMI 2.0 rules for one declaration (before flattening).
pub(super) fn check_declaration<M: 'static>(var: &Var<M>) -> Result<(), String> {
    if var.setter_mismatch {
        return Err(format!("a setter of another type than {} was given", var.access.var_type().as_str()));
    }
    if var.len == Some(0) {
        return Err("an array needs at least one element".into());
    }
    let ty = var.access.var_type();
    if let Some(v) = var.start.iter().find(|v| v.var_type() != ty) {
        return Err(format!("start value {v:?} is not a {}", ty.as_str()));
    }
    let n = var.len.unwrap_or(1);
    if var.start.len() > 1 && var.start.len() != n {
        return Err(format!("expected 1 or {n} start values, received {}", var.start.len()));
    }
    if var.unit.len() > 1 && var.unit.len() != n {
        return Err(format!("expected 1 or {n} units, received {}", var.unit.len()));
    }
    if ty != VarType::Real && var.variability == Variability::Continuous {
        return Err(format!("a {} cannot be continuous (FMI 2.0: only Real)", ty.as_str()));
    }
    if let Some(Value::Real(x)) = var.start.iter().find(|v| matches!(v, Value::Real(x) if !x.is_finite())) {
        return Err(format!("start value {x} is not finite"));
    }
    if let (Some(lo), Some(hi)) = (var.min, var.max) {
        if !(lo <= hi) {
            return Err(format!("range min {lo} > max {hi}"));
        }
    }
    if var.min.is_some() || var.max.is_some() {
        if !matches!(ty, VarType::Real | VarType::Integer) {
            return Err(format!("a range is only allowed for Real and Integer, not {}", ty.as_str()));
        }
        for (i, v) in var.start.iter().enumerate() {
            if let Err(e) = check_value(&var.element_name(i), ty, var.min, var.max, v) {
                return Err(format!("start value outside its range: {e}"));
            }
        }
    }
    let needs_start = matches!(var.causality, Causality::Parameter | Causality::Input)
        || matches!(var.initial, Some(Initial::Exact | Initial::Approx));
    if needs_start && var.start.is_empty() {
        return Err(format!("a {} needs a start value", var.causality.as_str()));
    }
    if var.initial == Some(Initial::Calculated) && !var.start.is_empty() {
        return Err("initial=\"calculated\" forbids a start value".into());
    }
    let settable = var.access.settable();
    match var.causality {
        Causality::Parameter => {
            if !matches!(var.variability, Variability::Fixed | Variability::Tunable) {
                return Err(format!("a parameter must be fixed or tunable, not {}", var.variability.as_str()));
            }
            if !settable {
                return Err("a parameter needs a setter".into());
            }
        }
        Causality::Input => {
            if !matches!(var.variability, Variability::Discrete | Variability::Continuous) {
                return Err(format!("an input must be discrete or continuous, not {}", var.variability.as_str()));
            }
            if !settable {
                return Err("an input needs a setter".into());
            }
        }
        Causality::Output | Causality::Local | Causality::CalculatedParameter => {
            if settable {
                return Err(format!("a {} must not have a setter", var.causality.as_str()));
            }
        }
    }
    if var.depends_on.is_some() && var.causality != Causality::Output {
        return Err("only outputs declare dependencies".into());
    }
    if var.depends_on.is_none() && var.causality == Causality::Output {
        return Err("an output must declare the inputs it depends on directly (`depends_on(&[])` for none)".into());
    }
    Ok(())
}

/// Names: legal for the "structured" naming convention, unique, and never both a variable
/// and the prefix (`name.` or `name[`) of others.
pub(super) fn check_names(vars: &[ScalarVariable]) -> Result<(), String> {
    let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    for n in &names {
        if !structured_name_ok(n) {
            return Err(format!("`{n}` is not a legal structured name (identifier(.identifier)* with optional [i])"));
        }
    }
    names.sort_unstable();
    for w in names.windows(2) {
        if w[0] == w[1] {
            return Err(format!("the name `{}` is used twice", w[0]));
        }
    }
    // After sorting, a name that prefixes others is followed by them (possibly after other
    // names with the same prefix), so compare each name with all that start with it.
    for (i, a) in names.iter().enumerate() {
        for b in &names[i + 1..] {
            if !b.starts_with(a) {
                break;
            }
            let rest = &b[a.len()..];
            if rest.starts_with('.') || rest.starts_with('[') {
                return Err(format!("`{a}` is a variable and also the prefix of `{b}`"));
            }
        }
    }
    Ok(())
}

pub(super) fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

fn structured_name_ok(name: &str) -> bool {
    name.split('.').all(|part| {
        let (base, idx) = match part.find('[') {
            Some(p) => (&part[..p], Some(&part[p..])),
            None => (part, None),
        };
        let mut chars = base.chars();
        let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
        let rest_ok = chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
        let idx_ok = idx.is_none_or(|s| {
            s.len() > 2
                && s.ends_with(']')
                && s[1..s.len() - 1].split(',').all(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
        });
        first_ok && rest_ok && idx_ok
    })
}
