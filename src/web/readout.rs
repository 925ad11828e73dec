//! The readouts beside the animation: time, energy and its change, measured against exact
//! period, the fastest speed as a fraction of c, and the warnings (light speed reached, the
//! retarded time jumping back, a run that had to stop). Computed from the recording up to the
//! cursor, so they agree with what the animation shows.

use crate::analysis::crossings::{envelope, periods};
use crate::analysis::reference::{amplitude_from_energy, reference_period};
use crate::events::summary;
use crate::experiment::Run;
use crate::trace::Column;

use super::display_units::{significant, Dimension, UnitSystem};
use super::recording::{recent_crossings, RECENT_ROWS};

/// The texts of one widget's readouts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Readouts {
    /// Time at the cursor.
    pub tau: String,
    /// Steps taken up to the cursor.
    pub steps: String,
    /// Energy of the main run at the cursor.
    pub energy: String,
    /// Energy change since release (absolute and relative).
    pub denergy: String,
    /// Last full period measured from zero crossings of x1.
    pub period: String,
    /// The exact (or reference) period for this model and amplitude.
    pub exact: String,
    /// Fastest speed of the main run so far, as a fraction of c.
    pub vmax: String,
    /// Warnings, one sentence each; empty when all is well.
    pub warning: String,
}

/// One readout, as the page names and labels it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Readout {
    /// Time at the cursor.
    Tau,
    /// Steps up to the cursor.
    Steps,
    /// Energy of the main run.
    Energy,
    /// Its change since release.
    EnergyChange,
    /// The last measured period.
    Period,
    /// The reference period.
    Exact,
    /// Fastest speed so far.
    MaxSpeed,
    /// The warnings (a paragraph of its own on the page).
    Warning,
}

impl Readout {
    /// Every readout, in page order.
    pub const ALL: [Readout; 8] = [
        Readout::Tau,
        Readout::Steps,
        Readout::Energy,
        Readout::EnergyChange,
        Readout::Period,
        Readout::Exact,
        Readout::MaxSpeed,
        Readout::Warning,
    ];

    /// Its name (the page's `data-readout`).
    pub fn name(self) -> &'static str {
        match self {
            Readout::Tau => "tau",
            Readout::Steps => "steps",
            Readout::Energy => "energy",
            Readout::EnergyChange => "denergy",
            Readout::Period => "period",
            Readout::Exact => "exact",
            Readout::MaxSpeed => "vmax",
            Readout::Warning => "warning",
        }
    }

    /// Its label on the page ("" for the warnings, which speak for themselves).
    pub fn label(self) -> &'static str {
        match self {
            Readout::Tau => "τ",
            Readout::Steps => "Steps",
            Readout::Energy => "Energy",
            Readout::EnergyChange => "Energy change",
            Readout::Period => "Period, measured",
            Readout::Exact => "Period, exact",
            Readout::MaxSpeed => "Max speed / c",
            Readout::Warning => "",
        }
    }

    /// What it shows before the first frame.
    pub fn initial(self) -> &'static str {
        match self {
            Readout::Tau | Readout::Steps => "0",
            Readout::Warning => "",
            _ => "–",
        }
    }
}

impl Readouts {
    /// The text of one readout.
    pub fn text(&self, r: Readout) -> &str {
        match r {
            Readout::Tau => &self.tau,
            Readout::Steps => &self.steps,
            Readout::Energy => &self.energy,
            Readout::EnergyChange => &self.denergy,
            Readout::Period => &self.period,
            Readout::Exact => &self.exact,
            Readout::MaxSpeed => &self.vmax,
            Readout::Warning => &self.warning,
        }
    }
}

/// Significant digits of a readout.
const DIGITS: usize = 6;

/// A readout's number in `units`: six significant digits, a superscript power of ten outside
/// 10⁻³ to 10⁵ ("2.81735×10⁻⁷", never "2.817e-7"), its SI unit after it, "–" if not finite.
fn fmt_sig(v: f64, d: Dimension, units: &UnitSystem) -> String {
    if v.is_finite() {
        units.show(v, d, DIGITS)
    } else {
        "–".to_string()
    }
}

/// A relative change to three significant digits with its sign: "+2.82×10⁻⁷", "−0.125".
fn signed(v: f64) -> String {
    let text = significant(v, 3);
    if v > 0.0 {
        format!("+{text}")
    } else {
        text
    }
}

