//! Where the scene puts things, in CSS px: one lane per run with a track (mass 1 on the upper
//! rail, mass 2 on the lower one, so two masses at the same place are drawn side by side and
//! never hide each other), a scale bar, the light-speed gauge and the energy bars beside the
//! track (below it on a narrow screen). Plain numbers, no browser: tested natively. The map
//! between positions and pixels is `track`'s.

use super::track::{drawn_positions, nice_extent, TrackMap, MASS_D, MASS_R};
use crate::experiment::Run;
use crate::trace::Column;

/// Vertical distance between the two rails: a mass diameter and a gap, so two masses at the
/// same position sit one above the other, apart.
pub const RAIL_GAP: f64 = MASS_D + 8.0;

/// Narrower canvases put the gauge and the bars below the track instead of beside it.
pub const WIDE_PX: f64 = 600.0;
/// Width of the side panel (gauge and energy bars) beside the track on a wide canvas.
pub const SIDE_PX: f64 = 236.0;
/// Height of the gauge (its text, bar and the mark at c).
pub const GAUGE_H: f64 = 38.0;
/// Height of one energy bar's row.
pub const BAR_ROW_H: f64 = 14.0;
/// Height of the bars' header line (what they show, the release mark's legend).
pub const BAR_HEADER_H: f64 = 14.0;
/// Height of the bars' axis (line, tick labels).
pub const BAR_AXIS_H: f64 = 18.0;
/// Narrowest energy bars set beside the gauge; narrower, they go under it.
const STACK_BELOW_PX: f64 = 150.0;
/// Margin around everything in the lane.
const PAD: f64 = 8.0;
/// The first line of a lane: the run's label and the time.
const LABEL_H: f64 = 18.0;
/// Room above a rail for a velocity arrow (and below the lower rail for mass 2's).
const ARROW_ROOM: f64 = 16.0;
/// Room for the scale bar and its label under the track.
const SCALE_H: f64 = 22.0;
/// Room at the left of two rails for their labels, "1" and "2".
pub const RAIL_LABEL_W: f64 = 16.0;
/// Half-height of the wall of a one-mass model.
pub const WALL_HALF: f64 = 22.0;

/// A rectangle in CSS px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width.
    pub w: f64,
    /// Height.
    pub h: f64,
}

impl Rect {
    /// Right edge.
    pub fn right(&self) -> f64 {
        self.x + self.w
    }

    /// Bottom edge.
    pub fn bottom(&self) -> f64 {
        self.y + self.h
    }

    /// True when the two rectangles share any area.
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x < o.right() && o.x < self.right() && self.y < o.bottom() && o.y < self.bottom()
    }
}

/// What a lane needs to know of its run to be laid out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneSpec {
    /// Two masses (two rails, four energy bars) or one on a wall spring.
    pub two_mass: bool,
    /// Half-width the track must show (from [`nice_extent`]).
    pub extent: f64,
}

/// The lane a run needs at the cursor `tau`: its track shows the largest |position| the run
/// has reached up to then, rounded up by [`nice_extent`] (so the motion fills the track, and a
/// growing swing rescales it in steps).
pub fn lane_spec(run: &Run, tau: f64) -> LaneSpec {
    let p = run.params();
    let end = run.row_at(tau) + 1;
    let t = run.trace();
    let (x1, x2) = (&t.column(Column::X1)[..end], &t.column(Column::X2)[..end]);
    let two_mass = p.is_two_mass();
    let largest = x1.iter().zip(x2).fold(0.0_f64, |m, (&a, &b)| {
        let (d1, d2) = drawn_positions(p, a, b);
        let m = m.max(d1.abs());
        if two_mass {
            m.max(d2.abs())
        } else {
            m
        }
    });
    LaneSpec {
        two_mass,
        extent: nice_extent(largest),
    }
}

/// One run's lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneLayout {
    /// The whole lane.
    pub area: Rect,
    /// Baseline of the first line (run label and time), its left end.
    pub label: (f64, f64),
    /// The track's map between positions and pixels.
    pub track: TrackMap,
    /// The rails' heights: mass 1's, and mass 2's (the same as mass 1's for one mass).
    pub rails: [f64; 2],
    /// Where the scale bar's line is drawn (its left end, height).
    pub scale: (f64, f64),
    /// The light-speed gauge.
    pub gauge: Rect,
    /// The energy bars.
    pub bars: Rect,
}

