//! `report.html` of the study (cosim::report): the torque loop, tracking,
//! the modelling point, the stiffness, every plot, the parameters, the
//! FMUs and the command.

use crate::Error;
use crate::campaign::Study;
use crate::{paper, plots, report};
use cosim::format::fixed;
use cosim::report::{FMU_HEADER, PARAMETER_HEADER, Page, command_line, fmu_rows, parameter_rows};
use cosim::table::Table;
use std::path::Path;

fn find<'a>(tables: &'a [Table], id: &str) -> Option<&'a Table> {
    tables.iter().find(|t| t.id == id)
}

pub fn write(
    study: &Study,
    out: &Path,
    tables: &[Table],
    simulated: f64,
    wall: f64,
    loops: &cosim::hysteresis::Loops,
) -> Result<std::path::PathBuf, Error> {
    let mut page = Page::new("Hildebrandt 2005: a two-axis robot on four pneumatic muscles, cascaded torque control");
    page.explain_sets(&study.tcp)?;
    page.paragraph(&format!(
        "{}. Paper: {}.",
        study.tcp.spec.description,
        // The citation may end in an abbreviation's full stop ("ff.").
        study.tcp.spec.paper.trim_end_matches('.')
    ));
    page.note(&format!(
        "Made by the command {} in {wall:.2} s of wall time ({simulated:.2} s for the runs), at a 1 ms communication step, from the declarations systems/hildebrandt2005.toml and systems/hildebrandt2005-joints.toml.",
        command_line()
    ));
    let put = |page: &mut Page, id: &str| {
        if let Some(t) = find(tables, id) {
            t.put(page);
        }
    };

    page.heading("The torque loop");
    page.paragraph(&format!(
        "The paper designs its torque loop for about {} Hz and neglects the valve's dynamics of about {} Hz. A sine on one joint's reference gives, at rest, a sinusoidal torque demand tau_d; the muscles' torque tau = r (F_a - F_b) follows it through the pressure allocation, the pressure loops (k_p = 2 pi 20 rad/s), the valves and the air. With the joints clamped tau is what a torque sensor on the blocked joint reads; free, the position loop stays closed and the same ratio is taken between the two signals. The last row per joint removes the spool's first-order lag.",
        paper::TORQUE_BANDWIDTH_AIM,
        paper::VALVE_BANDWIDTH
    ));
    put(&mut page, "torque-bandwidth");

    page.heading("Tracking");
    page.paragraph("Joint 2 over 10 deg in 0 to 6 s with joint 1 held, as in the paper's measured plot; the TCP on circles of 5 cm radius at 0.25 and 0.5 Hz around the neutral pose's TCP, and on a straight line of 7.1 cm; all inside the +-15 deg of the joints. Errors are distances of the TCP from its reference and the joints' reference minus angle, from the end of a circle's spin-up on.");
    put(&mut page, "tracking");

    page.heading("The modelling point: a force proportional to the pressure");
    page.paragraph("The paper's argument for its force law F = p A(z) - F(z) is that a force proportional to the pressure misses the pressure-dependent free contraction. The plant and the controller both offer F = p A(z) (force_model = 2). A wrong plant under the paper's controller, the paper's plant under a controller that assumes the simpler law, and both simple (a controller whose model matches) are set against the paper's law in both.");
    put(&mut page, "modelling");

    page.heading("Stiffness");
    page.paragraph("Computed torque settles at M(q)^-1 tau_ext/K_P whatever the mean pressure; the mean pressure shows in the drive's own stiffness, before the position loop answers and when it is opened. Mode 1 chooses the highest mean pressure the bounds allow; mode 2 holds a fixed mean.");
    put(&mut page, "stiffness");
    page.paragraph(&report::stiffness_verdict(study));

    page.heading("Hysteresis of the muscles");
    page.paragraph(&format!(
        "The plant alone, joint 1's two valves cycled slowly in opposition (+-0.1, 4 s period): the torque of its muscles, \
         r (F1 - F2) without the friction, against its angle over the second period, with the muscles' friction off (the \
         named sets) and on (hysteresis = true, the declared F_h0, a_h, delta_h). Width of the loop at mid-stroke: {} N m \
         with the friction, {} N m without; docs/muscle-hysteresis.md gives the model.",
        cosim::format::sig(loops.on.width, 3),
        cosim::format::sig(loops.off.width, 3)
    ));

    page.heading("Plots");
    let own = [("hysteresis.svg", "The muscles' hysteresis loop: tau1 against q1 in a slow valve cycle, friction off and on")];
    for (file, caption) in plots::FILES.iter().chain(&own) {
        let path = out.join(file);
        if path.exists() {
            page.svg_file(caption, &path)?;
        }
    }

    page.heading("Torque loop: every frequency");
    put(&mut page, "torque-frequency-response");

    page.heading("Parameters");
    page.table(
        "plant-parameters",
        "Plant (the runs set force_model, clamp, b_j, tau_v and the start angles as the tables say)",
        &PARAMETER_HEADER,
        &parameter_rows(&study.tcp, "plant", &[])?,
    );
    page.table(
        "controller-parameters",
        "Controller (the runs set mode, p_mean, freeze_at and force_model as the tables say)",
        &PARAMETER_HEADER,
        &parameter_rows(&study.tcp, "controller", &[])?,
    );
    page.paragraph(&format!("K_P = {} 1/s2 (omega_n^2 of the controller's defaults).", fixed(study.k_p, 2)));

    page.heading("FMUs");
    page.table("fmus", "The packaged FMUs", &FMU_HEADER, &fmu_rows(&study.tcp));
    let path = out.join("report.html");
    std::fs::write(&path, page.finish()).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}
