//! What a reader should be told about a run: one typed list of events, each with its time (and
//! mass where one is involved), and the one place they are put into words.
//!
//! The simulation raises them while it steps ([`crate::simulation::Simulation::events`]); the
//! page's warnings, `springs simulate`'s note and the figures' index all show
//! [`summary_sentences`]. A new kind of event is one arm of [`EventKind`] and its sentence in
//! [`Event::sentence`].

use crate::order::sort_by_time;

/// Something a reader should be told about a run, when it happened.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// When it happened (interpolated between steps where the crossing of a threshold is).
    pub tau: f64,
    /// The mass it concerns (1 or 2), if it concerns one. For the kinds that always concern
    /// a mass (light speed, a lookback jump), `None` means both at once: [`summary`] merges
    /// the two masses' events of one step into one.
    pub mass: Option<u8>,
    /// What happened.
    pub kind: EventKind,
}

/// Why a retarded time fell behind the last meeting of the masses (the last zero of their
/// separation L + x1 - x2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LookbackCause {
    /// A mass had passed light speed: the retarded time has several values, and the one found
    /// may lie far back. This is the model, not the numerics.
    PastLightSpeed,
    /// No mass at light speed, thesis scheme: its bisection accepts any grid index with
    /// |F| < 10 dt, which can land that far behind.
    ThesisRounding,
    /// No mass at light speed, accurate method: a numerical artefact.
    Numerical,
}

/// The kinds of event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EventKind {
    /// |v| of the mass crossed 1 upwards; `speed` is |v| at the end of that step.
    LightSpeed {
        /// |v| at the end of the step where it happened.
        speed: f64,
    },
    /// A mass of a two-mass model has passed light speed (raised once, at the first time), so
    /// from now on the retarded times need not be unique: tau - s = |x_test - x_source(s)| can
    /// have several roots s once the source has moved faster than the news it sends.
    NotUnique,
    /// The retarded time of the mass jumped behind the last time the separation L + x1 - x2 of
    /// the masses passed zero, the last time they met (for L = 0 and the symmetric release: the
    /// last zero crossing of x1), which sub-light motion cannot do
    /// (docs/physics.md §Retarded time).
    LookbackJump {
        /// The retarded time found.
        retarded_time: f64,
        /// The last zero of the separation L + x1 - x2 before `tau`.
        last_zero: f64,
        /// Why it happened.
        cause: LookbackCause,
    },
    /// A bead of the chain reached light speed (none was at it the step before); the beads
    /// are Newtonian, so the chain is no fair model of a spring from here on.
    BeadLightSpeed {
        /// Which bead (1 ..= N, counted from mass 1).
        bead: usize,
        /// Its |v| at the end of that step.
        speed: f64,
    },
    /// The mass's 1 - |v| fell below [`crate::steppers::dense_step::NEAR_LIGHT_DEFICIT`]
    /// (raised once per mass): its speed is so close to light speed that double precision
    /// hardly tells them apart, and a further rise of its momentum no longer shows in v.
    NearLightSpeed,
    /// A fixed-step run whose turning points (where a velocity changes sign, lasting about
    /// |v|max / |dv/dtau|, 1/(2A) on the relativistic triangle wave) have become shorter than
    /// ten steps (raised once): from here on the step is too coarse for the amplitude.
    StepTooCoarse {
        /// The turning time measured at the turning point.
        turning_time: f64,
        /// The run's fixed step.
        dt: f64,
    },
    /// The adaptive method found no step its error control accepts; the run stopped.
    StepCollapsed,
    /// The retarded-time history reached the most points the core allows; the run stopped.
    HistoryCap {
        /// Points it would have needed.
        points: usize,
    },
    /// The state stopped being finite (the motion ran away); the run stopped.
    NonFinite,
    /// The run reached the cap on its number of steps; the run stopped.
    StepCap {
        /// The cap.
        max: u64,
    },
}

