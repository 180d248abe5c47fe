//! `docs/interface.md`: every variable of every FMU, written from the same variable tables as
//! modelDescription.xml, so the documentation cannot disagree with the FMUs. The README and
//! `docs/model.md` link to it instead of repeating the lists.
//!
//! One section per model, one table per causality and variability. An array whose elements
//! share type, unit, range, description and dependencies is one row `name[1..n]`; otherwise
//! its elements are rows of their own.

use std::fmt::Write as _;

use free_floating_servicer::fmu::model_description::fmt_real;
use free_floating_servicer::fmu::variables::{Causality, ScalarVariable, Value, VarType, Variability};
use free_floating_servicer::fmu::ModelEntry;

/// Where the generated file lives, relative to the repository.
pub const INTERFACE_DOC: &str = "docs/interface.md";

/// The command that rewrites the file (with the modelDescription.xml files).
pub const REGENERATE: &str = "cargo run --release -p fmu-build -- --regenerate";

/// The tables, in this order; any other pair gets a section after them.
const SECTIONS: &[(Causality, Variability, &str)] = &[
    (Causality::Parameter, Variability::Fixed, "Parameters (fixed after initialization)"),
    (Causality::Parameter, Variability::Tunable, "Parameters (tunable between steps)"),
    (Causality::CalculatedParameter, Variability::Fixed, "Calculated parameters"),
    (Causality::Input, Variability::Continuous, "Inputs"),
    (Causality::Input, Variability::Discrete, "Inputs (discrete)"),
    (Causality::Output, Variability::Continuous, "Outputs"),
    (Causality::Output, Variability::Discrete, "Outputs (discrete)"),
];

