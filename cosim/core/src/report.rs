//! A system's report as one self-contained HTML page: tables, text and
//! the SVG plots inline (data URIs), one embedded style sheet, no scripts,
//! no fonts, no external resources, so it opens offline from the file
//! system. Every system's experiments crate writes its `report.html` with
//! this, so the reports look alike.

use crate::Error;
use base64::Engine;
use std::fmt::Write;

/// One cell of a table: text, or a number that is right-aligned.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    Text(String),
    Number(String),
}

impl Cell {
    pub fn text(s: impl Into<String>) -> Cell {
        Cell::Text(s.into())
    }
    pub fn number(s: impl Into<String>) -> Cell {
        Cell::Number(s.into())
    }
}

/// Escapes text for HTML content and attributes.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A page under construction.
#[derive(Debug, Default)]
pub struct Page {
    title: String,
    body: String,
    /// (name, description) of the parameter sets the report may name: the
    /// finished page explains each one it does name.
    sets: Vec<(String, String)>,
}

/// Cells up to this many characters do not wrap ("FMU default", a
/// number with its unit); longer ones (descriptions, GUIDs) wrap so that
/// every table fits the page.
const SHORT: usize = 16;

const STYLE: &str = "body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:2em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:1em 0}caption{text-align:left;font-weight:bold;padding:.3em 0}\
th,td{border:1px solid #ccc;padding:.25em .6em}th{background:#f3f3f3}td.n{text-align:right;font-variant-numeric:tabular-nums}td.s{white-space:nowrap}div.t{overflow-x:auto}\
figure{margin:1.5em 0}figure img{max-width:100%;height:auto;border:1px solid #eee}figcaption{color:#555}\
pre{background:#f6f6f6;padding:.6em;overflow-x:auto}.note{color:#555}";

impl Page {
    pub fn new(title: &str) -> Page {
        let mut p = Page { title: title.to_owned(), body: String::new(), sets: Vec::new() };
        let _ = writeln!(p.body, "<h1>{}</h1>", escape(title));
        p
    }

    pub fn heading(&mut self, text: &str) {
        let id: String = text.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect();
        let _ = writeln!(self.body, "<h2 id=\"{}\">{}</h2>", escape(&id), escape(text));
    }

    pub fn paragraph(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", escape(text));
    }

    pub fn note(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p class=\"note\">{}</p>", escape(text));
    }

    pub fn list(&mut self, items: &[String]) {
        self.body.push_str("<ul>\n");
        for i in items {
            let _ = writeln!(self.body, "<li>{}</li>", escape(i));
        }
        self.body.push_str("</ul>\n");
    }

    pub fn code(&mut self, text: &str) {
        let _ = writeln!(self.body, "<pre>{}</pre>", escape(text));
    }

    /// A table with a caption, a header row and rows of cells; `id` lets a
    /// reader (or a test) find it.
    pub fn table(&mut self, id: &str, caption: &str, header: &[&str], rows: &[Vec<Cell>]) {
        // A table wider than the column scrolls inside it.
        let _ = writeln!(self.body, "<div class=\"t\"><table id=\"{}\"><caption>{}</caption>", escape(id), escape(caption));
        self.body.push_str("<tr>");
        for h in header {
            let _ = write!(self.body, "<th>{}</th>", escape(h));
        }
        self.body.push_str("</tr>\n");
        for r in rows {
            self.body.push_str("<tr>");
            for c in r {
                let _ = match c {
                    // A short text (a name, "FMU default", a GUID) keeps
                    // to one line; a description wraps.
                    Cell::Text(t) if t.chars().count() <= SHORT => write!(self.body, "<td class=\"s\">{}</td>", escape(t)),
                    Cell::Text(t) => write!(self.body, "<td>{}</td>", escape(t)),
                    Cell::Number(t) if t.chars().count() <= SHORT => write!(self.body, "<td class=\"n s\">{}</td>", escape(t)),
                    Cell::Number(t) => write!(self.body, "<td class=\"n\">{}</td>", escape(t)),
                };
            }
            self.body.push_str("</tr>\n");
        }
        self.body.push_str("</table></div>\n");
    }

    /// An SVG image inline (as a data URI, so that it scales like an image).
    pub fn svg(&mut self, caption: &str, svg: &[u8]) {
        let data = base64::engine::general_purpose::STANDARD.encode(svg);
        let _ = writeln!(
            self.body,
            "<figure><img alt=\"{}\" src=\"data:image/svg+xml;base64,{data}\"><figcaption>{}</figcaption></figure>",
            escape(caption),
            escape(caption)
        );
    }

    /// The SVG file at `path`, inline.
    pub fn svg_file(&mut self, caption: &str, path: &std::path::Path) -> Result<(), Error> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        self.svg(caption, &bytes);
        Ok(())
    }

    /// The parameter sets of `setup` (each with its .ssv's description):
    /// the finished page explains, under its title, every one it names.
    pub fn explain_sets(&mut self, setup: &crate::Setup) -> Result<(), Error> {
        self.sets.extend(setup.set_descriptions()?);
        Ok(())
    }

    /// The whole document.
    pub fn finish(mut self) -> String {
        let named: Vec<String> = self
            .sets
            .iter()
            .filter(|(n, _)| system_spec::names::names_word(&self.body, n))
            .map(|(n, d)| format!("<li><b>{}</b>: {}</li>", escape(n), escape(d)))
            .collect();
        if !named.is_empty() {
            let at = self.body.find("</h1>\n").map_or(0, |k| k + 6);
            let list = format!("<p class=\"sets\">Parameter sets named in this report:</p><ul class=\"sets\">{}</ul>\n", named.join(""));
            self.body.insert_str(at, &list);
        }
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
             <title>{}</title><style>{STYLE}</style></head><body>\n{}</body></html>\n",
            escape(&self.title),
            self.body
        )
    }
}

