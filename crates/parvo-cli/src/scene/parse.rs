//! Reading a scene file: TOML through serde, with every error placed at
//! its file, line and column and saying what was expected.

use super::format::SceneFile;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// An error in a scene file (or in a file it names), at a place in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SceneError {
    /// The scene file.
    pub file: PathBuf,
    /// 1-based line, 0 when the error has no place in the file.
    pub line: usize,
    /// 1-based column (in characters), 0 when the error has no place.
    pub column: usize,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file.display(), self.message)
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file.display(),
                self.line,
                self.column,
                self.message
            )
        }
    }
}

impl std::error::Error for SceneError {}

/// The text of a scene file, for placing errors found after parsing.
#[derive(Debug, Clone)]
pub struct Source {
    /// The file's path as given.
    pub path: PathBuf,
    /// Its text.
    pub text: String,
}

impl Source {
    /// Reads `path` (an error without a place when it cannot be read or is
    /// not UTF-8).
    pub fn read(path: &Path) -> Result<Source, SceneError> {
        let bytes = std::fs::read(path).map_err(|e| SceneError {
            file: path.to_path_buf(),
            line: 0,
            column: 0,
            message: format!("cannot read the scene file: {e}"),
        })?;
        let text = String::from_utf8(bytes).map_err(|e| {
            let at = e.utf8_error().valid_up_to();
            let text = String::from_utf8_lossy(e.as_bytes()).into_owned();
            let (line, column) = line_column(&text, at);
            SceneError {
                file: path.to_path_buf(),
                line,
                column,
                message: "expected UTF-8 text (TOML), found invalid bytes".into(),
            }
        })?;
        Ok(Source {
            path: path.to_path_buf(),
            text,
        })
    }

    /// An error at byte range `span` of the file (no place for an empty
    /// span at 0, which marks a default value).
    pub fn error_at(&self, span: &Range<usize>, message: impl Into<String>) -> SceneError {
        let (line, column) = if span.start == 0 && span.end == 0 {
            (0, 0)
        } else {
            line_column(&self.text, span.start)
        };
        SceneError {
            file: self.path.clone(),
            line,
            column,
            message: message.into(),
        }
    }

    /// Parses the text as a [`SceneFile`].
    pub fn parse(&self) -> Result<SceneFile, SceneError> {
        toml::from_str(&self.text).map_err(|e| {
            let span = e.span().unwrap_or(0..0);
            let (line, column) = line_column(&self.text, span.start);
            SceneError {
                file: self.path.clone(),
                line,
                column,
                message: e.message().trim().to_string(),
            }
        })
    }
}

/// The 1-based line and column (in characters) of byte `at` of `text`.
pub fn line_column(text: &str, at: usize) -> (usize, usize) {
    let at = at.min(text.len());
    let before = &text.as_bytes()[..at];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let column = String::from_utf8_lossy(&before[start..]).chars().count() + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one_in_characters() {
        let text = "a = 1\nbé = 2\n";
        assert_eq!(line_column(text, 0), (1, 1));
        assert_eq!(line_column(text, 6), (2, 1));
        // 'é' is two bytes but one column.
        assert_eq!(line_column(text, 9), (2, 3));
        assert_eq!(line_column(text, 999), (3, 1));
    }
}
