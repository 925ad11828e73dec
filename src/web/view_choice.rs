//! What a link may choose to show of a widget, for compact embeds: which of the chapter's plots
//! (`&plots=position,energy`, in the link's order) and which set of controls (`&controls=basic`:
//! play, reset, the amplitude and the presets). Unknown or repeated plot names are left out,
//! each with a reason the page lists in its note on the link. Plain data, tested natively.

use super::chapter::{Chapter, PlotKind};

/// Every plot kind, in the order the chapters name them.
pub const PLOT_KINDS: [PlotKind; 13] = [
    PlotKind::Position,
    PlotKind::Velocity,
    PlotKind::Energy,
    PlotKind::Phase,
    PlotKind::PeriodAmplitude,
    PlotKind::Envelope,
    PlotKind::Spectrum,
    PlotKind::Delay,
    PlotKind::HalfPeriod,
    PlotKind::Spacetime,
    PlotKind::EnergySplit,
    PlotKind::Growth,
    PlotKind::Xy,
];

/// The set of controls a widget shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ControlSet {
    /// Every control of the chapter.
    #[default]
    Full,
    /// Play, reset, the amplitude and the presets: a widget small enough for a page of notes.
    Basic,
}

impl ControlSet {
    /// Every set, the default first.
    pub const ALL: [ControlSet; 2] = [ControlSet::Full, ControlSet::Basic];

    /// Its name in a link (`controls=basic`).
    pub fn name(self) -> &'static str {
        match self {
            ControlSet::Full => "full",
            ControlSet::Basic => "basic",
        }
    }

    /// The controls it keeps: transport actions (`play`, `reset`, ...) and setting names;
    /// `None` keeps them all.
    pub fn keeps(self) -> Option<&'static [&'static str]> {
        match self {
            ControlSet::Full => None,
            ControlSet::Basic => Some(&["play", "reset", "a", "preset"]),
        }
    }

    /// Whether the control called `name` is shown.
    pub fn shows(self, name: &str) -> bool {
        self.keeps().is_none_or(|k| k.contains(&name))
    }
}

/// A plot name the link gave and the page left out, with why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LeftOut {
    /// The name as the link gave it.
    pub name: String,
    /// Why it was left out (completes "plots = NAME: ...").
    pub reason: String,
}

/// The plots `chapter` shows for a link's `plots` value `text` (names separated by commas),
/// in the link's order, and the names left out. With no known name left, the chapter's own
/// plots are shown.
pub fn choose_plots(chapter: Chapter, text: &str) -> (Vec<PlotKind>, Vec<LeftOut>) {
    let offered = chapter.plots();
    let names: Vec<&str> = offered.iter().map(|k| k.name()).collect();
    let mut chosen = Vec::new();
    let mut left_out = Vec::new();
    let mut leave = |name: &str, reason: String| {
        left_out.push(LeftOut {
            name: name.to_string(),
            reason,
        });
    };
    for name in text.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        match offered.iter().find(|k| k.name() == name) {
            Some(kind) if chosen.contains(kind) => leave(name, "named twice; shown once".into()),
            Some(&kind) => chosen.push(kind),
            None if PLOT_KINDS.iter().any(|k| k.name() == name) => leave(
                name,
                format!("not a plot of this chapter (it has {})", names.join(", ")),
            ),
            None => leave(
                name,
                format!("not a plot name (this chapter has {})", names.join(", ")),
            ),
        }
    }
    if chosen.is_empty() {
        return (offered.to_vec(), left_out);
    }
    (chosen, left_out)
}

/// The link's `plots` value for `shown`: empty when it is the chapter's own list.
pub fn plots_value(chapter: Chapter, shown: &[PlotKind]) -> String {
    if shown == chapter.plots() {
        return String::new();
    }
    let names: Vec<&str> = shown.iter().map(|k| k.name()).collect();
    names.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_chapter_names_only_known_plot_kinds() {
        for c in Chapter::ALL {
            for k in c.plots() {
                assert!(PLOT_KINDS.contains(k), "{c:?} {k:?}");
            }
        }
        let mut names: Vec<&str> = PLOT_KINDS.iter().map(|k| k.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), PLOT_KINDS.len(), "names are distinct");
    }

    #[test]
    fn a_link_chooses_plots_in_its_order_and_unknown_names_are_left_out_with_a_reason() {
        use PlotKind::*;
        let (shown, left) = choose_plots(Chapter::Delayed, "energy, position,nope,position,phase");
        assert_eq!(shown, [Energy, Position]);
        let why: Vec<(&str, &str)> = left
            .iter()
            .map(|l| (l.name.as_str(), l.reason.as_str()))
            .collect();
        assert_eq!(why[0].0, "nope");
        assert!(why[0]
            .1
            .starts_with("not a plot name (this chapter has position, velocity"));
        assert_eq!(why[1], ("position", "named twice; shown once"));
        assert_eq!(why[2].0, "phase");
        assert!(why[2].1.starts_with("not a plot of this chapter"));
        assert_eq!(plots_value(Chapter::Delayed, &shown), "energy,position");
        // Nothing usable: the chapter's own plots, and an empty link value.
        let (all, left) = choose_plots(Chapter::Intro, "zzz");
        assert_eq!(all, Chapter::Intro.plots());
        assert_eq!(left.len(), 1);
        assert_eq!(plots_value(Chapter::Intro, &all), "");
        assert_eq!(choose_plots(Chapter::Intro, "").1, []);
    }

    #[test]
    fn the_basic_controls_are_play_reset_amplitude_and_presets() {
        let basic = ControlSet::Basic;
        for name in ["play", "reset", "a", "preset"] {
            assert!(basic.shows(name), "{name}");
        }
        for name in ["back", "step", "frame", "dt", "v1", "x2", "method", "speed"] {
            assert!(!basic.shows(name), "{name}");
            assert!(ControlSet::Full.shows(name));
        }
        assert_eq!(ControlSet::default(), ControlSet::Full);
    }
}
