//! The task registry: every task the CLI, the oracle sweep and the reports know. Adding a task
//! is its file, its `pub mod` line in `lib.rs` and one line in [`all`].

use crate::task::Task;

/// Every task, in the paper's Table I order of the DESIGN (ids are stable).
pub fn all() -> Vec<Box<dyn Task>> {
    vec![
        Box::new(crate::sequential_place::SequentialPlace),
        Box::new(crate::soft_place::SoftPlace),
        Box::new(crate::drawer_close::DrawerClose),
        Box::new(crate::fruit_place::FruitPlace),
        Box::new(crate::pour_water::PourWater),
        Box::new(crate::bimanual_place::BimanualPlace),
    ]
}

/// The ids of every task.
pub fn ids() -> Vec<&'static str> {
    all().iter().map(|t| t.id()).collect()
}

/// The task with this id.
pub fn by_id(id: &str) -> Option<Box<dyn Task>> {
    all().into_iter().find(|t| t.id() == id)
}
