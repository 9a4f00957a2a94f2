//! Colour for the words a person scans for on stderr (`error:`, `warning:`, `note:`), on a
//! terminal only: never when stderr is a pipe or a file, and never with `NO_COLOR` set to
//! anything but the empty string (<https://no-color.org>).

use anstyle::{AnsiColor, Style};
use std::io::IsTerminal;

/// Whether stderr gets colour.
pub fn colour() -> bool {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    !no_color && std::io::stderr().is_terminal()
}

fn painted(word: &str, style: Style) -> String {
    if colour() {
        format!("{style}{word}{style:#}")
    } else {
        word.to_string()
    }
}

/// `error:`, red and bold on a terminal.
pub fn error_word() -> String {
    painted("error:", AnsiColor::Red.on_default().bold())
}

/// `warning:`, yellow and bold on a terminal.
pub fn warning_word() -> String {
    painted("warning:", AnsiColor::Yellow.on_default().bold())
}

/// `note:`, cyan on a terminal.
pub fn note_word() -> String {
    painted("note:", AnsiColor::Cyan.on_default())
}

/// Prints `warning: {message}` on stderr (above a progress bar, if one is drawn); nothing
/// with `-qq`.
pub fn warn(message: impl std::fmt::Display) {
    if super::progress::silent() {
        return;
    }
    super::progress::above_bar(|| eprintln!("{} {message}", warning_word()));
}

/// Prints `note: {message}` on stderr (above a progress bar, if one is drawn); nothing with
/// `-qq`.
pub fn note(message: impl std::fmt::Display) {
    if super::progress::silent() {
        return;
    }
    super::progress::above_bar(|| eprintln!("{} {message}", note_word()));
}
