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

/// The marker of the list of parameter sets a page names, and its end.
pub const SETS_BEGIN: &str = "<!-- parameter sets named on this page (generated from the declaration) -->";
const SETS_END: &str = "<!-- end of generated parameter sets -->";

/// The parameter sets `page` names outside its generated list, each with
/// its gloss, as Markdown list items.
fn sets_list(page: &str, glossary: &[(&str, &str)]) -> String {
    let outside = match (page.find(SETS_BEGIN), page.find(SETS_END)) {
        (Some(a), Some(b)) if a < b => format!("{}{}", &page[..a], &page[b..]),
        _ => page.to_owned(),
    };
    let named = crate::glossary::named_in(&outside, glossary);
    let mut out = String::from("Parameter sets named on this page:\n\n");
    for (n, g) in named {
        out.push_str(&format!("- **{n}**: {g}\n"));
    }
    out
}

/// The parameter sets `page` names and, if it names any, whether it has
/// the generated list that explains them.
pub fn unexplained_sets(page: &str, glossary: &[(&str, &str)]) -> Vec<String> {
    if page.contains(SETS_BEGIN) {
        return Vec::new();
    }
    crate::glossary::named_in(page, glossary).into_iter().map(|(n, _)| n.to_owned()).collect()
}

/// `page` with every generated table and its list of parameter sets
/// replaced by the current ones; an unknown FMU or a missing end marker is
/// an error naming it.
pub fn refresh(page: &str, fmus: &[FmuSpec]) -> Result<String, String> {
    let page = &refresh_tables(page, fmus)?;
    let Some(at) = page.find(SETS_BEGIN) else {
        return Ok(page.clone());
    };
    let glossary = crate::glossary::sets().map_err(|e| e.to_string())?;
    let after = at + SETS_BEGIN.len();
    let end = page[after..].find(SETS_END).map(|k| after + k).ok_or_else(|| format!("`{SETS_BEGIN}` has no `{SETS_END}`"))?;
    Ok(format!("{}\n{}{}", &page[..after], sets_list(page, &glossary), &page[end..]))
}

fn refresh_tables(page: &str, fmus: &[FmuSpec]) -> Result<String, String> {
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