/// The label of readout `r` in `units`: the nondimensional time τ is t when shown in seconds.
pub fn label_in(r: Readout, units: &UnitSystem) -> &'static str {
    match r {
        Readout::Tau if units.is_si() => "t",
        _ => r.label(),
    }
}

/// Readouts at the cursor `tau` in `units`; the first run is the main one.
pub fn readouts(runs: &[Run], tau: f64, units: &UnitSystem) -> Readouts {
    let Some(main) = runs.first() else {
        return Readouts::default();
    };
    let t = main.trace();
    let row = main.row_at(tau);
    let end = row + 1;
    let energy = t.column(Column::Energy);
    let (e0, e) = (energy[0], energy[row]);
    let energy_text = |v: f64| fmt_sig(v, Dimension::Energy, units);
    let denergy = if e0 != 0.0 {
        let relative = (e - e0) / e0.abs();
        format!("{} ({} relative)", energy_text(e - e0), signed(relative))
    } else {
        energy_text(e - e0)
    };
    let time_text = |v: f64| fmt_sig(v, Dimension::Time, units);
    let crossings = recent_crossings(main, end);
    let period = periods(&crossings)
        .last()
        .map_or("–".to_string(), |p| time_text(p.1));
    let amp = current_amplitude(main, end);
    let (exact, what) = reference_period(main.params(), amp);
    let vmax = max_speed(main, tau);
    let (tau_text, vmax) = if units.is_si() {
        let speed = units.show(vmax, Dimension::Velocity, 3);
        (time_text(tau), format!("{vmax:.4} ({speed})"))
    } else {
        (format!("{tau:.3}"), format!("{vmax:.4}"))
    };
    Readouts {
        tau: tau_text,
        steps: steps_at(main, row).to_string(),
        energy: energy_text(e),
        denergy,
        period,
        exact: format!("{} ({what})", time_text(exact)),
        vmax,
        warning: warnings(runs, tau),
    }
}

/// Steps taken up to recorded row `row`: the head's count at the head, else the row's (a row
/// is recorded every `stride` steps from the release; steps need not be even in time).
fn steps_at(run: &Run, row: usize) -> u64 {
    if row + 1 >= run.trace().len() {
        run.steps()
    } else {
        row as u64 * run.trace().stride()
    }
}

/// The amplitude the reference period is taken at: from the energy for the conservative
/// one-mass models (a release with speed swings wider than `a`), from the last turning point
/// for the delayed models, whose amplitude grows.
fn current_amplitude(run: &Run, end: usize) -> f64 {
    let p = run.params();
    let t = run.trace();
    if let Some(amp) = amplitude_from_energy(p, t.column(Column::Energy)[0]) {
        return amp;
    }
    let start = end.saturating_sub(RECENT_ROWS);
    let (taus, x1, v1) = (
        &t.column(Column::Tau)[start..end],
        &t.column(Column::X1)[start..end],
        &t.column(Column::V1)[start..end],
    );
    envelope(taus, x1, v1).last().map_or(p.a.abs(), |e| e.1)
}

/// Fastest |v| of either mass up to `tau`.
fn max_speed(run: &Run, tau: f64) -> f64 {
    let end = run.row_at(tau) + 1;
    let t = run.trace();
    // At the live end the simulation already keeps the maximum over every step (the trace may
    // be thinned); only a scrubbed or replayed view needs the scan.
    if end >= t.len() {
        return run.max_speed();
    }
    let fold = |c: Column| {
        t.column(c)[..end]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()))
    };
    let m = fold(Column::V1);
    if run.params().is_two_mass() {
        m.max(fold(Column::V2))
    } else {
        m
    }
}

