//! The widget's state in one snapshot, taken from the settings and the runner on every change
//! and frame: whether it plays or has ended (so what the play button does), the cursor and its
//! place in the recording, every setting's value, the presets and which is loaded, the note,
//! the runs shown (labels, colours, dashes), their readouts and their events up to the cursor.
//! The page draws every control, label and readout from it (`to_json`, read by `www/`), so no
//! control keeps a state of its own that could disagree with the runs.

use crate::charts::Theme;
use crate::experiment::Experiment;
use crate::number::compact;
use crate::params::Method;

use super::description::chapter_settings;
use super::display_units::UnitSystem;
use super::event_list::listed;
use super::json::{array, boolean, number, object, text};
use super::readout::{readout_table, Readout, ReadoutTable};
use super::runner::{uneven, Runner};
use super::settings::Settings;

/// What pressing the play button does, which is also its label.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlayAction {
    /// Plays on from the cursor.
    Play,
    /// Pauses.
    Pause,
    /// Plays the finished run again from its start.
    Replay,
}

impl PlayAction {
    /// The button's label.
    pub fn label(self) -> &'static str {
        match self {
            PlayAction::Play => "Play",
            PlayAction::Pause => "Pause",
            PlayAction::Replay => "Replay",
        }
    }
}

/// One preset button: a table experiment run with one method.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetButton {
    /// The preset's id (`fig2.2`).
    pub id: &'static str,
    /// Its visible label.
    pub label: String,
    /// Its full name for assistive technology.
    pub name: String,
    /// The method it loads the preset with.
    pub method: Method,
    /// Whether this preset with this method is what runs now.
    pub pressed: bool,
}

/// One run as the legend, the readouts and the CSV menu name it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunKey {
    /// Its label.
    pub label: String,
    /// Its palette colour (the plots' index) and that colour as CSS.
    pub colour: usize,
    /// The colour as CSS (`#0072b2`).
    pub css: String,
    /// Drawn dashed (a comparison run).
    pub dashed: bool,
    /// Its release: where mass 1 starts (a) and, for the two-mass models, mass 2 (the first row
    /// of its CSV).
    pub a: f64,
    /// Where mass 2 starts (the two-mass models only).
    pub x2: Option<f64>,
}

/// One event listed at the cursor.
#[derive(Debug, Clone, PartialEq)]
pub struct EventItem {
    /// The run it happened in.
    pub run: usize,
    /// When.
    pub tau: f64,
    /// The core's sentence for it.
    pub text: String,
}

/// A release being set by hand on the scene: the setting dragged, what the page says of it
/// (beside that setting's field) and whether the value reached can be released.
#[derive(Debug, Clone, PartialEq)]
pub struct DragNote {
    /// The setting the drag changes (`a`, `x2`, `v1`, `v2`).
    pub setting: &'static str,
    /// Why the drag stopped at a limit, or why the value reached cannot be released; or "".
    pub message: String,
    /// Whether ending the drag here starts a run.
    pub releasable: bool,
}

/// Everything the page shows of one widget.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// Playback is on.
    pub playing: bool,
    /// Nothing is left to play: pressing play replays.
    pub ended: bool,
    /// The cursor's time.
    pub tau: f64,
    /// The cursor's row in the recording, and the rows recorded (the scrub thumb's place).
    pub row: usize,
    /// Rows recorded.
    pub rows: usize,
    /// The cursor's time as a fraction of the recording (0 at the release, 1 at its head):
    /// the scrub slider's place, in time, whatever the steps.
    pub position: f64,
    /// What the Step button does now.
    pub step_title: &'static str,
    /// How far the figure being computed has got (0..1), while it is.
    pub computing: Option<f64>,
    /// What is being computed, in words ("figure 3.2", "the run").
    pub computing_what: String,
    /// The time the figure being computed runs to.
    pub computing_end: f64,
    /// Where its computation was cut short, if it took too long.
    pub cut: Option<f64>,
    /// Every setting of the chapter and its text (presets excepted).
    pub values: Vec<(&'static str, String)>,
    /// The playback speed in words ("2 τ per second").
    pub speed_text: String,
    /// The loaded preset's id, or "".
    pub preset: &'static str,
    /// The chapter's preset buttons.
    pub presets: Vec<PresetButton>,
    /// What the reader should know about the loaded preset and the method shown, or "".
    pub note: String,
    /// The runs shown, main run first.
    pub runs: Vec<RunKey>,
    /// Their readouts at the cursor.
    pub readouts: ReadoutTable,
    /// Their events up to the cursor, by time.
    pub events: Vec<EventItem>,
    /// The readouts are in SI units (time t in seconds, not τ).
    pub units_si: bool,
    /// A release being set by hand (its value is in `values`), if any.
    pub drag: Option<DragNote>,
    /// The graph's quantities across and up, by name (its menus show them), if it has one.
    pub xy: Option<[&'static str; 2]>,
    /// The kept runs, keyed as runs are (set by the widget, which owns them: `kept_runs.rs`).
    pub kept: Vec<RunKey>,
}

/// The scrub slider's range: its value is the cursor's time in this many parts of the
/// recording (fine enough for a pixel of any slider).
pub const SCRUB_TICKS: u32 = 10_000;

/// The scrub slider's value at `position` (0..1) of the recording.
pub fn scrub_value(position: f64) -> u32 {
    (position.clamp(0.0, 1.0) * f64::from(SCRUB_TICKS)).round() as u32
}

/// What the Step button does: live, one step of the main run (uneven with the adaptive method),
/// else one recorded row.
fn step_title(runner: &Runner) -> &'static str {
    match runner.runs().first() {
        Some(run) if uneven(run) => {
            "One accepted step of the adaptive method: its length varies (Right arrow)"
        }
        _ => "One physics step of dτ (Right arrow)",
    }
}

