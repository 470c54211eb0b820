//! `harness`: what users run. So far the robot self-check ([`selfcheck`]), the task viewer
//! with the privileged oracle ([`scene`]) and demo files ([`demo`]); trial execution with methods, metrics, the paired
//! trial runner, reports and recording come with the methods.
pub mod demo;
pub mod scene;
pub mod selfcheck;
