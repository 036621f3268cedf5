//! The table of force models: one entry per model, from which the per-link wrench breakdown,
//! `nekton inspect`, the Rerun arrows and the per-model force CSV all derive.

use super::builtin::{BUILTINS, same_name};
use super::models;
use bevy_ecs::prelude::Resource;
use bevy_ecs::world::EntityRef;
use glam::DVec3;
use thiserror::Error;

/// A force model's index in the [`ForceModels`] table (its place in every link's
/// [`LinkWrench`](crate::LinkWrench)). A built-in model's id is its place in the list of built-ins
/// (`forces/builtin.rs`), found by its name at compile time: the constants below name the
/// built-ins the engine's own systems add to outside their models' modules, and the tests; a
/// plugin's model gets the next free id when it registers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ForceModelId(pub(crate) u16);

impl ForceModelId {
    /// Weight `m g` at the centre of mass.
    pub const WEIGHT: Self = Self::builtin(models::weight::NAME);
    /// Buoyancy at the centre of buoyancy.
    pub const BUOYANCY: Self = Self::builtin(models::buoyancy::NAME);
    /// Every drag law of a link.
    pub const DRAG: Self = Self::builtin(models::drag::NAME);
    /// Kirchhoff's added-mass force.
    pub const ADDED_MASS: Self = Self::builtin(models::added_mass::NAME);
    /// Servo torques.
    pub const ACTUATOR: Self = Self::builtin(models::actuator::NAME);
    /// Prescribed external loads.
    pub const APPLIED: Self = Self::builtin(models::applied::NAME);
    /// Lighthill's trailing-edge force.
    pub const REACTIVE: Self = Self::builtin(models::reactive::NAME);
    /// Blade-element fins: the lift of every strip.
    pub const LIFT: Self = Self::builtin(models::fin::LIFT_NAME);
    /// Blade-element fins: the drag of every strip.
    pub const FIN_DRAG: Self = Self::builtin(models::fin::DRAG_NAME);
    /// MuJoCo's ellipsoid fluid model.
    pub const FLUID: Self = Self::builtin(models::fluid::NAME);

    /// The id of the built-in model named `name`: its place in the list of built-ins (a name
    /// that is not there does not compile).
    const fn builtin(name: &str) -> Self {
        let mut i = 0;
        while i < BUILTINS.len() {
            if same_name(BUILTINS[i].name, name) {
                return Self(i as u16);
            }
            i += 1;
        }
        panic!("not a built-in force model")
    }

    /// The index into a link's per-model entries.
    #[must_use]
    pub fn index(self) -> usize {
        usize::from(self.0)
    }
}

/// What reads a model's parameters off a link's entity, for `nekton inspect` (see
/// [`ModelParameters`]).
pub type ParameterReader = fn(&EntityRef<'_>) -> Vec<Parameter>;

/// One row of the table: what a force model is called, how it is drawn and what it does.
#[derive(Clone, Debug)]
pub struct ForceModelInfo {
    /// The name used in entity paths (`world/<robot>/<link>/force/<name>`), in `nekton inspect`
    /// and in CSV headers: 1 to 32 characters of `a-z`, `0-9` and `_`, starting with a letter,
    /// unique in the table.
    pub name: String,
    /// Colour of its arrows in the Rerun viewer (sRGB).
    pub color: [u8; 3],
    /// Drawn in the 3D view when a recording opens (`false`: recorded, but left out of the view
    /// at first, as weight and buoyancy are: nearly constant and long, they would hide the rest).
    pub shown: bool,
    /// One line on what it computes.
    pub description: String,
    /// Reads its parameters off a link that carries it (`None`: it has none to show).
    pub parameters: Option<ParameterReader>,
}

impl ForceModelInfo {
    /// An entry with no parameter reader.
    #[must_use]
    pub fn new(name: impl Into<String>, color: [u8; 3], shown: bool, description: impl Into<String>) -> Self {
        Self { name: name.into(), color, shown, description: description.into(), parameters: None }
    }

    /// The same entry, reading its parameters from the component `C` of the links it acts on.
    #[must_use]
    pub fn with_parameters_of<C: ModelParameters>(self) -> Self {
        self.with_parameter_reader(|entity| entity.get::<C>().map(ModelParameters::parameters).unwrap_or_default())
    }

    /// The same entry, reading its parameters off a link with `read`.
    #[must_use]
    pub fn with_parameter_reader(mut self, read: ParameterReader) -> Self {
        self.parameters = Some(read);
        self
    }
}

/// A value of a force model's parameter, as `nekton inspect` shows it.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValue {
    /// A number with its unit.
    Number(f64, &'static str),
    /// A vector (body frame unless the name says otherwise) with its unit.
    Vector(DVec3, &'static str),
    /// Words (a law's name, a basis).
    Text(String),
}

/// One named parameter of a force model on a link.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Its name (`volume`, `law`, `k`...).
    pub name: String,
    /// Its value.
    pub value: ParameterValue,
}

impl Parameter {
    /// A number with its unit.
    #[must_use]
    pub fn number(name: impl Into<String>, value: f64, unit: &'static str) -> Self {
        Self { name: name.into(), value: ParameterValue::Number(value, unit) }
    }

    /// A vector with its unit.
    #[must_use]
    pub fn vector(name: impl Into<String>, value: DVec3, unit: &'static str) -> Self {
        Self { name: name.into(), value: ParameterValue::Vector(value, unit) }
    }

    /// Words.
    #[must_use]
    pub fn text(name: impl Into<String>, value: impl Into<String>) -> Self {
        Self { name: name.into(), value: ParameterValue::Text(value.into()) }
    }
}

/// A force model's component, which can say what its parameters are.
pub trait ModelParameters: bevy_ecs::component::Component {
    /// The parameters of this link's model.
    fn parameters(&self) -> Vec<Parameter>;
}

/// Why a force model cannot be added to the table.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum TableError {
    /// The name is not 1 to 32 characters of `a-z`, `0-9`, `_` starting with a letter.
    #[error("force model name `{0}`: expected 1 to 32 characters of a-z, 0-9 and _, starting with a letter")]
    BadName(String),
    /// Another model has the name.
    #[error("a force model named `{0}` is already registered")]
    Duplicate(String),
    /// The table is full.
    #[error("no more than {max} force models can be registered")]
    Full {
        /// The limit.
        max: usize,
    },
}

