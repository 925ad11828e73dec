//! An independent reader of the axes in a chart SVG, as a student would read them: it finds the
//! plot frame, the tick labels and the axis titles from the SVG alone, parses the labels back
//! (with the factor and offset the title states) and lists everything a reader would trip on.
//! Text boxes are estimated from the font size and the characters, generously.
#![allow(dead_code)]

/// Axis colour of the light theme: the plot frame is the one unfilled rect stroked in it.
const FRAME_STROKE: &str = "#444444";

/// A box: left, top, right, bottom (px).
pub type Rect = (f64, f64, f64, f64);

/// One `<text>` of the SVG.
#[derive(Debug, Clone)]
pub struct Text {
    pub x: f64,
    pub y: f64,
    pub dy: String,
    pub anchor: String,
    pub font: f64,
    pub rotated: bool,
    pub text: String,
}

impl Text {
    /// A generous box from the characters: 0.7 em a digit, 0.65 a lower-case letter (0.45 the
    /// narrow ones, 1 for m and w), 0.8 a capital, 0.35 a dot or space, 0.85 − + ×, 0.45 a
    /// superscript;
    /// 1.2 em high, placed by the anchor and `dy` the SVG gives it.
    pub fn rect(&self) -> Rect {
        let em: f64 = self
            .text
            .chars()
            .map(|c| match c {
                '.' | ',' | ' ' | ':' | '\'' => 0.35,
                'i' | 'j' | 'l' | 'f' | 't' | 'r' | '(' | ')' => 0.45,
                '−' | '+' | '×' | '=' => 0.85,
                '⁰'..='⁹' | '¹' | '²' | '³' | '⁻' => 0.45,
                'm' | 'w' | 'M' | 'W' => 1.0,
                'A'..='Z' => 0.8,
                'a'..='z' => 0.65,
                _ => 0.7,
            })
            .sum();
        let (len, thick) = (em * self.font, 1.2 * self.font);
        let start = match self.anchor.as_str() {
            "middle" => -len / 2.0,
            "end" => -len,
            _ => 0.0,
        };
        let across = match self.dy.as_str() {
            "0.76em" => 0.0,
            "0.5ex" => -thick / 2.0,
            _ => -thick,
        };
        if self.rotated {
            // rotate(270) about (x, y): the text runs upwards from y, its top to the left.
            (
                self.x + across,
                self.y - start - len,
                self.x + across + thick,
                self.y - start,
            )
        } else {
            (
                self.x + start,
                self.y + across,
                self.x + start + len,
                self.y + across + thick,
            )
        }
    }
}

/// What the SVG shows: its size, the plot frame and every text.
pub struct Chart {
    pub size: (f64, f64),
    pub plot: Rect,
    pub texts: Vec<Text>,
}

fn num(node: roxmltree::Node, name: &str) -> f64 {
    node.attribute(name)
        .and_then(|v| v.trim_end_matches("px").parse().ok())
        .unwrap_or(f64::NAN)
}

/// Reads the chart from an SVG document.
pub fn read(svg: &str) -> Result<Chart, String> {
    let doc = roxmltree::Document::parse(svg).map_err(|e| format!("not well-formed: {e}"))?;
    let root = doc.root_element();
    let size = (num(root, "width"), num(root, "height"));
    let plot = doc
        .descendants()
        .find(|n| {
            n.has_tag_name("rect")
                && n.attribute("fill") == Some("none")
                && n.attribute("stroke") == Some(FRAME_STROKE)
        })
        .map(|n| {
            let (x, y) = (num(n, "x"), num(n, "y"));
            (x, y, x + num(n, "width"), y + num(n, "height"))
        })
        .ok_or("no plot frame")?;
    let texts = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| Text {
            x: num(n, "x"),
            y: num(n, "y"),
            dy: n.attribute("dy").unwrap_or("").to_string(),
            anchor: n.attribute("text-anchor").unwrap_or("start").to_string(),
            font: num(n, "font-size"),
            rotated: n
                .attribute("transform")
                .is_some_and(|t| t.starts_with("rotate(270")),
            text: n.text().unwrap_or("").trim().to_string(),
        })
        .filter(|t| !t.text.is_empty())
        .collect();
    Ok(Chart { size, plot, texts })
}

