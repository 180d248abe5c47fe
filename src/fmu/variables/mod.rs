//! The one table of FMI variables of a model.
//!
//! Each variable (scalar or array) is declared once, as a [`Var`], with its name, causality,
//! variability, start value(s), unit, description, dependencies and its accessors into the
//! model struct. [`VariableTable::new`] flattens arrays into scalars `name[i]` (1-based),
//! assigns value references (the 0-based position in `ModelVariables`, unique over all types),
//! checks every rule of the FMI 2.0 standard that the table can break, and generates
//! `modelDescription.xml` and the GUID from the result. The FMI layer dispatches
//! `fmi2Get*`/`fmi2Set*` through the same table, so the XML and the code cannot disagree.
//!
//! Start values may be computed by code when the table is built (for example from a URDF),
//! because the table is built by a function, not typed into a file. Each model's table is built
//! once per library load and shared by its instances (`super::cache`); the library's unload hook
//! frees it, so nothing is left behind when an importer unloads the library.
//!
//! One job per file:
//! - `types.rs`: the FMI 2.0 base types, causality, variability and `initial`, [`Value`], and
//!   [`VarValue`] (the Rust types of the base types);
//! - `var.rs`: [`Var`], the declaration of one variable and its builder, with its accessors
//!   into the model ([`Access`]);
//! - `table.rs`: [`VariableTable`], which flattens, numbers and checks the declarations and
//!   generates the XML, with [`ScalarVariable`], [`TableMeta`] and [`TableError`];
//! - `rules.rs`: the FMI 2.0 rules a declaration, a set of names or a value can break
//!   ([`check_value`]).

mod rules;
mod table;
mod types;
mod var;

