//! The task registry: every task the CLI, the oracle sweep and the reports know, and the
//! [`Registry`] it is made of (the method registry, `baselines::registry`, is another).
//!
//! The built-in tasks are [`BUILTIN`], in the paper's Table I order of the DESIGN (ids are
//! stable). A task of your own is registered in one of two ways:
//! - in your own binary, without touching this crate: [`install`] it before the CLI runs
//!   (`harness::cli::main_with`, shown by `harness/examples/own_task.rs`);
//! - in this crate: its file under `src/` and one line in [`BUILTIN`] (plus its `pub mod`).

use crate::task::Task;
use std::sync::OnceLock;

/// Makes one value of a registry.
pub type Maker<T> = fn() -> Box<T>;

/// The registered values of one kind (tasks, methods): built-in factories, extended once by
/// [`Registry::install`]. Each lookup makes fresh values.
pub struct Registry<T: ?Sized + 'static> {
    /// What it registers, for its errors ("task", "method").
    kind: &'static str,
    builtin: &'static [Maker<T>],
    /// A value's id.
    id: fn(&T) -> &'static str,
    installed: OnceLock<Vec<Maker<T>>>,
}

impl<T: ?Sized + 'static> Registry<T> {
    /// A registry of `builtin`, whose values `id` names.
    pub const fn new(
        kind: &'static str,
        builtin: &'static [Maker<T>],
        id: fn(&T) -> &'static str,
    ) -> Self {
        Self {
            kind,
            builtin,
            id,
            installed: OnceLock::new(),
        }
    }

    fn factories(&self) -> &[Maker<T>] {
        self.installed.get_or_init(|| self.builtin.to_vec())
    }

    /// Adds `extra` after the built-in values, for the rest of the process. An id that is
    /// already taken is refused, naming it. The registry is fixed at its first use: a second
    /// call, or a call after anything has looked a value up (a factory that looks one up
    /// included), is refused saying so.
    pub fn install(&self, extra: &[Maker<T>]) -> Result<(), String> {
        let mut all = self.builtin.to_vec();
        for f in extra {
            let id = (self.id)(f().as_ref());
            if all.iter().any(|g| (self.id)(g().as_ref()) == id) {
                return Err(format!("{} '{id}' is registered twice", self.kind));
            }
            all.push(*f);
        }
        self.installed.set(all).map_err(|_| {
            format!(
                "the {} registry is already fixed (installed before, or looked up): install \
                 {}s once, before any lookup",
                self.kind, self.kind
            )
        })
    }

    /// Every registered value, fresh.
    pub fn all(&self) -> Vec<Box<T>> {
        self.factories().iter().map(|f| f()).collect()
    }

    /// The ids of every registered value.
    pub fn ids(&self) -> Vec<&'static str> {
        self.all().iter().map(|v| (self.id)(v.as_ref())).collect()
    }

    /// A fresh value of the registered one with this id.
    pub fn by_id(&self, id: &str) -> Option<Box<T>> {
        self.all().into_iter().find(|v| (self.id)(v.as_ref()) == id)
    }
}

/// Makes a task value.
pub type Factory = Maker<dyn Task>;

/// The built-in tasks, in order.
pub const BUILTIN: [Factory; 6] = [
    || Box::new(crate::sequential_place::SequentialPlace),
    || Box::new(crate::soft_place::SoftPlace),
    || Box::new(crate::drawer_close::DrawerClose),
    || Box::new(crate::fruit_place::FruitPlace),
    || Box::new(crate::pour_water::PourWater),
    || Box::new(crate::bimanual_place::BimanualPlace),
];

static TASKS: Registry<dyn Task> = Registry::new("task", &BUILTIN, |t| t.id());

/// Adds `extra` after the built-in tasks ([`Registry::install`]).
pub fn install(extra: &[Factory]) -> Result<(), String> {
    TASKS.install(extra)
}

/// Every registered task.
pub fn all() -> Vec<Box<dyn Task>> {
    TASKS.all()
}

/// The ids of every registered task.
pub fn ids() -> Vec<&'static str> {
    TASKS.ids()
}

/// The registered task with this id.
pub fn by_id(id: &str) -> Option<Box<dyn Task>> {
    TASKS.by_id(id)
}
