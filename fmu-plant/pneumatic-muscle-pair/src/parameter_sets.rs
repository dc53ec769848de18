//! The two named parameter sets of docs/takosoglu2020.md, shipped as SSP
//! parameter files (.ssv) by the packager. Both list every physical
//! parameter (the declaration of `muscle-pair`), so that applying one
//! after the other gives exactly that set.

use fmi2_slave::ParameterSet;
use muscle_pair::PairParameters;
use parameters::Declared;

/// P-NOM: the proposed physical plant, every calibration element neutral
/// (no line, no sensor filter, no dead band, null gain 1).
pub const P_NOM: ParameterSet = ParameterSet {
    name: "P-NOM",
    gloss: "Takosoglu 2020, the nominal physical plant with every calibration element neutral",
    description: "The proposed physical plant with every calibration element neutral: no lines, no sensor filter, \
                  no dead band, valve null gain 1, V_d = 20 ml, b_v = 0.5 N m s/rad.",
    physics: || PairParameters::P_NOM.values(),
    more: &[],
};

/// P-CAL: the calibrated set (the defaults), listed explicitly so that a
/// master can return to it after applying P-NOM.
pub const P_CAL: ParameterSet = ParameterSet {
    name: "P-CAL",
    gloss: "Takosoglu 2020, calibrated to reproduce the paper's responses (the plant's defaults)",
    description: "Calibrated set, the FMU's defaults: lines, valve null gain, sensor filter and damping chosen so \
                  that the open-loop 5.0 -> 4.9 V step identifies as the paper's T = 0.64 s, T0 = 0.11 s.",
    physics: || PairParameters::P_CAL.values(),
    more: &[],
};

pub const SETS: &[ParameterSet] = &[P_CAL, P_NOM];
