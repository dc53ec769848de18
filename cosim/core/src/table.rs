//! A table of results as text cells under `name [unit]` headers, written
//! once for the terminal, a CSV file and a report page, so that the three
//! show the same numbers.

use crate::format::column;
use crate::report::{Cell, Page};
use std::fmt::Write;

/// The cell of an index that does not apply to the row (a voltage range
/// of a controller that commands pressures, a rise time on a ramp): "n/a"
/// on a page and in a terminal, empty in the CSV.
pub const NA: &str = "n/a";

pub struct Table {
    /// The table's id in the page and its CSV file's stem.
    pub id: String,
    pub caption: String,
    /// (name, unit); "" for a column without a unit (text).
    pub header: Vec<(String, String)>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new(id: &str, caption: &str, header: &[(&str, &str)]) -> Table {
        Table {
            id: id.to_owned(),
            caption: caption.to_owned(),
            header: header.iter().map(|(n, u)| ((*n).to_owned(), (*u).to_owned())).collect(),
            rows: Vec::new(),
        }
    }

    fn heads(&self, csv: bool) -> Vec<String> {
        self.header
            .iter()
            .map(|(n, u)| {
                if u.is_empty() {
                    n.clone()
                } else if csv {
                    column(n, u)
                } else {
                    format!("{n} [{u}]")
                }
            })
            .collect()
    }

    /// The CSV text: `name [unit]` headers, cells with a comma quoted.
    pub fn csv(&self) -> String {
        let mut s = self.heads(true).join(",");
        s.push('\n');
        for r in &self.rows {
            let cell = |c: &String| match c.as_str() {
                NA => String::new(),
                c if c.contains(',') => format!("\"{c}\""),
                c => c.to_owned(),
            };
            s.push_str(&r.iter().map(cell).collect::<Vec<_>>().join(","));
            s.push('\n');
        }
        s
    }

    /// Aligned columns under the caption, for a terminal.
    pub fn text(&self) -> String {
        let heads = self.heads(false);
        let width = |c: usize| {
            self.rows.iter().map(|r| r.get(c).map_or(0, |x| x.chars().count())).chain([heads[c].chars().count()]).max().unwrap_or(0)
        };
        let widths: Vec<usize> = (0..heads.len()).map(width).collect();
        let line = |cells: &[String]| {
            let mut l = String::from(" ");
            for (c, x) in cells.iter().enumerate() {
                let w = widths.get(c).copied().unwrap_or(0);
                let _ = if c == 0 { write!(l, " {x:<w$}") } else { write!(l, "  {x:>w$}") };
            }
            l.trim_end().to_owned()
        };
        let mut s = format!("{}\n{}\n", self.caption, line(&heads));
        for r in &self.rows {
            let _ = writeln!(s, "{}", line(r));
        }
        s
    }

    /// Puts the table on a page, numbers right-aligned.
    pub fn put(&self, page: &mut Page) {
        let heads = self.heads(false);
        let header: Vec<&str> = heads.iter().map(String::as_str).collect();
        let rows: Vec<Vec<Cell>> = self
            .rows
            .iter()
            .map(|r| r.iter().map(|c| if c.parse::<f64>().is_ok() { Cell::number(c.clone()) } else { Cell::text(c.clone()) }).collect())
            .collect();
        page.table(&self.id, &self.caption, &header, &rows);
    }
}

#[cfg(test)]
mod tests {
    use super::Table;

    #[test]
    fn the_csv_has_units_in_its_header_and_quotes_commas() {
        let mut t = Table::new("t", "a table", &[("case", ""), ("error", "mm")]);
        t.rows.push(vec!["a, b".into(), "1.5".into()]);
        assert_eq!(t.csv(), "case,error [mm]\n\"a, b\",1.5\n");
        t.rows.push(vec!["ramp".into(), super::NA.into()]);
        assert!(t.csv().ends_with("\nramp,\n") && t.text().contains("n/a"));
        let text = t.text();
        assert!(text.starts_with("a table\n") && text.contains("error [mm]") && text.contains("1.5"), "{text}");
    }
}
