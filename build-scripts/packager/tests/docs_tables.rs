//! The parameter tables of `docs/` are the declaration's: each generated
//! block must equal what the declaration gives now, and every plant's page
//! has its plant's table. After an intended change of a parameter:
//! `UPDATE_DOCS=1 cargo test -p fmu-packager --test docs_tables` rewrites
//! the blocks.
#![forbid(unsafe_code)]

use fmu_packager::docs_tables::refresh;
use std::path::Path;

#[test]
fn the_parameter_tables_of_the_docs_are_generated_from_the_declaration() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs");
    let fmus = fmu_packager::all_fmus().unwrap();
    let update = std::env::var_os("UPDATE_DOCS").is_some();
    for spec in fmu_packager::FMUS.iter().filter(|f| f.plant) {
        let page = std::fs::read_to_string(dir.join(spec.docs)).unwrap();
        let marker = format!("<!-- parameters of {} (generated from the declaration) -->", spec.info.model_identifier);
        assert!(
            page.contains(&marker),
            "docs/{} has no table of {}'s parameters: add the line `{marker}`",
            spec.docs,
            spec.info.model_identifier
        );
    }
    let glossary = fmu_packager::glossary::sets().unwrap();
    let mut pages: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    pages.push(dir.join("../README.md"));
    for path in pages {
        if path.extension().is_none_or(|e| e != "md") {
            continue;
        }
        let page = std::fs::read_to_string(&path).unwrap();
        let unexplained = fmu_packager::docs_tables::unexplained_sets(&page, &glossary);
        assert!(
            unexplained.is_empty(),
            "{} names the parameter sets {unexplained:?} but does not explain them: add the line `{}` and the end line \
             `<!-- end of generated parameter sets -->`, then run this test with UPDATE_DOCS=1",
            path.display(),
            fmu_packager::docs_tables::SETS_BEGIN
        );
        let fresh = refresh(&page, &fmus).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        if update {
            std::fs::write(&path, &fresh).unwrap();
        } else {
            assert!(
                fresh == page,
                "{}: a generated parameter table or set list differs from the declaration; rerun this test with UPDATE_DOCS=1",
                path.display()
            );
        }
    }
}

#[test]
fn a_table_shows_display_units_and_the_sets_where_they_differ() {
    let arm = fmu_packager::FMUS.iter().find(|f| f.info.model_identifier == "HydraulicMuscleArm").unwrap();
    let table = fmu_packager::docs_tables::parameter_table(arm);
    let row = |name: &str| table.lines().find(|l| l.starts_with(&format!("| `{name}` |"))).unwrap().to_owned();
    // beta_e: 6 MPa by default, 1 GPa in M-STIFF, shown in bar.
    assert!(row("beta_e").starts_with("| `beta_e` | 60 bar | 10000 bar |"), "{}", row("beta_e"));
    // l0 is the same in both sets: only its default is shown.
    assert!(row("l0").starts_with("| `l0` | 177.8 mm |  |"), "{}", row("l0"));
    // M-CAL is the defaults: it gets no column.
    assert!(table.starts_with("| name | default | M-STIFF | range |"), "{}", &table[..80]);
    let page = "a\n<!-- parameters of Nope (generated from the declaration) -->\n<!-- end of generated parameters -->\n";
    assert!(refresh(page, fmu_packager::FMUS).unwrap_err().contains("no FMU `Nope`"));
}
