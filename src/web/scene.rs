//! The animation: one lane per run with the masses on their rails (mass 1 above, mass 2 below),
//! the spring as a coil between them (or to the wall for one-mass models), velocity arrows, a
//! scale bar, the light-speed gauge and the energy bars; for the delayed models the light
//! signals on their way to each test mass, and the "ghost" of where it sees its partner (the
//! partner at the retarded time). Where everything goes is `scene_layout`'s (plain, tested
//! natively); the canvas also carries that layout in `data-scene` for tools and tests. While a
//! release is set by hand (`drag`), the main run's lane shows that release instead, with the
//! handles a pointer or a key can take.

use wasm_bindgen::JsValue;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::analysis::energy_parts::energy_parts_at;
use crate::charts::Theme;
use crate::experiment::Run;
use crate::trace::{Column, Trace};

use super::chain_shape::{gain_for, magnified, ShapeLog};
use super::display_units::{significant, Dimension, UnitSystem};
use super::drag::{spots, Handle, MainLane, Preview};
use super::energy_scale::{BarAxis, TotalTracker};
use super::kept_runs::KeptRuns;
use super::runner::column_at;
use super::scene_bars::{draw_bars, Bars};
use super::scene_handles::{draw_handles, Shown};
use super::scene_json::{scene_json, DrawnLane, LaneEnergy};
use super::scene_kept::draw_kept;
use super::scene_layout::{lane_spec, layout, LaneLayout};
use super::scene_parts::{
    arrow, chain_coil, coil, gauge, ghost, line, mass, pulse, text, wall, Paint,
};
use super::surface::Surface;
use super::track::{drawn_positions, scale_bar};

/// The scene canvas and what it keeps between frames: the largest energy each run has had,
/// and what a drag on it needs.
pub struct Scene {
    surface: Surface,
    totals: Vec<TotalTracker>,
    /// The CSS height last given to the canvas.
    height: f64,
    /// A release being set by hand: drawn in place of the main run's state at the cursor.
    pub preview: Option<Preview>,
    /// The handles the main run's lane offers (rings at rest, taken by a pointer or a key).
    pub handles: Vec<Handle>,
    /// The handle with the keyboard's focus or being dragged: drawn with a ring round it.
    pub focus: Option<Handle>,
    /// The main run's lane as last drawn, for hit tests.
    pub main: Option<MainLane>,
    /// The kept runs, drawn as grey rings on the main run's lane (`scene_kept.rs`).
    pub kept: KeptRuns,
}

/// One run's state at the cursor, and where its masses are drawn.
struct Now {
    x: [f64; 2],
    v: [f64; 2],
    /// Retarded times r1, r2.
    r: [f64; 2],
    /// Pixels of the masses along the track.
    px: [f64; 2],
}

impl Scene {
    /// The scene on `canvas`.
    pub fn new(canvas: HtmlCanvasElement) -> Result<Scene, JsValue> {
        Ok(Scene {
            surface: Surface::new(canvas)?,
            totals: Vec::new(),
            height: 0.0,
            preview: None,
            handles: Vec::new(),
            focus: None,
            main: None,
            kept: KeptRuns::new(),
        })
    }

    /// Forgets what it kept of the runs (new runs replace them).
    pub fn reset(&mut self) {
        self.totals.clear();
    }

    /// Measures its canvas ([`Surface::measure`]).
    pub fn measure(&mut self) {
        self.surface.measure();
    }

    /// Resizes the backing store as last measured; true when it changed (and must be redrawn).
    pub fn resize(&mut self) -> bool {
        self.surface.resize()
    }

