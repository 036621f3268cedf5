//! A published speed a robot's run is shown against: a robot's optional
//! `reference: (source: "...", speed: 0.25, band: 0.5)`, printed in the run's summary beside the
//! simulated forward speed, with the relative difference and whether it is within the band.

use crate::checker::Checker;
use crate::error::SceneError;
use serde::Deserialize;

/// Longest `source` text, characters: a citation, not a paper.
pub const MAX_SOURCE_CHARS: usize = 300;

/// Fastest published speed accepted, m/s (the fastest fish swim about 30 m/s; a robot scene
/// with more is a typo).
pub const MAX_SPEED: f64 = 100.0;

/// A published forward speed, its source and the relative band within which a run agrees.
#[derive(Clone, Debug, PartialEq)]
pub struct PublishedSpeed {
    /// Where the number is from (paper, table or figure, conditions).
    pub source: String,
    /// The forward speed it reports, m/s.
    pub speed: f64,
    /// The band, relative: the run agrees when `|U - speed| <= band * speed`.
    pub band: f64,
    /// A value of the robot that the run set apart from the scene as written (`--set`), if any:
    /// the published speed is for the scene as written, so it is then shown but not compared.
    pub changed: Option<String>,
}

impl PublishedSpeed {
    /// The summary's line for a run that swam at `simulated` m/s: both speeds, the relative
    /// difference and the verdict.
    #[must_use]
    pub fn compare(&self, robot: &str, simulated: f64) -> String {
        if let Some(path) = &self.changed {
            return format!(
                "{robot}: U {simulated:.4} m/s; published {:.4} m/s for the scene as written, not compared: \
                 this run set {path}: {}",
                self.speed, self.source
            );
        }
        let difference = (simulated - self.speed) / self.speed;
        let verdict = if difference.abs() <= self.band { "within" } else { "OUTSIDE" };
        format!(
            "{robot}: U {simulated:.4} m/s, published {:.4} m/s ({:+.1} %, {verdict} its +-{:.0} % band): {}",
            self.speed,
            100.0 * difference,
            100.0 * self.band,
            self.source
        )
    }
}

/// The `reference` field as written.
#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields, rename = "reference")]
pub(crate) struct ReferenceEntry {
    pub source: String,
    pub speed: f64,
    pub band: f64,
}

impl ReferenceEntry {
    /// The reference, each field checked: `source` a non-empty line of at most
    /// [`MAX_SOURCE_CHARS`] characters, `speed` in (0, [`MAX_SPEED`]] m/s, `band` in (0, 1].
    pub(crate) fn check(&self, c: &Checker<'_>) -> Result<PublishedSpeed, SceneError> {
        let source = self.source.trim();
        if source.is_empty() {
            return Err(c.error("reference.source", "expected the number's source (paper, table, conditions)"));
        }
        if source.chars().count() > MAX_SOURCE_CHARS || source.chars().any(char::is_control) {
            return Err(c.error(
                "reference.source",
                format!("expected one line of at most {MAX_SOURCE_CHARS} characters, without control characters"),
            ));
        }
        if !(self.speed.is_finite() && self.speed > 0.0 && self.speed <= MAX_SPEED) {
            return Err(c.error(
                "reference.speed",
                format!("expected a published forward speed in (0, {MAX_SPEED}] m/s, got {}", self.speed),
            ));
        }
        if !(self.band.is_finite() && self.band > 0.0 && self.band <= 1.0) {
            return Err(c.error(
                "reference.band",
                format!("expected a relative band in (0, 1] (0.2 for +-20 %), got {}", self.band),
            ));
        }
        Ok(PublishedSpeed { source: source.to_owned(), speed: self.speed, band: self.band, changed: None })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_comparison_names_both_speeds_and_its_verdict() {
        let r = PublishedSpeed { source: "paper 000, Table 3".into(), speed: 0.25, band: 0.1, changed: None };
        // (0.26 - 0.25) / 0.25 = +4.0 %; (0.2 - 0.25) / 0.25 = -20.0 %.
        assert_eq!(
            r.compare("fish", 0.26),
            "fish: U 0.2600 m/s, published 0.2500 m/s (+4.0 %, within its +-10 % band): paper 000, Table 3"
        );
        assert!(r.compare("fish", 0.2).contains("(-20.0 %, OUTSIDE its +-10 % band)"), "{}", r.compare("fish", 0.2));
    }

    #[test]
    fn a_run_that_changed_the_robot_shows_the_published_speed_without_comparing() {
        let r = PublishedSpeed {
            source: "paper 000, Table 3".into(),
            speed: 0.25,
            band: 0.1,
            changed: Some("robots[fish].gait.frequency".into()),
        };
        assert_eq!(
            r.compare("fish", 0.38),
            "fish: U 0.3800 m/s; published 0.2500 m/s for the scene as written, not compared: this run set \
             robots[fish].gait.frequency: paper 000, Table 3"
        );
    }
}
