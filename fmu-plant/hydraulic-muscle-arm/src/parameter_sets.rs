//! The two named parameter sets of docs/meller2018.md, shipped as SSP
//! parameter files (.ssv) by the packager. Each lists every physical
//! parameter (from the declaration of `hydraulics`) and the integrator, so
//! that applying one after the other gives exactly that set.

use fmi2_slave::ParameterSet;
use hydraulics::PlantParameters;
use parameters::Declared;

/// M-STIFF: the paper's own physical assumptions (stiff oil). Stiff: the
/// set selects the Rosenbrock integrator.
pub const M_STIFF: ParameterSet = ParameterSet {
    name: "M-STIFF",
    gloss: "Meller 2018 with the paper's own physical assumptions (stiff oil), a what-if case",
    description: "Stiff oil, the paper's physical assumptions (docs/meller2018.md section 5): beta_e = 1 GPa, b_v = 0.5 N m s/rad, \
                  q_sat = 15.1 L/min (HPU rating), tau_c = 0; integrated with RODAS (solver = 2). A what-if case.",
    physics: || PlantParameters::M_STIFF.values(),
    more: &[("solver", 2.0)],
};

/// M-CAL: the calibrated nominal set (the defaults).
pub const M_CAL: ParameterSet = ParameterSet {
    name: "M-CAL",
    gloss: "Meller 2018, calibrated to reproduce the paper's results (the plant's defaults)",
    description: "Calibrated nominal set (docs/meller2018.md section 5), the FMU's defaults: reproduces the published behaviour.",
    physics: || PlantParameters::M_CAL.values(),
    more: &[("solver", 1.0)],
};

pub const SETS: &[ParameterSet] = &[M_CAL, M_STIFF];
