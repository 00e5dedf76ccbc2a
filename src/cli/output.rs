//! A table written where `--csv FILE` says, in the format its extension
//! names: `.sto` an OpenSim storage file (every numeric column), `.mot` an
//! OpenSim motion (the time and the coordinates), anything else the CSV.

use std::path::Path;

use crate::core::report::storage::{motion_from_csv, storage_from_csv};

/// The file's text for `path`: the CSV `csv` as it is, or converted.
/// `time_column` is the CSV column that becomes OpenSim's `time`;
/// `coordinates` the names a `.mot` carries (`{name}_deg` in the CSV).
///
/// Returns: the text, or why the table cannot be written so.
pub fn table_for(
    path: &Path,
    title: &str,
    csv: &str,
    time_column: &str,
    coordinates: &[String],
) -> Result<String, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    match path.extension().and_then(|e| e.to_str()) {
        Some("sto") => storage_from_csv(title, csv, time_column, true).map_err(at),
        Some("mot") => motion_from_csv(title, csv, time_column, coordinates).map_err(at),
        _ => Ok(csv.to_string()),
    }
}
