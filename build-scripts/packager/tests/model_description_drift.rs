//! The committed modelDescription/<id>.xml must equal what the build
//! generates from the Rust declaration. To update after an intended
//! interface change: build-scripts/build-fmus.sh (it rewrites them).

use std::path::Path;

#[test]
fn committed_model_descriptions_match_the_declarations() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription");
    for spec in fmu_packager::FMUS {
        let id = spec.info.model_identifier;
        let generated = fmu_packager::model_description(spec).unwrap();
        let path = dir.join(format!("{id}.xml"));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == generated,
            "{} differs from the generated modelDescription of {id}; run build-scripts/build-fmus.sh and commit the result",
            path.display()
        );
    }
}

#[test]
fn guid_changes_with_the_interface() {
    let spec = &fmu_packager::FMUS[0];
    let mut vars = spec.info.variables.to_vec();
    let original = fmi2_slave::guid::guid(spec.info);
    vars[0].name = "renamed";
    let leaked: &'static [fmi2_slave::Variable] = Box::leak(vars.into_boxed_slice());
    let changed = fmi2_slave::ModelInfo { variables: leaked, ..*spec.info };
    assert_ne!(original, fmi2_slave::guid::guid(&changed));
    assert_eq!(original, fmi2_slave::guid::guid(spec.info), "deterministic");
}