pub use rules::check_value;
pub use table::{Group, ScalarVariable, TableError, TableMeta, VariableTable};
pub use types::{Causality, Enumeration, EnumerationRef, FmiVersion, Initial, Value, VarType, VarValue, Variability};
pub use var::{Access, Var};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::model::{DefaultExperiment, ModelInfo};

    #[derive(Default)]
    struct M {
        a: f64,
        v: [f64; 3],
        k: i32,
    }

    fn info() -> ModelInfo {
        ModelInfo {
            name: "Test",
            description: "test model",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
            embedded: "",
        }
    }

    fn good() -> Vec<Var<M>> {
        vec![
            Var::real("a", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).tunable().start(1.0).unit("m"),
            Var::real("v", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).starts(&[1.0, 2.0, 3.0]),
            Var::integer("k", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(2).range(0.0, 3.0),
            Var::real("out.y", |m: &M, i| m.v[i] * m.a).output().array(3).depends_on(&["v"]),
            Var::real("out.z", |m: &M, _| m.a).output().depends_on(&[]),
        ]
    }

    #[test]
    fn flattening_numbering_and_dependencies() {
        let t = VariableTable::new(info(), good()).expect("valid table");
        let names: Vec<&str> = t.meta.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a", "v[1]", "v[2]", "v[3]", "k", "out.y[1]", "out.y[2]", "out.y[3]", "out.z"]);
        for (i, v) in t.meta.variables.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
        }
        assert_eq!(t.meta.by_name("v[3]").unwrap().start, Some(Value::Real(3.0)));
        assert_eq!(t.meta.by_name("out.y[2]").unwrap().depends_on, Some(vec![1, 2, 3]));
        assert_eq!(t.meta.by_name("out.z").unwrap().depends_on, Some(vec![]));
        assert_eq!(t.access.len(), 9);
    }

    fn expect_err(vars: Vec<Var<M>>, needle: &str) {
        match VariableTable::new(info(), vars) {
            Ok(_) => panic!("expected an error containing {needle:?}, the table was accepted"),
            Err(e) => assert!(e.to_string().contains(needle), "expected {needle:?} in {e}"),
        }
    }

    #[test]
    fn an_array_may_carry_one_unit_per_element() {
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "rad", "m"]).depends_on(&[]));
        let t = VariableTable::new(info(), v).expect("valid table");
        let units: Vec<_> = (1..=3).map(|i| t.meta.by_name(&format!("w[{i}]")).and_then(|s| s.unit)).collect();
        assert_eq!(units, [Some("m"), Some("rad"), Some("m")]);
        let md = &t.meta.model_description;
        let w2 = &md[md.find(r#"name="w[2]""#).expect("w[2] written")..];
        assert!(w2[..w2.find("</ScalarVariable>").expect("closed")].contains(r#"unit="rad""#));
        assert!(md.contains(r#"<Unit name="rad">"#) && md.contains(r#"<Unit name="m">"#));
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "rad"]).depends_on(&[]));
        expect_err(v, "expected 1 or 3 units, received 2");
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).output().array(3).units(&["m", "furlong", "m"]).depends_on(&[]));
        expect_err(v, "`w[2]` has unit `furlong`");
    }

    #[test]
    fn values_are_checked_and_lifted_declarations_reach_the_inner_part() {
        struct Outer {
            inner: M,
            touched: bool,
        }
        let k = Var::integer("k", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(2).range(0.0, 3.0);
        let mut m = M::default();
        assert!(k.set_value(&mut m, 0, &Value::Integer(3)).is_ok());
        let e = k.set_value(&mut m, 0, &Value::Integer(4)).unwrap_err();
        assert!(e.contains("`k` must be in [0, 3], received 4"), "{e}");
        assert!(k.set_value(&mut m, 0, &Value::Real(1.0)).unwrap_err().contains("is a Integer"));
        assert_eq!(m.k, 3, "a refused value is not written");
        let lifted = k.lift(
            |o: &Outer| &o.inner,
            |o: &mut Outer| {
                o.touched = true;
                &mut o.inner
            },
        );
        let mut o = Outer { inner: M::default(), touched: false };
        lifted.set_value(&mut o, 0, &Value::Integer(1)).unwrap();
        assert_eq!((o.inner.k, o.touched), (1, true));
        assert_eq!(lifted.value(&o, 0), Value::Integer(1));
        let v = Var::real("v", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).min(0.0).start(0.0);
        let mut m = M::default();
        m.v[2] = -1.0;
        assert!(v.check(&m).unwrap_err().contains("`v[3]` must be in [0, inf], received -1"));
        assert!(v.set_value(&mut m, 0, &Value::Real(f64::INFINITY)).unwrap_err().contains("finite"));
    }

    #[test]
    fn broken_rules_are_reported() {
        let mut v = good();
        v.push(Var::real("a", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "used twice");
        let mut v = good();
        v.push(Var::real("out", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "prefix of");
        let mut v = good();
        v.push(Var::real("p", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).fixed());
        expect_err(v, "needs a start value");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["nothere"]));
        expect_err(v, "not a variable");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["out.y"]));
        expect_err(v, "direct dependencies are inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output().depends_on(&["a"]));
        expect_err(v, "direct dependencies are inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).output());
        expect_err(v, "must declare the inputs");
        let mut v = good();
        v.push(Var::real("q", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).fixed().start(1.0).unit("furlong"));
        expect_err(v, "not one of the known units");
        let mut v = good();
        v.push(Var::integer("i", |m: &M, _| m.k).set_real(|m, _, x| m.a = x).fixed().start(1));
        expect_err(v, "setter of another type");
        let mut v = good();
        v.push(Var::real("w", |m: &M, i| m.v[i]).set_real(|m, i, x| m.v[i] = x).input().array(3).starts(&[1.0, 2.0]));
        expect_err(v, "expected 1 or 3 start values, received 2");
        let mut v = good();
        v.push(Var::integer("j", |m: &M, _| m.k).set_integer(|m, _, x| m.k = x).fixed().start(7).range(0.0, 3.0));
        expect_err(v, "outside its range");
        let mut v = good();
        v.push(Var::real("2bad", |m: &M, _| m.a).output().depends_on(&[]));
        expect_err(v, "not a legal structured name");
        let mut v = good();
        v.push(Var::real("z", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).input().start(f64::NAN));
        expect_err(v, "not finite");
    }
}
