//! The project speaks of the papers by their names: no model description,
//! FMU documentation page, docs page or README calls a paper "the seed"
//! (the word the project's sources used among themselves). A random
//! number generator's seed (`--seed`, `seed 11`, a seeded relay) is another
//! word and stays.
#![forbid(unsafe_code)]

use std::path::Path;

/// Phrases that only ever mean a paper.
const PAPER_SENSE: [&str; 7] = ["the seed's", "a seed's", "of the seed", "the seed argues", "seed paper", "the seeds", "in the seed"];

/// Up to 40 bytes either side of `s[at..at + len]`, on character boundaries.
fn context(s: &str, at: usize, len: usize) -> String {
    let mut from = at.saturating_sub(40);
    while !s.is_char_boundary(from) {
        from -= 1;
    }
    let mut to = (at + len + 40).min(s.len());
    while !s.is_char_boundary(to) {
        to += 1;
    }
    s[from..to].to_owned()
}

fn paper_sense(text: &str) -> Option<String> {
    let lower = text.to_lowercase();
    PAPER_SENSE.iter().find_map(|p| lower.find(p).map(|at| context(&lower, at, p.len())))
}

/// Whole words `seed` in a text that has no random numbers at all.
fn any_seed(text: &str) -> Option<String> {
    let lower = text.to_lowercase();
    lower.match_indices("seed").find_map(|(at, _)| {
        let before = lower[..at].chars().next_back().is_some_and(|c| c.is_alphanumeric() || c == '_');
        let after = lower[at + 4..].chars().next().is_some_and(|c| c.is_alphanumeric() || c == '_');
        (!before && !after).then(|| context(&lower, at, 4))
    })
}

#[test]
fn no_generated_file_calls_a_paper_the_seed() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for spec in fmu_packager::all_fmus().unwrap() {
        let id = spec.info.model_identifier;
        let xml = fmu_packager::model_description(&spec).unwrap();
        assert_eq!(any_seed(&xml), None, "{id}: modelDescription.xml");
        let page = std::fs::read_to_string(root.join("docs").join(spec.docs)).unwrap();
        let html =
            fmu_packager::documentation_html(spec.info, &page, &[fmu_packager::Platform::host()], &fmu_packager::glossary::sets().unwrap());
        assert_eq!(paper_sense(&html), None, "{id}: documentation/index.html");
    }
    let mut pages = vec![root.join("README.md")];
    pages.extend(
        std::fs::read_dir(root.join("docs")).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|x| x == "md")),
    );
    for page in pages {
        let text = std::fs::read_to_string(&page).unwrap();
        assert_eq!(paper_sense(&text), None, "{}", page.display());
    }
}

#[test]
fn the_check_sees_the_paper_sense_and_only_that() {
    assert!(paper_sense("Eq. 5 of the seed, 2 = F").is_some());
    assert!(paper_sense("[ASSUMED] the seed's plots sit near 90 deg").is_some());
    assert!(paper_sense("cosim relay --seed N; seed 11; a seeded generator").is_none());
    assert!(any_seed("the seed").is_some());
    assert!(any_seed("noise_seed, seeded, seeds_txt").is_none());
}

/// Every model description and FMU page that names a parameter set (M-CAL,
/// P-NOM, ...) says what the set is, in the same file.
#[test]
fn every_generated_file_explains_the_parameter_sets_it_names() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let glossary = fmu_packager::glossary::sets().unwrap();
    let mut named_somewhere = 0;
    for spec in fmu_packager::all_fmus().unwrap() {
        let id = spec.info.model_identifier;
        let xml = fmu_packager::model_description(&spec).unwrap();
        let page = std::fs::read_to_string(root.join("docs").join(spec.docs)).unwrap();
        let html = fmu_packager::documentation_html(spec.info, &page, &[fmu_packager::Platform::host()], &glossary);
        let description = fmi2_schema::model_description::ModelDescription::parse(&xml).unwrap().description.unwrap_or_default();
        for (name, gloss) in fmu_packager::glossary::named_in(&xml, &glossary) {
            named_somewhere += 1;
            let explained = format!("{name}: {gloss}");
            assert!(description.contains(&explained), "{id}: modelDescription.xml names {name}; its description lacks `{explained}`");
        }
        for (name, gloss) in fmu_packager::glossary::named_in(&html, &glossary) {
            named_somewhere += 1;
            let explained = format!("<code>{name}</code>: {gloss}");
            assert!(html.contains(&explained), "{id}: documentation/index.html names {name} without `{explained}`");
        }
    }
    assert!(named_somewhere > 10, "the files name the sets; the check must see them");
}
