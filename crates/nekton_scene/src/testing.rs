//! For a morphology plugin's own tests: its `params` block built exactly as the scene loader
//! builds it (raw RON that knows where it sits in its text, at the field path
//! `robots[<robot>].params`, in fresh water), and its refusals read back with their line, column
//! and field path. The readers panic where a test should fail: this module is for tests.

use crate::{Morphology, PluginContext, RobotBody, SceneError, SceneSource};
use nekton_core::Water;
use ron::value::RawValue;

/// One refusal of a block: (line, column, field path, message).
pub type Refusal = (usize, usize, String, String);

/// A morphology's parameter block under test, as robot `robot`.
pub struct ParamsBlock<'m> {
    morphology: &'m dyn Morphology,
    robot: &'m str,
}

impl<'m> ParamsBlock<'m> {
    /// The blocks of `morphology`, built as robot `robot`.
    #[must_use]
    pub const fn new(morphology: &'m dyn Morphology, robot: &'m str) -> Self {
        Self { morphology, robot }
    }

    /// Builds the robot whose `params` block is the whole of `params` (file `<robot>.ron`), in
    /// water of 1000 kg/m^3, as the loader does.
    ///
    /// # Errors
    /// What the morphology refuses, located in `params`.
    ///
    /// # Panics
    /// When `params` is not RON at all.
    pub fn build(&self, params: &str) -> Result<RobotBody, SceneError> {
        let source = SceneSource::new(format!("{}.ron", self.robot), params);
        let raw = RawValue::from_ron(&source.text).expect("the block is RON");
        let water = Water { density: 1000.0, ..Water::default() };
        let ctx =
            PluginContext { source: &source, robot: self.robot, path: format!("robots[{}].params", self.robot), water };
        self.morphology.build(raw, &ctx)
    }

    /// The body `params` builds.
    ///
    /// # Panics
    /// When it is refused.
    #[must_use]
    pub fn built(&self, params: &str) -> RobotBody {
        self.build(params).unwrap_or_else(|error| panic!("{} builds: {error}", self.robot))
    }

    /// Every refusal of the block, in the order reported.
    ///
    /// # Panics
    /// When the block builds, or an error is not a value refused at its field.
    #[must_use]
    pub fn refusals(&self, params: &str) -> Vec<Refusal> {
        let error = self.build(params).map(|_| ()).expect_err("the block is refused");
        error
            .into_all()
            .into_iter()
            .map(|error| match error {
                SceneError::Invalid { location, field, message } => (location.line, location.col, field, message),
                other => panic!("expected a value refused at its field, got {other}"),
            })
            .collect()
    }

    /// The block's one refusal.
    ///
    /// # Panics
    /// When there is not exactly one.
    #[must_use]
    pub fn refusal(&self, params: &str) -> Refusal {
        let mut all = self.refusals(params);
        assert_eq!(all.len(), 1, "one refusal: {all:?}");
        all.remove(0)
    }

    /// What ron could not read in the block: (line, column, message).
    ///
    /// # Panics
    /// When the block builds, or its error is not ron's.
    #[must_use]
    pub fn unreadable(&self, params: &str) -> (usize, usize, String) {
        match self.build(params).map(|_| ()).expect_err("the block is refused") {
            SceneError::Syntax { location, message } => (location.line, location.col, message),
            other => panic!("expected ron's located error, got {other}"),
        }
    }
}

/// `text` with its first `from` replaced by `to`.
///
/// # Panics
/// When `text` has no `from`.
#[must_use]
pub fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "the block contains {from}");
    text.replacen(from, to, 1)
}
