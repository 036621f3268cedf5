//! What a scene may name, and the one API through which a crate adds to it: a [`Plugin`]
//! registers morphologies, force models (the table entry, the system that computes the model in
//! the Hydro set, and the parser of the scene entries that attach it to links), gaits and
//! controllers. The built-ins register through the same calls.

use crate::attach::ForceAttachment;
use crate::gait::{BUILTIN_GAITS, GaitFactory};
use crate::morphology::Morphology;
use nekton_core::bevy_ecs::prelude::{Component, IntoScheduleConfigs};
use nekton_core::bevy_ecs::system::ScheduleSystem;
use nekton_core::{Extensions, ForceModelId, ForceModelInfo, LinkForce, TableError};
use std::collections::BTreeMap;
use thiserror::Error;

/// A crate's additions to Nekton, registered in one call ([`Registry::add`]).
///
/// ```ignore
/// impl Plugin for LabPlugin {
///     fn name(&self) -> &str { "lab" }
///     fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
///         registry.register_morphology(Eel)?;
///         registry.add_link_force_model(TETHER_INFO, tether_force, TetherAttachment)?;
///         Ok(())
///     }
/// }
/// ```
pub trait Plugin {
    /// The plugin's name, for listings.
    fn name(&self) -> &str;

    /// Registers what the plugin adds.
    ///
    /// # Errors
    /// A name already taken, or a force model the table refuses.
    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError>;
}

/// Why something cannot be registered.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum RegistryError {
    /// The force-model table refused the model.
    #[error(transparent)]
    Table(#[from] TableError),
    /// A morphology takes the name of one registered before (the built-in `chain`, or another
    /// plugin's).
    #[error("a morphology named `{0}` is already registered: give this one another name")]
    MorphologyTaken(String),
    /// A plugin's gait takes a built-in gait's name, or another plugin's.
    #[error("a gait named `{0}` is already registered (built-in: {builtin})", builtin = BUILTIN_GAITS.join(", "))]
    GaitTaken(String),
    /// A scene entry for a force model that is not in the table.
    #[error("the force model `{0}` is not in the table: add it before its scene entries")]
    NoSuchModel(String),
    /// Two attachments for one force model.
    #[error("the force model `{0}` already has its scene entries")]
    AttachmentTaken(String),
}

/// The morphologies, force models, gaits and controllers a scene may name.
pub struct Registry {
    morphologies: BTreeMap<String, Box<dyn Morphology>>,
    extensions: Extensions,
    attachments: BTreeMap<String, Box<dyn ForceAttachment>>,
    gaits: BTreeMap<String, Box<dyn GaitFactory>>,
    plugins: Vec<String>,
}

impl Default for Registry {
    fn default() -> Self {
        Self::with_builtins()
    }
}

impl Registry {
    /// The built-ins: the `chain` morphology, the built-in force models and gaits, and the
    /// built-in models a scene attaches to any link (`attach:`), registered as a plugin's are.
    #[must_use]
    pub fn with_builtins() -> Self {
        let mut registry = Self {
            morphologies: BTreeMap::new(),
            extensions: Extensions::new(),
            attachments: BTreeMap::new(),
            gaits: BTreeMap::new(),
            plugins: Vec::new(),
        };
        let chain = crate::chain::Chain;
        registry.morphologies.insert(chain.name().to_owned(), Box::new(chain));
        use crate::models::{inertia_box, linear_damping};
        registry
            .add_link_force_model(linear_damping::info(), linear_damping::force, linear_damping::Attachment)
            .expect("the built-in attached models have valid, distinct names");
        registry
            .add_link_force_model(inertia_box::info(), inertia_box::force, inertia_box::Attachment)
            .expect("the built-in attached models have valid, distinct names");
        registry
    }

    /// Adds a plugin.
    ///
    /// # Errors
    /// What the plugin's [`Plugin::build`] returns.
    pub fn add(&mut self, plugin: &dyn Plugin) -> Result<&mut Self, RegistryError> {
        plugin.build(self)?;
        self.plugins.push(plugin.name().to_owned());
        Ok(self)
    }

