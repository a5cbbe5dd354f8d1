//! Progress on stderr for the commands that can take more than a few seconds (`cad`, `dv`,
//! `slice`, `batch`, `demo`; `aspects` and `verify` can use it the same way): an indicatif bar
//! or a spinner with the elapsed time and the current step, and a line per finished step.
//!
//! Drawn only when stderr is a terminal and `--quiet` was not given, so pipes, files, scripts
//! and tests see nothing (no stray output to parse around). Usage:
//!
//! ```no_run
//! use rps3::cli::progress::Progress;
//! let p = Progress::spinner(false);       // quiet = false
//! p.step("exact projection");             // the spinner shows the step
//! p.step("sample slices");                // "done: exact projection (1.2 s)" stays above it
//! let bar = Progress::bar(false, 40, "certificates");
//! bar.inc(1);                             // from any thread: `bar.handle()` is a clone
//! ```
//!
//! Dropping a `Progress` clears it (the last step's line is printed first).

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Whether progress is drawn: stderr is a terminal and the user did not ask for quiet.
pub fn wanted(quiet: bool) -> bool {
    !quiet && std::io::stderr().is_terminal()
}

/// A spinner or a bar on stderr (hidden when not [`wanted`]).
pub struct Progress {
    bar: ProgressBar,
    /// The running step and when it started (for its "done" line).
    current: Mutex<Option<(String, Instant)>>,
}

impl Progress {
    fn styled(bar: ProgressBar, template: &str) -> Progress {
        if let Ok(style) = ProgressStyle::with_template(template) {
            bar.set_style(style);
        }
        Progress { bar, current: Mutex::new(None) }
    }

    /// A spinner with the elapsed time and the current step, ticking on its own (for steps
    /// whose length is not known in advance).
    pub fn spinner(quiet: bool) -> Progress {
        if !wanted(quiet) {
            return Progress::hidden();
        }
        let p = Progress::styled(ProgressBar::new_spinner(), "{spinner} [{elapsed_precise}] {wide_msg}");
        p.bar.enable_steady_tick(Duration::from_millis(120));
        p
    }

    /// A bar over `len` items called `unit` ("rows", "slices", "certificates"); the length can
    /// be set later with [`Progress::set_length`].
    pub fn bar(quiet: bool, len: u64, unit: &str) -> Progress {
        if !wanted(quiet) {
            return Progress::hidden();
        }
        let template = format!("{{spinner}} [{{elapsed_precise}}] {{wide_bar}} {{pos}}/{{len}} {unit}  {{per_sec}}  ETA {{eta}}  {{msg}}");
        let p = Progress::styled(ProgressBar::new(len), &template);
        p.bar.enable_steady_tick(Duration::from_millis(250));
        p
    }

    /// Draws nothing.
    pub fn hidden() -> Progress {
        Progress { bar: ProgressBar::hidden(), current: Mutex::new(None) }
    }

    /// Starts a step: the previous one gets its "done" line (with its time) above the bar.
    pub fn step(&self, msg: impl Into<String>) {
        let msg = msg.into();
        self.end_step();
        self.bar.set_message(msg.clone());
        if let Ok(mut c) = self.current.lock() {
            *c = Some((msg, Instant::now()));
        }
    }

    /// Shows `msg` next to the bar without starting a step (no "done" line later).
    pub fn message(&self, msg: impl Into<String>) {
        self.bar.set_message(msg.into());
    }

    fn end_step(&self) {
        let done = self.current.lock().ok().and_then(|mut c| c.take());
        if let Some((msg, t)) = done {
            self.bar.println(format!("  done: {msg} ({:.1} s)", t.elapsed().as_secs_f64()));
        }
    }

    /// Advances the bar by `n` items.
    pub fn inc(&self, n: u64) {
        self.bar.inc(n);
    }

    /// Sets the bar's total.
    pub fn set_length(&self, len: u64) {
        self.bar.set_length(len);
    }

    /// The underlying indicatif bar, to hand to library code or worker threads (a clone that
    /// draws on the same line; hidden when this one is).
    pub fn handle(&self) -> ProgressBar {
        self.bar.clone()
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.end_step();
        self.bar.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quiet_or_not_a_terminal_draws_nothing() {
        // under `cargo test` stderr is captured (not a terminal); quiet always hides
        for p in [Progress::spinner(true), Progress::bar(true, 10, "rows"), Progress::hidden()] {
            assert!(p.handle().is_hidden());
            p.step("a step");
            p.inc(1);
        }
        if !std::io::stderr().is_terminal() {
            assert!(Progress::spinner(false).handle().is_hidden());
        }
    }
}