/// The columns of [`parameter_rows`].
pub const PARAMETER_HEADER: [&str; 5] = ["parameter", "value", "unit", "from", "description"];

/// A component's parameters as the run used them, in display units: the
/// value `overrides` set ("this run"), else its parameter set's (named by
/// the set), else the FMU's default.
pub fn parameter_rows(setup: &crate::Setup, component: &str, overrides: &[(String, f64)]) -> Result<Vec<Vec<Cell>>, Error> {
    let md = &setup.fmu(component)?.md;
    let (set_name, set) = setup.set(component).map_or(("", &[][..]), |(n, v)| (n.as_str(), v.as_slice()));
    let mut rows = Vec::new();
    for v in md.variables().iter().filter(|v| v.causality == "parameter") {
        let from_set = set.iter().find(|(n, _)| *n == v.name).and_then(|(_, x)| x.as_f64());
        let overridden = overrides.iter().find(|(n, _)| *n == v.name).map(|(_, x)| *x);
        let (value, source) = match (overridden, from_set) {
            (Some(x), _) => (Some(x), "this run"),
            (None, Some(x)) => (Some(x), set_name),
            (None, None) => (v.numeric_start(), "FMU default"),
        };
        let Some(si) = value else { continue };
        let (shown, unit) = md.to_display(v, si);
        rows.push(vec![
            Cell::text(&v.name),
            Cell::number(crate::format::sig(shown, 6)),
            Cell::text(unit),
            Cell::text(source),
            Cell::text(v.description.clone().unwrap_or_default()),
        ]);
    }
    Ok(rows)
}

/// The columns of [`fmu_rows`].
pub const FMU_HEADER: [&str; 6] = ["component", "modelIdentifier", "version", "GUID", "generated", "file"];

/// The packaged FMUs a setup loaded, one row per component.
pub fn fmu_rows(setup: &crate::Setup) -> Vec<Vec<Cell>> {
    fmu_rows_of(&[setup])
}

/// [`fmu_rows`] of several systems of one study, each FMU once; a
/// component of a later system is named with its system. The file is the
/// archive's name in the `--dist` folder (a report names no path of the
/// machine that made it).
pub fn fmu_rows_of(setups: &[&crate::Setup]) -> Vec<Vec<Cell>> {
    let mut rows: Vec<Vec<Cell>> = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for (k, setup) in setups.iter().enumerate() {
        for (c, f) in setup.spec.components.iter().zip(&setup.fmus) {
            if seen.iter().any(|s| s == f.model_identifier()) {
                continue;
            }
            seen.push(f.model_identifier().to_owned());
            let component = if k == 0 { c.name.clone() } else { format!("{} ({})", c.name, setup.spec.name) };
            let file = f.path.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
            rows.push(vec![
                Cell::text(component),
                Cell::text(f.model_identifier()),
                Cell::text(f.md.version.clone().unwrap_or_default()),
                Cell::text(&f.md.guid),
                Cell::text(f.md.generation_date_and_time.clone().unwrap_or_default()),
                Cell::text(file),
            ]);
        }
    }
    rows
}

/// The command line of this process, for the report's "made by" line.
pub fn command_line() -> String {
    std::env::args().map(|a| if a.contains(' ') { format!("'{a}'") } else { a }).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_page_is_self_contained_and_escaped() {
        let mut p = Page::new("A <b> report");
        p.table("t", "numbers", &["x [s]", "y"], &[vec![Cell::number("0.850"), Cell::text("a & b")]]);
        p.svg("plot", b"<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'/>");
        let html = p.finish();
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("A &lt;b&gt; report") && html.contains("a &amp; b"));
        assert!(html.contains("<td class=\"n s\">0.850</td>") && html.contains("<td class=\"s\">a &amp; b</td>"));
        let long = "a description long enough to wrap";
        p = Page::new("t");
        p.table("t", "wraps", &["d"], &[vec![Cell::text(long)]]);
        assert!(p.finish().contains(&format!("<td>{long}</td>")), "long text wraps");
        assert!(html.contains("src=\"data:image/svg+xml;base64,"));
        assert!(!html.contains("http"), "no external resource");
        assert!(!html.contains("<script"));
    }
}