impl LaneLayout {
    /// The height of a velocity arrow over (mass 1) or under (mass 2) its rail.
    pub fn arrow_y(&self, mass: usize) -> f64 {
        if mass == 1 {
            self.rails[0] - MASS_R - 7.0
        } else {
            self.rails[1] + MASS_R + 7.0
        }
    }
}

/// The whole scene: its height and one lane per run, top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneLayout {
    /// Canvas width (CSS px).
    pub width: f64,
    /// Canvas height the lanes need (CSS px).
    pub height: f64,
    /// Whether the gauge and bars sit beside the track (else below it).
    pub wide: bool,
    /// The lanes.
    pub lanes: Vec<LaneLayout>,
}

/// Height of the energy bars of a lane: the header, one row per part and one for the total,
/// and the axis.
pub fn bars_height(two_mass: bool) -> f64 {
    let rows = if two_mass { 4.0 } else { 3.0 };
    BAR_HEADER_H + rows * BAR_ROW_H + BAR_AXIS_H
}

/// Lays out the lanes of `specs` on a canvas `width` CSS px wide.
pub fn layout(width: f64, specs: &[LaneSpec]) -> SceneLayout {
    let width = if width.is_finite() {
        width.max(160.0)
    } else {
        640.0
    };
    let wide = width >= WIDE_PX;
    let mut top = 0.0;
    let mut lanes = Vec::with_capacity(specs.len());
    for spec in specs {
        let lane = lane(width, top, wide, spec);
        top = lane.area.bottom();
        lanes.push(lane);
    }
    SceneLayout {
        width,
        height: top.max(40.0),
        wide,
        lanes,
    }
}

