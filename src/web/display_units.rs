//! How the page shows quantities: nondimensionally (c = m = k = 1, docs/physics.md §Units) or in
//! SI for a chosen mass and spring constant (1 kg and 1 N/m by default, with the real c), so a
//! reader can see what an amplitude of 1 means in metres. The conversion factors are the core's
//! (`analysis::units`); this file only picks them per kind of quantity and writes the units.

use crate::analysis::units::Units;
use crate::charts::{scientific, MINUS};
use crate::error::SpringsError;
use crate::number::parse_decimal;

/// What kind of quantity a number is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dimension {
    /// A time τ (seconds in SI).
    Time,
    /// A time shown as the distance light covers in it, c τ (metres in SI): the spacetime
    /// diagram's time axis, so that light stays at 45°.
    LightTime,
    /// A position x (metres).
    Length,
    /// A velocity as a fraction of c (m/s).
    Velocity,
    /// A momentum (kg m/s).
    Momentum,
    /// An energy in units of m c² (joules).
    Energy,
    /// A frequency in cycles per unit τ (hertz).
    Frequency,
    /// A ratio or a count: the same in every system.
    Ratio,
}

/// The system the page shows quantities in.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum UnitSystem {
    /// Nondimensional: the core's own numbers.
    #[default]
    Natural,
    /// SI for the given mass and spring constant.
    Si(Units),
}

impl UnitSystem {
    /// The names the `units` setting takes.
    pub const NAMES: [&'static str; 2] = ["natural", "si"];

    /// The system called `name` ("natural" or "si") for a mass of `mass` kg on a spring of `k`
    /// N/m, both as typed (ignored for "natural"; empty means 1). A bad value is an error
    /// naming it and saying what is allowed.
    pub fn parse(name: &str, mass: &str, k: &str) -> Result<UnitSystem, SpringsError> {
        let number = |what: &'static str, text: &str| -> Result<f64, SpringsError> {
            if text.trim().is_empty() {
                return Ok(1.0);
            }
            parse_decimal(text).map_err(|e| {
                SpringsError::invalid(what, text, format!("{}; {}", e.reason(), POSITIVE))
            })
        };
        match name.trim() {
            "natural" => Ok(UnitSystem::Natural),
            "si" => Ok(UnitSystem::Si(Units::new(
                number("mass", mass)?,
                number("k", k)?,
            )?)),
            other => Err(SpringsError::invalid(
                "units",
                other,
                format!("must be one of {}", UnitSystem::NAMES.join(", ")),
            )),
        }
    }

    /// What a nondimensional value of kind `d` is multiplied by to show it.
    pub fn factor(&self, d: Dimension) -> f64 {
        let UnitSystem::Si(u) = self else {
            return 1.0;
        };
        match d {
            Dimension::Time => u.time_scale(),
            Dimension::LightTime | Dimension::Length => u.length_scale(),
            Dimension::Velocity => u.velocity_to_si(1.0),
            Dimension::Momentum => u.momentum_scale(),
            Dimension::Energy => u.energy_scale(),
            Dimension::Frequency => u.frequency_to_si(1.0),
            Dimension::Ratio => 1.0,
        }
    }

    /// The unit written after a value of kind `d` ("" when nondimensional).
    pub fn unit(&self, d: Dimension) -> &'static str {
        if *self == UnitSystem::Natural {
            return "";
        }
        match d {
            Dimension::Time => "s",
            Dimension::LightTime | Dimension::Length => "m",
            Dimension::Velocity => "m/s",
            Dimension::Momentum => "kg m/s",
            Dimension::Energy => "J",
            Dimension::Frequency => "Hz",
            Dimension::Ratio => "",
        }
    }

    /// True for SI.
    pub fn is_si(&self) -> bool {
        matches!(self, UnitSystem::Si(_))
    }

    /// A nondimensional `value` of kind `d` as text with its unit, to `digits` significant
    /// digits: "0.12346", "3.701×10⁸ m".
    pub fn show(&self, value: f64, d: Dimension, digits: usize) -> String {
        let v = value * self.factor(d);
        let number = significant(v, digits);
        match self.unit(d) {
            "" => number,
            unit => format!("{number} {unit}"),
        }
    }

    /// An axis title in this system: unchanged when nondimensional; in SI the nondimensional
    /// time τ becomes t, "v / c" becomes v, and the unit is added in brackets.
    pub fn axis_title(&self, title: &str, d: Dimension) -> String {
        let unit = self.unit(d);
        if unit.is_empty() {
            return title.to_string();
        }
        let mut t = title.replace(" / c", "").replace('τ', "t");
        if d == Dimension::LightTime {
            t = t.replace("time t", "time c t");
        }
        format!("{t} ({unit})")
    }
}

