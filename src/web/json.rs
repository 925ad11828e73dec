//! A few lines of JSON writing for what the page reads from Rust (its description, the widget's
//! snapshot): strings escaped, objects and arrays from already-written values, numbers finite
//! or `null`. The crate has no JSON dependency, and these texts are small.

/// A JSON string literal.
pub fn text(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A JSON object from (key, already-written value) pairs.
pub fn object(fields: &[(&str, String)]) -> String {
    let inner: Vec<String> = fields
        .iter()
        .map(|(k, v)| format!("{}:{v}", text(k)))
        .collect();
    format!("{{{}}}", inner.join(","))
}

/// A JSON array from already-written values.
pub fn array(items: impl IntoIterator<Item = String>) -> String {
    let inner: Vec<String> = items.into_iter().collect();
    format!("[{}]", inner.join(","))
}

/// A finite number in its shortest form that reads back the same, else `null`.
pub fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        "null".to_string()
    }
}

/// `true` or `false`.
pub fn boolean(b: bool) -> String {
    b.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings_are_escaped_and_numbers_finite() {
        assert_eq!(text("a \"b\" \\ \n"), "\"a \\\"b\\\" \\\\ \\u000a\"");
        assert_eq!(number(f64::INFINITY), "null");
        assert_eq!(number(0.001), "0.001");
        let o = object(&[("a", array([number(1.0), boolean(true)]))]);
        assert_eq!(o, "{\"a\":[1,true]}");
    }
}