/// The tick labels of each axis and the two axis titles, told apart by where they sit.
pub struct Axes<'a> {
    pub x_ticks: Vec<&'a Text>,
    pub y_ticks: Vec<&'a Text>,
    /// The title's lines joined by two spaces (a title may take two lines).
    pub x_title: String,
    pub y_title: String,
}

/// Sorts the chart's texts into tick labels and titles.
pub fn axes(c: &Chart) -> Axes<'_> {
    let (l, _, _, b) = c.plot;
    let smallest = c.texts.iter().map(|t| t.font).fold(f64::INFINITY, f64::min);
    let below = |t: &&Text| !t.rotated && t.anchor == "middle" && t.y > b && t.dy == "0.76em";
    let mut x_ticks: Vec<&Text> = c
        .texts
        .iter()
        .filter(below)
        .filter(|t| t.font == smallest)
        .collect();
    x_ticks.sort_by(|a, b| a.x.total_cmp(&b.x));
    let mut y_ticks: Vec<&Text> = c
        .texts
        .iter()
        .filter(|t| !t.rotated && t.anchor == "end" && t.x < l && t.dy == "0.5ex")
        .collect();
    y_ticks.sort_by(|a, b| b.y.total_cmp(&a.y));
    let join = |mut lines: Vec<&Text>, key: fn(&Text) -> f64| {
        lines.sort_by(|a, b| key(a).total_cmp(&key(b)));
        lines
            .iter()
            .map(|t| t.text.as_str())
            .collect::<Vec<_>>()
            .join("  ")
    };
    let x_title = join(
        c.texts
            .iter()
            .filter(below)
            .filter(|t| t.font > smallest)
            .collect(),
        |t| t.y,
    );
    let y_title = join(c.texts.iter().filter(|t| t.rotated).collect(), |t| t.x);
    Axes {
        x_ticks,
        y_ticks,
        x_title,
        y_title,
    }
}

/// Reads "… (×10⁻⁴ + 1000)" at the end of a title: (power of ten, offset).
pub fn factor_and_offset(title: &str) -> Result<(i32, f64), String> {
    let Some(open) = title.rfind("  (").filter(|_| title.ends_with(')')) else {
        return Ok((0, 0.0));
    };
    let inner = &title[open + 3..title.len() - 1];
    let (factor, offset) = match inner.find(['+', '−']) {
        Some(i) => (inner[..i].trim(), inner[i..].trim()),
        None => (inner.trim(), ""),
    };
    let exponent = if factor.is_empty() {
        0
    } else {
        let power = factor
            .strip_prefix("×10")
            .ok_or(format!("factor {factor:?}"))?;
        superscript_number(power).ok_or(format!("exponent {power:?}"))? as i32
    };
    let offset = if offset.is_empty() {
        0.0
    } else {
        let sign = if offset.starts_with('−') { -1.0 } else { 1.0 };
        let body = offset.trim_start_matches(['+', '−']).trim();
        sign * match body.split_once("×10") {
            Some((m, p)) => {
                let p = superscript_number(p).ok_or(format!("offset {body:?}"))?;
                m.parse::<f64>()
                    .map_err(|e| format!("offset {body:?}: {e}"))?
                    * 10f64.powi(p as i32)
            }
            None => body
                .parse::<f64>()
                .map_err(|e| format!("offset {body:?}: {e}"))?,
        }
    };
    Ok((exponent, offset))
}

fn superscript_number(s: &str) -> Option<i64> {
    let digits: String = s
        .chars()
        .map(|c| match c {
            '⁻' => Some('-'),
            '⁰' => Some('0'),
            '¹' => Some('1'),
            '²' => Some('2'),
            '³' => Some('3'),
            '⁴'..='⁹' => char::from_u32(c as u32 - '⁴' as u32 + '4' as u32),
            _ => None,
        })
        .collect::<Option<String>>()?;
    digits.parse().ok()
}

