//! The page's clock (`performance.now()`) and the budgets of a frame measured on it
//! (web::frame_budget), for the widget and its frame.

use super::frame_budget::Budget;

/// The page's clock in ms (`performance.now()`; 0 without one, when every budget lasts until
/// its work is done).
pub(super) fn page_clock() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// A budget on the page's clock.
pub(super) type PageBudget = Budget<fn() -> f64>;

/// "Is there time left?" for `ms` from now, as the runner asks it between slices.
pub(super) fn budget_left(ms: f64) -> impl FnMut() -> bool {
    let mut budget: PageBudget = Budget::new(page_clock, ms);
    move || budget.left()
}