fn lane(width: f64, top: f64, wide: bool, spec: &LaneSpec) -> LaneLayout {
    let rail1 = top + LABEL_H + ARROW_ROOM + MASS_R;
    let (rails, track_bottom) = if spec.two_mass {
        let rail2 = rail1 + RAIL_GAP;
        ([rail1, rail2], rail2 + MASS_R + ARROW_ROOM)
    } else {
        ([rail1, rail1], rail1 + WALL_HALF + 4.0)
    };
    let scale_y = track_bottom + 6.0;
    let track_area_bottom = track_bottom + SCALE_H;
    let bars_h = bars_height(spec.two_mass);
    // The wall of a one-mass model takes the track's first 24 px, the rails' labels 16.
    let wall = if spec.two_mass { RAIL_LABEL_W } else { 24.0 };
    let (track_right, gauge, bars, bottom);
    if wide {
        let side = width - PAD - SIDE_PX;
        track_right = side - 2.0 * PAD;
        gauge = Rect {
            x: side,
            y: top + LABEL_H,
            w: SIDE_PX,
            h: GAUGE_H,
        };
        bars = Rect {
            x: side,
            y: gauge.bottom() + 4.0,
            w: SIDE_PX,
            h: bars_h,
        };
        bottom = track_area_bottom.max(bars.bottom() + PAD);
    } else {
        track_right = width - PAD;
        let gauge_w = (width * 0.34).clamp(110.0, 140.0);
        gauge = Rect {
            x: PAD,
            y: track_area_bottom,
            w: gauge_w,
            h: GAUGE_H,
        };
        let bars_x = gauge.right() + 2.0 * PAD;
        bars = if width - PAD - bars_x >= STACK_BELOW_PX {
            Rect {
                x: bars_x,
                y: track_area_bottom,
                w: width - PAD - bars_x,
                h: bars_h,
            }
        } else {
            // Too narrow for both side by side: the bars go under the gauge.
            Rect {
                x: PAD,
                y: gauge.bottom() + 4.0,
                w: width - 2.0 * PAD,
                h: bars_h,
            }
        };
        bottom = bars.bottom().max(gauge.bottom()) + PAD;
    }
    let track = TrackMap::new(PAD + wall, track_right, spec.extent);
    LaneLayout {
        area: Rect {
            x: 0.0,
            y: top,
            w: width,
            h: bottom - top,
        },
        label: (PAD, top + 14.0),
        track,
        rails,
        scale: (PAD + wall, scale_y),
        gauge,
        bars,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    // The masses stay at least 14 px across (checked when the tests compile).
    const _: () = assert!(MASS_D >= 14.0);
    use crate::params::Params;

    const WIDTHS: [f64; 5] = [160.0, 370.0, 599.0, 800.0, 1340.0];

    fn two(extent: f64) -> LaneSpec {
        LaneSpec {
            two_mass: true,
            extent,
        }
    }

    #[test]
    fn two_masses_never_overlap_and_the_spring_keeps_its_length() {
        // The symmetric release at a = 0.05 (chapter 2): the masses meet at the centre twice
        // a period. On their two rails they are still RAIL_GAP apart, more than a diameter.
        for width in WIDTHS {
            let lane = layout(width, &[two(nice_extent(0.05))]).lanes[0];
            for k in 0..200 {
                let x1 = 0.05 * (f64::from(k) * 0.1).cos();
                let (p1, p2) = (lane.track.to_px(x1), lane.track.to_px(-x1));
                let (dx, dy) = (p1 - p2, lane.rails[1] - lane.rails[0]);
                assert!(dx.hypot(dy) >= MASS_D + 4.0, "{width}: masses overlap");
            }
            // At release the spring spans most of the track: not squashed.
            let span = lane.track.to_px(0.05) - lane.track.to_px(-0.05);
            assert!(
                span >= 0.8 * (lane.track.right - lane.track.left - MASS_D - 4.0),
                "{width}"
            );
        }
    }

    #[test]
    fn arrows_stay_on_the_canvas_and_clear_of_the_gauge() {
        for width in WIDTHS {
            let scene = layout(width, &[two(1.0), two(0.3)]);
            for lane in &scene.lanes {
                let t = lane.track;
                for x in [-t.extent, -0.5 * t.extent, 0.0, t.extent] {
                    let from = t.to_px(x);
                    for v in [-5.0, -1.2, -0.3, 0.3, 1.0, 1.7, 40.0] {
                        let tip = t.arrow_tip(from, v).expect("drawn");
                        assert!(
                            tip >= 0.0 && tip <= width,
                            "{width}: tip {tip} off the canvas"
                        );
                        let arrow = Rect {
                            x: from.min(tip) - 5.0,
                            y: lane.arrow_y(1) - 4.0,
                            w: (tip - from).abs() + 10.0,
                            h: 8.0,
                        };
                        assert!(arrow.x >= -5.0 && arrow.right() <= width + 5.0);
                        assert!(
                            !arrow.overlaps(&lane.gauge),
                            "{width}: arrow over the gauge"
                        );
                        assert!(!arrow.overlaps(&lane.bars), "{width}: arrow over the bars");
                    }
                }
                assert_eq!(t.arrow_tip(t.centre, 0.0), None);
                assert_eq!(t.arrow_tip(t.centre, f64::NAN), None);
            }
        }
    }

    #[test]
    fn lanes_stack_without_overlap_and_fit_their_parts() {
        for width in WIDTHS {
            let specs = [
                two(1.0),
                LaneSpec {
                    two_mass: false,
                    extent: 2.0,
                },
                two(0.5),
            ];
            let scene = layout(width, &specs);
            assert_eq!(scene.wide, width >= WIDE_PX);
            let mut bottom = 0.0;
            for lane in &scene.lanes {
                assert!((lane.area.y - bottom).abs() < 1e-9, "lanes touch, in order");
                bottom = lane.area.bottom();
                for part in [lane.gauge, lane.bars] {
                    assert!(
                        part.x >= 0.0 && part.right() <= width + 1e-9,
                        "{width}: {part:?}"
                    );
                    assert!(part.y >= lane.area.y && part.bottom() <= lane.area.bottom());
                    assert!(part.w >= 100.0, "{width}: room to read: {part:?}");
                }
                assert!(!lane.gauge.overlaps(&lane.bars));
                assert!(lane.track.right <= lane.gauge.x || lane.gauge.y >= lane.rails[1]);
            }
            assert!((scene.height - bottom).abs() < 1e-9);
        }
    }

    #[test]
    fn a_lane_shows_the_motion_so_far() {
        use crate::experiment::{Recording, RunSpec};
        use crate::params::Model;
        let p = Params {
            model: Model::Delayed,
            a: 0.05,
            dt: 0.005,
            ..Params::default()
        };
        let mut run = Run::new(RunSpec::new(p, "r"), Recording::bounded(1 << 14)).expect("run");
        run.advance(9000); // τ = 45: the swing has grown about tenfold
        let at_release = lane_spec(&run, 0.0);
        assert!(at_release.two_mass && (at_release.extent - 0.05).abs() < 1e-15);
        let later = lane_spec(&run, run.tau());
        let x1 = run.trace().column(Column::X1);
        let largest = x1.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!(
            later.extent >= largest && later.extent <= 1.25 * largest,
            "{later:?} {largest}"
        );
    }
}
