//! Run progress on stderr: trials done, successes so far and the time left, as a bar on a
//! terminal or as a plain line every [`LINE_EVERY`] in a log (under Slurm, in CI, piped).

use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How a run reports its progress.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Progress {
    /// Nothing is printed.
    Off,
    /// A progress bar (for a terminal).
    Bar,
    /// A plain line every [`LINE_EVERY`] and one at the end (for a log file).
    Lines,
}

impl Progress {
    /// A bar when stderr is a terminal, plain lines otherwise.
    pub fn for_stderr() -> Self {
        if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
            Progress::Bar
        } else {
            Progress::Lines
        }
    }
}

/// How often a log gets a progress line.
pub const LINE_EVERY: Duration = Duration::from_secs(30);

struct State {
    done: usize,
    succeeded: usize,
    last_line: Instant,
}

/// Counts finished trials and shows them as chosen by [`Progress`].
pub struct Reporter {
    mode: Progress,
    total: usize,
    start: Instant,
    bar: Option<indicatif::ProgressBar>,
    state: Mutex<State>,
}

impl Reporter {
    /// A reporter for `total` trials to run.
    pub fn new(mode: Progress, total: usize) -> Self {
        let mode = if total == 0 { Progress::Off } else { mode };
        let bar = (mode == Progress::Bar).then(|| {
            let b = indicatif::ProgressBar::new(total as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} trials, {msg}, {elapsed} ({eta} left)",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            b.set_message("0 succeeded");
            b
        });
        let start = Instant::now();
        Self {
            mode,
            total,
            start,
            bar,
            state: Mutex::new(State {
                done: 0,
                succeeded: 0,
                last_line: start,
            }),
        }
    }

    /// One trial finished.
    pub fn trial_done(&self, success: bool) {
        let mut s = self.state.lock().expect("progress lock");
        s.done += 1;
        s.succeeded += usize::from(success);
        if let Some(b) = &self.bar {
            b.set_message(format!("{} succeeded", s.succeeded));
            b.inc(1);
        }
        if self.mode == Progress::Lines {
            let now = Instant::now();
            if now.duration_since(s.last_line) >= LINE_EVERY || s.done == self.total {
                s.last_line = now;
                eprintln!(
                    "{}",
                    line(s.done, self.total, s.succeeded, now - self.start)
                );
            }
        }
    }

    /// Clears the bar (the lines stay in the log).
    pub fn finish(self) {
        if let Some(b) = self.bar {
            b.finish_and_clear();
        }
    }
}

/// One progress line: "objr: 120/1080 trials, 14 succeeded, 5m 12s elapsed, about 41m 36s
/// left". The time left assumes the remaining trials take as long on average as those done.
pub fn line(done: usize, total: usize, succeeded: usize, elapsed: Duration) -> String {
    let left = if done == 0 {
        "time left unknown".to_string()
    } else if done >= total {
        "done".to_string()
    } else {
        let per_trial = elapsed.as_secs_f64() / done as f64;
        format!(
            "about {} left",
            hms(Duration::from_secs_f64(per_trial * (total - done) as f64))
        )
    };
    format!(
        "objr: {done}/{total} trials, {succeeded} succeeded, {} elapsed, {left}",
        hms(elapsed)
    )
}

/// A duration as "1h 02m 05s", "5m 12s" or "12s" (whole seconds).
fn hms(d: Duration) -> String {
    let s = d.as_secs();
    match (s / 3600, s % 3600 / 60, s % 60) {
        (0, 0, sec) => format!("{sec}s"),
        (0, m, sec) => format!("{m}m {sec:02}s"),
        (h, m, sec) => format!("{h}h {m:02}m {sec:02}s"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_says_done_successes_elapsed_and_left() {
        assert_eq!(
            line(120, 1080, 14, Duration::from_secs(312)),
            "objr: 120/1080 trials, 14 succeeded, 5m 12s elapsed, about 41m 36s left"
        );
        assert_eq!(
            line(0, 10, 0, Duration::from_millis(900)),
            "objr: 0/10 trials, 0 succeeded, 0s elapsed, time left unknown"
        );
        assert_eq!(
            line(10, 10, 3, Duration::from_secs(3725)),
            "objr: 10/10 trials, 3 succeeded, 1h 02m 05s elapsed, done"
        );
    }

    #[test]
    fn the_reporter_counts_trials_and_successes() {
        let r = Reporter::new(Progress::Off, 3);
        r.trial_done(true);
        r.trial_done(false);
        let s = r.state.lock().unwrap();
        assert_eq!((s.done, s.succeeded), (2, 1));
    }
}
