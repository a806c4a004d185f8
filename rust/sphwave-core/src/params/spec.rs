//! The types of the parameter table: a setting's default, its allowed range, its unit and a
//! one-sentence description, and the one range check that every setting goes through.

use crate::error::{Result, SphError};

/// A default value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A real number.
    Float(f64),
    /// A non-negative integer.
    Int(u64),
    /// One of the setting's choices.
    Text(&'static str),
}

impl Value {
    /// The value as a real number (an integer converted; NaN for text).
    pub const fn as_f64(self) -> f64 {
        match self {
            Value::Float(x) => x,
            Value::Int(k) => k as f64,
            Value::Text(_) => f64::NAN,
        }
    }
}

/// The allowed values of a numeric setting: an interval, open or closed at each end, or
/// unbounded (`None`), and optionally whole numbers only. Always finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound, `None` when unbounded.
    pub min: Option<f64>,
    /// Upper bound, `None` when unbounded.
    pub max: Option<f64>,
    /// Whether `min` itself is allowed.
    pub min_inclusive: bool,
    /// Whether `max` itself is allowed.
    pub max_inclusive: bool,
    /// Whole numbers only.
    pub integer: bool,
}

impl Range {
    /// Every finite number (the range of a setting given by choices).
    pub const ANY: Range = Range {
        min: None,
        max: None,
        min_inclusive: false,
        max_inclusive: false,
        integer: false,
    };
    /// Finite and > 0.
    pub const POSITIVE: Range = Range {
        min: Some(0.0),
        ..Range::ANY
    };
    /// Finite and >= 0.
    pub const NON_NEGATIVE: Range = Range {
        min: Some(0.0),
        min_inclusive: true,
        ..Range::ANY
    };

    /// The closed interval [lo, hi].
    pub const fn closed(lo: f64, hi: f64) -> Range {
        Range {
            min: Some(lo),
            max: Some(hi),
            min_inclusive: true,
            max_inclusive: true,
            integer: false,
        }
    }

    /// The integers in [lo, hi].
    pub const fn integers(lo: u64, hi: u64) -> Range {
        Range {
            integer: true,
            ..Range::closed(lo as f64, hi as f64)
        }
    }

    /// Whether `x` is allowed (never for NaN or an infinity).
    pub fn contains(&self, x: f64) -> bool {
        let above = match self.min {
            None => true,
            Some(lo) if self.min_inclusive => x >= lo,
            Some(lo) => x > lo,
        };
        let below = match self.max {
            None => true,
            Some(hi) if self.max_inclusive => x <= hi,
            Some(hi) => x < hi,
        };
        x.is_finite() && above && below && (!self.integer || x.fract() == 0.0)
    }

    /// The bounds as written in the documentation: "[0, 1]", "(0, 1]", "> 0", ">= 0", or ""
    /// when unbounded.
    pub fn interval(&self) -> String {
        match (self.min, self.max) {
            (Some(lo), Some(hi)) => format!(
                "{}{}, {}{}",
                if self.min_inclusive { '[' } else { '(' },
                short(lo),
                short(hi),
                if self.max_inclusive { ']' } else { ')' },
            ),
            (Some(lo), None) => {
                format!(
                    "{} {}",
                    if self.min_inclusive { ">=" } else { ">" },
                    short(lo)
                )
            }
            (None, Some(hi)) => {
                format!(
                    "{} {}",
                    if self.max_inclusive { "<=" } else { "<" },
                    short(hi)
                )
            }
            (None, None) => String::new(),
        }
    }

    /// The range in words, for messages: "a finite number in [0, 1]", "a finite number > 0",
    /// "an integer in [0, 1024]".
    pub fn describe(&self) -> String {
        let what = if self.integer {
            "an integer"
        } else {
            "a finite number"
        };
        match (self.min, self.max) {
            (None, None) => what.to_string(),
            (Some(_), Some(_)) => format!("{what} in {}", self.interval()),
            _ => format!("{what} {}", self.interval()),
        }
    }
}

/// One setting: its name (as the caller spells it), default, allowed values, unit and a
/// one-sentence description. The table of all of them is [`super::specs`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// Name of the setting.
    pub name: &'static str,
    /// Default value.
    pub default: Value,
    /// Allowed values of a numeric setting.
    pub range: Range,
    /// Allowed values of a setting given by name; `None` for a numeric one.
    pub choices: Option<&'static [&'static str]>,
    /// Unit (UDUNITS spelling; "1" for a dimensionless number, "-" for a name).
    pub unit: &'static str,
    /// What it is, in one sentence.
    pub doc: &'static str,
}

impl ParamSpec {
    /// The default as a real number (see [`Value::as_f64`]).
    pub const fn default_f64(&self) -> f64 {
        self.default.as_f64()
    }

    /// Checks `value` against the range; the error names the setting and the range.
    pub fn check(&self, value: f64) -> Result<()> {
        if self.range.contains(value) {
            Ok(())
        } else {
            Err(SphError::invalid(
                self.name,
                format!("must be {}, got {value}", self.range.describe()),
            ))
        }
    }
}

/// A number in at most four significant digits, without trailing zeros: "0.013", "17.16",
/// "1000", "1e-9", "1e9" (for messages and documentation).
pub fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let exp = x.abs().log10().floor() as i32;
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    if !(-3..6).contains(&exp) {
        let s = format!("{x:.3e}");
        let (mantissa, e) = s.split_once('e').unwrap_or((&s, "0"));
        format!("{}e{e}", trim(mantissa.to_string()))
    } else {
        trim(format!("{x:.*}", (3 - exp).max(0) as usize))
    }
}
