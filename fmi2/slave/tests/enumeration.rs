//! Selectors as FMI Enumerations: the declaration writes a TypeDefinitions
//! entry and an `<Enumeration>` variable, the interface read back from the
//! XML has the same items, a value that is no item is refused with
//! fmi2Error naming the variable and the items, and a declaration the
//! standard does not allow is refused.

#![forbid(unsafe_code)]

use fmi2_schema::model_description::ModelDescription;
use fmi2_slave::boundary::testing::Slave;
use fmi2_slave::description::{model_description, model_info};
use fmi2_slave::ffi::*;
use fmi2_slave::variables::check_declaration;
use fmi2_slave::{Model, ModelError, ModelInfo, Restored, SnapshotError, StateReader, StateWriter, Values, Variable, si};
use parameters::{Choice, Choices};
use std::path::Path;

/// Two codes with a gap between them, so that a value inside [min, max]
/// can still be no item.
const BRANCH: Choices = Choices {
    type_name: "Branch",
    description: "Which branch",
    items: &[Choice { value: 1, name: "positive", label: "the first branch" }, Choice { value: -1, name: "mirrored", label: "its mirror" }],
};

static VARS: [Variable; 2] = [
    Variable::enumeration(0, "branch", &BRANCH).parameter(1.0).describe("the branch"),
    Variable::real(1, "y").output().unit("1").describe("the code, as a Real"),
];

static INFO: ModelInfo = ModelInfo::new("Brancher", "test model", &VARS, &[si::ONE]);

#[derive(Default)]
struct Brancher;

impl Model for Brancher {
    fn info(_: Option<&Path>) -> Result<&'static ModelInfo, String> {
        Ok(&INFO)
    }
    fn new(_: &'static ModelInfo, _: Option<&Path>) -> Self {
        Brancher
    }
    fn validate(&self, _: &Values) -> Result<(), ModelError> {
        Ok(())
    }
    fn update_initial(&mut self, v: &mut Values, _: f64) {
        v.set_real(1, f64::from(v.integer(0)));
    }
    fn initialize(&mut self, _: &mut Values, _: &fmi2_slave::Experiment) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _: f64, _: f64) -> Result<(), ModelError> {
        v.set_real(1, f64::from(v.integer(0)));
        Ok(())
    }
    fn save(&self, _: &mut StateWriter<'_>) {}
    fn restore(&mut self, _: &mut StateReader<'_>, _: &Values, _: Restored) -> Result<(), SnapshotError> {
        Ok(())
    }
}

#[test]
fn the_xml_declares_the_type_and_the_variable_refers_to_it() {
    let xml = model_description(&INFO).unwrap();
    let md = ModelDescription::parse(&xml).unwrap();
    let t = &md.type_definitions.as_ref().expect("TypeDefinitions").types;
    assert_eq!(t.len(), 1);
    assert_eq!((t[0].name.as_str(), t[0].description.as_deref()), ("Branch", Some("Which branch")));
    let items: Vec<(&str, i32, &str)> =
        t[0].enumeration.as_ref().unwrap().items.iter().map(|i| (i.name.as_str(), i.value, i.description.as_deref().unwrap())).collect();
    assert_eq!(items, [("positive", 1, "the first branch"), ("mirrored", -1, "its mirror")]);
    let v = md.variable("branch").unwrap();
    assert!(v.integer.is_none(), "an enumeration carries no <Integer>");
    let e = v.enumeration.as_ref().unwrap();
    assert_eq!((e.declared_type.as_str(), e.min, e.max, e.start), ("Branch", Some(-1), Some(1), Some(1)));
    assert_eq!(md.item_value(v, "mirrored"), Some(-1));
    assert_eq!(md.item_of(v, 1).map(|i| i.name.as_str()), Some("positive"));
    assert_eq!(md.item_value(v, "Positive"), None);
    // TypeDefinitions comes after UnitDefinitions and before LogCategories
    // (the XSD's sequence).
    let at = |tag: &str| xml.find(tag).unwrap();
    assert!(at("<UnitDefinitions") < at("<TypeDefinitions") && at("<TypeDefinitions") < at("<LogCategories"));
}

#[test]
fn the_interface_read_back_has_the_same_items_and_guid() {
    let md = ModelDescription::parse(&model_description(&INFO).unwrap()).unwrap();
    let back = model_info(&md).unwrap();
    let v = back.variable("branch").unwrap();
    assert_eq!(v.choices.copied(), Some(BRANCH));
    assert_eq!((v.min, v.max, v.start), (Some(-1.0), Some(1.0), Some(1.0)));
    assert_eq!(fmi2_slave::guid::guid(back), fmi2_slave::guid::guid(&INFO));
}

#[test]
fn a_code_that_is_no_item_is_refused_and_an_item_is_taken() {
    let s = Slave::<Brancher>::with_logging(true);
    assert_eq!(s.set_integer(&[0], &[0]), fmi2Error);
    let lines = s.log();
    assert!(lines.iter().any(|l| l.contains("`branch` (vr 0) = 0 is not one of its items: 1 (positive) or -1 (mirrored)")), "{lines:?}");
    // An fmi2Error puts the instance in the error state: a new one for each.
    assert_eq!(Slave::<Brancher>::new().set_integer(&[0], &[2]), fmi2Error, "above the maximum");
    let s = Slave::<Brancher>::new();
    assert_eq!(s.set_integer(&[0], &[-1]), fmi2OK);
    s.init();
    assert_eq!(s.do_step(0.0, 1e-3), fmi2OK);
    let mut y = [0.0];
    assert_eq!(s.get_real(&[1], &mut y), fmi2OK);
    assert_eq!(y, [-1.0]);
}

#[test]
fn declarations_the_standard_forbids_are_refused() {
    let units = &[si::ONE];
    let bad_start = [Variable::enumeration(0, "branch", &BRANCH).parameter(0.0).describe("d")];
    assert!(check_declaration(&bad_start, units).unwrap_err().contains("start 0 is not one of its items"));
    const NAMED_LIKE_A_VARIABLE: Choices = Choices { type_name: "branch", ..BRANCH };
    let clash = [Variable::enumeration(0, "branch", &NAMED_LIKE_A_VARIABLE).parameter(1.0).describe("d")];
    assert!(check_declaration(&clash, units).unwrap_err().contains("has the name of a variable"));
    const OTHER: Choices = Choices { items: &[Choice { value: 1, name: "one", label: "one" }], ..BRANCH };
    let two = [
        Variable::enumeration(0, "a", &BRANCH).parameter(1.0).describe("d"),
        Variable::enumeration(1, "b", &OTHER).parameter(1.0).describe("d"),
    ];
    assert!(check_declaration(&two, units).unwrap_err().contains("another enumeration is also named `Branch`"));
    const TWICE: Choices =
        Choices { items: &[Choice { value: 1, name: "a", label: "A" }, Choice { value: 2, name: "a", label: "B" }], ..BRANCH };
    let twice = [Variable::enumeration(0, "v", &TWICE).parameter(1.0).describe("d")];
    assert!(check_declaration(&twice, units).unwrap_err().contains("item `a` appears twice"));
}