/// Most force models one engine can hold.
pub const MAX_FORCE_MODELS: usize = 256;

/// The table of force models, in id order: a world resource, read by recorders and `inspect`.
#[derive(Resource, Clone, Debug, Default)]
pub struct ForceModels {
    models: Vec<ForceModelInfo>,
}

/// Whether `name` is a valid force-model name.
fn valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    matches!(chars.next(), Some('a'..='z'))
        && name.len() <= 32
        && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

impl ForceModels {
    /// Adds a model at the next id.
    ///
    /// # Errors
    /// A bad or taken name, or a full table.
    pub fn register(&mut self, info: ForceModelInfo) -> Result<ForceModelId, TableError> {
        if !valid_name(&info.name) {
            return Err(TableError::BadName(info.name));
        }
        if self.find(&info.name).is_some() {
            return Err(TableError::Duplicate(info.name));
        }
        if self.models.len() >= MAX_FORCE_MODELS {
            return Err(TableError::Full { max: MAX_FORCE_MODELS });
        }
        let id = ForceModelId(self.models.len() as u16);
        self.models.push(info);
        Ok(id)
    }

    /// The entry of a model.
    ///
    /// # Panics
    /// If the id is not from this table.
    #[must_use]
    pub fn info(&self, id: ForceModelId) -> &ForceModelInfo {
        &self.models[id.index()]
    }

    /// The model named `name`.
    #[must_use]
    pub fn find(&self, name: &str) -> Option<ForceModelId> {
        self.models.iter().position(|m| m.name == name).map(|i| ForceModelId(i as u16))
    }

    /// Every model with its id, in id order.
    pub fn iter(&self) -> impl Iterator<Item = (ForceModelId, &ForceModelInfo)> {
        self.models.iter().enumerate().map(|(i, m)| (ForceModelId(i as u16), m))
    }

    /// How many models there are.
    #[must_use]
    pub fn len(&self) -> usize {
        self.models.len()
    }

    /// Whether the table is empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.models.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_checked_and_unique() {
        let mut table = ForceModels::default();
        let info = |name: &str| ForceModelInfo::new(name, [0, 0, 0], true, "test");
        assert_eq!(table.register(info("ground_effect")), Ok(ForceModelId(0)));
        assert_eq!(table.register(info("wake2")), Ok(ForceModelId(1)));
        assert_eq!(table.register(info("ground_effect")), Err(TableError::Duplicate("ground_effect".into())));
        for bad in ["", "Drag", "2d", "a/b", "a-b", "../x", &"x".repeat(33)] {
            assert_eq!(table.register(info(bad)), Err(TableError::BadName(bad.into())), "{bad:?}");
        }
        assert_eq!(table.find("wake2"), Some(ForceModelId(1)));
        assert_eq!(table.len(), 2);
    }
}
