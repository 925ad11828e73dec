//! Names defined once (issue 8, point 5): the chapters, the settings with their limits, the
//! readouts, the plot kinds and the graph's quantities are defined in Rust and reach the page
//! as one description
//! (`web::description::page_description`); `index.html` and `www/*.js` hold no second list
//! of them. (The browser test `tests/e2e/settings.test.mjs` checks that every control the
//! built page offers is a setting the core takes.)
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::experiment::Chapter;
use relativistic_springs::web::description::page_description;
use relativistic_springs::web::readout::Readout;
use relativistic_springs::web::setting_specs::SETTINGS;
use serde_json::Value;
use std::path::Path;

fn read(rel: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn names(list: &Value, key: &str) -> Vec<String> {
    list.as_array()
        .map(|items| {
            items
                .iter()
                .filter_map(|i| i[key].as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn the_description_is_json_naming_every_chapter_setting_readout_and_plot() {
    let d: Value = serde_json::from_str(&page_description()).expect("valid JSON");
    let chapters: Vec<String> = Chapter::ALL
        .iter()
        .map(|c| c.as_str().to_string())
        .collect();
    assert_eq!(names(&d["chapters"], "id"), chapters);
    let settings: Vec<String> = SETTINGS.iter().map(|s| s.name.to_string()).collect();
    assert_eq!(names(&d["settings"], "name"), settings);
    let readouts: Vec<String> = Readout::ALL.iter().map(|r| r.name().to_string()).collect();
    assert_eq!(names(&d["readouts"], "name"), readouts);
    for (c, json) in Chapter::ALL
        .iter()
        .zip(d["chapters"].as_array().expect("a list"))
    {
        let listed = |key: &str| -> Vec<String> {
            json[key]
                .as_array()
                .expect("a list")
                .iter()
                .map(|v| v.as_str().unwrap_or("").to_string())
                .collect()
        };
        for name in listed("settings").iter().chain(&listed("fields")) {
            assert!(
                settings.contains(name),
                "{c:?} names unknown setting {name}"
            );
        }
        let plots: Vec<String> = c.plots().iter().map(|k| k.name().to_string()).collect();
        assert_eq!(names(&json["plots"], "name"), plots, "{c:?}");
        assert_eq!(json["title"], c.title());
        let quantities: Vec<String> = relativistic_springs::web::xy_choice::offered(*c)
            .iter()
            .map(|q| q.name().to_string())
            .collect();
        // The graph's entry lists its menus' quantities as [name, axis title] pairs.
        let graph = json["plots"]
            .as_array()
            .and_then(|plots| plots.iter().find(|p| p["name"] == "graph"))
            .expect("every chapter has a graph");
        let listed: Vec<&str> = graph["quantities"]
            .as_array()
            .expect("a list")
            .iter()
            .filter_map(|pair| pair[0].as_str())
            .collect();
        assert_eq!(listed, quantities, "{c:?}");
    }
    assert!(d["maxValueChars"].as_u64().is_some_and(|n| n > 0));
}

/// The values of every `attr="..."` in `html`.
fn attribute_values(html: &str, attr: &str) -> Vec<String> {
    let key = format!("{attr}=\"");
    html.match_indices(&key)
        .filter_map(|(at, _)| {
            let rest = &html[at + key.len()..];
            rest.find('"').map(|end| rest[..end].to_string())
        })
        .collect()
}

#[test]
fn index_html_writes_no_control_readout_or_chapter_link_of_its_own() {
    let html = read("index.html");
    for attr in [
        "data-param",
        "data-field",
        "data-slider",
        "data-error-for",
        "data-readout",
        "data-nav",
        "data-value-of",
    ] {
        assert!(
            attribute_values(&html, attr).is_empty(),
            "index.html writes {attr}: the page builds it from the description"
        );
    }
    // The chapters' prose sections: exactly the described chapters, in order.
    let chapters: Vec<String> = Chapter::ALL
        .iter()
        .map(|c| c.as_str().to_string())
        .collect();
    assert_eq!(attribute_values(&html, "data-chapter"), chapters);
    assert_eq!(attribute_values(&html, "data-widget"), chapters);
}

#[test]
fn the_page_scripts_name_no_chapter_setting_readout_or_plot() {
    let mut names: Vec<String> = Vec::new();
    names.extend(Chapter::ALL.iter().map(|c| c.as_str().to_string()));
    names.extend(SETTINGS.iter().map(|s| s.name.to_string()));
    names.extend(Readout::ALL.iter().map(|r| r.name().to_string()));
    names.extend(
        Chapter::ALL
            .iter()
            .flat_map(|c| c.plots().iter().map(|k| k.name().to_string())),
    );
    // The graph's quantities: the CSV's column names and the three read off them.
    names.extend(Chapter::ALL.iter().flat_map(|&c| {
        relativistic_springs::web::xy_choice::offered(c)
            .into_iter()
            .map(|q| q.name().to_string())
    }));
    // One-letter names ("a", "1") are too common as strings to be told apart.
    names.retain(|n| n.len() > 1);
    // Strings that are the same word for something else: an HTML element, a CSS class.
    let other_meaning = [
        ("controls.js", "\"dt\""),
        ("controls.js", "\"warning\""),
        ("readouts.js", "\"dt\""),
    ];
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("www");
    let mut found = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("www/") {
        let path = entry.expect("an entry").path();
        if path.extension().is_none_or(|e| e != "js") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        for name in &names {
            for quoted in [
                format!("\"{name}\""),
                format!("'{name}'"),
                format!("`{name}`"),
            ] {
                let file = path.file_name().and_then(|f| f.to_str()).unwrap_or("");
                if text.contains(&quoted) && !other_meaning.contains(&(file, quoted.as_str())) {
                    found.push(format!("{} names {quoted}", path.display()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "take these from the page description:\n{}",
        found.join("\n")
    );
}