/// One sentence per kind of event up to `tau` (the earliest of each kind, per run, in the
/// words of [`crate::events::Event::sentence`]), each naming its run when several are shown.
fn warnings(runs: &[Run], tau: f64) -> String {
    let named = runs.len() > 1;
    let mut out = Vec::new();
    for run in runs {
        // The first of each kind only: how often it recurred is for the CLI and the index.
        for sentence in summary(run.events(), tau).iter().map(|(e, _)| e.sentence()) {
            if named {
                out.push(format!("⚠ {}: {sentence}", run.spec().label));
            } else {
                out.push(format!("⚠ {sentence}"));
            }
        }
    }
    out.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::settings::Settings;

    #[test]
    fn classical_release_above_one_warns_of_light_speed() {
        let mut s = Settings::new(Chapter::Intro);
        s.set("a", "1.5").expect("a");
        let r = Runner::new(s.runs(), 1000).expect("runner");
        let out = readouts(r.runs(), r.head_tau(), &UnitSystem::Natural);
        assert!(out.warning.contains("light speed"), "{}", out.warning);
        let vmax: f64 = out.vmax.parse().expect("a number");
        assert!(
            (vmax - 1.5).abs() < 1e-3,
            "classical top speed is a: {vmax}"
        );
        assert!(out.exact.starts_with("6.28319"), "{}", out.exact);
    }

    #[test]
    fn measured_period_matches_the_exact_one_in_chapter_one() {
        let r = Runner::new(Settings::new(Chapter::Relativistic).runs(), 3000).expect("runner");
        let out = readouts(r.runs(), r.head_tau(), &UnitSystem::Natural);
        let measured: f64 = out.period.parse().expect("a measured period");
        // T1(1) = 7.38068454944 (docs/physics.md §Relativistic oscillator); leapfrog at dt = 0.01 is well within 1e-3.
        assert!((measured - 7.380_684_549_44).abs() < 1e-3, "{measured}");
        assert!(out.denergy.contains("relative"));
        assert!(out.exact.starts_with("7.38068"), "{}", out.exact);
        assert!(
            out.energy.parse::<f64>().is_ok(),
            "plain digits: {}",
            out.energy
        );
    }

    #[test]
    fn in_si_the_readouts_give_seconds_joules_and_metres_per_second() {
        use crate::analysis::units::SPEED_OF_LIGHT;
        let r = Runner::new(Settings::new(Chapter::Relativistic).runs(), 3000).expect("runner");
        let natural = readouts(r.runs(), r.head_tau(), &UnitSystem::Natural);
        // 4 kg on 1 N/m: t0 = 2 s, so every time doubles; E in units of m c² = 4 c² J.
        let si = UnitSystem::parse("si", "4", "1").expect("SI");
        let out = readouts(r.runs(), r.head_tau(), &si);
        let number = |text: &str, unit: &str| -> f64 {
            let t = text
                .split(" (")
                .next()
                .expect("a value")
                .trim_end_matches(unit)
                .trim();
            match t.split_once("×10") {
                None => t.parse().expect("a number"),
                Some((m, p)) => {
                    let digits: String = p.chars().map(superscript_digit).collect();
                    m.parse::<f64>().expect("a mantissa")
                        * 10f64.powi(digits.parse().expect("a power"))
                }
            }
        };
        let period: f64 = natural.period.parse().expect("a period");
        assert!(out.period.ends_with(" s"), "{}", out.period);
        assert!(
            (number(&out.period, "s") / period - 2.0).abs() < 1e-5,
            "{}",
            out.period
        );
        assert!(
            out.exact.starts_with("14.7614 s ("),
            "2 T1(1) = 14.76137: {}",
            out.exact
        );
        let e: f64 = natural.energy.parse().expect("an energy");
        let joules = number(&out.energy, "J");
        assert!(out.energy.ends_with(" J"), "{}", out.energy);
        assert!((joules / (4.0 * SPEED_OF_LIGHT * SPEED_OF_LIGHT * e) - 1.0).abs() < 1e-5);
        assert!(
            out.vmax.starts_with(&natural.vmax) && out.vmax.ends_with(" m/s)"),
            "{}",
            out.vmax
        );
        assert_eq!(label_in(Readout::Tau, &si), "t");
        assert_eq!(label_in(Readout::Tau, &UnitSystem::Natural), "τ");
    }

    #[test]
    fn a_relative_change_carries_its_sign_and_a_real_power_of_ten() {
        assert_eq!(signed(2.817_35e-7), "+2.82×10⁻⁷");
        assert_eq!(signed(-0.125), "−0.125");
        assert_eq!(signed(0.0), "0.00");
    }

    fn superscript_digit(c: char) -> char {
        match "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c) {
            Some(i) => char::from(b'0' + i as u8),
            None if c == '⁻' => '-',
            None => c,
        }
    }
}