/// A value read off an axis titled `title`, as a crosshair shows it: the axis's symbol (the
/// title's last word), the value and the unit an SI title carries (see
/// [`UnitSystem::axis_title`]): "τ = 1.25" for "time τ", "t = 1.25 s" for "time t (s)". A
/// title with other brackets is kept whole.
pub fn reading(title: &str, value: &str) -> String {
    let (name, unit) = match split_unit(title) {
        Some((name, unit)) => (name, format!(" {unit}")),
        None => (title, String::new()),
    };
    let symbol = if name.contains('(') {
        name
    } else {
        name.rsplit(' ').next().unwrap_or(name)
    };
    format!("{symbol} = {value}{unit}")
}

/// `value` followed by the unit of the axis titled `title`, if it has one ("0.5 m").
pub fn with_unit(title: &str, value: &str) -> String {
    match split_unit(title) {
        Some((_, unit)) => format!("{value} {unit}"),
        None => value.to_string(),
    }
}

/// "name (unit)" split in two; `None` for a title without one of the SI units the axes use
/// ("power (peak = 1)" keeps its brackets).
fn split_unit(title: &str) -> Option<(&str, &str)> {
    const UNITS: [&str; 6] = ["s", "m", "m/s", "kg m/s", "J", "Hz"];
    title
        .strip_suffix(')')
        .and_then(|t| t.rsplit_once(" ("))
        .filter(|(_, unit)| UNITS.contains(unit))
}

/// What the mass and the spring constant must be.
const POSITIVE: &str = "must be a finite number > 0";

