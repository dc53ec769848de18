//! Every display unit any FMU declares, against a table of SI conversions
//! written here from the units' definitions (not from the declarations):
//! display value = factor · SI value + offset.
#![forbid(unsafe_code)]

use std::f64::consts::PI;

/// (SI unit, display unit, factor, offset), each from its definition.
fn table() -> Vec<(&'static str, &'static str, f64, f64)> {
    let deg = 180.0 / PI; // degrees in a radian
    let litre = 1e3; // litres in a cubic metre
    let minute = 60.0; // seconds in a minute
    let bar = 1e-5; // bar in a pascal
    vec![
        ("1", "%", 100.0, 0.0),
        ("rad", "deg", deg, 0.0),
        ("rad/s", "deg/s", deg, 0.0),
        ("rad/s", "Hz", 1.0 / (2.0 * PI), 0.0),
        ("rad/s2", "deg/s2", deg, 0.0),
        ("s", "ms", 1e3, 0.0),
        ("m", "mm", 1e3, 0.0),
        ("m/s", "mm/s", 1e3, 0.0),
        ("m2", "cm2", 1e4, 0.0),
        ("m3", "ml", 1e6, 0.0),
        ("kg/s", "g/s", 1e3, 0.0),
        ("K", "degC", 1.0, -273.15),
        ("Pa", "bar", bar, 0.0),
        ("Pa/s", "bar/s", bar, 0.0),
        ("m3/s", "L/min", litre * minute, 0.0),
        ("m3/(s.Pa)", "L/(min.bar)", litre * minute / bar, 0.0),
        ("m3/(s.Pa)", "L/(s.bar)", litre / bar, 0.0),
        // 1 / sqrt(Pa) = 1 / sqrt(1e-5 bar) = sqrt(1e5) / sqrt(bar).
        ("m3/(s.V.Pa0.5)", "L/(min.V.bar0.5)", litre * minute / bar.sqrt(), 0.0),
        ("V/rad", "V/deg", 1.0 / deg, 0.0),
        ("V/(rad.s)", "V/(deg.s)", 1.0 / deg, 0.0),
        ("Pa/rad", "bar/deg", bar / deg, 0.0),
        ("Pa/(rad.s)", "bar/(deg.s)", bar / deg, 0.0),
        ("V/Pa", "V/bar", 1.0 / bar, 0.0),
    ]
}

#[test]
fn every_declared_display_unit_converts_as_its_definition_says() {
    let table = table();
    let mut seen = 0;
    for spec in fmu_packager::all_fmus().unwrap() {
        let id = spec.info.model_identifier;
        for unit in spec.info.units {
            for d in unit.display {
                let Some(&(_, _, factor, offset)) = table.iter().find(|(u, n, _, _)| *u == unit.name && *n == d.name) else {
                    panic!("{id}: {} in {}: not in the table of definitions; add it there from its definition", d.name, unit.name)
                };
                assert!(
                    (d.factor / factor - 1.0).abs() < 1e-12,
                    "{id}: 1 {} = {} {} (the definition gives {factor})",
                    unit.name,
                    d.factor,
                    d.name
                );
                assert_eq!(d.offset, offset, "{id}: the offset of {} in {}", d.name, unit.name);
                seen += 1;
            }
        }
    }
    assert!(seen > 20, "only {seen} display units seen");
}

#[test]
fn a_temperature_reads_in_degrees_celsius() {
    let k = fmi2_schema::units::si::K;
    let c = k.display[0];
    assert_eq!(c.factor * 293.15 + c.offset, 20.0);
    assert_eq!(fmi2_schema::units::display_to_si(20.0, c.factor, c.offset), 293.15);
}
