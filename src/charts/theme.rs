//! Colours, fonts and line widths of the charts and the scene, with a scale factor for HiDPI
//! canvases: a light theme, a dark one, and a projector theme (larger text, thicker lines,
//! black on white).
//!
//! Series colours come from the Okabe–Ito palette (Okabe & Ito, *Color Universal Design*, 2008),
//! which readers with any of the common colour-vision deficiencies can tell apart. Each theme
//! orders the palette so the first colours have the most contrast against its background. Every
//! text colour meets WCAG 2's AA contrast (4.5:1) on its background; the tests check the ratios.

use plotters::style::RGBColor;

/// The eight Okabe–Ito colours: black, orange, sky blue, bluish green, yellow, blue,
/// vermillion, reddish purple.
pub const OKABE_ITO: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 158, 115),
    RGBColor(240, 228, 66),
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(204, 121, 167),
];

/// How a chart looks: colours, font sizes and line widths in CSS pixels, times `scale`.
///
/// `scale` is the canvas's `devicePixelRatio` (1 for SVG): the page sizes its backing store to
/// CSS size × dpr and passes the same dpr here, so text and lines keep their apparent size.
#[derive(Debug, Clone, PartialEq)]
pub struct Theme {
    /// Device pixels per CSS pixel; multiplies every size and width below.
    pub scale: f64,
    /// Background fill of the axes layer.
    pub background: RGBColor,
    /// Title, labels and tick labels.
    pub text: RGBColor,
    /// Axis lines and tick marks.
    pub axis: RGBColor,
    /// Grid lines.
    pub grid: RGBColor,
    /// Reference lines (vertical and horizontal) and their labels.
    pub reference: RGBColor,
    /// Series colours; `SeriesStyle::colour` indexes this (modulo its length).
    pub palette: [RGBColor; 8],
    /// Warnings: faster than light, a run that stopped.
    pub warning: RGBColor,
    /// The light signals of the scene.
    pub signal: RGBColor,
    /// What every line width is multiplied by (the projector draws thicker lines).
    pub line_factor: f64,
    /// CSS font family of every text.
    pub font_family: &'static str,
    /// Title size in CSS px.
    pub title_px: f64,
    /// Axis description size in CSS px.
    pub label_px: f64,
    /// Tick label and legend size in CSS px.
    pub tick_px: f64,
    /// What font sizes are multiplied by when handed to the backend, so text comes out at the
    /// sizes above: 1 for a canvas; plotters' SVG backend writes `font-size` as the size / 1.24,
    /// so [`Theme::with_svg_fonts`] sets 1.24.
    pub backend_font_factor: f64,
}

impl Default for Theme {
    fn default() -> Self {
        Theme::light()
    }
}

impl Theme {
    /// Dark text on white; palette ordered by contrast on white (the first five ≥ 3:1).
    pub fn light() -> Theme {
        let [black, orange, sky, green, yellow, blue, vermillion, purple] = OKABE_ITO;
        Theme {
            scale: 1.0,
            background: RGBColor(255, 255, 255),
            text: RGBColor(17, 17, 17),
            axis: RGBColor(68, 68, 68),
            grid: RGBColor(221, 221, 221),
            reference: RGBColor(85, 85, 85),
            palette: [blue, vermillion, green, black, purple, orange, sky, yellow],
            warning: RGBColor(163, 55, 0),
            signal: RGBColor(176, 112, 0),
            line_factor: 1.0,
            font_family: "sans-serif",
            title_px: 16.0,
            label_px: 14.0,
            tick_px: 12.0,
            backend_font_factor: 1.0,
        }
    }

    /// Light text on a near-black background; palette ordered by contrast on it.
    pub fn dark() -> Theme {
        let [_, orange, sky, green, yellow, blue, vermillion, purple] = OKABE_ITO;
        Theme {
            background: RGBColor(24, 26, 31),
            text: RGBColor(238, 238, 238),
            axis: RGBColor(170, 170, 170),
            grid: RGBColor(60, 63, 70),
            reference: RGBColor(190, 190, 190),
            palette: [
                orange,
                sky,
                yellow,
                purple,
                green,
                vermillion,
                RGBColor(238, 238, 238),
                blue,
            ],
            warning: RGBColor(255, 138, 92),
            signal: orange,
            ..Theme::light()
        }
    }

    /// For a projector: black on white, text a quarter larger, lines twice as thick, and the
    /// palette's darkest colours first.
    pub fn projector() -> Theme {
        let [black, orange, _, green, _, blue, vermillion, purple] = OKABE_ITO;
        Theme {
            background: RGBColor(255, 255, 255),
            text: RGBColor(0, 0, 0),
            axis: RGBColor(0, 0, 0),
            grid: RGBColor(190, 190, 190),
            reference: RGBColor(40, 40, 40),
            palette: [
                blue,
                vermillion,
                black,
                green,
                purple,
                RGBColor(0, 70, 110),
                orange,
                RGBColor(120, 40, 0),
            ],
            line_factor: 2.0,
            title_px: 20.0,
            label_px: 17.5,
            tick_px: 15.0,
            ..Theme::light()
        }
    }

    /// The theme called `name` ("light", "dark" or "projector", as in [`THEMES`]).
    pub fn named(name: &str) -> Option<Theme> {
        match name {
            "light" => Some(Theme::light()),
            "dark" => Some(Theme::dark()),
            "projector" => Some(Theme::projector()),
            _ => None,
        }
    }
    /// The same theme at another scale (e.g. `window.devicePixelRatio`). A scale that is not a
    /// finite number is taken as 1; others are clamped to [0.25, 8].
    pub fn with_scale(mut self, scale: f64) -> Theme {
        self.scale = if scale.is_finite() {
            scale.clamp(0.25, 8.0)
        } else {
            1.0
        };
        self
    }

