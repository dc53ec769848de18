//! Tables a user brings: a CSV file with a header of `name [unit]` columns
//! (the project's convention, [`crate::format`]), numbers below. Read once,
//! checked once, with a message that names the file, the row and the
//! column: a missing column, a cell that is not a finite number (NaN,
//! empty, text), a row of the wrong length, time that does not increase.

use crate::Error;
use crate::format::parse_column;

/// A checked table: a first column and the rest, all finite.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    /// Where it came from, for messages.
    pub source: String,
    /// The first column's name and unit (`time`, `s` for a recorded run).
    pub key: (String, String),
    /// The first column, strictly increasing.
    pub time: Vec<f64>,
    /// (name, unit, values) of every other column.
    pub columns: Vec<(String, String, Vec<f64>)>,
}

impl Recorded {
    /// Parses `text`; `key` is the name the first column must have (`time`
    /// for a recorded run) and `unit` its unit, or None to take any first
    /// column (still strictly increasing).
    pub fn parse(text: &str, source: &str, key: Option<(&str, &str)>) -> Result<Recorded, Error> {
        let mut reader = csv::ReaderBuilder::new().has_headers(true).trim(csv::Trim::All).from_reader(text.as_bytes());
        let headers = reader.headers().map_err(|e| Error::Invalid(format!("{source}: the header cannot be read: {e}")))?.clone();
        if headers.len() < 2 {
            return Err(Error::Invalid(format!("{source}: needs at least two columns, the header has {}", headers.len())));
        }
        let names: Vec<(String, String)> = headers
            .iter()
            .map(|h| {
                let (n, u) = parse_column(h);
                (n.to_owned(), u.to_owned())
            })
            .collect();
        if let Some((k, u)) = key {
            if names[0].0 != k || names[0].1 != u {
                return Err(Error::Invalid(format!("{source}: the first column must be `{k} [{u}]`, not `{}`", &headers[0])));
            }
        }
        for (i, (n, _)) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(Error::Invalid(format!("{source}: column {} has no name", i + 1)));
            }
            if names[..i].iter().any(|(m, _)| m == n) {
                return Err(Error::Invalid(format!("{source}: the column `{n}` appears twice")));
            }
        }
        let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        for (r, row) in reader.records().enumerate() {
            let line = r + 2;
            let row = row.map_err(|e| Error::Invalid(format!("{source}: line {line}: {e}")))?;
            if row.len() != names.len() {
                return Err(Error::Invalid(format!("{source}: line {line} has {} cells, the header {}", row.len(), names.len())));
            }
            for (c, cell) in row.iter().enumerate() {
                let v: f64 = cell
                    .parse()
                    .map_err(|_| Error::Invalid(format!("{source}: line {line}, column `{}`: `{cell}` is not a number", names[c].0)))?;
                if !v.is_finite() {
                    return Err(Error::Invalid(format!("{source}: line {line}, column `{}`: {cell} is not a finite number", names[c].0)));
                }
                values[c].push(v);
            }
        }
        if values[0].len() < 2 {
            return Err(Error::Invalid(format!("{source}: needs at least two rows of data, has {}", values[0].len())));
        }
        if let Some(k) = values[0].windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::Invalid(format!(
                "{source}: line {}: `{}` must increase from row to row ({} after {})",
                k + 3,
                names[0].0,
                values[0][k + 1],
                values[0][k]
            )));
        }
        let mut columns = values.into_iter();
        let time = columns.next().unwrap_or_default();
        let mut names = names.into_iter();
        let key = names.next().unwrap_or_default();
        Ok(Recorded { source: source.to_owned(), key, time, columns: names.zip(columns).map(|((n, u), v)| (n, u, v)).collect() })
    }

    /// Reads and parses a file.
    pub fn read(path: &std::path::Path, key: Option<(&str, &str)>) -> Result<Recorded, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Recorded::parse(&text, &path.display().to_string(), key)
    }

    /// The column named `name`, or else the one column named
    /// `instance.name` (as `cosim run` writes them: `plant.u` answers `u`).
    fn find(&self, name: &str) -> Result<&(String, String, Vec<f64>), Error> {
        if let Some(c) = self.columns.iter().find(|(n, _, _)| n == name) {
            return Ok(c);
        }
        let suffix = format!(".{name}");
        let matching: Vec<&(String, String, Vec<f64>)> = self.columns.iter().filter(|(n, _, _)| n.ends_with(&suffix)).collect();
        match matching.as_slice() {
            [one] => Ok(one),
            [] => {
                let have: Vec<&str> = self.columns.iter().map(|(n, _, _)| n.as_str()).collect();
                Err(Error::Invalid(format!("{}: no column `{name}` (it has `{}`: {})", self.source, self.key.0, have.join(", "))))
            }
            many => {
                let names: Vec<&str> = many.iter().map(|(n, _, _)| n.as_str()).collect();
                Err(Error::Invalid(format!("{}: `{name}` could be any of {}: name the column in full", self.source, names.join(", "))))
            }
        }
    }

    /// The values of column `name` (or of the one `instance.name`), or an
    /// error that lists the columns.
    pub fn column(&self, name: &str) -> Result<&[f64], Error> {
        self.find(name).map(|(_, _, v)| v.as_slice())
    }

    /// The unit of column `name` (or of the one `instance.name`).
    pub fn unit(&self, name: &str) -> Option<&str> {
        self.find(name).ok().map(|(_, u, _)| u.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KEY: Option<(&str, &str)> = Some(("time", "s"));

    #[test]
    fn a_good_table_reads() {
        let r = Recorded::parse("time [s],plant.theta [rad], u [V]\n0,1,2\n0.5,3,4e-3\n", "x.csv", KEY).unwrap();
        assert_eq!(r.time, vec![0.0, 0.5]);
        assert_eq!(r.column("plant.theta").unwrap(), &[1.0, 3.0]);
        assert_eq!(r.column("u").unwrap(), &[2.0, 4e-3]);
        assert_eq!(r.unit("u"), Some("V"));
    }

    #[test]
    fn bad_tables_are_refused_with_what_is_wrong() {
        let e = |t: &str| Recorded::parse(t, "run.csv", KEY).unwrap_err().to_string();
        assert_eq!(e("time [s],y [1]\n0,1\n0,2\n"), "run.csv: line 3: `time` must increase from row to row (0 after 0)");
        assert_eq!(e("time [s],y [1]\n0,1\n1,NaN\n"), "run.csv: line 3, column `y`: NaN is not a finite number");
        assert_eq!(e("time [s],y [1]\n0,1\n1,abc\n"), "run.csv: line 3, column `y`: `abc` is not a number");
        assert_eq!(e("t [s],y [1]\n0,1\n1,2\n"), "run.csv: the first column must be `time [s]`, not `t [s]`");
        assert!(e("time [s],y [1]\n0,1\n1\n").starts_with("run.csv: line 3"));
        assert_eq!(e("time [s],y [1]\n0,1\n"), "run.csv: needs at least two rows of data, has 1");
        let r = Recorded::parse("time [s],y [1]\n0,1\n1,2\n", "run.csv", KEY).unwrap();
        assert_eq!(r.column("z").unwrap_err().to_string(), "run.csv: no column `z` (it has `time`: y)");
    }

    #[test]
    fn a_column_of_cosim_run_answers_its_variable_s_name() {
        let r = Recorded::parse("time [s],p.u [V],p.phi [rad],c.phi [rad]\n0,1,2,3\n1,4,5,6\n", "run.csv", KEY).unwrap();
        assert_eq!(r.column("u").unwrap(), &[1.0, 4.0]);
        assert_eq!(r.unit("u"), Some("V"));
        assert_eq!(r.column("p.phi").unwrap(), &[2.0, 5.0]);
        assert_eq!(r.column("phi").unwrap_err().to_string(), "run.csv: `phi` could be any of p.phi, c.phi: name the column in full");
    }
}
