//! The parameter tables of `docs/`: generated from the declaration, so
//! that the pages cannot drift from the FMUs. A page asks for a table with
//! a marker line and the packager (or the test that checks the pages)
//! fills in what follows it up to the end marker:
//!
//! ```text
//! <!-- parameters of HydraulicMuscleArm (generated from the declaration) -->
//! ...
//! <!-- end of generated parameters -->
//! ```

use crate::documentation::{display_value, range_text};
use crate::registry::FmuSpec;
use fmi2_slave::variables::Causality;

const BEGIN: &str = "<!-- parameters of ";
const BEGIN_END: &str = " (generated from the declaration) -->";
const END: &str = "<!-- end of generated parameters -->";

fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The Markdown table of `spec`'s parameters: name, default, the value in
/// each named set where it differs (a set that is the defaults gets no
/// column), range, description and source.
pub fn parameter_table(spec: &FmuSpec) -> String {
    let info = spec.info;
    let differs_from_default =
        |values: &[(&str, f64)]| values.iter().any(|&(n, x)| info.variables.iter().any(|v| v.name == n && v.start != Some(x)));
    let sets: Vec<(&str, Vec<(&str, f64)>)> =
        spec.parameter_sets.iter().map(|s| (s.name, s.values())).filter(|(_, values)| differs_from_default(values)).collect();
    let mut out = String::from("| name | default |");
    for (name, _) in &sets {
        out.push_str(&format!(" {name} |"));
    }
    out.push_str(" range | description | source |\n|---|---|");
    out.push_str(&"---|".repeat(sets.len()));
    out.push_str("---|---|---|\n");
    for v in info.variables.iter().filter(|v| v.causality == Causality::Parameter) {
        let shown = |x: f64| display_value(info, v, x);
        let start = v.start.map(shown).or(v.start_text.map(|s| format!("\"{s}\""))).unwrap_or_default();
        out.push_str(&format!("| `{}` | {} |", v.name, cell(&start)));
        for (_, values) in &sets {
            let x = values.iter().find(|(n, _)| *n == v.name).map(|&(_, x)| x);
            let differs = x.filter(|&x| Some(x) != v.start).map(shown).unwrap_or_default();
            out.push_str(&format!(" {} |", cell(&differs)));
        }
        let range = range_text(info, v, "≥", "≤");
        out.push_str(&format!(" {} | {} | {} |\n", cell(&range), cell(v.description), cell(v.source)));
    }
    out
}

/// `page` with every generated table replaced by the current one; an
/// unknown FMU or a missing end marker is an error naming it.
pub fn refresh(page: &str, fmus: &[FmuSpec]) -> Result<String, String> {
    let mut out = String::new();
    let mut rest = page;
    while let Some(at) = rest.find(BEGIN) {
        let line_end = rest[at..].find('\n').map_or(rest.len(), |k| at + k + 1);
        let marker = rest[at..line_end].trim_end();
        let id = marker
            .strip_prefix(BEGIN)
            .and_then(|m| m.strip_suffix(BEGIN_END))
            .ok_or_else(|| format!("malformed marker `{marker}`: write `{BEGIN}<modelIdentifier>{BEGIN_END}`"))?;
        let spec = fmus.iter().find(|f| f.info.model_identifier == id).ok_or_else(|| format!("`{marker}`: no FMU `{id}`"))?;
        let end = rest[line_end..].find(END).map(|k| line_end + k).ok_or_else(|| format!("`{marker}` has no `{END}`"))?;
        out.push_str(&rest[..line_end]);
        out.push_str(&parameter_table(spec));
        rest = &rest[end..];
    }
    out.push_str(rest);
    Ok(out)
}
