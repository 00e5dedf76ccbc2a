//! Inverse dynamics' outputs (`neckload inverse`): CSV, a row per time —
//! the coordinates, the generalised force the muscles must supply about
//! each, each muscle's force by static optimisation (empty beyond the
//! model's strength) and a status — and the same as an OpenSim storage
//! file (`.sto`: `time`, `{coordinate}_moment`, the muscles by name), which
//! OpenSim's tools and its Python API read.

use super::csv::fmt_num;
use crate::core::chain::inverse::InverseRow;
use crate::core::chain::model::ChainModel;

/// The rows' CSV.
pub fn inverse_csv(model: &ChainModel, rows: &[InverseRow]) -> String {
    let mut cols = vec!["t_s".to_string()];
    cols.extend(model.coordinates.iter().map(|c| format!("{}_deg", c.name)));
    cols.extend(
        model
            .coordinates
            .iter()
            .map(|c| format!("{}_muscles_nm", c.name)),
    );
    cols.extend(model.muscles.iter().map(|m| format!("{}_n", m.name)));
    cols.push("status".into());
    let mut out = cols.join(",") + "\n";
    for r in rows {
        let mut cells = vec![fmt_num(super::round_deg(r.time_s))];
        cells.extend(r.q_rad.iter().map(|q| fmt_num(q.to_degrees())));
        cells.extend(r.muscles_nm.iter().map(|v| fmt_num(*v)));
        match &r.solution {
            Ok(s) => {
                cells.extend(s.force_n.iter().map(|f| fmt_num(*f)));
                cells.push("ok".into());
            }
            Err(_) => {
                cells.extend(model.muscles.iter().map(|_| String::new()));
                cells.push("beyond-strength".into());
            }
        }
        out += &cells.join(",");
        out.push('\n');
    }
    out
}

/// The rows as an OpenSim storage file: tab-separated, coordinates'
/// moments in N·m, muscle forces in N (NaN beyond the model's strength).
pub fn inverse_sto(model: &ChainModel, rows: &[InverseRow]) -> String {
    let mut cols = vec!["time".to_string()];
    cols.extend(
        model
            .coordinates
            .iter()
            .map(|c| format!("{}_moment", c.name)),
    );
    cols.extend(model.muscles.iter().map(|m| m.name.clone()));
    let mut out = format!(
        "neckload inverse dynamics\nversion=1\nnRows={}\nnColumns={}\ninDegrees=no\nendheader\n",
        rows.len(),
        cols.len()
    );
    out += &(cols.join("\t") + "\n");
    for r in rows {
        let mut cells = vec![format!("{}", super::round_deg(r.time_s))];
        cells.extend(r.muscles_nm.iter().map(|v| format!("{v}")));
        match &r.solution {
            Ok(s) => cells.extend(s.force_n.iter().map(|f| format!("{f}"))),
            Err(_) => cells.extend(model.muscles.iter().map(|_| "NaN".to_string())),
        }
        out += &(cells.join("\t") + "\n");
    }
    out
}
