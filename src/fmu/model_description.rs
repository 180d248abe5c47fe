//! Writer of `modelDescription.xml` (FMI 2.0, Co-Simulation), valid against the FMI 2.0 XSD:
//! the children of `<fmiModelDescription>` in the order the schema's sequence demands
//! (CoSimulation, UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure), per-variable units, and a ModelStructure whose Outputs and
//! InitialUnknowns are exactly the sets FMI 2.0 §2.2.8 requires.
//!
//! The GUID is derived from the document itself: a 128-bit FNV-1a hash of the XML written with
//! an empty guid, formatted as a UUID. Same table → same GUID; any change → another GUID.

use std::fmt::Write as _;

use super::log::LogCategory;
use super::model::ModelInfo;
use super::units;
use super::variables::{Causality, Initial, ScalarVariable, Value};

/// Tool name written to `generationTool`.
const GENERATION_TOOL: &str = concat!("free-floating-servicer ", env!("CARGO_PKG_VERSION"));

/// The XML text and the GUID it contains.
pub fn generate(info: &ModelInfo, vars: &[ScalarVariable]) -> (String, String) {
    let mut draft = write(info, vars, "").into_bytes();
    draft.extend_from_slice(info.embedded.as_bytes());
    let guid = guid_of(&draft);
    (write(info, vars, &guid), guid)
}

/// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` from a 128-bit FNV-1a hash of `bytes`.
pub fn guid_of(bytes: &[u8]) -> String {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for b in bytes {
        h ^= u128::from(*b);
        h = h.wrapping_mul(PRIME);
    }
    let x = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}

/// An f64 as xs:double text that parses back to the same value.
pub fn fmt_real(x: f64) -> String {
    let a = x.abs();
    if x != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\t' => out.push_str("&#9;"),
            c if (c as u32) < 0x20 => {}
            c => out.push(c),
        }
    }
    out
}

