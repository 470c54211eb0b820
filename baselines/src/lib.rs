//! `baselines`: every retargeting method behind one `Retargeter` trait (ObjRetarget, OKAMI-
//! style, ORION-style, direct). Empty so far: the methods come after the tasks and the
//! demonstrations; the crate exists so the crate graph is in place.
pub use tasks;
