//! `harness`: what users run: the robot self-check ([`selfcheck`]), the task viewer with the
//! privileged oracle ([`scene`]), demo files ([`demo`]), one trial ([`trial`]) and the trial
//! runner with its run directory ([`run`]), the trial metrics ([`metrics`]), the paper's tables
//! and figure ([`report`]) and the one-command paper run ([`paper`]). Recording comes next.
pub mod demo;
pub mod metrics;
pub mod paper;
pub mod report;
pub mod run;
pub mod scene;
pub mod selfcheck;
pub mod trial;
