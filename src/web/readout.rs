//! The readouts beside the animation, for every run shown: time, energy and its change,
//! the measured period against the exact (or predicted) one at the run's current amplitude,
//! and the fastest speed as a fraction of c. Computed at the cursor from the run's recording
//! and its swing log (which sees every step, whatever the recording keeps), so they agree with
//! what the animation shows. One run reads as a list; several as a table, one row per run.

use crate::analysis::reference::{amplitude_from_energy, reference_period};
use crate::experiment::Run;
use crate::trace::Column;

use super::display_units::{significant, Dimension, UnitSystem};

/// One readout, as the page names and labels it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Readout {
    /// Time at the cursor.
    Tau,
    /// Steps up to the cursor.
    Steps,
    /// Energy of the run.
    Energy,
    /// Its change since release (with the relative change when one run is shown).
    EnergyChange,
    /// Its change relative to the release energy.
    RelativeChange,
    /// The last measured period.
    Period,
    /// The exact or predicted period at the current amplitude.
    Exact,
    /// Fastest speed so far.
    MaxSpeed,
}

impl Readout {
    /// Every readout.
    pub const ALL: [Readout; 8] = [
        Readout::Tau,
        Readout::Steps,
        Readout::Energy,
        Readout::EnergyChange,
        Readout::RelativeChange,
        Readout::Period,
        Readout::Exact,
        Readout::MaxSpeed,
    ];

    /// What one run shows, in page order.
    pub const ONE_RUN: [Readout; 7] = [
        Readout::Tau,
        Readout::Steps,
        Readout::Energy,
        Readout::EnergyChange,
        Readout::Period,
        Readout::Exact,
        Readout::MaxSpeed,
    ];

    /// The columns of the table of several runs.
    pub const TABLE: [Readout; 6] = [
        Readout::Tau,
        Readout::EnergyChange,
        Readout::RelativeChange,
        Readout::Period,
        Readout::Exact,
        Readout::MaxSpeed,
    ];

    /// Its name (the page's `data-readout`).
    pub fn name(self) -> &'static str {
        match self {
            Readout::Tau => "tau",
            Readout::Steps => "steps",
            Readout::Energy => "energy",
            Readout::EnergyChange => "denergy",
            Readout::RelativeChange => "drel",
            Readout::Period => "period",
            Readout::Exact => "exact",
            Readout::MaxSpeed => "vmax",
        }
    }

    /// Its label in the list of one run.
    pub fn label(self) -> &'static str {
        match self {
            Readout::Tau => "τ",
            Readout::Steps => "Steps",
            Readout::Energy => "Energy",
            Readout::EnergyChange => "Energy change",
            Readout::RelativeChange => "Relative energy change",
            Readout::Period => "Period, measured",
            Readout::Exact => "Period, exact",
            Readout::MaxSpeed => "Max speed / c",
        }
    }

    /// Its header in the table of several runs (short).
    pub fn header(self) -> &'static str {
        match self {
            Readout::EnergyChange => "ΔE",
            Readout::RelativeChange => "ΔE / E₀",
            Readout::Exact => "Period, exact or predicted",
            Readout::MaxSpeed => "max |v| / c",
            other => other.label(),
        }
    }

    /// What it shows before the first frame.
    pub fn initial(self) -> &'static str {
        match self {
            Readout::Tau | Readout::Steps => "0",
            _ => "–",
        }
    }
}

/// The readouts of one run at the cursor, as texts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunReadouts {
    /// Time at the cursor (the run's end, if it stopped before).
    pub tau: String,
    /// Steps taken up to the cursor.
    pub steps: String,
    /// Energy at the cursor.
    pub energy: String,
    /// E − E₀.
    pub change: String,
    /// (E − E₀) / |E₀|.
    pub relative: String,
    /// The last full period measured before the cursor (or twice the last half period).
    pub period: String,
    /// The exact or predicted period at the current amplitude.
    pub exact: String,
    /// What `exact` is ("exact T₁(a)", "T₂(A), current A", ...).
    pub exact_what: String,
    /// Fastest speed of either mass up to the cursor.
    pub vmax: String,
}

impl RunReadouts {
    /// The text of `r` as the list of one run shows it.
    pub fn listed(&self, r: Readout) -> String {
        match r {
            Readout::EnergyChange if self.relative != "–" => {
                format!("{} ({} relative)", self.change, self.relative)
            }
            Readout::Exact => format!("{} ({})", self.exact, self.exact_what),
            other => self.cell(other),
        }
    }