/// The markdown text of `docs/interface.md` for `models`.
pub fn markdown(models: &[ModelEntry]) -> String {
    let mut s = String::new();
    s.push_str("# FMU interface\n\n");
    s.push_str("<!-- Generated from the variable tables in the source code. Do not edit. -->\n\n");
    let _ = writeln!(
        s,
        "Every variable of every FMU, generated from the same tables as the `modelDescription.xml`\n\
         files by `{REGENERATE}`; a test of `fmu-build` fails when\n\
         this file is stale. Arrays are flattened `name[i]`, 1-based; an array whose elements share\n\
         unit, range and description is one row `name[1..n]`, with one start value when all elements\n\
         start there and a list otherwise. Value references are those of the FMU's\n\
         `modelDescription.xml`.\n"
    );
    for m in models {
        let meta = (m.meta)();
        let _ = writeln!(s, "- [{0}](#{1}) (`{0}.fmu`, `fmi3/{0}.fmu`)", meta.info.name, anchor(meta.info.name));
    }
    s.push_str(FMI3_RULES);
    for m in models {
        let meta = (m.meta)();
        let info = &meta.info;
        let d = info.default_experiment;
        let _ = write!(s, "\n## {}\n\n{}\n\n", info.name, md_text(info.description));
        let _ = writeln!(s, "- GUID: `{}`", meta.guid);
        let _ = writeln!(
            s,
            "- Default experiment: start {} s, stop {} s, step {} s",
            fmt_real(d.start_time),
            fmt_real(d.stop_time),
            fmt_real(d.step_size)
        );
        let _ = writeln!(
            s,
            "- {} scalar variables; [`{}`](../{})",
            meta.variables.len(),
            m.model_description_path,
            m.model_description_path
        );
        let fmi3 = (m.fmi3)();
        let _ = writeln!(
            s,
            "- FMI 3.0: instantiation token `{}`, {} variables; [`{}`](../{})",
            fmi3.token,
            fmi3.layout.variables.len() + 1,
            m.fmi3_model_description_path(),
            m.fmi3_model_description_path()
        );
        let vars = &meta.variables;
        let mut keys: Vec<(Causality, Variability, String)> =
            SECTIONS.iter().map(|(c, v, t)| (*c, *v, t.to_string())).collect();
        for v in vars {
            if !keys.iter().any(|(c, va, _)| *c == v.causality && *va == v.variability) {
                keys.push((
                    v.causality,
                    v.variability,
                    format!("{} ({})", v.causality.as_str(), v.variability.as_str()),
                ));
            }
        }
        for (causality, variability, title) in keys {
            let group: Vec<&ScalarVariable> =
                vars.iter().filter(|v| v.causality == causality && v.variability == variability).collect();
            if group.is_empty() {
                continue;
            }
            let outputs = causality == Causality::Output;
            let _ = write!(s, "\n### {title}\n\n");
            s.push_str("| name | value reference | type | unit | range | start | description |");
            s.push_str(if outputs { " depends directly on |\n" } else { "\n" });
            s.push_str("|---|---|---|---|---|---|---|");
            s.push_str(if outputs { "---|\n" } else { "\n" });
            for row in rows(&group) {
                let first = row[0];
                let name = match split_array(&first.name) {
                    Some((base, _)) if row.len() > 1 => format!("{base}[1..{}]", row.len()),
                    _ => first.name.clone(),
                };
                let vr = if row.len() > 1 {
                    format!("{}–{}", first.vr, row[row.len() - 1].vr)
                } else {
                    first.vr.to_string()
                };
                let _ = write!(
                    s,
                    "| `{}` | {} | {} | {} | {} | {} | {} |",
                    name,
                    vr,
                    first.var_type.as_str(),
                    first.unit.map_or(String::new(), md_text),
                    range(first),
                    starts(row),
                    md_text(first.description)
                );
                if outputs {
                    let _ = write!(s, " {} |", dependencies(first, vars));
                }
                s.push('\n');
            }
        }
        let _ = write!(s, "\n### FMI 3.0 value references\n\n");
        s.push_str("| FMI 3.0 name | FMI 3.0 value reference | type | dimension | FMI 2.0 value references |\n");
        s.push_str("|---|---|---|---|---|\n");
        let _ = writeln!(
            s,
            "| `time` | {} | Float64 | | (none: independent) |",
            free_floating_servicer::fmu::fmi3_layout::TIME_VR
        );
        for f in &fmi3.layout.variables {
            let first = &vars[f.scalars.start];
            let ty = match (&first.enumeration, first.var_type) {
                (Some(e), _) => format!("Enumeration ({})", e.name),
                (None, t) => t.name_in(free_floating_servicer::fmu::variables::FmiVersion::Fmi3).to_string(),
            };
            let dim = f.dimension.map_or(String::new(), |n| n.to_string());
            let scalars = if f.scalars.len() > 1 {
                format!("{}–{}", f.scalars.start, f.scalars.end - 1)
            } else {
                f.scalars.start.to_string()
            };
            let _ = writeln!(s, "| `{}` | {} | {ty} | {dim} | {scalars} |", f.name, f.vr);
        }
    }
    s
}

/// The FMI 3.0 part of the document that is the same for every model (docs/interface.md).
const FMI3_RULES: &str = "
## FMI 3.0

The same models ship as FMI 3.0 Co-Simulation FMUs (issue 32), from the same variable tables:

- **Packaging.** One shared library exports both APIs (the `fmi2*` and `fmi3*` names do not
  clash), packed twice by `fmu-build`: `target/fmu/<Model>.fmu` (FMI 2.0, unchanged, binaries in
  `linux64/`) and `target/fmu/fmi3/<Model>.fmu` (FMI 3.0, binaries in `x86_64-linux/`, with
  `--platforms` also `x86_64-windows/` and `aarch64-linux/`), also for `--urdf` arms. One binary
  means one build, one set of tests of the physics and one cache; each zip carries only its own
  modelDescription.xml, so an importer sees one version. The checked-in FMI 3.0 descriptions are
  under `modelDescription/fmi3/`.
