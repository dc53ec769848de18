//! Published results of Meller et al. 2018 (docs/meller2018.md), the
//! explanations of the deviations, and the prototype tables of the
//! model's first calibration, to print and test against.

/// Table 2 of \[M18\]: rise (0→100 %), delay, settling (5 %), overshoot [%],
/// for PI, PI+FF, PI-P+FF.
pub const TABLE2: [[f64; 4]; 3] = [[0.88, 0.26, 7.52, 22.8], [0.61, 0.13, 7.38, 13.8], [0.27, 0.16, 1.81, 20.3]];

/// The disturbance-rejection row of Table 2 \[M18\]: PI, PI+FF, PI-P+FF.
pub const DISTURBANCE_REJECTION: [&str; 3] = ["fair", "fair", "good"];

/// Text observations of the frequency response [M18 §5.1-5.2, §6].
pub const OBSERVATIONS: [&str; 3] = [
    "PI: -3 dB near 3/8 Hz, about -11 dB at 1 Hz, about 67 deg lag at 1/4 Hz, RMS error quickly over 4 deg",
    "PI+FF: near 0 dB, phase lag almost eliminated, RMS error below 1 deg for most frequencies",
    "PI-P+FF: near 0 dB, slightly closer to 0 dB than PI+FF, RMS error below 1 deg for most frequencies",
];

/// Why the model's step response differs from Table 2 (docs/meller2018.md
/// §7), in the report's words.
pub const DEVIATIONS: [&str; 4] = [
    "Settling times come out shorter than published, PI+FF's most: the rig has hysteresis and creep in the muscles that the model leaves out, so its slow final approach is missing.",
    "PI+FF's rise time depends strongly on the valve's flow limit q_sat, which the paper does not give (4 L/min: 0.58 s; 4.5 L/min: 0.19 s; 15 L/min: 0.11 s with 67 % overshoot).",
    "The cascade's inner gain Kpi and the place where the feedforward enters (Fig. 5) are this project's readings of the paper; they set PI-P+FF's delay and overshoot.",
    "The ideal muscle model gives a narrower pressure swing (p_m/p_s at 1 Hz) than the paper's Fig. 13a suggests; a bladder-elasticity term would raise and widen it.",
];

/// Spec §3.4 prototype (M-CAL, Kpi = 2 V/bar): step rise, delay, settling,
/// overshoot per controller.
pub const PROTOTYPE_STEP: [[f64; 4]; 3] = [[0.85, 0.34, 5.2, 29.3], [0.58, 0.10, 2.9, 13.9], [0.20, 0.11, 0.92, 17.4]];

/// Spec §3.4 prototype frequency response at f = 1/8 … 1 Hz:
/// `[controller][dB, phase, RMS][frequency]`.
pub const PROTOTYPE_BODE: [[[f64; 8]; 3]; 3] = [
    [
        [2.7, 1.4, -3.1, -6.2, -8.4, -10.2, -11.3, -12.1],
        [-15.0, -66.0, -87.0, -94.0, -99.0, -102.0, -105.0, -108.0],
        [1.72, 4.24, 4.20, 4.05, 3.97, 3.92, 3.90, 3.89],
    ],
    [
        [0.5, -0.1, -0.6, -0.7, -0.6, -0.5, -0.3, 0.0],
        [-3.0, -11.0, -10.0, -10.0, -11.0, -12.0, -13.0, -14.0],
        [0.33, 0.68, 0.68, 0.69, 0.71, 0.77, 0.84, 0.93],
    ],
    [
        [0.0, -0.3, -0.5, -0.4, -0.2, 0.1, 0.5, 0.8],
        [-6.0, -9.0, -11.0, -13.0, -14.0, -17.0, -20.0, -23.0],
        [0.38, 0.60, 0.71, 0.80, 0.90, 1.05, 1.27, 1.56],
    ],
];