/// `v` to `digits` significant digits: fixed notation between 10⁻³ and 10⁵, else scientific
/// with a superscript power; the minus sign is U+2212.
pub fn significant(v: f64, digits: usize) -> String {
    let digits = digits.clamp(1, 17);
    if !v.is_finite() || (v != 0.0 && !(1e-3..1e5).contains(&v.abs())) {
        return scientific(v, digits - 1);
    }
    let magnitude = if v == 0.0 {
        0
    } else {
        v.abs().log10().floor() as i64
    };
    let decimals = (digits as i64 - 1 - magnitude).max(0) as usize;
    format!("{v:.decimals$}").replace('-', &MINUS.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reading_names_the_axis_and_puts_its_unit_after_the_number() {
        let si = UnitSystem::Si(Units::default());
        let time = si.axis_title("τ", Dimension::Time);
        assert_eq!(reading(&time, "1.25"), "t = 1.25 s");
        assert_eq!(
            reading(&si.axis_title("time τ", Dimension::Time), "2"),
            "t = 2 s"
        );
        assert_eq!(reading("time τ", "2"), "τ = 2");
        assert_eq!(reading("τ", "1.25"), "τ = 1.25");
        let natural = UnitSystem::Natural.axis_title("τ", Dimension::Time);
        assert_eq!(reading(&natural, "3"), "τ = 3");
        // A title whose brackets are part of its name, not a unit.
        assert_eq!(reading("x1 (m)", "0.5"), "x1 = 0.5 m");
        assert_eq!(reading("f()", "2"), "f() = 2");
        assert_eq!(with_unit("x1 (m)", "0.5"), "0.5 m");
        assert_eq!(with_unit("(E − E₀) / E₀", "0.5"), "0.5");
        assert_eq!(with_unit("power (peak = 1)", "0.5"), "0.5");
        assert_eq!(reading("power (peak = 1)", "2"), "power (peak = 1) = 2");
        // Every unit an SI axis can carry is recognised.
        for d in [
            Dimension::Time,
            Dimension::Length,
            Dimension::Velocity,
            Dimension::Momentum,
        ] {
            let title = si.axis_title("q", d);
            assert_eq!(
                with_unit(&title, "1"),
                format!("1 {}", si.unit(d)),
                "{title}"
            );
        }
        for d in [
            Dimension::Energy,
            Dimension::Frequency,
            Dimension::LightTime,
        ] {
            let title = si.axis_title("q", d);
            assert_eq!(
                with_unit(&title, "1"),
                format!("1 {}", si.unit(d)),
                "{title}"
            );
        }
    }
    use crate::analysis::units::SPEED_OF_LIGHT;

    fn si(mass: f64, k: f64) -> UnitSystem {
        UnitSystem::Si(Units::new(mass, k).expect("valid units"))
    }

    #[test]
    fn an_amplitude_of_one_is_the_distance_light_covers_in_t0() {
        // 1 kg on 1 N/m: t0 = 1 s, so a = 1 is c × 1 s.
        let units = si(1.0, 1.0);
        assert_eq!(units.factor(Dimension::Length), SPEED_OF_LIGHT);
        assert_eq!(units.show(1.0, Dimension::Length, 4), "2.998×10⁸ m");
        // 4 kg on 1 N/m: t0 = 2 s; the classical period 2π is 4π s.
        let heavy = si(4.0, 1.0);
        assert_eq!(
            heavy.show(2.0 * std::f64::consts::PI, Dimension::Time, 5),
            "12.566 s"
        );
        assert_eq!(heavy.show(0.5, Dimension::Velocity, 3), "1.50×10⁸ m/s");
        // E = a²/2 m c² for the classical release a = 1 at 4 kg.
        let joules = 0.5 * 4.0 * SPEED_OF_LIGHT * SPEED_OF_LIGHT;
        assert!((heavy.factor(Dimension::Energy) * 0.5 / joules - 1.0).abs() < 1e-15);
        assert_eq!(heavy.factor(Dimension::Ratio), 1.0);
        assert_eq!(
            heavy.factor(Dimension::LightTime),
            heavy.factor(Dimension::Length)
        );
    }

    #[test]
    fn natural_units_leave_values_and_titles_alone() {
        let n = UnitSystem::Natural;
        for d in [Dimension::Time, Dimension::Energy, Dimension::Length] {
            assert_eq!(n.factor(d), 1.0);
            assert_eq!(n.unit(d), "");
        }
        assert_eq!(n.show(0.123_456, Dimension::Length, 5), "0.12346");
        assert_eq!(n.axis_title("time τ", Dimension::Time), "time τ");
        assert!(!n.is_si() && si(1.0, 1.0).is_si());
    }

    #[test]
    fn si_titles_name_t_and_the_unit() {
        let u = si(1.0, 1.0);
        assert_eq!(u.axis_title("time τ", Dimension::Time), "time t (s)");
        assert_eq!(
            u.axis_title("velocity v / c", Dimension::Velocity),
            "velocity v (m/s)"
        );
        assert_eq!(
            u.axis_title("position x", Dimension::Length),
            "position x (m)"
        );
        assert_eq!(u.axis_title("time τ", Dimension::LightTime), "time c t (m)");
        assert_eq!(
            u.axis_title("(E − E₀) / E₀", Dimension::Ratio),
            "(E − E₀) / E₀"
        );
    }

    #[test]
    fn a_system_is_parsed_from_its_name_and_the_values_as_typed() {
        assert_eq!(
            UnitSystem::parse("natural", "abc", ""),
            Ok(UnitSystem::Natural)
        );
        assert_eq!(UnitSystem::parse("si", "", " "), Ok(si(1.0, 1.0)));
        assert_eq!(UnitSystem::parse("si", "0,25", "4"), Ok(si(0.25, 4.0)));
        let cases = [
            ("si", "0", "1", "mass"),
            ("si", "1", "-2", "k"),
            ("si", "heavy", "1", "mass"),
            ("si", "1", "NaN", "k"),
            ("imperial", "1", "1", "natural, si"),
        ];
        for (name, mass, k, said) in cases {
            let err = UnitSystem::parse(name, mass, k)
                .expect_err(mass)
                .to_string();
            assert!(err.contains(said), "{name} {mass} {k}: {err}");
            assert!(!err.contains('\n'), "one line: {err}");
        }
        let err = UnitSystem::parse("si", "heavy", "1")
            .expect_err("a word")
            .to_string();
        assert!(err.contains("> 0"), "says what is allowed: {err}");
    }

    #[test]
    fn significant_digits_read_as_a_person_writes_them() {
        assert_eq!(significant(0.0, 4), "0.000");
        assert_eq!(significant(-1.5, 3), "−1.50");
        assert_eq!(significant(12345.0, 3), "12345");
        assert_eq!(significant(1.0e-4, 3), "1.00×10⁻⁴");
        assert_eq!(significant(4.5e14, 2), "4.5×10¹⁴");
        assert_eq!(significant(f64::NAN, 3), "NaN");
    }
}
