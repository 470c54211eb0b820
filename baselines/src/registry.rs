//! The method registry: every retargeting method the CLI, `objr paper` and the reports know.
//!
//! The built-in methods are [`BUILTIN`]. A method of your own is registered in one of two
//! ways:
//! - in your own binary, without touching this crate: [`install`] it before the CLI runs
//!   (`harness::cli::main_with`, shown by `harness/examples/own_method.rs`);
//! - in this crate: its file under `src/` and one line in [`BUILTIN`] (plus its `pub mod`).
//!
//! Each lookup makes a fresh value, so the switches a run sets on one
//! ([`Retargeter::set_switches`]) never reach another.

use crate::retargeter::Retargeter;
use tasks::registry::Registry;

/// Makes a fresh method value.
pub type Factory = tasks::registry::Maker<dyn Retargeter>;

/// The built-in methods, in the registry's order.
pub const BUILTIN: [Factory; 4] = [
    || Box::new(crate::direct::Direct),
    || Box::new(crate::objretarget::ObjRetarget::default()),
    || Box::new(crate::okami::Okami::default()),
    || Box::new(crate::orion::Orion::default()),
];

static METHODS: Registry<dyn Retargeter> = Registry::new("method", &BUILTIN, |m| m.id());

/// Adds `extra` after the built-in methods, for the rest of the process
/// ([`tasks::registry::Registry::install`]: an id taken twice, or a registry already in use,
/// is refused).
pub fn install(extra: &[Factory]) -> Result<(), String> {
    METHODS.install(extra)
}

/// Every registered method, fresh.
pub fn all() -> Vec<Box<dyn Retargeter>> {
    METHODS.all()
}

/// The ids of every registered method.
pub fn ids() -> Vec<&'static str> {
    METHODS.ids()
}

/// A fresh value of the registered method with this id.
pub fn by_id(id: &str) -> Option<Box<dyn Retargeter>> {
    METHODS.by_id(id)
}

/// The registered method with this id and these switches set (`Ok(None)`: no such method; an
/// error: a switch it does not take).
pub fn configured(id: &str, switches: &[&str]) -> Result<Option<Box<dyn Retargeter>>, String> {
    match by_id(id) {
        None => Ok(None),
        Some(mut m) => {
            m.set_switches(switches)?;
            Ok(Some(m))
        }
    }
}

/// A method's label in the tables: its own, or the id itself if no such method is registered.
pub fn label(id: &str) -> String {
    by_id(id).map_or_else(|| id.to_string(), |m| m.label().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_unique_and_switches_are_checked() {
        let ids = ids();
        let mut sorted = ids.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), ids.len(), "{ids:?}");
        assert!(configured("okami", &["no-remap"]).unwrap().is_some());
        assert!(configured("direct", &["no-remap"]).is_err());
        assert!(configured("nope", &[]).unwrap().is_none());
        assert_eq!(label("okami"), "OKAMI");
        assert_eq!(label("mine"), "mine");
    }
}