impl Event {
    /// The event, said once, as a plain sentence.
    pub fn sentence(&self) -> String {
        let at = format!("τ = {:.2}", self.tau);
        let mass = self
            .mass
            .map_or("both masses".to_string(), |m| format!("mass {m}"));
        match self.kind {
            EventKind::LightSpeed { .. } => match self.mass {
                Some(m) => format!("Mass {m} reached light speed at {at}."),
                None => format!("Both masses reached light speed at {at}."),
            },
            EventKind::NotUnique => format!(
                "From {at} on, the retarded times need not be unique: a mass has passed light \
                 speed, so the news can arrive from several moments at once."
            ),
            EventKind::LookbackJump {
                retarded_time,
                last_zero,
                cause,
            } => self.lookback_sentence(retarded_time, last_zero, cause),
            EventKind::BeadLightSpeed { bead, .. } => format!(
                "Bead {bead} of the chain reached light speed at {at}: its beads are Newtonian, \
                 so past this the chain is no fair model of a spring."
            ),
            EventKind::NearLightSpeed => format!(
                "At {at} {mass} moved within 1e-15 of light speed: double precision can hardly \
                 tell its speed from c any more, so its further speed-up no longer shows in v."
            ),
            EventKind::StepTooCoarse { turning_time, dt } => format!(
                "At {at} a turning point took only τ = {turning_time:.2e}, under ten steps of \
                 dt = {dt}: the step is now too coarse for this amplitude (the accurate, \
                 adaptive method follows it)."
            ),
            EventKind::StepCollapsed => format!(
                "At {at} the run stopped: the adaptive method found no step it could accept \
                 (the motion is no longer smooth enough to follow)."
            ),
            EventKind::HistoryCap { points } => format!(
                "At {at} the run stopped: the retarded-time history would need {points} points, \
                 more than the core allows (the lookback ran away)."
            ),
            EventKind::NonFinite => format!(
                "At {at} the run stopped: the state became non-finite (the motion ran away)."
            ),
            EventKind::StepCap { max } => {
                format!("At {at} the run stopped: it reached the cap of {max} steps.")
            }
        }
    }

    /// A lookback jump in words: when, whose retarded time, how far back, and why.
    fn lookback_sentence(&self, retarded: f64, last_zero: f64, cause: LookbackCause) -> String {
        let (zero, whose) = match self.mass {
            Some(m) => {
                let (zero, back) = distinct(last_zero, retarded);
                let whose = format!("the retarded time of mass {m} jumped back to τ = {back}");
                (zero, whose)
            }
            None => (
                format!("{last_zero:.2}"),
                "the retarded times of both masses jumped back".to_string(),
            ),
        };
        let when = format!("{:.2}", self.tau);
        let just = if when == format!("{last_zero:.2}") {
            ", just before"
        } else {
            ""
        };
        let head = format!(
            "At τ = {when} {whose}, behind the last moment the masses met \
             (τ = {zero}{just})"
        );
        match cause {
            LookbackCause::PastLightSpeed => format!(
                "{head}: past light speed the delayed model has several retarded times and is \
                 unphysical."
            ),
            LookbackCause::ThesisRounding => format!(
                "{head}, with no mass at light speed: this is the thesis scheme's coarse retarded \
                 time (any grid index with |F| < 10 dt), not the physics; the accurate method does \
                 not do it."
            ),
            LookbackCause::Numerical => format!(
                "{head}, with no mass at light speed: a numerical artefact; try a smaller dt."
            ),
        }
    }

    /// True when `other` is the same kind of event (whatever its time, mass and details).
    pub fn same_kind(&self, other: &Event) -> bool {
        std::mem::discriminant(&self.kind) == std::mem::discriminant(&other.kind)
    }
}

/// `a` and `b` written with two decimals, or with as many more (up to six) as it takes for the
/// two texts to differ, so a sentence never says "τ = 3.64 ... before τ = 3.64".
fn distinct(a: f64, b: f64) -> (String, String) {
    for digits in 2..=6 {
        let (x, y) = (format!("{a:.digits$}"), format!("{b:.digits$}"));
        if x != y || digits == 6 {
            return (x, y);
        }
    }
    unreachable!("the loop returns at 6 digits")
}

/// Whether two events happened in the same step (their times agree to rounding).
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// One event of a list that spans several runs, with the index of the run it belongs to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunEvent {
    /// Which run (an index into the list of runs it was taken from).
    pub run: usize,
    /// The event.
    pub event: Event,
}

/// The first event of each kind up to time `until`, in order of time, each with how many times
/// events of its kind happened up to then. Events of one kind in one step count once, and
/// the two masses' events of one step become one event of both (`mass: None`).
pub fn summary(events: &[Event], until: f64) -> Vec<(Event, usize)> {
    // (first event, occurrences, time of the latest occurrence)
    let mut out: Vec<(Event, usize, f64)> = Vec::new();
    for e in events.iter().filter(|e| e.tau <= until) {
        match out.iter_mut().find(|(first, ..)| first.same_kind(e)) {
            Some((first, count, latest)) => {
                if same_time(first.tau, e.tau) && first.mass.is_some() && first.mass != e.mass {
                    first.mass = None;
                }
                if !same_time(*latest, e.tau) {
                    *count += 1;
                    *latest = e.tau;
                }
                if e.tau < first.tau && !same_time(first.tau, e.tau) {
                    *first = *e;
                }
            }
            None => out.push((*e, 1, e.tau)),
        }
    }
    sort_by_time(&mut out, |e| e.0.tau);
    out.into_iter().map(|(e, count, _)| (e, count)).collect()
}

