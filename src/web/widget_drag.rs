//! Setting a release by hand on the scene (`drag`): the coarse `Widget` methods the page's
//! `www/drag.js` calls with the pointer's CSS px on the scene canvas (mouse, pen or touch) or
//! with a handle's name and a number of steps (the arrow keys). While a drag lasts the run
//! waits at its release, the main lane shows the release reached, and the snapshot shows its
//! value in the setting's field with any message; ending the drag sets the value as if typed
//! (the run restarts from it) unless the core's validation refuses that release.

use wasm_bindgen::prelude::*;

use super::drag::{grab_radius, hit, offered, Drag, Handle, Preview};
use super::drag_held::Held;
use super::json::{array, object, text};
use super::messages::field_message;
use super::setting_specs::setting;
use super::settings::{format_number, Settings};
use super::track::drawn_positions;
use super::widget::Widget;

/// A handle's setting as `settings` have it now (mass 2's release is -a when not set).
fn current(settings: &Settings, handle: Handle) -> f64 {
    let p = &settings.params;
    match handle {
        Handle::Position(0) => p.a,
        Handle::Position(_) => p.release_x2(),
        Handle::Speed(0) => p.v1,
        Handle::Speed(_) => p.v2,
    }
}

fn js_error(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

impl Widget {
    /// The offered handle under CSS px (`x`, `y`) of the scene canvas, if any.
    fn handle_at(&self, x: f64, y: f64, touch: bool) -> Option<Handle> {
        let main = self.scene.main.as_ref()?;
        let handles: Vec<Handle> = self
            .scene
            .handles
            .iter()
            .copied()
            .filter(|h| h.mass() < main.masses)
            .collect();
        let (x, y) = (x / main.zoom, y / main.zoom);
        hit(&main.spots, &handles, x, y, grab_radius(touch))
    }

    /// Takes hold of `handle`: the run waits at its release while the drag lasts.
    fn take(&mut self, handle: Handle) -> bool {
        let Some(main) = self.scene.main else {
            return false;
        };
        if handle.mass() >= main.masses || !self.scene.handles.contains(&handle) {
            return false;
        }
        let half = self.settings.params.length / 2.0;
        let offset = match handle {
            Handle::Position(0) => half,
            Handle::Position(_) => -half,
            Handle::Speed(_) => 0.0,
        };
        let value = current(&self.settings, handle);
        self.runner.set_playing(false);
        self.runner.seek(0.0);
        self.held = Some(Held {
            drag: Drag::start(handle, main.lane.track, offset, value),
            trial: Ok(self.settings.clone()),
            message: String::new(),
            drawn: [0.0; 2],
        });
        self.scene.focus = Some(handle);
        self.follow_drag();
        true
    }

    /// After the value moved: tries it as the core would, and shows it.
    fn follow_drag(&mut self) {
        let Some(held) = self.held.as_mut() else {
            return;
        };
        let handle = held.drag.handle;
        let name = handle.setting();
        let value = format_number(held.drag.value);
        let mut next = self.settings.clone();
        held.trial = match next.set(name, &value) {
            Ok(()) => Ok(next),
            Err(e) => Err(field_message(name, &value, &e)),
        };
        held.message = match &held.trial {
            Err(why) => format!("{why} Not released here: move it on, or press Escape."),
            Ok(_) if held.drag.at_limit() => {
                let wanted = format_number(held.drag.wanted);
                let why = self
                    .settings
                    .clone()
                    .set(name, &wanted)
                    .err()
                    .map_or_else(String::new, |e| field_message(name, &wanted, &e));
                format!("{why} The drag stops at {value}.")
            }
            Ok(_) => String::new(),
        };
        // The release reached, drawn even when it cannot run (the settings keep the last good one).
        let Some(run) = self.runner.runs().first() else {
            return;
        };
        // The settings' own values (mass 2's release follows -a unless x2 is set), with the
        // main run's model (a chapter's settings may name another).
        let mut p = self.settings.params.clone();
        p.model = run.params().model;
        match handle {
            Handle::Position(0) => p.a = held.drag.value,
            Handle::Position(_) => p.x2 = Some(held.drag.value),
            Handle::Speed(0) => p.v1 = held.drag.value,
            Handle::Speed(_) => p.v2 = held.drag.value,
        }
        let (d1, d2) = drawn_positions(&p, p.a, p.release_x2());
        held.drawn = [d1, d2];
        self.scene.preview = Some(Preview {
            extent: held.drag.track.extent,
            drawn: held.drawn,
            v: [p.v1, p.v2],
        });
        self.changed();
    }

    /// The drag is over: the scene shows the runs again.
    fn let_go(&mut self) -> Option<Held> {
        self.scene.preview = None;
        self.scene.focus = None; // the page rings a handle again while its button has the focus
        self.held.take()
    }
}

#[wasm_bindgen]
impl Widget {
    /// Offers the scene's handles for the settings among `fields` (the shown fields' names,
    /// comma separated) and returns them as JSON, [{"id", "setting", "label"}], for the page's
    /// keyboard buttons: mass 1 sets a, mass 2 sets x2, their arrows v1 and v2.
    pub fn offer_handles(&mut self, fields: &str) -> String {
        let names: Vec<&str> = fields.split(',').map(str::trim).collect();
        let mut handles = offered(&names);
        if !self.settings.params.is_two_mass() {
            handles.retain(|h| h.mass() == 0);
        }
        self.scene.handles = handles.clone();
        self.dirty = true;
        let listed = handles.iter().map(|h| {
            let label = setting(h.setting()).map_or("", |s| s.label);
            object(&[
                ("id", text(h.id())),
                ("setting", text(h.setting())),
                ("label", text(label)),
            ])
        });
        array(listed)
    }

    /// Whether a handle is under CSS px (`x`, `y`) of the scene (`touch` gives a finger more
    /// room); with `take`, a press there takes it (the run waits at its release). Returns
    /// whether there was one (and, with `take`, it was taken): the page's cursor and drags.
    pub fn grab(&mut self, x: f64, y: f64, touch: bool, take: bool) -> bool {
        match self.handle_at(x, y, touch) {
            Some(h) if take => self.take(h),
            found => found.is_some(),
        }
    }

    /// The pointer of a drag moved to CSS px (`x`, `y`) of the scene.
    pub fn drag_move(&mut self, x: f64, _y: f64) {
        let zoom = self.scene.main.map_or(1.0, |m| m.zoom);
        if let Some(held) = self.held.as_mut() {
            let k = held.drag.handle.mass();
            let mass_px = held.drag.track.to_px(held.drawn[k]);
            held.drag.pointer_at(x / zoom, mass_px);
            self.follow_drag();
        }
    }

    /// Moves handle `id` by `steps` of its snap step (the arrow keys; Shift gives ten), taking
    /// it first if needed. Returns whether the handle exists here.
    pub fn drag_key(&mut self, id: &str, steps: f64) -> bool {
        let Some(handle) = Handle::parse(id) else {
            return false;
        };
        let holding = self.held.as_ref().map(|h| h.drag.handle) == Some(handle);
        if !holding && !self.take(handle) {
            return false;
        }
        if let Some(held) = self.held.as_mut() {
            held.drag.nudge(steps);
        }
        self.follow_drag();
        true
    }

    /// Ends the drag. With `release`, the value reached is set as if typed (`set_param`: the
    /// run restarts from the new release, playing if `play`); a release the core refuses is
    /// not made: the settings stay and this throws an Error with the reason. Without
    /// `release` the drag is dropped and nothing changes. Returns whether the release changed.
    pub fn drag_end(&mut self, play: bool, release: bool) -> Result<bool, JsValue> {
        let Some(held) = self.let_go() else {
            return Ok(false);
        };
        let name = held.drag.handle.setting();
        match held.trial {
            Ok(next) if release && next != self.settings => {
                self.set_param(name, &format_number(held.drag.value))?;
                self.set_playing(play);
                Ok(true)
            }
            Err(why) if release => {
                self.changed();
                Err(js_error(&format!(
                    "{why} Not released there: the run keeps its last release."
                )))
            }
            _ => {
                self.changed();
                Ok(false)
            }
        }
    }

    /// Rings the handle `id` on the scene (it has the keyboard's focus); "" rings none.
    pub fn scene_focus(&mut self, id: &str) {
        let focus = Handle::parse(id).filter(|h| self.scene.handles.contains(h));
        if focus != self.scene.focus {
            self.scene.focus = focus;
            self.dirty = true;
        }
    }

    /// Where handle `id` would be drawn for `value` on the main lane as last drawn: the CSS px
    /// along the scene canvas (the inverse of a drag: for tests and tools). NaN when the
    /// handle is not on the scene.
    pub fn scene_px_of(&self, id: &str, value: f64) -> f64 {
        let (Some(main), Some(handle)) = (self.scene.main, Handle::parse(id)) else {
            return f64::NAN;
        };
        if handle.mass() >= main.masses {
            return f64::NAN;
        }
        let t = main.lane.track;
        let half = self.settings.params.length / 2.0;
        let px = match handle {
            Handle::Position(0) => t.centre + (value + half) * t.px_per_unit,
            Handle::Position(_) => t.centre + (value - half) * t.px_per_unit,
            Handle::Speed(k) => {
                main.spots.masses[k.min(1)].0 + value * super::track::ARROW_PX_PER_C
            }
        };
        px * main.zoom
    }
}
