//! The method registry: every retargeting method the CLI, `objr paper` and the reports know.
//! Adding a method is its file, its `pub mod` line in `lib.rs` and one line in [`all`].

use crate::retargeter::Retargeter;

/// Every registered method (add yours here).
pub fn all() -> Vec<Box<dyn Retargeter>> {
    vec![
        Box::new(crate::direct::Direct),
        Box::new(crate::objretarget::ObjRetarget::default()),
        Box::new(crate::okami::Okami::default()),
        Box::new(crate::orion::Orion::default()),
    ]
}

/// The ids of every registered method.
pub fn ids() -> Vec<&'static str> {
    all().iter().map(|m| m.id()).collect()
}

/// The registered method with this id.
pub fn by_id(id: &str) -> Option<Box<dyn Retargeter>> {
    all().into_iter().find(|m| m.id() == id)
}
