//! A check: one simulated number against its expected one, held to a band. The expected number is
//! a literal from the check's source, except for the two relations between simulated numbers
//! ([`Band::Ordering`], [`Band::Agrees`]), where it is the other simulated number and the source
//! names the claim, not a value.

/// How a simulated value is held to its expected one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Band {
    /// `|simulated - expected| <= r |expected|`.
    Relative(f64),
    /// `|simulated - expected| <= a`.
    Absolute(f64),
    /// `lo <= simulated <= hi` (the expected value is the band's middle).
    Within(f64, f64),
    /// `simulated < expected`.
    Below,
    /// A property that holds (simulated 1) or not (0); expected 1.
    Holds,
    /// Printed with its relative error and this relative band, not asserted: a number a fit was
    /// made to, one that rests on a stand-in input, or one the case's page says why the engine
    /// cannot meet.
    Printed(f64),
    /// `simulated < expected`, both simulated: the ordering a source claims (the check's
    /// [`Check::claim`] names where), not a reference value.
    Ordering,
    /// `|simulated - expected| <= r |expected|`, both simulated: two routes to one quantity that
    /// must agree (the check's [`Check::claim`] says why they must).
    Agrees(f64),
}

/// A fraction in percent, without the float's tail (0.3 shows 30, not 30.000000000000004).
fn percent(fraction: f64) -> f64 {
    (fraction * 1e8).round() / 1e6
}

/// One simulated number against its expected one.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    /// The case it belongs to (`A1`, `C4`).
    pub case: &'static str,
    /// What is compared, with its unit.
    pub quantity: String,
    /// The expected value: a literal from the case's source; for [`Band::Ordering`] and
    /// [`Band::Agrees`], the other simulated number.
    pub expected: f64,
    /// What the engine gave.
    pub simulated: f64,
    /// How close it must be.
    pub band: Band,
    /// The source of this check's claim where it is not the case's (always set for the relations
    /// between simulated numbers): paper and page, or the law that makes it hold.
    pub claim: Option<&'static str>,
}

impl Check {
    /// A check of `quantity` in `case`.
    #[must_use]
    pub fn new(case: &'static str, quantity: impl Into<String>, expected: f64, simulated: f64, band: Band) -> Self {
        Self { case, quantity: quantity.into(), expected, simulated, band, claim: None }
    }

    /// The claim that `lower < higher`, two simulated numbers, as `claim` states it.
    #[must_use]
    pub fn ordering(
        case: &'static str,
        quantity: impl Into<String>,
        lower: f64,
        higher: f64,
        claim: &'static str,
    ) -> Self {
        Self { claim: Some(claim), ..Self::new(case, quantity, higher, lower, Band::Ordering) }
    }

    /// The claim that two simulated numbers agree within `r` of `reference`'s size.
    #[must_use]
    pub fn agrees(
        case: &'static str,
        quantity: impl Into<String>,
        reference: f64,
        simulated: f64,
        r: f64,
        claim: &'static str,
    ) -> Self {
        Self { claim: Some(claim), ..Self::new(case, quantity, reference, simulated, Band::Agrees(r)) }
    }

    /// A property that holds or not.
    #[must_use]
    pub fn holds(case: &'static str, quantity: impl Into<String>, holds: bool) -> Self {
        Self::new(case, quantity, 1.0, if holds { 1.0 } else { 0.0 }, Band::Holds)
    }

    /// Whether it passes; `None` for a printed check.
    #[must_use]
    pub fn passed(&self) -> Option<bool> {
        let (e, s) = (self.expected, self.simulated);
        if !s.is_finite() {
            return (!matches!(self.band, Band::Printed(_))).then_some(false);
        }
        match self.band {
            Band::Relative(r) | Band::Agrees(r) => Some(e.is_finite() && (s - e).abs() <= r * e.abs()),
            Band::Absolute(a) => Some((s - e).abs() <= a),
            Band::Within(lo, hi) => Some((lo..=hi).contains(&s)),
            Band::Below => Some(s < e),
            Band::Ordering => Some(e.is_finite() && s < e),
            Band::Holds => Some(s == 1.0),
            Band::Printed(_) => None,
        }
    }

    /// The error in units of the band: within `[-1, 1]` passes (for `Below`, the simulated value
    /// over its limit, below 1 passing); `None` for a property that holds or not, or a value that
    /// is not finite.
    #[must_use]
    pub fn scaled_error(&self) -> Option<f64> {
        let (e, s) = (self.expected, self.simulated);
        let scaled = match self.band {
            Band::Relative(r) | Band::Printed(r) | Band::Agrees(r) => (s - e) / (r * e.abs()),
            Band::Absolute(a) => (s - e) / a,
            Band::Within(lo, hi) => (s - 0.5 * (lo + hi)) / (0.5 * (hi - lo)),
            Band::Below | Band::Ordering if e > 0.0 => s / e,
            Band::Below | Band::Ordering | Band::Holds => return None,
        };
        scaled.is_finite().then_some(scaled)
    }

