//! A drag of a release on the scene while it lasts (see `widget_drag`): what the widget
//! holds between the pointer's events, in a file of its own so that the widget can hold it
//! without depending on the file that implements the dragging.

use super::drag::Drag;
use super::settings::{format_number, Settings};
use super::snapshot::DragNote;

/// A drag in progress and what it has reached.
pub struct Held {
    /// The handle taken, its track and the value reached.
    pub(super) drag: Drag,
    /// The settings the value reached gives, or the core's reason why that release is refused.
    pub(super) trial: Result<Settings, String>,
    /// What the page says beside the field ("" for nothing).
    pub(super) message: String,
    /// Where the main lane's masses are drawn for the value reached.
    pub(super) drawn: [f64; 2],
}

impl Held {
    /// The value reached as a field shows it, and the note for the snapshot.
    pub fn note(&self) -> (String, DragNote) {
        let note = DragNote {
            setting: self.drag.handle.setting(),
            message: self.message.clone(),
            releasable: self.trial.is_ok(),
        };
        (format_number(self.drag.value), note)
    }
}