/// Palette colour `colour` of `theme` as CSS (the kept runs' grey for `GHOST_COLOUR`).
pub fn css(theme: &Theme, colour: usize) -> String {
    let c = theme.colour(colour);
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// The buttons of a chapter's presets: each preset with the method the page runs it with,
/// and, where the thesis used another, a companion button with the thesis's own.
fn preset_buttons(settings: &Settings) -> Vec<PresetButton> {
    let now = settings.preset.map(|p| p.id);
    let method = settings.params.method;
    let button = |e: &'static Experiment, m: Method, label: String, name: String| PresetButton {
        id: e.id,
        label,
        name,
        method: m,
        pressed: now == Some(e.id) && method == m,
    };
    let mut out = Vec::new();
    for e in settings.chapter.presets() {
        let Some(page) = e.page else { continue };
        let main = e.button_label();
        out.push(button(e, page.method, main.clone(), main.clone()));
        if e.thesis_method == Some(Method::Thesis) && page.method != Method::Thesis {
            let name = format!("{main} with the thesis's scheme");
            out.push(button(
                e,
                Method::Thesis,
                "with the thesis's scheme".into(),
                name,
            ));
        }
    }
    out
}

impl Snapshot {
    /// The state of a widget with `settings` whose runs are `runner`'s, its run colours those
    /// of `theme` (the canvases').
    pub fn take(
        settings: &Settings,
        runner: &Runner,
        theme: &Theme,
        units: &UnitSystem,
    ) -> Snapshot {
        let mut s = Snapshot {
            playing: false,
            ended: false,
            tau: 0.0,
            row: 0,
            rows: 1,
            position: 0.0,
            step_title: step_title(runner),
            computing: None,
            computing_what: settings.preset.map_or("the run".to_string(), |p| {
                p.figure_number()
                    .map_or(format!("“{}”", p.title), |n| format!("figure {n}"))
            }),
            computing_end: settings.steps as f64 * settings.params.dt,
            cut: None,
            values: chapter_settings(settings.chapter)
                .into_iter()
                .filter(|&n| n != "preset")
                .map(|n| (n, settings.get(n)))
                .collect(),
            speed_text: format!("{} τ per second", compact(settings.speed)),
            preset: settings.preset.map_or("", |p| p.id),
            presets: preset_buttons(settings),
            note: settings.preset_note(),
            runs: runner
                .runs()
                .iter()
                .enumerate()
                .map(|(i, r)| RunKey {
                    label: r.spec().label.clone(),
                    colour: i,
                    css: css(theme, i),
                    dashed: r.spec().comparison,
                    a: r.params().a,
                    x2: r.params().is_two_mass().then(|| r.params().release_x2()),
                })
                .collect(),
            readouts: readout_table(
                &runner.runs().iter().collect::<Vec<_>>(),
                runner.view_tau(),
                units,
            ),
            units_si: units.is_si(),
            events: Vec::new(),
            drag: None,
            xy: None,
            kept: Vec::new(),
        };
        s.follow(runner);
        s.events = listed(runner.runs(), s.tau)
            .into_iter()
            .map(|l| EventItem {
                run: l.run,
                tau: l.event.tau,
                text: l.sentence(),
            })
            .collect();
        s
    }

    /// Follows the runner's playback and cursor only (between full snapshots while playing:
    /// the readouts and events are refreshed a few times a second, the cursor every frame).
    pub fn follow(&mut self, runner: &Runner) {
        self.playing = runner.playing();
        self.ended = runner.ended();
        self.tau = runner.view_tau();
        (self.row, self.rows) = runner.cursor_row();
        self.position = runner.position();
        self.computing = runner.computing().then(|| runner.progress());
        self.cut = runner.cut_at();
    }

