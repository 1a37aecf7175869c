//! Progress bars of the long commands, on standard error.
//!
//! A bar is drawn only when a person can see it: standard error is a
//! terminal (not a pipe or a file), `TERM` is set and not `dumb`, and the
//! command was not asked for machine output (`--json`). Otherwise every call
//! is a no-op, so that a command calls the same lines either way:
//!
//! ```ignore
//! let bar = Progress::new("stability-map", cells.len(), "cells", args.json);
//! cells.par_iter().for_each(|c| { work(c); bar.inc(1); });
//! bar.finish();
//! ```
//!
//! The bar shows the command, a bar, `done/total UNIT`, the elapsed time and
//! an estimate of the time left (from the rate so far), and an optional
//! message (e.g. the speed being run). [`Progress`] is `Clone + Send + Sync`:
//! parallel workers (rayon) may share one. [`Progress::println`] prints a log
//! line above the bar (or plainly on standard error when there is no bar),
//! for commands that also log their steps.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressFinish, ProgressStyle};
use std::io::IsTerminal;

/// A progress bar on standard error, or nothing (see the module documentation).
#[derive(Clone)]
pub struct Progress {
    bar: ProgressBar,
}

/// Whether a bar would be seen: standard error is a terminal that can draw
/// one and the command is not `quiet` (its output is for a program).
pub fn visible(quiet: bool) -> bool {
    let dumb = std::env::var("TERM").map_or(true, |t| t.is_empty() || t == "dumb");
    !quiet && !dumb && std::io::stderr().is_terminal()
}

impl Progress {
    /// A bar of `total` steps counted in `unit` (plural, e.g. `"cells"`,
    /// `"speeds"`, `"steps"`) for `command`; hidden when [`visible`]`(quiet)`
    /// is false.
    pub fn new(command: &str, total: usize, unit: &str, quiet: bool) -> Progress {
        let target = if visible(quiet) { ProgressDrawTarget::stderr_with_hz(10) } else { ProgressDrawTarget::hidden() };
        // Dropped unfinished (a command returning an error), the bar clears
        // itself so that the error message starts on a clean line.
        let bar = ProgressBar::with_draw_target(Some(total as u64), target).with_finish(ProgressFinish::AndClear);
        let template = format!("{command} {{bar:32}} {{pos}}/{{len}} {unit}  {{elapsed}} elapsed, ≈ {{eta}} left  {{msg}}");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style.progress_chars("=> "));
        }
        Progress { bar }
    }

    /// Whether the bar is drawn.
    pub fn is_shown(&self) -> bool {
        !self.bar.is_hidden()
    }

    /// `n` more steps done.
    pub fn inc(&self, n: usize) {
        self.bar.inc(n as u64);
    }

    /// `done` steps done in all.
    pub fn set(&self, done: usize) {
        self.bar.set_position(done as u64);
    }

    /// Changes the total (when a command learns how much is left).
    pub fn set_total(&self, total: usize) {
        self.bar.set_length(total as u64);
    }

    /// The text after the estimate, e.g. `"V = 42.0 m/s"`.
    pub fn message(&self, text: impl Into<String>) {
        self.bar.set_message(text.into());
    }

    /// Prints `line` on standard error above the bar (plainly when there is
    /// no bar, so that a command's log reads the same in a pipe).
    pub fn println(&self, line: impl AsRef<str>) {
        if self.is_shown() {
            self.bar.println(line);
        } else {
            eprintln!("{}", line.as_ref());
        }
    }

    /// Removes the bar: what the command prints next starts on a clean line.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
