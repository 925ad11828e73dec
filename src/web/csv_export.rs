//! The page's side of a CSV export in parts ([`crate::csv_parts`]): the widget starts one and
//! gives its parts to `www/export.js`, which writes one a task.

#[cfg(target_arch = "wasm32")]
mod page {
    use wasm_bindgen::prelude::*;

    use super::super::widget::Widget;
    use crate::csv_parts::CsvExport;

    #[wasm_bindgen]
    impl Widget {
        /// Starts exporting run `run` (as [`Widget::export_csv`] numbers them) as CSV as it
        /// is now; returns its number of rows. The text comes in parts from
        /// [`Widget::export_csv_part`].
        pub fn export_csv_start(&mut self, run: usize) -> Result<usize, JsValue> {
            let export = CsvExport::new(self.export_run(run)?);
            let rows = export.rows();
            self.csv = Some(export);
            Ok(rows)
        }

        /// The next part of the CSV started by [`Widget::export_csv_start`]: at most `rows`
        /// rows; `undefined` once it is all given (or none was started).
        pub fn export_csv_part(&mut self, rows: usize) -> Option<String> {
            let part = self.csv.as_mut()?.part(rows);
            if part.is_none() {
                self.csv = None;
            }
            part
        }
    }
}