    /// The error as the band reads it: relative in %, absolute, or none.
    #[must_use]
    pub fn error_text(&self) -> String {
        match self.band {
            Band::Relative(_) | Band::Printed(_) | Band::Agrees(_) if self.expected != 0.0 => {
                format!("{:+.2} %", 100.0 * (self.simulated - self.expected) / self.expected.abs())
            }
            Band::Absolute(_) => format!("{:+.2e}", self.simulated - self.expected),
            _ => String::new(),
        }
    }

    /// The band, as a reader would write it.
    #[must_use]
    pub fn band_text(&self) -> String {
        match self.band {
            Band::Relative(r) => format!("+-{} %", percent(r)),
            Band::Absolute(a) => format!("+-{a}"),
            Band::Within(lo, hi) => format!("in [{lo}, {hi}]"),
            Band::Below => "below".to_owned(),
            Band::Holds => "holds".to_owned(),
            Band::Printed(r) => format!("+-{} % (printed)", percent(r)),
            Band::Ordering => "ordering".to_owned(),
            Band::Agrees(r) => format!("agree +-{} %", percent(r)),
        }
    }

    /// `pass`, `FAIL` or `printed`.
    #[must_use]
    pub fn verdict(&self) -> &'static str {
        match self.passed() {
            Some(true) => "pass",
            Some(false) => "FAIL",
            None => "printed",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_pass_and_fail_where_they_should() {
        assert_eq!(Check::new("A", "x", 2.0, 2.019, Band::Relative(0.01)).passed(), Some(true));
        assert_eq!(Check::new("A", "x", 2.0, 2.021, Band::Relative(0.01)).passed(), Some(false));
        assert_eq!(Check::new("A", "x", 0.2, 0.2009, Band::Absolute(0.001)).passed(), Some(true));
        assert_eq!(Check::new("A", "x", 0.3, 0.41, Band::Within(0.2, 0.4)).passed(), Some(false));
        assert_eq!(Check::new("A", "x", 1.0, 1.0, Band::Below).passed(), Some(false));
        assert_eq!(Check::holds("A", "x", false).passed(), Some(false));
        assert_eq!(Check::new("A", "x", 1.0, 9.0, Band::Printed(0.3)).passed(), None);
        assert_eq!(Check::new("A", "x", 1.0, f64::NAN, Band::Relative(0.5)).passed(), Some(false));
        assert_eq!(Check::new("A", "x", 0.25, 0.2, Band::Relative(0.5)).error_text(), "-20.00 %");
        // In units of the band: -20 % of a 50 % band is -0.4; 0.35 in [0.2, 0.4] is 0.5; 0.1
        // below a limit of 0.2 is 0.5.
        assert!(
            (Check::new("A", "x", 0.25, 0.2, Band::Relative(0.5)).scaled_error().unwrap_or(0.0) + 0.4).abs() < 1e-12
        );
        assert!(
            (Check::new("A", "x", 0.3, 0.35, Band::Within(0.2, 0.4)).scaled_error().unwrap_or(0.0) - 0.5).abs() < 1e-12
        );
        assert!((Check::new("A", "x", 0.2, 0.1, Band::Below).scaled_error().unwrap_or(0.0) - 0.5).abs() < 1e-12);
        assert_eq!(Check::holds("A", "x", true).scaled_error(), None);
        // Relations between simulated numbers: the first number of `ordering` is the lower one.
        assert_eq!(Check::ordering("A", "x", 1.0, 2.0, "claim").passed(), Some(true));
        assert_eq!(Check::ordering("A", "x", 2.0, 1.0, "claim").passed(), Some(false));
        assert_eq!(Check::ordering("A", "x", 1.0, f64::NAN, "claim").passed(), Some(false));
        assert_eq!(Check::agrees("A", "x", 2.0, 2.019, 0.01, "claim").passed(), Some(true));
        assert_eq!(Check::agrees("A", "x", 2.0, 2.021, 0.01, "claim").passed(), Some(false));
        assert_eq!(Check::agrees("A", "x", f64::NAN, 2.0, 0.01, "claim").passed(), Some(false));
        assert_eq!(Check::ordering("A", "x", 1.0, 2.0, "claim").claim, Some("claim"));
    }
}