    /// What pressing the play button does now.
    pub fn play(&self) -> PlayAction {
        if self.playing {
            PlayAction::Pause
        } else if self.ended {
            PlayAction::Replay
        } else {
            PlayAction::Play
        }
    }

    /// The snapshot as the JSON text the page reads.
    pub fn to_json(&self) -> String {
        let values: Vec<(&str, String)> = self.values.iter().map(|(n, v)| (*n, text(v))).collect();
        let presets = self.presets.iter().map(|p| {
            object(&[
                ("id", text(p.id)),
                ("label", text(&p.label)),
                ("name", text(&p.name)),
                ("method", text(p.method.as_str())),
                ("pressed", boolean(p.pressed)),
            ])
        });
        let runs = self.runs.iter().map(run_json);
        let events = self.events.iter().map(|e| {
            object(&[
                ("run", e.run.to_string()),
                ("tau", number(e.tau)),
                ("text", text(&e.text)),
            ])
        });
        object(&[
            ("playing", boolean(self.playing)),
            ("ended", boolean(self.ended)),
            ("play", text(self.play().label())),
            ("tau", number(self.tau)),
            ("row", self.row.to_string()),
            ("rows", self.rows.to_string()),
            ("scrub", scrub_value(self.position).to_string()),
            ("scrubMax", SCRUB_TICKS.to_string()),
            ("stepTitle", text(self.step_title)),
            ("progress", self.progress_json()),
            ("values", object(&values)),
            ("speedText", text(&self.speed_text)),
            ("preset", text(self.preset)),
            ("presets", array(presets)),
            ("note", text(&self.note)),
            ("runs", array(runs)),
            ("readouts", self.readouts_json()),
            ("events", array(events)),
            (
                "xy",
                self.xy
                    .map_or_else(|| "null".into(), |n| array(n.iter().map(|q| text(q)))),
            ),
            (
                "drag",
                self.drag.as_ref().map_or_else(|| "null".into(), drag_json),
            ),
            ("kept", array(self.kept.iter().map(run_json))),
        ])
    }

    /// Shows a release being set by hand: its setting's value is `value` (as text) and the
    /// note is `note`.
    pub fn set_drag(&mut self, value: String, note: DragNote) {
        if let Some(slot) = self.values.iter_mut().find(|(n, _)| *n == note.setting) {
            slot.1 = value;
        }
        self.drag = Some(note);
    }

    /// The progress bar: null when nothing is being computed, else its value and what it
    /// says ("Computing figure 3.2: τ = 12 of 30 ...").
    fn progress_json(&self) -> String {
        if let Some(at) = self.cut {
            let words = format!(
                "The page stopped computing {} at τ = {} of {}: a run past light speed is slow \
                 to compute with the adaptive method. Fixed-step RK4 (the method menu) runs it \
                 to the end.",
                self.computing_what,
                at.floor(),
                compact(self.computing_end)
            );
            let value = number(at / self.computing_end.max(1e-300));
            return object(&[("value", value), ("text", text(&words))]);
        }
        let Some(p) = self.computing else {
            return "null".to_string();
        };
        let words = format!(
            "Computing {}: τ = {} of {} ({} %). Everything stays usable meanwhile.",
            self.computing_what,
            (p * self.computing_end).floor(),
            compact(self.computing_end),
            (p * 100.0).floor()
        );
        object(&[("value", number(p)), ("text", text(&words))])
    }

    fn readouts_json(&self) -> String {
        let one = self.runs.len() == 1;
        let columns = self.readouts.columns.iter().map(|c| {
            let label = match c {
                Readout::Tau if self.units_si => "t",
                c if one => c.label(),
                c => c.header(),
            };
            object(&[("name", text(c.name())), ("label", text(label))])
        });
        let rows = self
            .readouts
            .rows
            .iter()
            .map(|cells| array(cells.iter().map(|c| text(c))));
        object(&[("columns", array(columns)), ("rows", array(rows))])
    }
}

fn run_json(r: &RunKey) -> String {
    object(&[
        ("label", text(&r.label)),
        ("colour", r.colour.to_string()),
        ("css", text(&r.css)),
        ("dashed", boolean(r.dashed)),
        ("a", number(r.a)),
        ("x2", r.x2.map_or_else(|| "null".to_string(), number)),
    ])
}

fn drag_json(d: &DragNote) -> String {
    object(&[
        ("setting", text(d.setting)),
        ("message", text(&d.message)),
        ("releasable", boolean(d.releasable)),
    ])
}
