//! Writers of `modelDescription.xml` for FMI 2.0 ([`generate`]) and FMI 3.0 ([`generate_fmi3`],
//! of the layout [`Fmi3Layout`]) Co-Simulation, from the same scalars. What the two documents
//! share is written once (units, log categories, default experiment, the dependency sets of the
//! model structure); what differs is the header, the capability flags and the variables.
//!
//! FMI 2.0, valid against the FMI 2.0 XSD:
//! the children of `<fmiModelDescription>` in the order the schema's sequence demands
//! (CoSimulation, UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure), per-variable units, and a ModelStructure whose Outputs and
//! InitialUnknowns are exactly the sets FMI 2.0 §2.2.8 requires.
//!
//! The GUID is derived from the document itself: a 128-bit FNV-1a hash of the XML written with
//! an empty guid, formatted as a UUID. Same table → same GUID; any change → another GUID.

use std::fmt::Write as _;

use super::fmi3_layout::{Fmi3Layout, Fmi3Variable};
use super::log::LogCategory;
use super::model::ModelInfo;
use super::units;
use super::variables::{Causality, FmiVersion, Initial, ScalarVariable, Value, VarType};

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

    write_units(&mut x, vars);
    write_log_categories(&mut x);
    write_default_experiment(&mut x, info);

    x.push_str("  <ModelVariables>\n");
    for (i, v) in vars.iter().enumerate() {
        let _ = write!(
            x,
            "    <!-- index {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\"",
            i + 1,
            escape(&v.name),
            v.vr
        );
        write_kind(&mut x, v);
        let _ = write!(x, ">\n      <{}", v.var_type.as_str());
        write_unit_and_range(&mut x, v);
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
    let outputs = outputs(vars);
    if !outputs.is_empty() {
        x.push_str("    <Outputs>\n");
        for (v, deps) in &outputs {
            write_unknown2(&mut x, v, deps);
        }
        x.push_str("    </Outputs>\n");
    }
    let initial_unknowns = initial_unknowns(vars);
    if !initial_unknowns.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for (v, deps) in &initial_unknowns {
            write_unknown2(&mut x, v, deps);
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The outputs with the inputs (0-based scalar indices) each depends on directly (direct
/// feedthrough); parameters are not listed here (FMI 2.0 §2.2.8, FMI 3.0 §2.4.8: the knowns of
/// `<Outputs>` are inputs and states).
fn outputs(vars: &[ScalarVariable]) -> Vec<(&ScalarVariable, Vec<usize>)> {
    vars.iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v, v.depends_on.clone().unwrap_or_default()))
        .collect()
}

/// The initial unknowns (outputs with initial approx/calculated, calculated parameters) with
/// their dependencies (0-based scalar indices): at initialization every unknown also depends on
/// every parameter with initial exact/approx (the initial state is computed from them).
fn initial_unknowns(vars: &[ScalarVariable]) -> Vec<(&ScalarVariable, Vec<usize>)> {
    let parameters: Vec<usize> = (0..vars.len())
        .filter(|&j| {
            vars[j].causality == Causality::Parameter
                && matches!(vars[j].initial, Some(Initial::Exact | Initial::Approx))
        })
        .collect();
    vars.iter()
        .filter(|v| {
            (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|v| {
            let mut deps = parameters.clone();
            deps.extend(v.depends_on.iter().flatten().copied());
            deps.sort_unstable();
            deps.dedup();
            (v, deps)
        })
        .collect()
}

/// UnitDefinitions: the units used, in the order of KNOWN_UNITS (deterministic); the same
/// elements in FMI 2.0 and FMI 3.0.
fn write_units(x: &mut String, vars: &[ScalarVariable]) {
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
}

fn write_log_categories(x: &mut String) {
    x.push_str("  <LogCategories>\n");
    for c in LogCategory::ALL {
        let _ = writeln!(x, "    <Category name=\"{}\" description=\"{}\"/>", c.name(), escape(c.description()));
    }
    x.push_str("  </LogCategories>\n");
}

fn write_default_experiment(x: &mut String, info: &ModelInfo) {
    let d = info.default_experiment;
    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" stepSize=\"{}\"/>",
        fmt_real(d.start_time),
        fmt_real(d.stop_time),
        fmt_real(d.step_size)
    );
}

/// `description`, `causality`, `variability` and `initial` (where it is not the default of the
/// causality/variability pair): the same attributes in both versions.
fn write_kind(x: &mut String, v: &ScalarVariable) {
    if !v.description.is_empty() {
        let _ = write!(x, " description=\"{}\"", escape(v.description));
    }
    let _ = write!(x, " causality=\"{}\" variability=\"{}\"", v.causality.as_str(), v.variability.as_str());
    if let Some(init) = v.initial {
        if v.causality != Causality::Parameter {
            let _ = write!(x, " initial=\"{}\"", init.as_str());
        }
    }
}

/// `unit`, `min` and `max` of the type element (Real/Float64 and Integer/Int64/Enumeration).
fn write_unit_and_range(x: &mut String, v: &ScalarVariable) {
    if let Some(u) = v.unit {
        let _ = write!(x, " unit=\"{}\"", escape(u));
    }
    if matches!(v.var_type, VarType::Real | VarType::Integer) {
        if let Some(m) = v.min {
            let _ = write!(x, " min=\"{}\"", fmt_bound(v, m));
        }
        if let Some(m) = v.max {
            let _ = write!(x, " max=\"{}\"", fmt_bound(v, m));
        }
    }
}

fn fmt_bound(v: &ScalarVariable, b: f64) -> String {
    if v.var_type == VarType::Integer {
        (b as i64).to_string()
    } else {
        fmt_real(b)
    }
}

/// `<{element} {attr}="{id}" dependencies="…" dependenciesKind="…"/>`, written in place (a list
/// of strings per output made most of the document's cost). FMI 2.0: `<Unknown index=…>` with
/// 1-based indices; FMI 3.0: `<Output valueReference=…>` with value references.
fn write_unknown(x: &mut String, element: &str, attr: &str, id: u64, deps: &[u64]) {
    let _ = write!(x, "      <{element} {attr}=\"{id}\" dependencies=\"");
    for (k, j) in deps.iter().enumerate() {
        let sep = if k == 0 { "" } else { " " };
        let _ = write!(x, "{sep}{j}");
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

/// The FMI 2.0 `<Unknown>` of scalar `v` (1-based indices).
fn write_unknown2(x: &mut String, v: &ScalarVariable, deps: &[usize]) {
    let deps: Vec<u64> = deps.iter().map(|&j| j as u64 + 1).collect();
    write_unknown(x, "Unknown", "index", u64::from(v.vr) + 1, &deps);
}

// ----- FMI 3.0 ------------------------------------------------------------------------------

/// The FMI 3.0 XML text and the instantiation token it contains, for the layout `layout` of
/// the scalars `vars`. The token is derived like the FMI 2.0 GUID: a hash of the document written
/// with an empty token, so that it differs from the GUID (another document) and changes with it.
pub fn generate_fmi3(info: &ModelInfo, vars: &[ScalarVariable], layout: &Fmi3Layout) -> (String, String) {
    let mut draft = write_fmi3(info, vars, layout, "").into_bytes();
    draft.extend_from_slice(info.embedded.as_bytes());
    let token = guid_of(&draft);
    (write_fmi3(info, vars, layout, &token), token)
}

fn write_fmi3(info: &ModelInfo, vars: &[ScalarVariable], layout: &Fmi3Layout, token: &str) -> String {
    let mut x = String::with_capacity(400 + 300 * layout.variables.len());
    let name = escape(info.name);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<!-- Generated from the variable table in the source code. Do not edit. -->\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{name}\"\n  instantiationToken=\"{token}\"\n  \
         description=\"{}\"\n  generationTool=\"{GENERATION_TOOL}\"\n  \
         variableNamingConvention=\"structured\">",
        escape(info.description)
    );
    // The same capabilities as the FMI 2.0 description; no event mode, no intermediate update,
    // no early return (docs/interface.md, "FMI 3.0").
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"true\"\n    \
         canSerializeFMUState=\"true\"\n    providesDirectionalDerivatives=\"false\"\n    \
         providesAdjointDerivatives=\"false\"\n    providesPerElementDependencies=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    maxOutputDerivativeOrder=\"0\"\n    \
         providesIntermediateUpdate=\"false\"\n    mightReturnEarlyFromDoStep=\"false\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"false\"\n    hasEventMode=\"false\"/>"
    );
    write_units(&mut x, vars);
    let mut enums: Vec<&super::variables::Enumeration> = Vec::new();
    for v in vars {
        if let Some(e) = v.enumeration.as_deref() {
            if !enums.iter().any(|k| k.name == e.name) {
                enums.push(e);
            }
        }
    }
    if !enums.is_empty() {
        x.push_str("  <TypeDefinitions>\n");
        for e in enums {
            let _ = writeln!(x, "    <EnumerationType name=\"{}\">", escape(e.name));
            for (item, value) in &e.items {
                let _ = writeln!(x, "      <Item name=\"{}\" value=\"{value}\"/>", escape(item));
            }
            x.push_str("    </EnumerationType>\n");
        }
        x.push_str("  </TypeDefinitions>\n");
    }
    write_log_categories(&mut x);
    write_default_experiment(&mut x, info);

    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{}\" causality=\"independent\" variability=\"continuous\" \
         description=\"Simulation time (the independent variable of FMI 3.0)\"/>",
        super::fmi3_layout::TIME_VR
    );
    for f in &layout.variables {
        write_variable3(&mut x, vars, f);
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let unknowns = |x: &mut String, element: &str, list: Vec<(&ScalarVariable, Vec<usize>)>| {
        let mut done: Vec<u32> = Vec::new();
        for (v, deps) in list {
            let vr = layout.vr_of_scalar(v.vr as usize);
            if done.last() == Some(&vr) {
                continue; // the other elements of an array already written
            }
            done.push(vr);
            let mut d: Vec<u64> = deps.iter().map(|&j| u64::from(layout.vr_of_scalar(j))).collect();
            d.sort_unstable();
            d.dedup();
            write_unknown(x, element, "valueReference", u64::from(vr), &d);
        }
    };
    unknowns(&mut x, "Output", outputs(vars));
    unknowns(&mut x, "InitialUnknown", initial_unknowns(vars));
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// One FMI 3.0 variable: an array (one `<Dimension>`) or a scalar, its attributes from its first
/// scalar and its start values from all of them.
fn write_variable3(x: &mut String, vars: &[ScalarVariable], f: &Fmi3Variable) {
    let scalars = &vars[f.scalars.clone()];
    let Some(v) = scalars.first() else { return };
    let element = match (&v.enumeration, v.var_type) {
        (Some(_), VarType::Integer) => "Enumeration",
        (_, ty) => ty.name_in(FmiVersion::Fmi3),
    };
    let _ = write!(x, "    <{element} name=\"{}\" valueReference=\"{}\"", escape(&f.name), f.vr);
    write_kind(x, v);
    if let Some(e) = &v.enumeration {
        let _ = write!(x, " declaredType=\"{}\"", escape(e.name));
    }
    write_unit_and_range(x, v);
    let starts: Vec<&Value> = scalars.iter().filter_map(|s| s.start.as_ref()).collect();
    let has_start = !starts.is_empty() && starts.len() == scalars.len();
    if has_start && v.var_type != VarType::String {
        x.push_str(" start=\"");
        for (k, s) in starts.iter().enumerate() {
            if k > 0 {
                x.push(' ');
            }
            match s {
                Value::Real(r) => x.push_str(&fmt_real(*r)),
                Value::Integer(i) => {
                    let _ = write!(x, "{i}");
                }
                Value::Boolean(b) => {
                    let _ = write!(x, "{b}");
                }
                Value::String(s) => x.push_str(&escape(s)),
            }
        }
        x.push('"');
    }
    let string_starts = has_start && v.var_type == VarType::String;
    if f.dimension.is_none() && !string_starts {
        x.push_str("/>\n");
        return;
    }
    x.push_str(">\n");
    if let Some(n) = f.dimension {
        let _ = writeln!(x, "      <Dimension start=\"{n}\"/>");
    }
    if string_starts {
        for s in starts {
            if let Value::String(s) = s {
                let _ = writeln!(x, "      <Start value=\"{}\"/>", escape(s));
            }
        }
    }
    let _ = writeln!(x, "    </{element}>");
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
