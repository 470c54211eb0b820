//! `tasks`: the six tabletop tasks, demonstrator profiles, the perception model and the demo
//! file format. Empty so far: the tasks are the next issue; the crate exists so the crate
//! graph `scenes ← tasks ← baselines ← harness` is in place.
pub use scenes;
