//! `tasks`: the six tabletop tasks, demonstrator profiles, the perception model and the demo
//! file format. So far: seeded layout sampling ([`layout`]) and the staged-success predicates
//! and failure labels ([`success`]); the tasks themselves are the next
//! issue.
pub mod layout;
pub mod success;
pub use scenes;
