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

/// How one of the paper's statements on a frequency response is checked
/// on ours. Phase lag is minus the phase, in degrees.
#[derive(Clone, Copy, Debug)]
pub enum Check {
    /// The -3 dB crossing (magnitude interpolated linearly in frequency)
    /// lies in [lo, hi] Hz.
    Crossing { lo: f64, hi: f64 },
    /// The magnitude at `hz` is `db` within `tol` dB.
    MagnitudeAt { hz: f64, db: f64, tol: f64 },
    /// The phase lag at `hz` is `deg` within `tol` degrees.
    LagAt { hz: f64, deg: f64, tol: f64 },
    /// The RMS error exceeds `deg` at some frequency up to `hz`.
    RmsAboveBy { hz: f64, deg: f64 },
    /// |magnitude| is at most `tol` dB at every frequency.
    NearZeroDb { tol: f64 },
    /// The phase lag is below `deg` at every frequency.
    LagBelow { deg: f64 },
    /// The RMS error is below `deg` at more than half of the frequencies.
    RmsBelowMost { deg: f64 },
    /// The mean |magnitude| is below that of controller `other` (0 PI,
    /// 1 PI+FF, 2 PI-P+FF).
    CloserToZeroDbThan { other: usize },
}

/// One statement of [M18 §5.1-5.2] about controller `controller` (0 PI, 1
/// PI+FF, 2 PI-P+FF), with this project's reading of its "about" and
/// "near" (`criterion`).
#[derive(Clone, Copy, Debug)]
pub struct Claim {
    pub controller: usize,
    pub statement: &'static str,
    pub criterion: &'static str,
    pub check: Check,
}

/// The statements of [`OBSERVATIONS`], one claim each.
pub const CLAIMS: [Claim; 10] = [
    Claim {
        controller: 0,
        statement: "-3 dB near 3/8 Hz",
        criterion: "-3 dB crossing in 1/4 ... 1/2 Hz",
        check: Check::Crossing { lo: 0.25, hi: 0.5 },
    },
    Claim {
        controller: 0,
        statement: "about -11 dB at 1 Hz",
        criterion: "-11 +- 3 dB at 1 Hz",
        check: Check::MagnitudeAt { hz: 1.0, db: -11.0, tol: 3.0 },
    },
    Claim {
        controller: 0,
        statement: "about 67 deg lag at 1/4 Hz",
        criterion: "67 +- 15 deg lag at 1/4 Hz",
        check: Check::LagAt { hz: 0.25, deg: 67.0, tol: 15.0 },
    },
    Claim {
        controller: 0,
        statement: "RMS error quickly over 4 deg",
        criterion: "RMS error > 4 deg at some frequency up to 1 Hz",
        check: Check::RmsAboveBy { hz: 1.0, deg: 4.0 },
    },
    Claim {
        controller: 1,
        statement: "near 0 dB",
        criterion: "|magnitude| <= 3 dB at every frequency",
        check: Check::NearZeroDb { tol: 3.0 },
    },
    Claim {
        controller: 1,
        statement: "phase lag almost eliminated",
        criterion: "lag < 20 deg at every frequency",
        check: Check::LagBelow { deg: 20.0 },
    },
    Claim {
        controller: 1,
        statement: "RMS error below 1 deg for most frequencies",
        criterion: "RMS error < 1 deg at more than half of them",
        check: Check::RmsBelowMost { deg: 1.0 },
    },
    Claim {
        controller: 2,
        statement: "near 0 dB",
        criterion: "|magnitude| <= 3 dB at every frequency",
        check: Check::NearZeroDb { tol: 3.0 },
    },
    Claim {
        controller: 2,
        statement: "slightly closer to 0 dB than PI+FF",
        criterion: "mean |magnitude| below PI+FF's",
        check: Check::CloserToZeroDbThan { other: 1 },
    },
    Claim {
        controller: 2,
        statement: "RMS error below 1 deg for most frequencies",
        criterion: "RMS error < 1 deg at more than half of them",
        check: Check::RmsBelowMost { deg: 1.0 },
    },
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
