//! Decimal numbers as a reader writes them: exact powers of ten, fixed-point labels with the
//! real minus sign (U+2212) and never "−0", superscript powers (×10⁻⁵) and scientific notation.

/// The real minus sign, wider and higher than a hyphen.
pub const MINUS: char = '\u{2212}';

/// `x` × 10^`e`, correctly rounded when `x` is an integer below 2^53 and |e| ≤ 22.
pub(crate) fn scale10(x: f64, e: i32) -> f64 {
    match e {
        0..=22 => x * 10f64.powi(e),
        -22..=-1 => x / 10f64.powi(-e),
        // Outside f64's exact powers of ten, let the parser round (rare: only huge or tiny axes).
        _ => format!("{x}e{e}").parse().unwrap_or(f64::NAN),
    }
}

/// ⌊log10 |v|⌋, robust to log10's rounding at exact powers of ten.
pub(crate) fn decade(v: f64) -> i32 {
    let v = v.abs();
    if !(v.is_finite() && v > 0.0) {
        return 0;
    }
    let mut e = v.log10().floor() as i32;
    if scale10(1.0, e + 1) <= v {
        e += 1;
    } else if scale10(1.0, e) > v {
        e -= 1;
    }
    e
}

/// `value` in scientific notation as a reader writes it, with `decimals` decimals in the
/// mantissa: 4.93×10⁻⁶ (plain when the power is 0; "∞", "−∞" or "NaN" when not finite).
pub fn scientific(value: f64, decimals: usize) -> String {
    if !value.is_finite() {
        let text = if value.is_nan() { "NaN" } else { "∞" };
        let sign = if value < 0.0 {
            MINUS.to_string()
        } else {
            String::new()
        };
        return format!("{sign}{text}");
    }
    let text = format!("{value:.decimals$e}");
    let (mantissa, power) = text.split_once('e').unwrap_or((&text, "0"));
    let mantissa = mantissa.replace('-', &MINUS.to_string());
    match power.parse::<i32>() {
        Ok(0) | Err(_) => mantissa,
        Ok(p) => format!("{mantissa}×10{}", superscript(p)),
    }
}

/// The superscript digits 0 to 9.
const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];

/// The power [`superscript`] wrote ("⁻⁵" → −5); `None` for anything else.
pub fn parse_superscript(text: &str) -> Option<i32> {
    let (negative, digits) = match text.strip_prefix('⁻') {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let plain: String = digits
        .chars()
        .map(|c| {
            DIGITS
                .iter()
                .position(|&d| d == c)
                .map(|i| char::from(b'0' + i as u8))
        })
        .collect::<Option<String>>()?;
    let n: i32 = plain.parse().ok()?;
    Some(if negative { -n } else { n })
}

/// `n` in Unicode superscript digits, with the superscript minus: −5 → "⁻⁵".
pub fn superscript(n: i32) -> String {
    let digits = n.unsigned_abs().to_string();
    let sign = (n < 0).then_some('⁻');
    sign.into_iter()
        .chain(digits.bytes().map(|b| DIGITS[usize::from(b - b'0')]))
        .collect()
}

/// `x` × 10^`e` for any finite `x` (one rounding for |e| ≤ 22; in steps beyond, so that
/// subnormal values times 10^310 do not meet an infinite power of ten).
pub(crate) fn scale10_f(x: f64, e: i32) -> f64 {
    match e {
        0..=22 => x * 10f64.powi(e),
        -22..=-1 => x / 10f64.powi(-e),
        23..=300 | -300..=-23 => x * scale10(1.0, e),
        _ => scale10_f(scale10_f(x, e / 2), e - e / 2),
    }
}

/// The integer `units` (a whole number of 10^−`decimals`) written with `decimals` decimals
/// and the real minus sign; zero never gets a sign.
pub(crate) fn fixed(units: f64, decimals: i32) -> String {
    let d = decimals.max(0) as usize;
    let digits = format!("{:0>width$.0}", units.abs(), width = d + 1);
    let (int, frac) = digits.split_at(digits.len() - d);
    let sign = if units < 0.0 {
        MINUS.to_string()
    } else {
        String::new()
    };
    if d == 0 {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decades_are_exact_at_powers_of_ten() {
        for e in -300..300 {
            assert_eq!(decade(scale10(1.0, e)), e, "10^{e}");
            assert_eq!(decade(scale10(9.99, e)), e, "9.99×10^{e}");
        }
    }

    #[test]
    fn fixed_point_never_reads_minus_zero() {
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-5.0, 2), "−0.05");
        assert_eq!(fixed(120.0, 0), "120");
        assert_eq!(fixed(-15.0, 1), "−1.5");
    }

    #[test]
    fn superscripts_read_back() {
        for n in [-308, -5, 0, 7, 12, 310] {
            assert_eq!(parse_superscript(&superscript(n)), Some(n));
        }
        for bad in ["", "⁻", "5", "¹x", "⁻⁻¹"] {
            assert_eq!(parse_superscript(bad), None, "{bad}");
        }
    }

    #[test]
    fn scientific_notation_uses_superscripts() {
        assert_eq!(scientific(4.93e-6, 2), "4.93×10⁻⁶");
        assert_eq!(scientific(-1234.5, 1), "−1.2×10³");
        assert_eq!(scientific(2.5, 1), "2.5");
        assert_eq!(scientific(f64::NEG_INFINITY, 1), "−∞");
    }

    #[test]
    fn superscripts() {
        assert_eq!(superscript(-5), "⁻⁵");
        assert_eq!(superscript(300), "³⁰⁰");
        assert_eq!(superscript(0), "⁰");
    }
}
