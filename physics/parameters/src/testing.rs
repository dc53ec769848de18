//! The checks every declared table must pass; each physics crate calls
//! [`check_table`] for its structs in a unit test.

use crate::{Declared, Kind, Parameter};
use std::fmt::Debug;

/// Checks that the table of `P` is consistent with the struct:
///
/// - names are unique, and every declared start equals the field's value
///   in `DEFAULTS` and lies in its range;
/// - every entry's writer sets exactly the field its reader reads (writing
///   a fresh value changes that entry and no other);
/// - the table covers every numeric field: after every entry is written
///   with a marker value, the struct's Debug text holds no other number
///   than the markers. Fields that are not parameters (derived values,
///   enums) must therefore not print as numbers, or be named in `derived`,
///   whose Debug values are skipped; so must declared parts, which are
///   checked with their own table.
///
/// # Panics
/// On the first inconsistency, naming it.
pub fn check_table<P: Declared + Debug + PartialEq>(derived: &[&str]) {
    let table = P::PARAMETERS;
    let d = P::DEFAULTS;
    for (i, par) in table.iter().enumerate() {
        let m = &par.meta;
        assert!(table[..i].iter().all(|q| q.meta.name != m.name), "`{}` is declared twice", m.name);
        assert_eq!((par.get)(&d).to_bits(), par.start.to_bits(), "`{}`: the declared start is not the field's default", m.name);
        assert_eq!(m.violation(par.start), None, "`{}`: the start {} is outside its range", m.name, par.start);
        assert!(!m.description.is_empty(), "`{}` has no description", m.name);
    }
    for (i, par) in table.iter().enumerate() {
        let mut p = P::DEFAULTS;
        let fresh = marker(i, par);
        (par.set)(&mut p, fresh);
        assert_eq!((par.get)(&p), fresh, "`{}`: its writer does not set what its reader reads", par.meta.name);
        for (j, other) in table.iter().enumerate() {
            if j != i {
                assert_eq!(
                    (other.get)(&p).to_bits(),
                    (other.get)(&d).to_bits(),
                    "writing `{}` changed `{}`: two entries share a field",
                    par.meta.name,
                    other.meta.name
                );
            }
        }
    }
    let mut p = P::DEFAULTS;
    for (i, par) in table.iter().enumerate() {
        (par.set)(&mut p, marker(i, par));
    }
    let text = without_fields(&format!("{p:?}"), derived);
    let markers: Vec<f64> = table.iter().enumerate().map(|(i, par)| marker(i, par)).collect();
    for number in numbers(&text) {
        assert!(markers.contains(&number), "a field of {text} with value {number} is not in the table of parameters");
    }
    let read = crate::own_from_lookup::<P>(&|name: &str| {
        table.iter().position(|q| q.meta.name == name).map(|i| marker(i, &table[i])).ok_or(format!("no {name}"))
    })
    .expect("from_lookup reads only declared names");
    assert_eq!(read, p, "from_lookup does not give the struct its table describes");
}

/// A value no default has: 7001.25, 7002.25, ... (integral for Integers).
/// An Integer with a short range (the code of an alternative, which its
/// field may hold as an enum) takes the end of its range that is not its
/// start instead; a Boolean its other value.
fn marker(i: usize, par: &Parameter<impl Sized>) -> f64 {
    let m = &par.meta;
    if m.kind == Kind::Boolean {
        return 1.0 - par.start;
    }
    if m.kind == Kind::Integer && m.max - m.min < 100.0 {
        return if par.start == m.min { m.max } else { m.min };
    }
    let x = 7001.0 + i as f64;
    if m.kind == Kind::Integer { x } else { x + 0.25 }
}

