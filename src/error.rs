//! Whose fault an error is, for every error type of the library in one place: the user's input
//! (a front end exits with 2, or raises `ValueError`) or an internal failure (exit 1).

use std::error::Error;

/// `Some(true)` when `e` is one of the library's errors and the input's fault, `Some(false)`
/// when it is one of them and an internal failure, `None` when it is not the library's.
pub fn is_input_error(e: &(dyn Error + 'static)) -> Option<bool> {
    if let Some(m) = e.downcast_ref::<crate::model::ModelError>() {
        return Some(m.is_input_error());
    }
    if let Some(s) = e.downcast_ref::<crate::signal::SignalError>() {
        return Some(s.is_input_error());
    }
    if let Some(c) = e.downcast_ref::<crate::campaign::CampaignError>() {
        return Some(c.is_input_error());
    }
    if let Some(l) = e.downcast_ref::<crate::modal::LscfError>() {
        return Some(l.is_input_error());
    }
    if e.downcast_ref::<crate::order::OrderError>().is_some() {
        return Some(true);
    }
    if e.downcast_ref::<crate::freqlist::FrequencyListError>()
        .is_some()
    {
        return Some(true);
    }
    None
}
