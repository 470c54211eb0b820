//! `harness`: what users run. So far the robot self-check ([`selfcheck`]) and the task viewer
//! with the privileged oracle ([`scene`]); trial execution with methods, metrics, the paired
//! trial runner, reports and recording come with the methods.
pub mod scene;
pub mod selfcheck;