    /// Draws every run's lane at time `tau`, resizing the canvas to the lanes first; a chain's
    /// spring is drawn through its shape at `tau` (`shapes`, in the runs' order).
    pub fn draw(
        &mut self,
        runs: &[Run],
        shapes: &[Option<ShapeLog>],
        tau: f64,
        theme: &Theme,
        units: &UnitSystem,
    ) -> Result<(), JsValue> {
        // The layout is made for 12 px text; a theme with larger text (the projector) draws
        // all of it larger, the lanes laid out for a canvas that much narrower.
        let zoom = scene_zoom(theme);
        let width = f64::from(self.surface.canvas.client_width().max(1)) / zoom;
        let mut specs: Vec<_> = runs.iter().map(|r| lane_spec(r, tau)).collect();
        if let (Some(p), Some(first)) = (&self.preview, specs.first_mut()) {
            first.extent = p.extent;
        }
        let scene = layout(width, &specs);
        if (scene.height * zoom - self.height).abs() > 0.5 {
            self.height = scene.height * zoom;
            let height = format!("{}px", self.height.ceil());
            self.surface
                .canvas
                .style()
                .set_property("height", &height)?;
            self.surface.fit();
        }
        self.totals.resize_with(runs.len(), TotalTracker::default);
        self.surface.use_css_pixels()?;
        let ctx = &self.surface.ctx;
        let paint = Paint::new(theme);
        let (w, h) = self.surface.css_size();
        ctx.set_fill_style_str(&paint.background);
        ctx.fill_rect(0.0, 0.0, w, h);
        ctx.scale(zoom, zoom)?;
        let single_pair = matches!(runs, [run] if run.params().is_two_mass());
        let mut exported = Vec::with_capacity(runs.len());
        for (i, (run, lane)) in runs.iter().zip(&scene.lanes).enumerate() {
            let colours = if single_pair {
                [paint.run(0), paint.run(1)]
            } else {
                [paint.run(i), paint.run(i)]
            };
            let largest = self.totals[i].update(run.params(), run.trace());
            let painter = LanePainter {
                ctx,
                lane,
                run,
                shape: shapes.get(i).and_then(Option::as_ref),
                tau,
                paint: &paint,
                units,
                colours,
                preview: self.preview.filter(|_| i == 0),
            };
            exported.push(painter.draw(largest, i > 0)?);
        }
        if let Some(lane) = scene.lanes.first() {
            draw_kept(ctx, lane, &self.kept, tau, theme, &paint)?;
        }
        self.main = None;
        if let (Some(run), Some(lane)) = (runs.first(), scene.lanes.first()) {
            let s = now(run, tau, lane, self.preview.as_ref());
            let masses = if run.params().is_two_mass() { 2 } else { 1 };
            let main = MainLane {
                zoom,
                lane: *lane,
                spots: spots(lane, s.px, s.v),
                masses,
            };
            let at_release = self.preview.is_some() || run.row_at(tau) == 0;
            let shown = Shown {
                handles: &self.handles,
                focus: self.focus,
                at_release,
            };
            draw_handles(&self.surface.ctx, &main, s.v, &shown, &paint);
            self.main = Some(main);
        }
        self.surface
            .canvas
            .set_attribute("data-scene", &scene_json(&scene, &exported, zoom))?;
        Ok(())
    }
}

/// How much larger than its layout the scene is drawn: 1 for 12 px text, up to 1.5.
fn scene_zoom(theme: &Theme) -> f64 {
    (theme.tick_px / 12.0).clamp(1.0, 1.5)
}

/// The run's state at `tau`, or the release being set by hand (`preview`).
fn now(run: &Run, tau: f64, lane: &LaneLayout, preview: Option<&Preview>) -> Now {
    if let Some(p) = preview {
        let half = run.params().length / 2.0;
        return Now {
            x: [p.drawn[0] - half, p.drawn[1] + half],
            v: p.v,
            r: [tau, tau],
            px: [lane.track.to_px(p.drawn[0]), lane.track.to_px(p.drawn[1])],
        };
    }
    let trace = run.trace();
    let at = |c| column_at(trace, c, tau);
    let (x1, x2) = (at(Column::X1), at(Column::X2));
    let (d1, d2) = drawn_positions(run.params(), x1, x2);
    Now {
        x: [x1, x2],
        v: [at(Column::V1), at(Column::V2)],
        r: [at(Column::R1), at(Column::R2)],
        px: [lane.track.to_px(d1), lane.track.to_px(d2)],
    }
}

struct LanePainter<'a> {
    ctx: &'a CanvasRenderingContext2d,
    lane: &'a LaneLayout,
    run: &'a Run,
    /// The chain's shapes, for a chain.
    shape: Option<&'a ShapeLog>,
    tau: f64,
    paint: &'a Paint,
    units: &'a UnitSystem,
    /// Mass 1's and mass 2's colours.
    colours: [String; 2],
    /// The release being set by hand, shown instead of the state at `tau`.
    preview: Option<Preview>,
}

