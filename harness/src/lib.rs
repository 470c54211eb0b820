//! `harness`: what users run. The command line is [`cli`] (the `objr` binary calls
//! [`cli::main`]; [`cli::main_with`] adds methods of your own), with one error type
//! ([`error`]). Behind it: the robot self-check ([`selfcheck`]), the task viewer with the
//! privileged oracle ([`scene`]), demo files ([`demo`]), one trial ([`trial`]), the trial
//! runner's plan ([`run`]) and its execution into a run directory ([`execute`], rows
//! [`trials_csv`]), the trial metrics ([`metrics`]), the paper's tables
//! and figure ([`report`]) and the one-command paper run ([`paper`]), shard merging
//! ([`merge`]) and the CI regression gate ([`check`]). Trials are
//! recorded as Foxglove MCAP by [`record`] and replayed by key
//! ([`replay`]); [`progress`] shows a run's progress on stderr. [`sweep`] draws success
//! against noise scale (Fig. 6) with the [`ceiling`] of the oracle planning from observations.
mod atomic;
pub mod ceiling;
pub mod check;
pub mod cli;
pub mod demo;
pub mod error;
pub mod execute;
pub mod merge;
pub mod metrics;
pub mod paper;
pub mod plan_compare;
pub mod progress;
pub mod provenance;
pub mod record;
pub mod replay;
pub mod report;
pub mod run;
pub mod scene;
pub mod selfcheck;
pub mod source_hash;
pub mod stats;
pub mod sweep;
pub mod trial;
pub mod trials_csv;
