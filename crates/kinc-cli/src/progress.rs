//! A progress bar on stderr for work long enough to wait for (indicatif's): drawn only when
//! stderr is a terminal (never into pipes or logs) and only once the work has taken longer than
//! [`SHOW_AFTER`], cleared at the end.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

/// Work that finishes sooner than this shows no progress.
pub const SHOW_AFTER: Duration = Duration::from_millis(500);

/// How the bar reads: `[####    ] 1200/5000 poses (24%, 3s left)`.
const TEMPLATE: &str = "[{bar:30}] {pos}/{len} {msg} ({percent}%, {eta} left)";

/// Progress over a known number of items.
pub struct Progress {
    total: usize,
    unit: &'static str,
    started: Instant,
    /// The bar, once the work has taken longer than [`SHOW_AFTER`].
    bar: Option<ProgressBar>,
}

impl Progress {
    /// Progress over `total` items called `unit` (`"poses"`, `"samples"`).
    pub fn new(total: usize, unit: &'static str) -> Progress {
        Progress {
            total,
            unit,
            started: Instant::now(),
            bar: None,
        }
    }

    /// `done` items are finished.
    pub fn update(&mut self, done: usize) {
        if self.bar.is_none() && self.started.elapsed() >= SHOW_AFTER {
            // Hidden by indicatif itself when stderr is not a terminal.
            let bar = ProgressBar::with_draw_target(
                Some(self.total as u64),
                ProgressDrawTarget::stderr(),
            );
            if let Ok(style) = ProgressStyle::with_template(TEMPLATE) {
                bar.set_style(style.progress_chars("#> "));
            }
            bar.set_message(self.unit);
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position(done as u64);
        }
    }

    /// Clears the bar, if one was drawn.
    pub fn finish(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