- **Value references.** A scalar keeps its FMI 2.0 value reference; an array has the FMI 2.0
  value reference of its first element (its other elements have none in FMI 3.0); `time`, the
  independent variable FMI 3.0 requires, has 2147483647. So a value reference never names two
  different variables across the versions, and adding a variable moves the same ones in both.
- **Arrays.** Every declared array whose elements share one unit is one FMI 3.0 variable with
  `<Dimension start=\"n\"/>`, set and read whole (`nValues` must be the sum of the sizes of the
  arrays named, else fmi3Error). An array with mixed units (q, qd, tau, motor.inertia… of an arm
  with a prismatic joint, whose elements are m or rad) stays scalars named as in FMI 2.0
  (`q[1]`), since an FMI 3.0 array has one unit.
- **Types.** Real is `Float64`, Boolean `Boolean` (C `bool`, read as bytes: any non-zero byte is
  true), String `String`; the Integer modes (`controller`, `trajectory`, `integrator`,
  `baseMode`) are `<Enumeration>`s of `<EnumerationType>`s named after their Rust enums, with the
  item names of `mode_items!` (src/mode.rs), set and read through fmi3SetInt64/fmi3GetInt64 with
  the FMI 2.0 values. A value FMI 2.0 refuses, FMI 3.0 refuses with the same message (docs/model.md
  section 6); an Int64 outside 32 bits is refused too.
- **Calls.** fmi3EnterInitializationMode carries fmi2SetupExperiment's arguments. fmi3DoStep
  reports eventHandlingNeeded = false, earlyReturn = false, terminateSimulation as FMI 2.0's
  fmi2Terminated status (true after a step it had to discard) and lastSuccessfulTime (the time the
  instance stands at); noSetFMUStatePriorToCurrentPoint frees nothing (the FMU keeps no history:
  every state is self-contained). Instantiation with eventModeUsed = true is refused (no event
  mode); earlyReturnAllowed and requiredIntermediateVariables are accepted and unused (no early
  return, no intermediate update). All 75 functions of fmi3Functions.h are exported (importers
  bind them all at load); those of Model Exchange, Scheduled Execution, clocks, event and
  configuration mode, derivatives, variable dependencies and of types without variables answer
  fmi3Error and log why. resourcePath is a native path, checked like the FMI 2.0 URI (a URI is
  refused with a warning).
- **FMU states.** One state format: a state serialized by the FMI 2.0 FMU restores in the FMI 3.0
  one and back (it names the variable table, which both share), bit for bit.
- **Clocks.** Basic Co-Simulation needs none: the controller's sampling is internal. A Scheduled
  Execution version would declare the control period as a periodic input clock with a model
  partition (the controller) activated by fmi3ActivateModelPartition, and the plant as another.
";

/// A GitHub heading anchor of a one-word heading.
fn anchor(heading: &str) -> String {
    heading.to_lowercase()
}

/// `base[i]` → (`base`, i).
fn split_array(name: &str) -> Option<(&str, usize)> {
    let open = name.rfind('[')?;
    let index = name.strip_suffix(']')?[open + 1..].parse().ok()?;
    Some((&name[..open], index))
}

fn same_declaration(a: &ScalarVariable, b: &ScalarVariable) -> bool {
    a.var_type == b.var_type
        && a.unit == b.unit
        && a.description == b.description
        && a.min.map(f64::to_bits) == b.min.map(f64::to_bits)
        && a.max.map(f64::to_bits) == b.max.map(f64::to_bits)
        && a.depends_on == b.depends_on
}

/// The rows of a table: each array whose elements are declared alike is one slice, every other
/// scalar a slice of one.
fn rows<'a>(group: &'a [&'a ScalarVariable]) -> Vec<&'a [&'a ScalarVariable]> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < group.len() {
        let mut j = i + 1;
        if let Some((base, 1)) = split_array(&group[i].name) {
            while j < group.len()
                && split_array(&group[j].name) == Some((base, j - i + 1))
                && group[j].vr == group[j - 1].vr + 1
            {
                j += 1;
            }
        }
        let array = &group[i..j];
        if array.iter().all(|v| same_declaration(v, array[0])) {
            out.push(array);
        } else {
            out.extend((i..j).map(|k| &group[k..k + 1]));
        }
        i = j;
    }
    out
}

