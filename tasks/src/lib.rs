//! `tasks`: the six tabletop tasks, demonstrator profiles, the perception model and the demo
//! file format. So far: seeded layout sampling ([`layout`]); the tasks themselves are the next
//! issue.
pub mod layout;
pub use scenes;
