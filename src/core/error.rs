//! Error types of the physics core. Each is small, owns its message, and
//! names the place that is wrong (a file and line, an angle and its range).

use std::fmt;

use super::ids::Angle;
use super::wrap::geometry::WrapError;

/// A model file that cannot be used: a TOML syntax error, a missing field,
/// an unknown name or an inconsistent definition.
///
/// Display form: `FILE:LINE:COLUMN: MESSAGE` (line and column 1-based), so
/// editors and terminals can jump to the place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError {
    /// The file name as given by the caller (`<built-in>` for the embedded model).
    pub file: String,
    /// 1-based line, where the problem has a place in the file.
    pub line: Option<usize>,
    /// 1-based column, where the problem has a place in the file.
    pub column: Option<usize>,
    /// What is wrong, in words.
    pub message: String,
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.column) {
            (Some(l), Some(c)) => write!(f, "{}:{}:{}: {}", self.file, l, c, self.message),
            (Some(l), None) => write!(f, "{}:{}: {}", self.file, l, self.message),
            _ => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for ModelError {}

/// A TOML file's parse error as a [`ModelError`] at its line and column
/// (the model, lessons and bone manifests share this one conversion).
pub(crate) fn toml_error(text: &str, file: &str, e: &toml::de::Error) -> ModelError {
    let (line, column) = match e.span() {
        Some(span) => {
            let (l, c) = line_col(text, span.start);
            (Some(l), Some(c))
        }
        None => (None, None),
    };
    ModelError {
        file: file.to_string(),
        line,
        column,
        message: e.message().trim().to_string(),
    }
}

/// Converts a byte offset into a 1-based (line, column) pair, counting
/// columns in characters.
pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let mut line = 1;
    let mut line_start = 0;
    for (i, b) in text.bytes().enumerate() {
        if i >= offset {
            break;
        }
        if b == b'\n' {
            line += 1;
            line_start = i + 1;
        }
    }
    let col = text
        .get(line_start..offset)
        .map(|s| s.chars().count())
        .unwrap_or(0)
        + 1;
    (line, col)
}

/// A pose or load the model cannot take.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    /// An angle outside the model's range for it.
    AngleOutOfRange {
        angle: Angle,
        value_deg: f64,
        min_deg: f64,
        max_deg: f64,
    },
    /// A number that is NaN or infinite.
    NotFinite { what: &'static str },
    /// A load outside what the model accepts.
    LoadOutOfRange { what: &'static str, message: String },
    /// A muscle has no wrapped path in this pose.
    Wrap {
        muscle: String,
        surface: String,
        problem: WrapError,
    },
    /// Coordinates a chain model cannot take (a wrong count, a value
    /// outside its range), in words that name them.
    Coordinates { message: String },
    /// The criterion needs a cross-section the model file does not give.
    Criterion {
        criterion: &'static str,
        muscle: String,
    },
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::AngleOutOfRange {
                angle,
                value_deg,
                min_deg,
                max_deg,
            } => write!(
                f,
                "{} = {}° is outside the model's range for {} ({}): choose a value from {}° to {}°",
                angle.symbol(),
                (value_deg * 1e9).round() / 1e9,
                angle.name(),
                angle_meaning(*angle),
                min_deg,
                max_deg
            ),
            InputError::NotFinite { what } => {
                write!(f, "{what} is not a finite number: give a plain number")
            }
            InputError::LoadOutOfRange { what, message } => write!(f, "{what}: {message}"),
            InputError::Coordinates { message } => write!(f, "{message}"),
            InputError::Criterion { criterion, muscle } => write!(
                f,
                "criterion {criterion} needs every muscle's cross-section, and muscle {muscle} has none: add `pcsa = {{ cm2 = …, source = \"…\" }}` to it in the model file, or use --criterion paper"
            ),
            InputError::Wrap {
                muscle,
                surface,
                problem: WrapError::EndInside,
            } => write!(
                f,
                "in this pose a point of muscle {muscle} lies inside wrap surface '{surface}', so it has no wrapped path: use straight paths (--paths paper) or make the surface smaller in the model file"
            ),
            InputError::Wrap {
                muscle,
                surface,
                problem: WrapError::NoConvergence,
            } => write!(
                f,
                "the path of muscle {muscle} over wrap surface '{surface}' was not found (the iterative method did not converge): use straight paths (--paths paper) for this pose"
            ),
            InputError::Wrap {
                muscle,
                surface,
                problem: WrapError::RimAndSide,
            } => write!(
                f,
                "in this pose muscle {muscle} would wrap over a cap of the cylinder '{surface}' and then round its side, which neckload does not compute: use straight paths (--paths paper) or make the cylinder longer in the model file"
            ),
        }
    }
}

fn angle_meaning(a: Angle) -> &'static str {
    match a {
        Angle::Beta => "flexion +, extension −",
        Angle::Alpha => "lateral flexion, + to the left",
        Angle::Gamma => "axial rotation, + to the left",
    }
}

impl std::error::Error for InputError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        let t = "ab\ncdé\nf";
        assert_eq!(line_col(t, 0), (1, 1));
        assert_eq!(line_col(t, 3), (2, 1));
        assert_eq!(line_col(t, 7), (2, 4));
        assert_eq!(line_col(t, 8), (3, 1));
        assert_eq!(line_col(t, 999), (3, 2));
    }
}
