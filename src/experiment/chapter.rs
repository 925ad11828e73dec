//! The chapters of the thesis (and this project's chapter 4, beyond it) as the page and the experiment table know them: an id (the page's
//! `chapter` parameter), a title, and the model each is about.

use std::str::FromStr;

use crate::error::SpringsError;
use crate::params::Model;

/// One chapter, named as in the page's `chapter` query parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Chapter {
    /// `intro`: the classical oscillator.
    Intro,
    /// `1`: relativistic momentum, with the classical run as comparison.
    Relativistic,
    /// `2`: the delayed (retarded) force between two masses.
    Delayed,
    /// `3`: both corrections, plain and rest-frame stiffness side by side.
    Combined,
    /// `4`: beyond the thesis, the spring given a body: model R (the delayed force with a rest
    /// length) beside model C (the chain) from one release.
    SpringBody,
    /// `closing`: all four models from one release.
    Closing,
}

impl Chapter {
    /// Every chapter, in reading order.
    pub const ALL: [Chapter; 6] = [
        Chapter::Intro,
        Chapter::Relativistic,
        Chapter::Delayed,
        Chapter::Combined,
        Chapter::SpringBody,
        Chapter::Closing,
    ];

    /// The name used in the `chapter` query parameter.
    pub fn as_str(self) -> &'static str {
        match self {
            Chapter::Intro => "intro",
            Chapter::Relativistic => "1",
            Chapter::Delayed => "2",
            Chapter::Combined => "3",
            Chapter::SpringBody => "4",
            Chapter::Closing => "closing",
        }
    }

    /// The chapter's title as the page's navigation shows it (a no-break space keeps a
    /// chapter's number with its name).
    pub fn title(self) -> &'static str {
        match self {
            Chapter::Intro => "Introduction",
            Chapter::Relativistic => "1\u{a0}Relativistic momentum",
            Chapter::Delayed => "2\u{a0}Delayed force",
            Chapter::Combined => "3\u{a0}Both together",
            Chapter::SpringBody => "4\u{a0}A spring with a body",
            Chapter::Closing => "Closing",
        }
    }

    /// The model this chapter is about.
    pub fn model(self) -> Model {
        match self {
            Chapter::Intro => Model::Classical,
            Chapter::Relativistic => Model::Relativistic,
            // Model R, the delayed force with a rest length; the chain runs beside it.
            Chapter::Delayed | Chapter::SpringBody => Model::Delayed,
            Chapter::Combined | Chapter::Closing => Model::Combined,
        }
    }
}

impl FromStr for Chapter {
    type Err = SpringsError;

    fn from_str(s: &str) -> Result<Chapter, SpringsError> {
        Chapter::ALL
            .into_iter()
            .find(|c| c.as_str() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Chapter::ALL.iter().map(|c| c.as_str()).collect();
                SpringsError::InvalidParam {
                    name: "chapter",
                    value: s.to_string(),
                    allowed: format!("must be one of {}", names.join(", ")),
                }
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chapter_names_round_trip_and_unknown_is_an_error() {
        for chapter in Chapter::ALL {
            assert_eq!(chapter.as_str().parse::<Chapter>(), Ok(chapter));
        }
        let err = "5".parse::<Chapter>().expect_err("no chapter 5");
        assert_eq!(
            err.to_string(),
            "chapter = 5: must be one of intro, 1, 2, 3, 4, closing"
        );
    }
}
