//! `report.html` of the study (cosim::report): the identification beside
//! the paper's, the Ziegler–Nichols gains, the black-box loop against its
//! reference, the physical loop's indices, the limit cycles and their
//! detuning, the two-regulator verdict, every plot, the parameters, the
//! FMUs and the command.

use crate::Error;
use crate::campaign::Study;
use crate::paper;
use crate::report;
use cosim::report::{FMU_HEADER, PARAMETER_HEADER, Page, command_line, fmu_rows_of, parameter_rows};
use std::path::Path;

pub fn write(study: &Study, out: &Path, wall: f64, loops: &cosim::hysteresis::Loops) -> Result<std::path::PathBuf, Error> {
    let mut page = Page::new("Takosoglu 2020: the antagonistic pneumatic muscle pair, identified and tuned by Ziegler and Nichols");
    if let Some(setup) = study.setups.first() {
        page.explain_sets(setup)?;
    }
    page.paragraph(&format!("{}. Paper: {}.", study.spec().description, study.spec().paper));
    page.note(&format!("Made by the command {} in {wall:.2} s of wall time, at a 1 ms communication step.", command_line()));

    page.heading("Identification");
    page.paragraph(
        "The paper's experiment: the valve stepped open-loop, the angle recorded, a first-order-plus-dead-time model fitted by the \
         tangent at the inflection point; here also by least squares. The paper applies the Ziegler-Nichols rule for 0.15 < T0/T < 0.6.",
    );
    report::identification(study).put(&mut page);
    page.note(&format!(
        "The paper gives its gain as k = {} without a unit; ours is the angle per valve volt, so its k cell reads n/a rather than \
         setting two incomparable numbers side by side. T, T0 and T0/T compare directly.",
        paper::FOPDT.k
    ));
    page.paragraph(&report::identification_verdict(study));
    for (set, i) in crate::campaign::SETS.iter().zip(&study.identification) {
        if let Some(w) = i.least_squares.bound_warning() {
            page.note(&format!("{set}: {w}."));
        }
    }
    report::ziegler_nichols(study).put(&mut page);

    page.heading("The black-box loop");
    page.paragraph("The PID with the Ziegler-Nichols gains of the paper's model on that model (FirstOrderDeadTime): the loop of the paper's own tuning. The reference row was computed independently when the model was specified.");
    report::blackbox(study).put(&mut page);
    page.paragraph(&report::blackbox_verdict(study));

    page.heading("The physical loop");
    page.paragraph("The controller on the pair (P-CAL) with the gains of the identification above: the 10 deg step and the ramp (0 to 20 deg in 10 s, then held 10 s); the error is the reference minus the angle the sensor reports.");
    report::indices(study).put(&mut page);
    report::true_indices(study).put(&mut page);
    page.note(
        "ISC and the u range are n/a for the two regulators: they command the muscles' pressures, not the valve voltage u, so an \
         integral of (u - 5 V)^2 has nothing to measure there.",
    );
    report::step_response(study).put(&mut page);
    page.paragraph(paper::TABLE4_WHY);
    page.heading("Limit cycles and detuning");
    page.paragraph("Where the Ziegler-Nichols gains make the loop oscillate on the nonlinear pair, the table gives the cycle and the factor on kp that a practitioner lowering the gain by 10 % at a time reaches first without it. P-NOM, whose T0/T lies outside the rule's range, shows why the paper's ratio matters.");
    report::limit_cycles(study).put(&mut page);
    page.heading("Beyond the paper: two pressure regulators");
    page.paragraph("The variant the paper's conclusion proposes, tuned by the same procedure as the valve: an open-loop step of the pressure difference, the tangent model, the rule's PID, and the detuning that ends a limit cycle.");
    report::regulator_tuning(study).put(&mut page);
    page.paragraph(&report::regulators_verdict(study));

    page.heading("Hysteresis of the muscles");
    page.paragraph(&format!(
        "The plant alone on its two regulators (valve = 2), the muscles' pressures cycled slowly in opposition (2.5 bar \
         +- 1 bar, 10 s period): the arm's angle against the pressure difference over the second period, with the \
         muscles' friction off (the named sets) and on (hysteresis = true, the declared F_h0, a_h, delta_h). Width of \
         the loop at mid-stroke: {} deg with the friction, {} deg without; docs/muscle-hysteresis.md gives the model.",
        cosim::format::sig(loops.on.width.to_degrees(), 3),
        cosim::format::sig(loops.off.width.to_degrees(), 3)
    ));

    page.heading("Plots");
    for (file, caption) in [
        ("characteristic.svg", "Blocked-port pressures over the valve voltage (like Fig. 5)"),
        ("identification.svg", "The open-loop step with the tangent construction (like Fig. 7)"),
        ("ramp.svg", "Ramp and hold: angle and error (like Fig. 8)"),
        ("step.svg", "The 10 deg step: P, PI, PID and the two regulators"),
        ("blackbox.svg", "The black-box loop, derivative on the measurement and on the error"),
        ("limit_cycles.svg", "PID at the Ziegler-Nichols gains of each set, and detuned"),
        ("hysteresis.svg", "The muscles' hysteresis loop: phi against p1 - p2 in a slow pressure cycle, friction off and on"),
    ] {
        let path = out.join(file);
        if path.exists() {
            page.svg_file(caption, &path)?;
        }
    }

    page.heading("Parameters");
    let setup = &study.setups[0];
    page.table("plant-parameters", "Plant (P-CAL)", &PARAMETER_HEADER, &parameter_rows(setup, "plant", &[])?);
    page.table(
        "controller-parameters",
        "Controller (defaults; the runs set kp, Ti, Td as above)",
        &PARAMETER_HEADER,
        &parameter_rows(setup, "controller", &[])?,
    );

    page.heading("FMUs");
    let blackbox = crate::blackbox_setup(&setup.dist)?;
    page.table("fmus", "The packaged FMUs of the physical and the black-box loop", &FMU_HEADER, &fmu_rows_of(&[setup, &blackbox]));
    let path = out.join("report.html");
    std::fs::write(&path, page.finish()).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}
