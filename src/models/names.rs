//! Physics words to FMI variables. The physics names each quantity in its own words, a label
//! ("integration step", "target orientation", "the grasp point's acceleration"); each adapter
//! pairs its model's labels with the variables that carry them ([`Names`]), so that a message
//! leaving the model through the FMI layer names the variable the user sets or reads.

use crate::error::Error;

/// A model's labels, each with its variable.
pub(crate) struct Names(Vec<(&'static str, &'static str)>);

impl Names {
    /// From (label, variable) pairs. A label may start with "the"; it is matched with or without.
    pub(crate) fn new(pairs: impl IntoIterator<Item = (&'static str, &'static str)>) -> Self {
        let mut pairs: Vec<_> =
            pairs.into_iter().map(|(label, v)| (label.strip_prefix("the ").unwrap_or(label), v)).collect();
        // Longest first: "prescribed base position" before "base position".
        pairs.sort_by_key(|(label, _)| std::cmp::Reverse(label.len()));
        Names(pairs)
    }

    /// The variable of the quantity `label`.
    pub(crate) fn variable(&self, label: &str) -> Option<&'static str> {
        let label = label.strip_prefix("the ").unwrap_or(label);
        self.0.iter().find(|(l, _)| *l == label).map(|(_, v)| *v)
    }

    /// `text` with every label, a whole phrase with or without "the" before it, replaced by its
    /// variable: "invalid value for integration step[2]: must divide the control period" becomes
    /// "invalid value for integrationStep[2]: must divide controlPeriod".
    pub(crate) fn rename(&self, text: &str) -> String {
        let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '\'');
        let mut out = String::with_capacity(text.len());
        let mut i = 0;
        while i < text.len() {
            let rest = &text[i..];
            let starts_word = !word(text[..i].chars().next_back());
            let found = starts_word
                .then(|| {
                    self.0.iter().find_map(|&(label, variable)| {
                        let body = rest.strip_prefix("the ").filter(|b| b.starts_with(label)).unwrap_or(rest);
                        let after = body.strip_prefix(label)?;
                        (!word(after.chars().next())).then(|| (rest.len() - after.len(), variable))
                    })
                })
                .flatten();
            match found {
                Some((matched, variable)) => {
                    out.push_str(variable);
                    i += matched;
                }
                None => {
                    let c = rest.chars().next().expect("i is inside the text");
                    out.push(c);
                    i += c.len_utf8();
                }
            }
        }
        out
    }

    /// The message of `e` at the FMI boundary: a check's error (a value, a parameter, an input,
    /// an output that is not as the model needs it) names the variables; other errors (a URDF
    /// file, a saved state, a numerical failure) are told as the model tells them.
    pub(crate) fn message(&self, e: &Error) -> String {
        match e {
            Error::InvalidValue { .. }
            | Error::InvalidParameter { .. }
            | Error::NonFiniteInput { .. }
            | Error::NonFiniteOutput { .. } => self.rename(&e.to_string()),
            _ => e.to_string(),
        }
    }
}

/// Every variable of `names` is declared by the table `meta` (a scalar or an array).
#[cfg(test)]
pub(crate) fn assert_declared(meta: &crate::fmu::variables::TableMeta, names: &Names) {
    for (label, variable) in &names.0 {
        let declared =
            meta.variables.iter().any(|v| v.name == *variable || v.name.starts_with(&format!("{variable}[")));
        assert!(declared, "{label}: no variable {variable} in {}", meta.info.name);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Names {
        Names::new([
            ("integration step", "integrationStep"),
            ("control period", "controlPeriod"),
            ("base position", "base.position"),
            ("prescribed base position", "baseMotion.position"),
            ("the grasp point's acceleration", "grasp.acceleration"),
        ])
    }

    #[test]
    fn labels_become_variables_as_whole_phrases() {
        let n = names();
        assert_eq!(
            n.rename("invalid value for integration step: must divide the control period = 0.001 s"),
            "invalid value for integrationStep: must divide controlPeriod = 0.001 s"
        );
        assert_eq!(n.rename("input prescribed base position[2] = NaN"), "input baseMotion.position[2] = NaN");
        assert_eq!(
            n.rename("the base position and the prescribed base position"),
            "base.position and baseMotion.position"
        );
        assert_eq!(n.rename("the grasp point's acceleration is not finite"), "grasp.acceleration is not finite");
        // Not inside other words: a plural, a longer word, a possessive.
        assert_eq!(n.rename("1000 integration steps"), "1000 integration steps");
        assert_eq!(n.rename("subcontrol period"), "subcontrol period");
        assert_eq!(n.rename("control period's end"), "control period's end");
        assert_eq!(n.rename("théta control period"), "théta controlPeriod");
        assert_eq!(n.variable("the control period"), Some("controlPeriod"));
        assert_eq!(n.variable("grasp point's acceleration"), Some("grasp.acceleration"));
        assert_eq!(n.variable("control"), None);
    }

    #[test]
    fn only_the_errors_of_checks_are_renamed() {
        let n = names();
        let e = Error::invalid("integration step", 3e-4, "must divide the control period = 0.001 s");
        assert_eq!(
            n.message(&e),
            "invalid value for integrationStep: must divide controlPeriod = 0.001 s (got 0.0003)"
        );
        let e = Error::Snapshot("time 1 s does not lie on integration step 5".into());
        assert_eq!(n.message(&e), e.to_string());
    }
}
