//! Value references are a contract across releases: a master's saved
//! connections and parameter files name them. The value reference of every
//! variable of every FMU is pinned in `value-references.txt`; a variable may
//! be added (with a new reference), but none may change its reference or
//! disappear. After adding variables: `UPDATE_VALUE_REFERENCES=1 cargo test
//! -p fmu-packager --test value_references` appends them.
#![forbid(unsafe_code)]

use std::collections::BTreeMap;
use std::path::Path;

fn current() -> BTreeMap<(String, String), u32> {
    let mut out = BTreeMap::new();
    for spec in fmu_packager::all_fmus().unwrap() {
        for v in spec.info.variables {
            out.insert((spec.info.model_identifier.to_owned(), v.name.to_owned()), v.vr);
        }
    }
    out
}

fn render(map: &BTreeMap<(String, String), u32>) -> String {
    let mut s = String::from("# modelIdentifier variable valueReference (pinned: see tests/value_references.rs)\n");
    for ((id, name), vr) in map {
        s.push_str(&format!("{id} {name} {vr}\n"));
    }
    s
}

#[test]
fn no_value_reference_changes_or_disappears() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/value-references.txt");
    let now = current();
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let mut pinned = BTreeMap::new();
    for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
        let f: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(f.len(), 3, "{}: malformed line `{line}`", path.display());
        pinned.insert((f[0].to_owned(), f[1].to_owned()), f[2].parse::<u32>().unwrap());
    }
    let mut broken = Vec::new();
    for (key, vr) in &pinned {
        match now.get(key) {
            Some(v) if v == vr => {}
            Some(v) => broken.push(format!("{}.{}: value reference {vr} became {v}", key.0, key.1)),
            None => broken.push(format!("{}.{} (value reference {vr}) is gone", key.0, key.1)),
        }
    }
    assert!(broken.is_empty(), "value references are a contract across releases:\n{}", broken.join("\n"));
    let added: Vec<_> = now.keys().filter(|k| !pinned.contains_key(*k)).collect();
    if std::env::var_os("UPDATE_VALUE_REFERENCES").is_some() {
        std::fs::write(&path, render(&now)).unwrap();
    } else {
        assert!(added.is_empty(), "new variables {added:?}: pin them with UPDATE_VALUE_REFERENCES=1");
    }
}