    /// The same theme for plotters' SVG backend (its text at the theme's sizes).
    pub fn with_svg_fonts(mut self) -> Theme {
        self.backend_font_factor = SVG_FONT_FACTOR;
        self
    }

    /// A length in CSS px as device px.
    pub fn px(&self, css_px: f64) -> f64 {
        css_px * self.scale
    }

    /// A length in CSS px as whole device px, at least `min`.
    pub fn px_i(&self, css_px: f64, min: i32) -> i32 {
        (self.px(css_px).round() as i32).max(min)
    }

    /// A line width in CSS px (times the theme's line factor) as a stroke width in device px
    /// (at least 1).
    pub fn stroke(&self, css_px: f64) -> u32 {
        let w = (self.px(css_px) * self.line_factor).round();
        if w.is_finite() && w >= 1.0 {
            w.min(64.0) as u32
        } else {
            1
        }
    }

    /// The palette colour for a series colour index; [`GHOST_COLOUR`] is the kept runs'
    /// grey, between the reference lines' colour and the background.
    pub fn colour(&self, index: usize) -> RGBColor {
        if index == GHOST_COLOUR {
            return self.ghost();
        }
        self.palette[index % self.palette.len()]
    }

    /// The grey kept runs are drawn in: the reference colour half way to the
    /// background, so a ghost reads as behind the live runs in every theme.
    pub fn ghost(&self) -> RGBColor {
        let mix = |a: u8, b: u8| ((u16::from(a) + u16::from(b)) / 2) as u8;
        let (r, b) = (self.reference, self.background);
        RGBColor(mix(r.0, b.0), mix(r.1, b.1), mix(r.2, b.2))
    }
}

/// The series colour index of a kept run (a ghost): drawn grey, whatever the palette.
pub const GHOST_COLOUR: usize = 1 << 16;

/// The themes' names, as a link asks for them (`&theme=dark`).
pub const THEMES: [&str; 3] = ["light", "dark", "projector"];

/// `c` as a CSS colour, "#rrggbb".
pub fn css(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// plotters' SVG backend writes `font-size` as the style's size / 1.24 while the canvas backend
/// uses it as CSS px.
const SVG_FONT_FACTOR: f64 = 1.24;

/// WCAG 2 contrast ratio between two colours (1 = none, 21 = black on white).
pub fn contrast_ratio(a: RGBColor, b: RGBColor) -> f64 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    let (hi, lo) = if la > lb { (la, lb) } else { (lb, la) };
    (hi + 0.05) / (lo + 0.05)
}

fn relative_luminance(c: RGBColor) -> f64 {
    let channel = |v: u8| {
        let s = f64::from(v) / 255.0;
        if s <= 0.04045 {
            s / 12.92
        } else {
            ((s + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * channel(c.0) + 0.7152 * channel(c.1) + 0.0722 * channel(c.2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contrast_of_black_on_white_is_21() {
        let r = contrast_ratio(RGBColor(0, 0, 0), RGBColor(255, 255, 255));
        assert!((r - 21.0).abs() < 1e-9, "{r}");
    }

    #[test]
    fn every_theme_meets_wcag_aa_for_text_and_3_to_1_for_graphics() {
        for name in THEMES {
            let theme = Theme::named(name).expect("a theme");
            let on_bg = |c| contrast_ratio(c, theme.background);
            // WCAG 2 AA: 4.5:1 for text (7:1, AAA, for the main text), 3:1 for graphics.
            assert!(
                on_bg(theme.text) >= 7.0,
                "{name} text {}",
                on_bg(theme.text)
            );
            for (what, c) in [
                ("axis", theme.axis),
                ("reference", theme.reference),
                ("warning", theme.warning),
            ] {
                assert!(on_bg(c) >= 4.5, "{name} {what}: {}", on_bg(c));
            }
            assert!(
                on_bg(theme.signal) >= 3.0,
                "{name} signal: {}",
                on_bg(theme.signal)
            );
            for (i, c) in theme.palette.iter().take(5).enumerate() {
                assert!(on_bg(*c) >= 3.0, "{name} palette[{i}]: {}", on_bg(*c));
            }
        }
        assert!(Theme::named("sepia").is_none());
        let (p, l) = (Theme::projector(), Theme::light());
        assert!(p.tick_px > l.tick_px && p.title_px > l.title_px && p.line_factor >= 2.0);
        assert!(
            contrast_ratio(p.text, p.background) >= 20.9,
            "projector: black on white"
        );
        assert_eq!(p.stroke(1.5), 3);
        assert_eq!(css(RGBColor(0, 114, 178)), "#0072b2");
    }

    #[test]
    fn scale_doubles_strokes_and_is_sanitised() {
        let t = Theme::light().with_scale(2.0);
        assert_eq!(Theme::light().stroke(2.0), 2);
        assert_eq!(t.stroke(2.0), 4);
        assert_eq!(Theme::light().stroke(0.2), 1);
        assert_eq!(t.px(12.0), 24.0);
        assert_eq!(Theme::light().with_scale(f64::NAN).scale, 1.0);
        assert_eq!(Theme::light().with_scale(1e9).scale, 8.0);
    }
}
