//! The task registry: every task the CLI, the oracle sweep and the reports know.
//!
//! The built-in tasks are [`BUILTIN`], in the paper's Table I order of the DESIGN (ids are
//! stable). A task of your own is registered in one of two ways:
//! - in your own binary, without touching this crate: [`install`] it before the CLI runs
//!   (`harness::cli::main_with`, shown by `harness/examples/own_task.rs`);
//! - in this crate: its file under `src/` and one line in [`BUILTIN`] (plus its `pub mod`).

use crate::task::Task;
use std::sync::OnceLock;

/// Makes a task value.
pub type Factory = fn() -> Box<dyn Task>;

/// The built-in tasks, in order.
pub const BUILTIN: [Factory; 6] = [
    || Box::new(crate::sequential_place::SequentialPlace),
    || Box::new(crate::soft_place::SoftPlace),
    || Box::new(crate::drawer_close::DrawerClose),
    || Box::new(crate::fruit_place::FruitPlace),
    || Box::new(crate::pour_water::PourWater),
    || Box::new(crate::bimanual_place::BimanualPlace),
];

static REGISTRY: OnceLock<Vec<Factory>> = OnceLock::new();

fn factories() -> &'static [Factory] {
    REGISTRY.get_or_init(|| BUILTIN.to_vec())
}

/// Adds `extra` after the built-in tasks, for the rest of the process. An id that is already
/// taken is refused, naming it. The registry is fixed at its first use: a second call, or a
/// call after anything has looked a task up, is refused saying so.
pub fn install(extra: &[Factory]) -> Result<(), String> {
    let mut all = BUILTIN.to_vec();
    for f in extra {
        let id = f().id();
        if all.iter().any(|g| g().id() == id) {
            return Err(format!("task '{id}' is registered twice"));
        }
        all.push(*f);
    }
    REGISTRY.set(all).map_err(|_| {
        "the task registry is already fixed (installed before, or looked up): install tasks \
         once, before any lookup"
            .into()
    })
}

/// Every registered task.
pub fn all() -> Vec<Box<dyn Task>> {
    factories().iter().map(|f| f()).collect()
}

/// The ids of every registered task.
pub fn ids() -> Vec<&'static str> {
    all().iter().map(|t| t.id()).collect()
}

/// The registered task with this id.
pub fn by_id(id: &str) -> Option<Box<dyn Task>> {
    all().into_iter().find(|t| t.id() == id)
}
