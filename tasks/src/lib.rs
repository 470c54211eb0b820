//! `tasks`: the six tabletop tasks ([`task::Task`], one file each), their seeded layouts
//! ([`layout`]), staged-success predicates and failure labels ([`success`]) and the privileged
//! oracle that proves each solvable ([`oracle`]); synthetic human demonstrations ([`demo`], files: [`demo_file`], Foxglove MCAP helpers:
//! [`foxglove`]) by
//! demonstrator profiles ([`demonstrator`]), and the perception model that is all a method
//! sees of them and of a trial ([`perception`]). [`fixture`] sets up one trial as `objr run`
//! does, for tests and examples.
pub mod bimanual_place;
pub mod demo;
pub mod demo_file;
pub mod demonstrator;
pub mod drawer_close;
pub mod fixture;
pub mod foxglove;
pub mod fruit_place;
pub mod layout;
pub mod oracle;
pub mod perception;
pub mod pour_water;
pub mod registry;
pub mod sequential_place;
pub mod soft_place;
pub mod step;
pub mod success;
pub mod task;
pub use scenes;
