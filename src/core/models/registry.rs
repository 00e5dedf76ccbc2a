//! The registry of models: name → constructor for the built-in ones, a
//! model file's `kind` → loader for files. The CLI's `--model-name`, the
//! app's model switch, `#model=` and the JS API's `setModel` list what it
//! holds.
//!
//! # Example
//! ```
//! use neckload::core::models::Registry;
//! let registry = Registry::builtin();
//! assert_eq!(registry.names(), ["snijders1991", "hyoid12", "ninebody"]);
//! let hyoid = registry.build("hyoid12").expect("shipped model");
//! assert_eq!(hyoid.name(), "hyoid12");
//! ```

use std::sync::Arc;

use super::chain::Chain;
use super::snijders::Snijders1991;
use super::NeckModel;
use crate::core::chain::model::{
    ChainModel, HYOID12_NAME, HYOID12_TOML, NINEBODY_NAME, NINEBODY_TOML,
};
use crate::core::model::Model;

/// Builds a model (the error is the message for the user).
pub type Build = Arc<dyn Fn() -> Result<Box<dyn NeckModel>, String> + Send + Sync>;
/// Reads a model file's text (`origin`: its name in errors).
pub type Load = Arc<dyn Fn(&str, &str) -> Result<Box<dyn NeckModel>, String> + Send + Sync>;

/// A model by name.
#[derive(Clone)]
pub struct Entry {
    /// The name in `--model-name` and `#model=`.
    pub name: String,
    /// Its name in the app's model switch.
    pub label: String,
    pub build: Build,
}

/// A model file's kind (its top-level `kind = "…"`; none is the 1991
/// model's, `lumped`).
#[derive(Clone)]
pub struct FileKind {
    pub kind: String,
    pub load: Load,
}

/// The models neckload knows.
#[derive(Clone, Default)]
pub struct Registry {
    entries: Vec<Entry>,
    kinds: Vec<FileKind>,
}

/// The `kind` a model file's text says at its top level (`lumped` where it
/// says none, or where the text is not TOML: its loader names the error).
pub fn file_kind(text: &str) -> String {
    #[derive(serde::Deserialize)]
    struct Kind {
        kind: Option<String>,
    }
    toml::from_str::<Kind>(text)
        .ok()
        .and_then(|k| k.kind)
        .unwrap_or_else(|| "lumped".into())
}

impl Registry {
    /// The shipped models: the 1991 model and HYOID 1.2; the file kinds
    /// `lumped` and `chain`.
    pub fn builtin() -> Registry {
        let mut r = Registry::default();
        r.register(Entry {
            name: "snijders1991".into(),
            label: "Snijders 1991 · 14 lines".into(),
            build: Arc::new(|| {
                let model = Model::builtin().map_err(|e| e.to_string())?;
                Ok(Box::new(Snijders1991 {
                    name: "snijders1991".into(),
                    model,
                }))
            }),
        });
        r.register(Entry {
            name: "hyoid12".into(),
            label: "HYOID 1.2 · 72 muscles".into(),
            build: Arc::new(|| {
                let model =
                    ChainModel::from_toml(HYOID12_TOML, HYOID12_NAME).map_err(|e| e.to_string())?;
                Ok(Box::new(Chain::new("hyoid12", model)))
            }),
        });
        r.register(Entry {
            name: "ninebody".into(),
            label: "Nine-body chain · seed 001".into(),
            build: Arc::new(|| {
                let model = ChainModel::from_toml(NINEBODY_TOML, NINEBODY_NAME)
                    .map_err(|e| e.to_string())?;
                Ok(Box::new(Chain::new("ninebody", model)))
            }),
        });
        r.register_kind(FileKind {
            kind: "lumped".into(),
            load: Arc::new(|text, origin| {
                let model = Model::from_toml(text, origin).map_err(|e| e.to_string())?;
                Ok(Box::new(Snijders1991 {
                    name: format!("file:{origin}"),
                    model,
                }))
            }),
        });
        r.register_kind(FileKind {
            kind: "chain".into(),
            load: Arc::new(|text, origin| {
                let model = ChainModel::from_toml(text, origin).map_err(|e| e.to_string())?;
                Ok(Box::new(Chain::new(format!("file:{origin}"), model)))
            }),
        });
        r
    }

    /// Adds (or replaces, by name) a model.
    pub fn register(&mut self, entry: Entry) {
        self.entries.retain(|e| e.name != entry.name);
        self.entries.push(entry);
    }

    /// Adds (or replaces) a model file's kind.
    pub fn register_kind(&mut self, kind: FileKind) {
        self.kinds.retain(|k| k.kind != kind.kind);
        self.kinds.push(kind);
    }

    /// The models' names, in the order they were registered.
    pub fn names(&self) -> Vec<&str> {
        self.entries.iter().map(|e| e.name.as_str()).collect()
    }

    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The entry named `name` (a trailing `.toml` allowed).
    pub fn entry(&self, name: &str) -> Option<&Entry> {
        let name = name.strip_suffix(".toml").unwrap_or(name);
        self.entries.iter().find(|e| e.name == name)
    }

    /// Builds the model named `name`; an unknown name is an error that
    /// lists the known ones.
    pub fn build(&self, name: &str) -> Result<Box<dyn NeckModel>, String> {
        match self.entry(name) {
            Some(e) => (e.build)(),
            None => Err(format!(
                "no built-in model named {name:?}: choose one of {}",
                self.names().join(", ")
            )),
        }
    }

    /// Reads a model file by its kind.
    pub fn load(&self, text: &str, origin: &str) -> Result<Box<dyn NeckModel>, String> {
        let kind = file_kind(text);
        match self.kinds.iter().find(|k| k.kind == kind) {
            Some(k) => (k.load)(text, origin),
            None => Err(format!(
                "{origin}: kind = {kind:?} is not a kind of model file neckload reads: use one of {}",
                self.kinds
                    .iter()
                    .map(|k| k.kind.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        }
    }
}