/// [`summary`] in words: one sentence per kind of event, and how often it happened when more
/// than once.
pub fn summary_sentences(events: &[Event], until: f64) -> Vec<String> {
    summary(events, until)
        .into_iter()
        .map(|(e, count)| counted_sentence(&e, count))
        .collect()
}

/// The sentence of the first event of a kind, and how often its kind happened when more than
/// once (as [`summary`] counts).
pub fn counted_sentence(first: &Event, count: usize) -> String {
    match count {
        1 => first.sentence(),
        n => format!("{} This happened {n} times.", first.sentence()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(tau: f64, mass: Option<u8>, kind: EventKind) -> Event {
        Event { tau, mass, kind }
    }

    #[test]
    fn sentences_are_one_line_with_tau_and_mass() {
        let light = at(48.5242, Some(1), EventKind::LightSpeed { speed: 1.001 });
        assert_eq!(light.sentence(), "Mass 1 reached light speed at τ = 48.52.");
        let jump = EventKind::LookbackJump {
            retarded_time: 40.0,
            last_zero: 47.9,
            cause: LookbackCause::PastLightSpeed,
        };
        let s = at(48.875, Some(2), jump).sentence();
        assert!(
            s.starts_with("At τ = 48.88 the retarded time of mass 2 jumped back to τ = 40.00"),
            "{s}"
        );
        assert!(s.contains("(τ = 47.90)") && s.contains("unphysical"), "{s}");
        // Issue 9: a lookback in the step of the zero crossing does not read "at τ = 3.64 ...
        // behind τ = 3.64": the times get the digits that tell them apart.
        let close = EventKind::LookbackJump {
            retarded_time: 3.6381,
            last_zero: 3.6412,
            cause: LookbackCause::ThesisRounding,
        };
        let s = at(3.6415, Some(1), close).sentence();
        assert!(
            s.contains("jumped back to τ = 3.638,") && s.contains("(τ = 3.641, just before)"),
            "{s}"
        );
        assert_eq!(
            at(2.0, None, EventKind::LightSpeed { speed: 1.0 }).sentence(),
            "Both masses reached light speed at τ = 2.00."
        );
        for kind in [
            EventKind::NotUnique,
            EventKind::BeadLightSpeed {
                bead: 7,
                speed: 1.2,
            },
            EventKind::HistoryCap { points: 1 << 22 },
            EventKind::NearLightSpeed,
            EventKind::StepTooCoarse {
                turning_time: 0.004,
                dt: 0.001,
            },
            EventKind::StepCollapsed,
            EventKind::NonFinite,
            EventKind::StepCap { max: 100 },
        ] {
            let s = at(3.0, None, kind).sentence();
            assert!(
                s.contains("τ = 3.00") && !s.contains('\n') && s.ends_with('.'),
                "{s}"
            );
        }
    }

    #[test]
    fn the_summary_keeps_the_first_of_each_kind_up_to_a_time_and_counts_them() {
        let jump = |tau| {
            let kind = EventKind::LookbackJump {
                retarded_time: 0.0,
                last_zero: 1.0,
                cause: LookbackCause::Numerical,
            };
            at(tau, Some(1), kind)
        };
        let light = at(2.0, Some(2), EventKind::LightSpeed { speed: 1.0 });
        let events = [jump(3.0), light, jump(4.0), jump(9.0)];
        let s = summary(&events, 5.0);
        assert_eq!(s, vec![(light, 1), (jump(3.0), 2)]);
        let words = summary_sentences(&events, f64::INFINITY);
        assert_eq!(words.len(), 2);
        assert!(words[1].ends_with("This happened 3 times."), "{}", words[1]);
        assert!(summary(&events, 1.0).is_empty());
    }

    #[test]
    fn both_masses_in_one_step_are_one_event_of_both() {
        let light = |tau, m| at(tau, Some(m), EventKind::LightSpeed { speed: 1.0 });
        let s = summary(&[light(5.0, 1), light(5.0, 2), light(9.0, 1)], 10.0);
        assert_eq!(s.len(), 1);
        assert_eq!(
            (s[0].0.mass, s[0].1),
            (None, 2),
            "both at 5, once more at 9"
        );
        let s = summary(&[light(5.0, 1), light(7.0, 2)], 10.0);
        assert_eq!(
            (s[0].0.mass, s[0].1),
            (Some(1), 2),
            "different steps stay apart"
        );
    }
}
