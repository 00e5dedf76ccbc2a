//! OpenSim storage files: a table as `.sto` (every numeric column) or a
//! chain model's motion as `.mot` (the time and its coordinates), in the
//! layout OpenSim 4's `Storage` and `TimeSeriesTable` read — a header of
//! `key=value` lines ending in `endheader`, then tab-separated columns, the
//! first `time` (docs/json.md §OpenSim storage files).
//!
//! # Example
//! ```
//! use neckload::core::report::storage::storage_from_csv;
//! let sto = storage_from_csv("a sweep", "beta_deg,FR_n,status\n0,169.5,ok\n10,181.25,ok\n", "beta_deg", true)
//!     .expect("a table");
//! assert!(sto.starts_with("a sweep\nversion=1\nnRows=2\nnColumns=2\ninDegrees=yes\n"));
//! assert!(sto.ends_with("time\tFR_n\n0\t169.5\n10\t181.25\n"));
//! ```

/// A CSV table (a header, then rows; as neckload's CSV writers give it)
/// as a storage file: `time_column` becomes `time` and comes first; every
/// other column whose cells are all numbers or empty follows, an empty cell
/// as NaN; the columns of words (a status, Nkm's kind) are left out, as a
/// storage file holds numbers only. `in_degrees` says the angles'
/// unit (OpenSim converts rotational coordinates by it).
///
/// Returns: the file's text, or what is missing (no such time column, no
/// rows).
pub fn storage_from_csv(
    title: &str,
    csv: &str,
    time_column: &str,
    in_degrees: bool,
) -> Result<String, String> {
    let mut lines = csv.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or("an empty table")?.split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let time = header
        .iter()
        .position(|h| *h == time_column)
        .ok_or_else(|| format!("the table has no column {time_column:?}"))?;
    let numeric = |c: usize| {
        rows.iter().all(|r| {
            let cell = r.get(c).copied().unwrap_or("");
            cell.is_empty() || cell.parse::<f64>().is_ok()
        })
    };
    let mut cols = vec![time];
    cols.extend((0..header.len()).filter(|&c| c != time && numeric(c)));
    let mut out = format!(
        "{title}\nversion=1\nnRows={}\nnColumns={}\ninDegrees={}\nendheader\n",
        rows.len(),
        cols.len(),
        if in_degrees { "yes" } else { "no" }
    );
    let names: Vec<&str> = cols
        .iter()
        .map(|&c| if c == time { "time" } else { header[c] })
        .collect();
    out += &(names.join("\t") + "\n");
    for r in &rows {
        let cells: Vec<&str> = cols
            .iter()
            .map(|&c| match r.get(c).copied().unwrap_or("") {
                "" => "NaN",
                v => v,
            })
            .collect();
        out += &(cells.join("\t") + "\n");
    }
    Ok(out)
}

/// The columns `{name}_deg` of a CSV for each of `names`, renamed bare
/// (`pitch1_deg` → `pitch1`) and turned into radians, with `time_column`
/// as `time`: a motion (`.mot`) of those coordinates, `inDegrees=no`.
///
/// Radians, because OpenSim 4.6 turns degrees into radians only for a
/// coordinate of motion type "rotational": HYOID's independent coordinates
/// (`pitch1` …) are "coupled", and a motion in degrees would drive them
/// 57 times too far (tests/reference/storage/opensim_read.json).
///
/// Returns: the file's text, or which column is missing.
pub fn motion_from_csv(
    title: &str,
    csv: &str,
    time_column: &str,
    names: &[String],
) -> Result<String, String> {
    let mut lines = csv.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or("an empty table")?.split(',').collect();
    let find = |h: &str| {
        header
            .iter()
            .position(|c| *c == h)
            .ok_or_else(|| format!("the table has no column {h:?}"))
    };
    let mut cols = vec![find(time_column)?];
    for n in names {
        cols.push(find(&format!("{n}_deg"))?);
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let mut out = format!(
        "{title}\nversion=1\nnRows={}\nnColumns={}\ninDegrees=no\nendheader\ntime",
        rows.len(),
        cols.len()
    );
    for n in names {
        out += &format!("\t{n}");
    }
    out.push('\n');
    for r in &rows {
        let cell = |c: usize| r.get(c).and_then(|v| v.parse::<f64>().ok());
        let mut cells = vec![r.get(cols[0]).copied().unwrap_or("NaN").to_string()];
        cells.extend(cols[1..].iter().map(|&c| match cell(c) {
            Some(deg) => format!("{}", deg.to_radians()),
            None => "NaN".to_string(),
        }));
        out += &(cells.join("\t") + "\n");
    }
    Ok(out)
}
