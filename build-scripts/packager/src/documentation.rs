//! documentation/index.html of an FMU: its page of `docs/` (Markdown,
//! rendered with pulldown-cmark) and tables of its variables generated from
//! the declaration, in one self-contained page.

use fmi2_schema::binaries::Platform;
use fmi2_slave::variables::{Causality, Kind};
use fmi2_slave::{ModelInfo, Variable, units};
use pulldown_cmark::{Options, Parser, html};

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Markdown to HTML (tables, footnotes, strikethrough).
pub fn markdown(text: &str) -> String {
    let mut out = String::new();
    html::push_html(&mut out, Parser::new_ext(text, Options::ENABLE_TABLES | Options::ENABLE_FOOTNOTES));
    out
}

/// A number as the tables show it: at most six significant digits,
/// trailing zeros dropped, in exponent form outside 1e-4 … 1e6 (the
/// declaration keeps every digit; the modelDescription.xml has them).
pub fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&e) {
        let s = format!("{x:.5e}");
        let (m, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        return format!("{m}e{exp}");
    }
    let decimals = (5 - e).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_owned() } else { s }
}

/// `x` (SI) in the variable's display unit if it has one, else in SI, with
/// the unit: "54.7356 deg", "0.1 m".
pub fn display_value(info: &ModelInfo, v: &Variable, x: f64) -> String {
    let unit = v.unit.and_then(|u| units::find(info.units, u));
    if let Some(c) = v.choices.and_then(|c| c.by_value(x as i32)) {
        return format!("{} ({})", c.value, c.name);
    }
    match (v.kind, v.display_unit, unit) {
        (Kind::Real, Some(d), Some(u)) => match u.display.iter().find(|x| x.name == d) {
            Some(du) => format!("{} {d}", short(du.factor * x + du.offset)),
            None => format!("{} {}", short(x), u.name),
        },
        (Kind::Real, _, Some(u)) if u.name != "1" => format!("{} {}", short(x), u.name),
        (Kind::Boolean, _, _) => (if x != 0.0 { "true" } else { "false" }).to_owned(),
        _ => short(x),
    }
}

/// A variable's declared range in its display unit: "a … b", or one bound
/// after `at_least` / `at_most` (the page's signs), or "" without bounds;
/// an enumeration's items.
pub(crate) fn range_text(info: &ModelInfo, v: &Variable, at_least: &str, at_most: &str) -> String {
    if let Some(c) = v.choices {
        return c.listing();
    }
    match (v.min, v.max) {
        (Some(a), Some(b)) => format!("{} … {}", display_value(info, v, a), display_value(info, v, b)),
        (Some(a), None) => format!("{at_least} {}", display_value(info, v, a)),
        (None, Some(b)) => format!("{at_most} {}", display_value(info, v, b)),
        (None, None) => String::new(),
    }
}

fn tables(info: &ModelInfo) -> (String, String) {
    let mut rows_io = String::new();
    let mut rows_par = String::new();
    for v in info.variables {
        let unit = v.unit.unwrap_or("");
        let display = v.display_unit.unwrap_or("");
        let start = v.start.map(|s| display_value(info, v, s)).or(v.start_text.map(|s| format!("\"{s}\""))).unwrap_or_default();
        let range = range_text(info, v, "&ge;", "&le;");
        match v.causality {
            Causality::Parameter | Causality::CalculatedParameter => {
                let si = v.start.filter(|_| v.display_unit.is_some()).map(|s| format!("{} {unit}", short(s))).unwrap_or_default();
                rows_par.push_str(&format!(
                    "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{range}</td><td>{}</td><td>{}</td></tr>\n",
                    v.name,
                    v.variability.name(),
                    escape(&start),
                    escape(&si),
                    escape(v.description),
                    escape(v.source)
                ));
            }
            _ => rows_io.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{unit}</td><td>{display}</td><td>{}</td><td>{range}</td><td>{}</td></tr>\n",
                v.name,
                v.causality.name(),
                v.variability.name(),
                escape(&start),
                escape(v.description)
            )),
        }
    }
    (rows_io, rows_par)
}

/// The platform sentence of a page: what the archive ships.
fn platforms_text(platforms: &[Platform]) -> String {
    let folders: Vec<String> = platforms.iter().map(|p| format!("<code>binaries/{}</code>", p.folder)).collect();
    let only = if platforms.len() == 1 { " only" } else { "" };
    format!(
        "Platforms: this archive ships {}{only}. For another platform, build the FMU from the project's source on that \
         platform, or cross-build it with <code>build-fmus.sh --target</code> (the README's \"Other platforms\").",
        folders.join(", ")
    )
}

/// The glossary of the parameter sets `text` names: each with its gloss.
fn sets_section(text: &str, glossary: &[(&str, &str)]) -> String {
    let named = crate::glossary::named_in(text, glossary);
    if named.is_empty() {
        return String::new();
    }
    let items: String = named.iter().map(|(n, g)| format!("<li><code>{n}</code>: {}</li>\n", escape(g))).collect();
    format!("<h2>Parameter sets named on this page</h2>\n<ul class=\"sets\">\n{items}</ul>\n")
}

/// The page: header, the parameter sets it names, the variables, then the
/// docs page. `platforms`: the binaries the archive carries.
pub fn documentation_html(info: &ModelInfo, docs_page: &str, platforms: &[Platform], glossary: &[(&str, &str)]) -> String {
    let (rows_io, rows_par) = tables(info);
    let page = markdown(docs_page);
    let sets = sets_section(&format!("{}{rows_io}{rows_par}{page}", info.description), glossary);
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{id}</title>
<style>
body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; padding: 0 1em; line-height: 1.4; }}
table {{ border-collapse: collapse; margin: 1em 0; width: 100%; }}
td, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; overflow-wrap: anywhere; }}
th {{ background: #eee; }}
pre {{ background: #f6f6f6; padding: 0.5em; white-space: pre-wrap; overflow-wrap: anywhere; }}
code {{ overflow-wrap: anywhere; }}
</style>
</head>
<body>
<h1>{id}</h1>
<p>{description}</p>
<p>FMI 2.0 co-simulation, GUID <code>{guid}</code>, default communication step {step} s.
All values inside the FMU are SI; display units are declared in modelDescription.xml. The tables show six
significant digits at most; modelDescription.xml holds every digit.</p>
<p>{platforms}</p>
{sets}<h2>Inputs and outputs</h2>
<table>
<tr><th>name</th><th>causality</th><th>variability</th><th>unit</th><th>display unit</th><th>start</th><th>range</th><th>description</th></tr>
{rows_io}</table>
<h2>Parameters</h2>
<table>
<tr><th>name</th><th>variability</th><th>default</th><th>default (SI)</th><th>range</th><th>description</th><th>source</th></tr>
{rows_par}</table>
<hr>
{page}
</body>
</html>
"#,
        id = info.model_identifier,
        description = escape(info.description),
        guid = fmi2_slave::guid::guid(info),
        step = info.default_step_size,
        platforms = platforms_text(platforms),
    )
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn numbers_show_six_significant_digits_at_most() {
        assert_eq!(short(0.9553166181245094), "0.955317");
        assert_eq!(short(54.735610317245346), "54.7356");
        assert_eq!(short(760000.0), "760000");
        assert_eq!(short(0.1), "0.1");
        assert_eq!(short(-2.5e-7), "-2.5e-7");
        assert_eq!(short(1.8973665961010275e7), "1.89737e7");
        assert_eq!(short(999999.4), "999999");
        assert_eq!(short(3.0e12), "3e12");
        assert_eq!(short(0.0), "0");
    }
}
