//! Progress bars with an estimate of the time left (indicatif), drawn on
//! standard error only when it is a terminal, and the closing summary.

use indicatif::{ProgressBar, ProgressStyle};
use std::time::{Duration, Instant};

/// A bar over `len` steps of `what` (frames, pictures).
pub fn bar(len: u64, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(len);
    let style = ProgressStyle::with_template(
        "{msg:>10} [{bar:32.cyan/blue}] {pos}/{len} {elapsed} elapsed, ETA {eta}",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar())
    .progress_chars("=> ");
    bar.set_style(style);
    bar.set_message(what.to_string());
    bar
}

/// What a command wrote and how long it took.
#[derive(Debug)]
pub struct Summary {
    start: Instant,
    files: Vec<String>,
}

impl Default for Summary {
    fn default() -> Summary {
        Summary::new()
    }
}

impl Summary {
    /// A summary whose clock starts now.
    pub fn new() -> Summary {
        Summary {
            start: Instant::now(),
            files: Vec::new(),
        }
    }

    /// Records a file written.
    pub fn wrote(&mut self, file: impl Into<String>) {
        self.files.push(file.into());
    }

    /// The time since the summary started.
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }

    /// The closing line: the files (the first and last of a long list)
    /// and the time taken.
    pub fn line(&self) -> String {
        let secs = self.elapsed().as_secs_f64();
        match self.files.as_slice() {
            [] => format!("wrote nothing in {secs:.2} s"),
            [one] => format!("wrote {one} in {secs:.2} s"),
            [first, .., last] => format!(
                "wrote {} files ({first} .. {last}) in {secs:.2} s ({:.1} ms each)",
                self.files.len(),
                secs * 1e3 / self.files.len() as f64
            ),
        }
    }
}