    /// The text of `r` as the table shows it.
    pub fn cell(&self, r: Readout) -> String {
        match r {
            Readout::Tau => self.tau.clone(),
            Readout::Steps => self.steps.clone(),
            Readout::Energy => self.energy.clone(),
            Readout::EnergyChange => self.change.clone(),
            Readout::RelativeChange => self.relative.clone(),
            Readout::Period => self.period.clone(),
            Readout::Exact => format!("{} ({})", self.exact, self.exact_what),
            Readout::MaxSpeed => self.vmax.clone(),
        }
    }
}

/// Significant digits of a readout.
const DIGITS: usize = 6;

/// A readout's number in `units`: six significant digits, a superscript power of ten outside
/// 10⁻³ to 10⁵ ("2.81735×10⁻⁷", never "2.817e-7"), its SI unit after it, "–" if not finite.
pub fn fmt_sig(v: f64, d: Dimension, units: &UnitSystem) -> String {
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

/// The readouts of `run` at the cursor `tau`, in `units`.
pub fn run_readouts(run: &Run, tau: f64, units: &UnitSystem) -> RunReadouts {
    let t = run.trace();
    let row = run.row_at(tau);
    let energy = t.column(Column::Energy);
    let (e0, e) = (energy[0], energy[row]);
    let at = tau.min(run.tau());
    let time_text = |v: f64| fmt_sig(v, Dimension::Time, units);
    let energy_text = |v: f64| fmt_sig(v, Dimension::Energy, units);
    let swings = run.swings();
    let period = swings.crossing_before(at).map_or("–".to_string(), |c| {
        if c.period.is_finite() {
            time_text(c.period)
        } else if c.half_period.is_finite() {
            format!("{} (twice a half)", time_text(2.0 * c.half_period))
        } else {
            "–".to_string()
        }
    });
    let (exact, what) = reference_period(run.params(), current_amplitude(run, at));
    let vmax = max_speed(run, tau);
    let (tau_text, vmax) = if units.is_si() {
        let speed = units.show(vmax, Dimension::Velocity, 3);
        (time_text(at), format!("{vmax:.4} ({speed})"))
    } else {
        (format!("{at:.3}"), format!("{vmax:.4}"))
    };
    RunReadouts {
        tau: tau_text,
        steps: steps_at(run, row).to_string(),
        energy: energy_text(e),
        change: energy_text(e - e0),
        relative: if e0 != 0.0 {
            signed((e - e0) / e0.abs())
        } else {
            "–".to_string()
        },
        period,
        exact: time_text(exact),
        exact_what: what.to_string(),
        vmax,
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

/// The amplitude the reference period is taken at, at time `tau`: from the energy for the
/// conservative one-mass models (a release with speed swings wider than `a`); for the others,
/// whose amplitude grows, the last turning point before `tau` in the swing log, however long
/// ago (the release amplitude before the first).
fn current_amplitude(run: &Run, tau: f64) -> f64 {
    let p = run.params();
    if let Some(amp) = amplitude_from_energy(p, run.trace().column(Column::Energy)[0]) {
        return amp;
    }
    let swings = run.swings();
    swings
        .turn_before(tau)
        .map_or(0.5 * (p.a - p.release_x2()).abs(), |t| t.amplitude)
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

/// The readouts of every run at the cursor, as the page lays them out: the list of one run,
/// or a table with a row per run.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadoutTable {
    /// The readouts shown, in order.
    pub columns: Vec<Readout>,
    /// One row per run, in the runs' order: the texts of `columns`.
    pub rows: Vec<Vec<String>>,
}

/// The readouts of `runs` at the cursor `tau`, in `units`: the runs shown, then any kept runs
/// (each read as a run is, at the cursor or at its own end if it was kept shorter).
pub fn readout_table(runs: &[&Run], tau: f64, units: &UnitSystem) -> ReadoutTable {
    let columns: Vec<Readout> = if runs.len() == 1 {
        Readout::ONE_RUN.to_vec()
    } else {
        Readout::TABLE.to_vec()
    };
    let rows = runs
        .iter()
        .map(|run| {
            let r = run_readouts(run, tau, units);
            let text = |&c: &Readout| {
                if runs.len() == 1 {
                    r.listed(c)
                } else {
                    r.cell(c)
                }
            };
            columns.iter().map(text).collect()
        })
        .collect();
    ReadoutTable { columns, rows }
}
