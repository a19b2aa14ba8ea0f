//! A `done/total` line on stderr for work long enough to wait for: drawn only when stderr is a
//! terminal (never into pipes or logs) and only once the work has taken longer than
//! [`SHOW_AFTER`], redrawn at every whole percent, cleared at the end.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// Work that finishes sooner than this shows no progress.
pub const SHOW_AFTER: Duration = Duration::from_millis(500);

/// Progress over a known number of items.
pub struct Progress {
    total: usize,
    unit: &'static str,
    started: Instant,
    shown: Option<usize>,
    terminal: bool,
}

impl Progress {
    /// Progress over `total` items called `unit` (`"poses"`, `"samples"`).
    pub fn new(total: usize, unit: &'static str) -> Progress {
        Progress {
            total,
            unit,
            started: Instant::now(),
            shown: None,
            terminal: std::io::stderr().is_terminal(),
        }
    }

    /// `done` items are finished.
    pub fn update(&mut self, done: usize) {
        if !self.terminal || self.started.elapsed() < SHOW_AFTER {
            return;
        }
        let percent = done * 100 / self.total.max(1);
        if self.shown != Some(percent) {
            self.shown = Some(percent);
            let mut err = std::io::stderr();
            let _ = write!(err, "\r{done}/{} {} ({percent}%)", self.total, self.unit);
            let _ = err.flush();
        }
    }

    /// Clears the progress line, if one was drawn.
    pub fn finish(&mut self) {
        if self.shown.is_some() {
            let _ = write!(std::io::stderr(), "\r\x1b[K");
        }
    }
}
