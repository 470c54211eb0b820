//! `harness`: what users run. For now the robot self-check; trial execution, metrics, the
//! paired trial runner, reports and recording come with the tasks and methods.
pub mod selfcheck;