    /// Adds a morphology.
    ///
    /// # Errors
    /// A morphology of the same name is registered already ([`RegistryError::MorphologyTaken`]):
    /// a scene's `morphology: "<name>"` must mean one thing.
    pub fn register_morphology(&mut self, morphology: impl Morphology + 'static) -> Result<&mut Self, RegistryError> {
        let name = morphology.name().to_owned();
        if self.morphologies.contains_key(&name) {
            return Err(RegistryError::MorphologyTaken(name));
        }
        self.morphologies.insert(name, Box::new(morphology));
        Ok(self)
    }

    /// Adds a force model computed by a function of its component `C` on a link (a system in the
    /// Hydro set, after the built-ins and every model registered before), and the parser of the
    /// scene entries (`attach: [(model: "<name>", links: [...], params: (...))]`) that put it on
    /// links of any morphology.
    ///
    /// # Errors
    /// The table refuses the model (a bad or taken name).
    pub fn add_link_force_model<C: Component>(
        &mut self,
        info: ForceModelInfo,
        model: LinkForce<C>,
        attachment: impl ForceAttachment + 'static,
    ) -> Result<ForceModelId, RegistryError> {
        let name = info.name.clone();
        if self.attachments.contains_key(&name) {
            return Err(RegistryError::AttachmentTaken(name));
        }
        let id = self.extensions.add_link_force_model(info, model)?;
        self.attachments.insert(name, Box::new(attachment));
        Ok(id)
    }

    /// Adds the parser of the scene entries of a force model already in the table (one whose
    /// system a plugin added itself, with [`Self::extensions_mut`]).
    ///
    /// # Errors
    /// The model is not in the table, or already has a parser.
    pub fn register_attachment(&mut self, attachment: impl ForceAttachment + 'static) -> Result<(), RegistryError> {
        let name = attachment.model().to_owned();
        if self.extensions.models().find(&name).is_none() {
            return Err(RegistryError::NoSuchModel(name));
        }
        if self.attachments.contains_key(&name) {
            return Err(RegistryError::AttachmentTaken(name));
        }
        self.attachments.insert(name, Box::new(attachment));
        Ok(())
    }

    /// Adds a gait scenes write `gait: <Name>(...)`.
    ///
    /// # Errors
    /// The name is a built-in gait's or taken.
    pub fn register_gait(&mut self, gait: impl GaitFactory + 'static) -> Result<(), RegistryError> {
        let name = gait.name().to_owned();
        if BUILTIN_GAITS.contains(&name.as_str()) || self.gaits.contains_key(&name) {
            return Err(RegistryError::GaitTaken(name));
        }
        self.gaits.insert(name, Box::new(gait));
        Ok(())
    }

    /// Adds a controller to the Control set (after the gaits and every controller before it):
    /// a system that writes joint targets from the robots' state.
    pub fn add_control_system<M>(
        &mut self,
        system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
    ) {
        self.extensions.add_control_system(system);
    }

    /// The engine's extension points (the force-model table, hydro and control systems), for a
    /// plugin that adds a system of its own.
    pub fn extensions_mut(&mut self) -> &mut Extensions {
        &mut self.extensions
    }

    /// What every engine built from a scene is built with.
    #[must_use]
    pub fn extensions(&self) -> &Extensions {
        &self.extensions
    }

    /// The morphology registered as `name`.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&dyn Morphology> {
        self.morphologies.get(name).map(|m| m.as_ref())
    }

    /// Registered morphology names, sorted.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.morphologies.keys().map(String::as_str).collect()
    }

    /// (name, description) of every morphology, sorted by name.
    #[must_use]
    pub fn describe(&self) -> Vec<(&str, &str)> {
        self.morphologies.values().map(|m| (m.name(), m.description())).collect()
    }

    /// The parser of a force model's scene entries.
    #[must_use]
    pub fn attachment(&self, model: &str) -> Option<&dyn ForceAttachment> {
        self.attachments.get(model).map(|a| a.as_ref())
    }

    /// The force models scenes can attach, sorted.
    #[must_use]
    pub fn attachable_models(&self) -> Vec<&str> {
        self.attachments.keys().map(String::as_str).collect()
    }

    /// The plugins' gaits, by name.
    #[must_use]
    pub fn gaits(&self) -> &BTreeMap<String, Box<dyn GaitFactory>> {
        &self.gaits
    }

    /// The plugins added, in order.
    #[must_use]
    pub fn plugins(&self) -> &[String] {
        &self.plugins
    }
}