fn write(info: &ModelInfo, vars: &[ScalarVariable], guid: &str) -> String {
    let mut x = String::with_capacity(400 + 400 * vars.len());
    let name = escape(info.name);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<!-- Generated from the variable table in the source code. Do not edit. -->\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{name}\"\n  guid=\"{guid}\"\n  \
         description=\"{}\"\n  generationTool=\"{GENERATION_TOOL}\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">",
        escape(info.description)
    );
    // Capability flags: honest. Variable step sizes, get/set and serialize state are implemented;
    // no directional derivatives, no input derivatives, no asynchronous steps.
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"false\"\n    \
         maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    \
         canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    \
         providesDirectionalDerivative=\"false\"/>"
    );

    // UnitDefinitions: the units used, in the order of KNOWN_UNITS (deterministic).
    let used: Vec<&units::UnitDef> =
        units::KNOWN_UNITS.iter().filter(|u| vars.iter().any(|v| v.unit == Some(u.name))).collect();
    if !used.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in used {
            let mut base = String::new();
            for (attr, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
                if e != 0 {
                    let _ = write!(base, " {attr}=\"{e}\"");
                }
            }
            let _ = write!(x, "    <Unit name=\"{}\">\n      <BaseUnit{base}/>\n", escape(u.name));
            for (dn, f) in u.display {
                let _ = writeln!(x, "      <DisplayUnit name=\"{}\" factor=\"{}\"/>", escape(dn), fmt_real(*f));
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for c in LogCategory::ALL {
        let _ = writeln!(x, "    <Category name=\"{}\" description=\"{}\"/>", c.name(), escape(c.description()));
    }
    x.push_str("  </LogCategories>\n");

    let d = info.default_experiment;
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        fmt_real(d.start_time),
        fmt_real(d.stop_time),
        fmt_real(d.step_size)
    );

    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = write!(
            x,
            "    <!-- index {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
            i + 1,
            escape(&v.name),
            v.vr
        );
        if !v.description.is_empty() {
            let _ = write!(x, " description=\"{}\"", escape(v.description));
        }
        let _ = write!(x, " causality=\"{}\" variability=\"{}\"", v.causality.as_str(), v.variability.as_str());
        // `initial` is written where it is not the default of the causality/variability pair.
        if let Some(init) = v.initial {
            if v.causality != Causality::Parameter {
                let _ = write!(x, " initial=\"{}\"", init.as_str());
            }
        }
        let _ = write!(x, ">\n      <{}", v.var_type.as_str());
        if let Some(u) = v.unit {
            let _ = write!(x, " unit=\"{}\"", escape(u));
        }
        match v.var_type {
            super::variables::VarType::Real | super::variables::VarType::Integer => {
                if let Some(m) = v.min {
                    let _ = write!(x, " min=\"{}\"", fmt_bound(v, m));
                }
                if let Some(m) = v.max {
                    let _ = write!(x, " max=\"{}\"", fmt_bound(v, m));
                }
            }
            _ => {}
        }
        if let Some(s) = &v.start {
            let text = match s {
                Value::Real(r) => fmt_real(*r),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::String(s) => escape(s),
            };
            let _ = write!(x, " start=\"{text}\"");
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<&ScalarVariable> = vars.iter().filter(|v| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for v in &outputs {
            // The inputs it depends on directly (direct feedthrough); parameters are not
            // listed here (FMI 2.0 §2.2.8: the knowns of <Outputs> are inputs and states).
            write_unknown(&mut x, v, v.depends_on.as_deref().unwrap_or(&[]));
        }
        x.push_str("    </Outputs>\n");
    }
    let initial_unknowns: Vec<&ScalarVariable> = vars
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .collect();
    if !initial_unknowns.is_empty() {
        // At initialization every unknown also depends on every parameter with initial
        // exact/approx (the initial state is computed from them).
        let parameters: Vec<usize> = (0..vars.len())
            .filter(|&j| {
                vars[j].causality == Causality::Parameter
                    && matches!(vars[j].initial, Some(Initial::Exact | Initial::Approx))
            })
            .collect();
        x.push_str("    <InitialUnknowns>\n");
        for v in &initial_unknowns {
            let mut deps = parameters.clone();
            deps.extend(v.depends_on.iter().flatten().copied());
            deps.sort_unstable();
            deps.dedup();
            write_unknown(&mut x, v, &deps);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

fn fmt_bound(v: &ScalarVariable, b: f64) -> String {
    if v.var_type == super::variables::VarType::Integer {
        (b as i64).to_string()
    } else {
        fmt_real(b)
    }
}

/// Written in place (a list of strings per output made most of the document's cost).
fn write_unknown(x: &mut String, v: &ScalarVariable, deps: &[usize]) {
    let _ = write!(x, "      <Unknown index=\"{}\" dependencies=\"", v.vr + 1);
    for (k, j) in deps.iter().enumerate() {
        let sep = if k == 0 { "" } else { " " };
        let _ = write!(x, "{sep}{}", j + 1);
    }
    x.push('"');
    if !deps.is_empty() {
        x.push_str(" dependenciesKind=\"dependent");
        for _ in 1..deps.len() {
            x.push_str(" dependent");
        }
        x.push('"');
    }
    x.push_str("/>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn real_formatting_round_trips() {
        for x in [0.0, 1.0, -2.5, 0.1, 1.0 / 3.0, 2.0f64.to_radians(), 1e-7, -3.2e-12, 1e20, 1.6400000000000001, 5e-324]
        {
            let s = fmt_real(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x} -> {s}");
        }
        assert_eq!(fmt_real(2.0), "2");
        assert_eq!(fmt_real(1e-7), "1e-7");
    }

    #[test]
    fn guid_is_deterministic_and_sensitive() {
        let a = guid_of(b"abc");
        assert_eq!(a, guid_of(b"abc"));
        assert_ne!(a, guid_of(b"abd"));
        assert_eq!(a.len(), 38);
        assert!(a.starts_with('{') && a.ends_with('}'));
    }

    #[test]
    fn escaping() {
        assert_eq!(escape("a<b & \"c\"\n"), "a&lt;b &amp; &quot;c&quot;&#10;");
    }
}