/// A label as a number: the real minus sign, no hyphen, no "−0".
pub fn label_number(label: &str) -> Result<f64, String> {
    if label.contains('-') {
        return Err(format!("{label:?} uses a hyphen for minus"));
    }
    let plain = label.replace('−', "-");
    let v: f64 = plain
        .parse()
        .map_err(|_| format!("{label:?} is not a number"))?;
    if label.starts_with('−') && v == 0.0 {
        return Err(format!("{label:?} reads minus zero"));
    }
    Ok(v)
}

pub fn decimals(label: &str) -> usize {
    label.split_once('.').map_or(0, |(_, f)| f.len())
}

/// Whether `step` (> 0) is 1, 2, 2.5 or 5 times a power of ten.
pub fn is_nice(step: f64) -> bool {
    let mantissa = step / 10f64.powf(step.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .any(|m| (mantissa - m).abs() < 1e-6)
}

/// A log axis label as the logarithm of its number: "10⁻³" → −3, "2×10⁻³" → log10(2) − 3
/// (mantissa 1, 2 or 5), else `None`.
pub fn log_label_number(label: &str) -> Option<f64> {
    let (mantissa, power) = match label.split_once("×10") {
        Some((m, p)) => (m.parse::<u32>().ok()?, p),
        None => (1, label.strip_prefix("10")?),
    };
    let e = superscript_number(power)? as i32;
    [1, 2, 5]
        .contains(&mantissa)
        .then(|| f64::from(mantissa).log10() + f64::from(e))
}

/// What is wrong with a log axis: its labels read as powers of ten increasing along the axis
/// and placed where their logarithms say (positions are snapped to whole pixels).
fn check_log_axis(name: &str, ticks: &[&Text], across: bool, logs: &[f64]) -> Vec<String> {
    let mut bad = Vec::new();
    if logs.windows(2).any(|p| p[1] <= p[0]) {
        bad.push(format!("{name}: log labels not increasing: {logs:?}"));
        return bad;
    }
    let at: Vec<f64> = ticks
        .iter()
        .map(|t| if across { t.x } else { t.y })
        .collect();
    if let (Some(&l0), Some(&ln), Some(&a0), Some(&an)) =
        (logs.first(), logs.last(), at.first(), at.last())
    {
        let per = (an - a0) / (ln - l0);
        for (l, a) in logs.iter().zip(&at) {
            if (a0 + (l - l0) * per - a).abs() > 2.0 {
                bad.push(format!(
                    "{name}: log tick {l} is not where its logarithm puts it"
                ));
            }
        }
    }
    bad
}

/// What is wrong with one axis: its ticks (in order along the axis), its title, whether it runs
/// across, and the chart's length that way.
fn check_axis(
    name: &str,
    ticks: &[&Text],
    title_text: &str,
    across: bool,
    chart_len: f64,
) -> Vec<String> {
    let mut bad = Vec::new();
    let least = if chart_len < 250.0 { 3 } else { 4 };
    if ticks.len() < least {
        bad.push(format!(
            "{name}: {} labelled ticks, want {least}",
            ticks.len()
        ));
    }
    if title_text.contains('…') {
        bad.push(format!("{name}: title cut: {title_text:?}"));
    }
    let (exponent, offset) = match factor_and_offset(title_text) {
        Ok(v) => v,
        Err(e) => return vec![format!("{name}: title {title_text:?}: {e}")],
    };
    let labels: Vec<&str> = ticks.iter().map(|t| t.text.as_str()).collect();
    let logs: Option<Vec<f64>> = labels.iter().map(|l| log_label_number(l)).collect();
    if let Some(values) = logs.filter(|v| !v.is_empty() && labels.iter().any(|l| l.contains("10")))
    {
        if exponent != 0 || offset != 0.0 {
            bad.push(format!(
                "{name}: a log axis with a factor or offset: {title_text:?}"
            ));
        }
        bad.extend(check_log_axis(name, ticks, across, &values));
        return bad;
    }
    let numbers: Vec<f64> = match labels.iter().map(|l| label_number(l)).collect() {
        Ok(n) => n,
        Err(e) => return vec![format!("{name}: {e}")],
    };
    if labels.iter().any(|l| decimals(l) != decimals(labels[0])) {
        bad.push(format!("{name}: decimals differ: {labels:?}"));
    }
    if numbers.len() < 2 {
        return bad;
    }
    let step = numbers[1] - numbers[0];
    let scale = numbers.iter().fold(step.abs(), |m, v| m.max(v.abs()));
    let even = numbers
        .windows(2)
        .all(|p| ((p[1] - p[0]) - step).abs() <= 1e-9 * scale);
    if !(step > 0.0 && even) {
        bad.push(format!("{name}: not increasing evenly: {labels:?}"));
        return bad;
    }
    if !is_nice(step) {
        bad.push(format!(
            "{name}: step {step} is not 1, 2, 2.5 or 5 × 10ⁿ: {labels:?}"
        ));
    }
    let whole = |v: f64| (v - v.round()).abs() < 1e-6 + 1e-12 * v.abs();
    if !numbers.iter().all(|n| whole(n / step)) {
        bad.push(format!(
            "{name}: ticks are not multiples of the step: {labels:?}"
        ));
    }
    let value_step = step * 10f64.powi(exponent);
    if offset != 0.0 && !whole(offset / value_step) {
        bad.push(format!(
            "{name}: offset {offset} is not a multiple of the step {value_step}"
        ));
    }
    let d = decimals(labels[0]) as i32;
    if d > 0 && whole(step * 10f64.powi(d - 1)) {
        bad.push(format!(
            "{name}: more decimals than the step needs: {labels:?}"
        ));
    }
    let at: Vec<f64> = ticks
        .iter()
        .map(|t| if across { t.x } else { t.y })
        .collect();
    let gap = at[1] - at[0];
    // Each position is snapped to whole pixels, so neighbouring gaps may differ by up to 2 px.
    if at.windows(2).any(|p| ((p[1] - p[0]) - gap).abs() > 2.0) {
        bad.push(format!("{name}: ticks unevenly spaced on screen: {at:?}"));
    }
    bad
}

fn overlap(a: Rect, b: Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

fn inside(a: Rect, outer: Rect) -> bool {
    a.0 >= outer.0 && a.1 >= outer.1 && a.2 <= outer.2 && a.3 <= outer.3
}

/// Everything a reader would trip on in the chart SVG `svg` (empty: it reads well).
pub fn problems(svg: &str) -> Vec<String> {
    let chart = match read(svg) {
        Ok(c) => c,
        Err(e) => return vec![e],
    };
    let a = axes(&chart);
    let mut bad = check_axis("x", &a.x_ticks, &a.x_title, true, chart.size.0);
    bad.extend(check_axis("y", &a.y_ticks, &a.y_title, false, chart.size.1));
    let canvas = (0.0, 0.0, chart.size.0, chart.size.1);
    let p = chart.plot;
    // Reference-line labels sit inside the plot by design; every other text sits outside it.
    let outside: Vec<&Text> = chart
        .texts
        .iter()
        .filter(|t| {
            let r = t.rect();
            let (cx, cy) = ((r.0 + r.2) / 2.0, (r.1 + r.3) / 2.0);
            !(cx > p.0 && cx < p.2 && cy > p.1 && cy < p.3)
        })
        .collect();
    for t in &chart.texts {
        if t.font < 12.0 {
            bad.push(format!("{:?} is {} px, under 12", t.text, t.font));
        }
        if !inside(t.rect(), canvas) {
            bad.push(format!("{:?} leaves the canvas: {:?}", t.text, t.rect()));
        }
    }
    for (i, t) in outside.iter().enumerate() {
        if overlap(t.rect(), p) {
            bad.push(format!(
                "{:?} overlaps the plot: {:?} and {p:?}",
                t.text,
                t.rect()
            ));
        }
        for u in &outside[i + 1..] {
            if overlap(t.rect(), u.rect()) {
                bad.push(format!(
                    "{:?} overlaps {:?}: {:?} and {:?}",
                    t.text,
                    u.text,
                    t.rect(),
                    u.rect()
                ));
            }
        }
    }
    bad
}
