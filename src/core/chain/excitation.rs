//! Muscle excitations against time (`neckload simulate --excitation-file`):
//! a CSV with `t_s` and either one column `all` (every muscle the same) or
//! a column per muscle by name; linear between samples, held before the
//! first and after the last.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::model::ChainModel;

/// Excitations (0…1) of every muscle at increasing times.
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationSeries {
    pub time_s: Vec<f64>,
    /// Per sample, per muscle (the model's order).
    pub values: Vec<Vec<f64>>,
}

impl ExcitationSeries {
    /// Every muscle's excitation at `t_s`.
    pub fn at(&self, t_s: f64) -> Vec<f64> {
        let n = self.time_s.len();
        let i = self.time_s.partition_point(|t| *t <= t_s);
        if i == 0 {
            return self.values[0].clone();
        }
        if i >= n {
            return self.values[n - 1].clone();
        }
        let (t0, t1) = (self.time_s[i - 1], self.time_s[i]);
        let w = (t_s - t0) / (t1 - t0);
        self.values[i - 1]
            .iter()
            .zip(&self.values[i])
            .map(|(a, b)| a + (b - a) * w)
            .collect()
    }
}

/// Reads an excitation file for `model`.
///
/// Returns: the series, or the first problem as `ORIGIN:LINE: what to
/// change`.
pub fn parse_excitation_csv(
    text: &str,
    origin: &str,
    model: &ChainModel,
) -> Result<ExcitationSeries, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let at = |i: usize| format!("{origin}:{}", i + 1);
    let Some((hi, header)) = lines.next() else {
        return Err(format!(
            "{origin}: empty: write t_s,all (or t_s and every muscle's name) and a line per sample"
        ));
    };
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    if header.first() != Some(&"t_s") {
        return Err(format!("{}: the first column must be t_s", at(hi)));
    }
    // Each muscle's column.
    let cols: Vec<usize> = if header[1..] == ["all"] {
        vec![1; model.muscles.len()]
    } else {
        model
            .muscles
            .iter()
            .map(|m| {
                header.iter().position(|h| *h == m.name).ok_or_else(|| {
                    format!(
                        "{}: no column {:?}: give `all`, or a column for every muscle",
                        at(hi),
                        m.name
                    )
                })
            })
            .collect::<Result<_, _>>()?
    };
    let mut s = ExcitationSeries {
        time_s: Vec::new(),
        values: Vec::new(),
    };
    for (i, l) in lines {
        let cells: Vec<Option<f64>> = l.split(',').map(|c| c.trim().parse::<f64>().ok()).collect();
        if cells.len() != header.len() {
            return Err(format!(
                "{}: {} values for {} columns",
                at(i),
                cells.len(),
                header.len()
            ));
        }
        let t = cells[0]
            .filter(|t| t.is_finite() && *t >= 0.0)
            .ok_or_else(|| format!("{}: the time is not a number of 0 or more", at(i)))?;
        if s.time_s.last().is_some_and(|last| t <= *last) {
            return Err(format!(
                "{}: the time {t} s does not come after the line before's",
                at(i)
            ));
        }
        let u = cols
            .iter()
            .map(|&c| cells[c].filter(|u| (0.0..=1.0).contains(u)))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| format!("{}: an excitation that is not a number from 0 to 1", at(i)))?;
        s.time_s.push(t);
        s.values.push(u);
    }
    if s.time_s.is_empty() {
        return Err(format!("{origin}: no samples"));
    }
    Ok(s)
}