fn value(v: &Value) -> String {
    match v {
        Value::Real(r) => fmt_real(*r),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => format!("`{s}`"),
    }
}

fn bound(v: &ScalarVariable, b: f64) -> String {
    if v.var_type == VarType::Integer {
        (b as i64).to_string()
    } else {
        fmt_real(b)
    }
}

fn range(v: &ScalarVariable) -> String {
    match (v.min, v.max) {
        (Some(lo), Some(hi)) => format!("[{}, {}]", bound(v, lo), bound(v, hi)),
        (Some(lo), None) => format!("≥ {}", bound(v, lo)),
        (None, Some(hi)) => format!("≤ {}", bound(v, hi)),
        (None, None) => String::new(),
    }
}

/// One value when every element starts there, else the list.
fn starts(row: &[&ScalarVariable]) -> String {
    let all: Vec<String> = row.iter().map(|v| v.start.as_ref().map_or(String::new(), value)).collect();
    if all.iter().all(|s| *s == all[0]) {
        all[0].clone()
    } else {
        format!("({})", all.join(", "))
    }
}

/// The inputs an output depends on directly, arrays collapsed.
fn dependencies(v: &ScalarVariable, vars: &[ScalarVariable]) -> String {
    let deps = v.depends_on.as_deref().unwrap_or(&[]);
    if deps.is_empty() {
        return "—".into();
    }
    let inputs: Vec<usize> = (0..vars.len()).filter(|&j| vars[j].causality == Causality::Input).collect();
    if deps.len() == inputs.len() && inputs.iter().all(|j| deps.contains(j)) {
        return "every input".into();
    }
    let mut names: Vec<String> = Vec::new();
    let mut k = 0;
    while k < deps.len() {
        let name = &vars[deps[k]].name;
        if let Some((base, 1)) = split_array(name) {
            let size = vars.iter().filter(|w| split_array(&w.name).is_some_and(|(b, _)| b == base)).count();
            let run = deps[k..]
                .iter()
                .enumerate()
                .take_while(|(n, &j)| split_array(&vars[j].name) == Some((base, n + 1)))
                .count();
            if run == size {
                names.push(format!("`{base}[1..{size}]`"));
                k += run;
                continue;
            }
        }
        names.push(format!("`{name}`"));
        k += 1;
    }
    names.join(", ")
}

/// Text from a table as markdown table cell content.
fn md_text(t: &str) -> String {
    let mut out = String::with_capacity(t.len());
    for c in t.chars() {
        match c {
            '|' => out.push_str("\\|"),
            '*' => out.push_str("\\*"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '\n' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_names_split() {
        assert_eq!(split_array("q[3]"), Some(("q", 3)));
        assert_eq!(split_array("target.position[12]"), Some(("target.position", 12)));
        assert_eq!(split_array("controller"), None);
        assert_eq!(split_array("x[a]"), None);
    }

    #[test]
    fn cells_are_escaped() {
        assert_eq!(md_text("a | b < c * d"), "a \\| b &lt; c \\* d");
    }

    #[test]
    fn every_model_has_its_section_and_every_scalar_a_row() {
        let models = free_floating_servicer::models::MODELS;
        let text = markdown(models);
        for m in models {
            let meta = (m.meta)();
            assert!(text.contains(&format!("\n## {}\n", meta.info.name)));
            assert!(text.contains(&meta.guid));
            for v in &meta.variables {
                let listed = text.contains(&format!("`{}`", v.name))
                    || split_array(&v.name).is_some_and(|(b, _)| text.contains(&format!("`{b}[1..")));
                assert!(listed, "{} of {} is not in the document", v.name, meta.info.name);
            }
        }
    }
}
