//! `harness`: what users run: the robot self-check ([`selfcheck`]), the task viewer with the
//! privileged oracle ([`scene`]), demo files ([`demo`]), one trial ([`trial`]) and the trial
//! runner with its run directory ([`run`]), the trial metrics ([`metrics`]). Reports and
//! recording come next.
pub mod demo;
pub mod metrics;
pub mod run;
pub mod scene;
pub mod selfcheck;
pub mod trial;
