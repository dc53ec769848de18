//! The parameter sets' names and what they mean: every generated page and
//! model description that names a set explains it with its gloss (the
//! declaration's [`fmi2_slave::ParameterSet::gloss`]).

use crate::{Error, Result};

/// (name, gloss) of every parameter set the registry ships, each once. A set
/// two FMUs share (H-SPEC: the robot and its controller) must mean one
/// thing.
pub fn sets() -> Result<Vec<(&'static str, &'static str)>> {
    let mut all: Vec<(&'static str, &'static str)> = Vec::new();
    for f in crate::FMUS {
        for s in f.parameter_sets {
            match all.iter().find(|(n, _)| *n == s.name) {
                Some((_, g)) if *g != s.gloss => {
                    return Err(Error::Invalid(format!("parameter set {} has two glosses: `{g}` and `{}`", s.name, s.gloss)));
                }
                Some(_) => {}
                None => all.push((s.name, s.gloss)),
            }
        }
    }
    Ok(all)
}

/// The entries of `glossary` whose name `text` contains as a word (not
/// inside a longer name such as `M-CAL2`).
pub fn named_in<'a>(text: &str, glossary: &[(&'a str, &'a str)]) -> Vec<(&'a str, &'a str)> {
    glossary.iter().filter(|(n, _)| system_spec::names::names_word(text, n)).copied().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_whole_names_only() {
        let g = [("M-CAL", "calibrated"), ("P-NOM", "nominal")];
        assert_eq!(named_in("the M-CAL holding pressure", &g), [("M-CAL", "calibrated")]);
        assert!(named_in("XM-CAL, M-CAL2, P-NOMS", &g).is_empty());
        assert_eq!(named_in("(P-NOM).", &g), [("P-NOM", "nominal")]);
    }

    #[test]
    fn every_shipped_set_has_one_gloss() {
        let s = sets().unwrap();
        let names: Vec<&str> = s.iter().map(|(n, _)| *n).collect();
        assert_eq!(names, ["M-CAL", "M-STIFF", "P-CAL", "P-NOM", "H-SPEC"]);
        assert!(s.iter().all(|(_, g)| !g.is_empty() && !g.ends_with('.')));
    }
}