impl LanePainter<'_> {
    fn draw(&self, largest_energy: f64, separator: bool) -> Result<DrawnLane, JsValue> {
        let (ctx, lane, paint) = (self.ctx, self.lane, self.paint);
        let two = self.run.params().is_two_mass();
        let s = now(self.run, self.tau, lane, self.preview.as_ref());
        if separator {
            line(
                ctx,
                (0.0, lane.area.y),
                (lane.area.w, lane.area.y),
                &paint.faint,
                1.0,
            );
        }
        let chain = self.coil_points(&s);
        self.heading(chain.as_ref().map_or(1.0, |c| c.1))?;
        let rails = if two {
            &lane.rails[..]
        } else {
            &lane.rails[..1]
        };
        let t = &lane.track;
        for (k, &y) in rails.iter().enumerate() {
            line(ctx, (t.left, y), (t.right, y), &paint.faint, paint.line);
            if two {
                let label = if k == 0 { "1" } else { "2" };
                text(
                    ctx,
                    label,
                    (lane.area.x + 8.0, y + 4.5),
                    &paint.font(1.0, true),
                    &self.colours[k],
                    "left",
                )?;
            }
        }
        // The equilibrium mark, across both rails.
        line(
            ctx,
            (t.centre, lane.rails[0] - 8.0),
            (t.centre, lane.rails[1] + 8.0),
            &paint.muted,
            paint.line,
        );
        let spring = if two {
            ((s.px[1], lane.rails[1]), (s.px[0], lane.rails[0]))
        } else {
            wall(ctx, t.left - 2.0, lane.rails[0], paint);
            ((t.left - 2.0, lane.rails[0]), (s.px[0], lane.rails[0]))
        };
        match chain.filter(|_| self.preview.is_none()) {
            Some((points, _)) => chain_coil(ctx, &points, &paint.muted, 1.6 * paint.line),
            None => coil(ctx, spring.0, spring.1, &paint.muted, 1.6 * paint.line),
        }
        if self.run.params().model.is_retarded() && self.preview.is_none() {
            self.signals(&s)?;
        }
        let count = if two { 2 } else { 1 };
        let mut masses = Vec::new();
        let mut arrows = Vec::new();
        for k in 0..count {
            let y = lane.rails[k];
            mass(ctx, s.px[k], y, &self.colours[k], paint)?;
            masses.push((s.px[k], y));
            if let Some(tip) = t.arrow_tip(s.px[k], s.v[k]) {
                let ay = lane.arrow_y(k + 1);
                // Past light speed, or not a number: the arrow says so.
                let fast = s.v[k].abs().partial_cmp(&1.0) != Some(std::cmp::Ordering::Less);
                arrow(ctx, s.px[k], tip, ay, fast, paint);
                arrows.push((s.px[k], tip, ay));
            }
        }
        let speed = if two {
            s.v[0].abs().max(s.v[1].abs())
        } else {
            s.v[0].abs()
        };
        gauge(ctx, &lane.gauge, speed, &self.colours[0], paint)?;
        let scale = self.scale_bar()?;
        let energy = self.bars(largest_energy)?;
        Ok(DrawnLane {
            masses,
            arrows,
            spring,
            scale,
            energy,
        })
    }

    /// For a chain, the points its coil is drawn through at the cursor, and how much their
    /// bunching is magnified (`chain_shape::gain_for` the largest departure so far): each sampled bead at its place
    /// (its share of the way from +L/2 to −L/2, plus its displacement, the departure from a
    /// uniform stretch magnified) and its share of the way from mass 1's rail to mass 2's;
    /// the ends at the masses as drawn.
    fn coil_points(&self, s: &Now) -> Option<(Vec<(f64, f64)>, f64)> {
        let log = self.shape?;
        let shape = log.at(self.tau)?;
        let (lane, length) = (self.lane, self.run.params().length);
        let rails = (lane.rails[0], lane.rails[1]);
        let fractions: Vec<f64> = log.fractions().collect();
        let gain = gain_for(shape.largest, shape.x.len(), length);
        let drawn = magnified(&fractions, shape.x, gain);
        let mut points: Vec<(f64, f64)> = fractions
            .iter()
            .zip(&drawn)
            .map(|(&f, &x)| {
                let place = length * (0.5 - f);
                (
                    lane.track.to_px(place + x),
                    rails.0 + f * (rails.1 - rails.0),
                )
            })
            .collect();
        if let Some(first) = points.first_mut() {
            *first = (s.px[0], rails.0);
        }
        if let Some(last) = points.last_mut() {
            *last = (s.px[1], rails.1);
        }
        Some((points, gain))
    }

    /// The run's label and the time at the cursor (and, for a chain whose bunching is drawn
    /// magnified, by how much).
    fn heading(&self, gain: f64) -> Result<(), JsValue> {
        let time = if self.units.is_si() {
            format!("t = {}", self.units.show(self.tau, Dimension::Time, 4))
        } else {
            format!("τ = {:.2}", self.tau)
        };
        let mut label = format!("{}   {time}", self.run.spec().label);
        if gain > 1.0 {
            label.push_str(&format!("   coils' bunching drawn ×{gain}"));
        }
        text(
            self.ctx,
            &label,
            self.lane.label,
            &self.paint.font(1.0, false),
            &self.paint.ink,
            "left",
        )
    }

    fn scale_bar(&self) -> Result<(f64, f64), JsValue> {
        let factor = self.units.factor(Dimension::Length);
        let (shown, px) = scale_bar(&self.lane.track, factor);
        let label = match self.units.unit(Dimension::Length) {
            "" => significant(shown, 1),
            unit => format!("{} {unit}", significant(shown, 1)),
        };
        super::scene_parts::scale_bar(self.ctx, self.lane.scale, px, &label, self.paint)?;
        Ok((shown, px))
    }

    fn bars(&self, largest: f64) -> Result<LaneEnergy, JsValue> {
        let (params, trace) = (self.run.params(), self.run.trace());
        let parts = energy_parts_at(params, trace, self.run.row_at(self.tau));
        let release = energy_parts_at(params, trace, 0).total();
        let factor = self.units.factor(Dimension::Energy);
        let axis = BarAxis::new(release * factor, largest * factor);
        let bars = Bars {
            parts: &parts,
            factor,
            release: release * factor,
            axis,
            colours: self.colours.clone(),
        };
        draw_bars(self.ctx, &self.lane.bars, &bars, self.units, self.paint)?;
        Ok(LaneEnergy {
            parts: parts
                .parts
                .iter()
                .map(|p| (p.kind.symbol(), p.value))
                .collect(),
            total: parts.total(),
            release,
            log: axis.is_log(),
        })
    }

    /// On each test mass's rail: the ghost of its partner where it sees it now, and the light
    /// pulses (sent at even times) still on their way to it.
    fn signals(&self, s: &Now) -> Result<(), JsValue> {
        let (trace, tau, lane, paint) = (self.run.trace(), self.tau, self.lane, self.paint);
        let p = self.run.params();
        let drawn = |x1: f64, x2: f64| drawn_positions(p, x1, x2);
        // Mass 1 sees mass 2 at r1; mass 2 sees mass 1 at r2.
        let seen2 = drawn(0.0, column_at(trace, Column::X2, s.r[0])).1;
        let seen1 = drawn(column_at(trace, Column::X1, s.r[1]), 0.0).0;
        ghost(
            self.ctx,
            lane.track.to_px(seen2),
            lane.rails[0],
            &self.colours[1],
            paint,
        )?;
        ghost(
            self.ctx,
            lane.track.to_px(seen1),
            lane.rails[1],
            &self.colours[0],
            paint,
        )?;
        let delay = (tau - s.r[0]).max(tau - s.r[1]);
        if delay.is_nan() || delay <= 1e-9 {
            return Ok(());
        }
        let every = delay / 3.0;
        let mut emitted = (tau / every).floor() * every;
        let oldest = (tau - 1.5 * delay).max(0.0);
        while emitted >= oldest {
            self.pulse_towards(
                trace,
                emitted,
                Column::X2,
                Column::X1,
                drawn(s.x[0], s.x[1]).0,
                0,
            );
            self.pulse_towards(
                trace,
                emitted,
                Column::X1,
                Column::X2,
                drawn(s.x[0], s.x[1]).1,
                1,
            );
            emitted -= every;
        }
        Ok(())
    }

    /// The pulse that left the source (`src`) at `emitted` towards the test mass (`dst`, now at
    /// drawn position `dst_now`, on rail `rail`), if it has not arrived yet.
    fn pulse_towards(
        &self,
        trace: &Trace,
        emitted: f64,
        src: Column,
        dst: Column,
        dst_now: f64,
        rail: usize,
    ) {
        let p = self.run.params();
        let place = |c: Column, x: f64| {
            if c == Column::X1 {
                drawn_positions(p, x, 0.0).0
            } else {
                drawn_positions(p, 0.0, x).1
            }
        };
        let from = place(src, column_at(trace, src, emitted));
        let towards = place(dst, column_at(trace, dst, emitted));
        let dir = (towards - from).signum();
        let at = from + dir * (self.tau - emitted);
        if (dst_now - at) * dir > 0.0 {
            pulse(
                self.ctx,
                self.lane.track.to_px(at),
                self.lane.rails[rail],
                self.paint,
            );
        }
    }
}