/// `text` with the values of the named fields removed (`name: value` up to
/// the next comma or closing brace at the same depth).
fn without_fields(text: &str, fields: &[&str]) -> String {
    let mut out = text.to_owned();
    for f in fields {
        let key = format!("{f}: ");
        while let Some(at) = out.find(&key) {
            let rest = &out[at + key.len()..];
            let mut depth = 0i32;
            let mut end = rest.len();
            for (k, c) in rest.char_indices() {
                match c {
                    '{' | '[' | '(' => depth += 1,
                    '}' | ']' | ')' if depth == 0 => {
                        end = k;
                        break;
                    }
                    '}' | ']' | ')' => depth -= 1,
                    ',' if depth == 0 => {
                        end = k;
                        break;
                    }
                    _ => {}
                }
            }
            out.replace_range(at..at + key.len() + end, "");
        }
    }
    out
}

/// Every number written in a Debug text.
fn numbers(text: &str) -> Vec<f64> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let starts = b[i].is_ascii_digit() && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if starts {
            let from = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len()
                && (b[j].is_ascii_digit()
                    || matches!(b[j], b'.' | b'e' | b'E')
                    || (matches!(b[j], b'-' | b'+') && matches!(b[j - 1], b'e' | b'E')))
            {
                j += 1;
            }
            if let Ok(x) = text[from..j].parse() {
                out.push(x);
            }
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Meta, field};

    #[derive(Debug, PartialEq)]
    struct Two {
        a: f64,
        b: f64,
    }

    const D: Two = Two { a: 1.0, b: 2.0 };

    /// A table that forgets `b`.
    #[derive(Debug, PartialEq)]
    struct Missing(Two);
    impl Declared for Missing {
        const DEFAULTS: Missing = Missing(D);
        const PARAMETERS: &'static [Parameter<Missing>] = &[Meta::real("a", "m").describe("a").of(field!(Self::DEFAULTS, 0.a))];
    }

    /// A table whose two entries write the same field.
    #[derive(Debug, PartialEq)]
    struct Crossed(Two);
    impl Declared for Crossed {
        const DEFAULTS: Crossed = Crossed(D);
        const PARAMETERS: &'static [Parameter<Crossed>] = &[
            Meta::real("a", "m").describe("a").of(field!(Self::DEFAULTS, 0.a)),
            Meta::real("b", "m").describe("b").of((2.0, |p| p.0.b, |p, x| p.0.a = x)),
        ];
    }

    /// A complete table.
    #[derive(Debug, PartialEq)]
    struct Whole(Two);
    impl Declared for Whole {
        const DEFAULTS: Whole = Whole(D);
        const PARAMETERS: &'static [Parameter<Whole>] = &[
            Meta::real("a", "m").above(0.0, 10.0).describe("a").of(field!(Self::DEFAULTS, 0.a)),
            Meta::real("b", "m").describe("b").of(field!(Self::DEFAULTS, 0.b)),
        ];
    }

    #[test]
    fn a_forgotten_or_crossed_field_fails_and_a_whole_table_passes() {
        let failed = |f: fn()| std::panic::catch_unwind(f).is_err();
        assert!(failed(|| check_table::<Missing>(&[])));
        assert!(failed(|| check_table::<Crossed>(&[])));
        assert!(!failed(|| check_table::<Whole>(&[])));
        assert!(!failed(|| check_table::<Missing>(&["b"])), "a field named as derived is skipped");
        let w = Whole(Two { a: 0.0, b: 5.0 });
        assert_eq!(w.check().unwrap_err().limit, "must be > 0");
        assert_eq!(w.values(), vec![("a", 0.0), ("b", 5.0)]);
    }

    #[test]
    fn numbers_and_fields_are_read_from_debug_text() {
        assert_eq!(numbers("A { x: 1.5, y: -2e-3, z: [3, 4.0], name_2: B }"), vec![1.5, -2e-3, 3.0, 4.0]);
        assert_eq!(without_fields("A { x: 1.5, k: K { a: 2 }, y: 3 }", &["k"]), "A { x: 1.5, , y: 3 }");
    }
}
