//! Markdown tables: the paper's Table 1 against neckload, and the
//! sensitivity study (`neckload table1`, `neckload sensitivity`).

use std::fmt::Write as _;

use crate::core::sensitivity::{Effect, Spread, StudySetup, CRITICAL};
use crate::core::table1::{mean_abs, mean_ratio, Table1Row};

/// The comparison as a Markdown table, with the means.
pub fn table1(rows: &[Table1Row]) -> String {
    let mut s = String::new();
    s.push_str("| case | FK paper (N) | FK neckload (N) | ΔFK | FR paper (N) | FR neckload (N) | ΔFR | FK:FR paper | FK:FR neckload |\n");
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    let num = |v: Option<f64>| v.map_or("no solution".to_string(), |v| format!("{v:.1}"));
    let pct = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{:+.1} %", v * 100.0));
    for r in rows {
        let ratio = match (r.fk_n, r.fr_n) {
            (Some(k), Some(f)) if k > 0.0 => format!("1:{:.2}", f / k),
            _ => "—".into(),
        };
        s.push_str(&format!(
            "| {} | {:.0} | {} | {} | {:.0} | {} | {} | 1:{:.2} | {} |\n",
            r.case.label,
            r.case.fk_paper_n,
            num(r.fk_n),
            pct(r.fk_rel_diff()),
            r.case.fr_paper_n,
            num(r.fr_n),
            pct(r.fr_rel_diff()),
            r.case.fr_paper_n / r.case.fk_paper_n,
            ratio
        ));
    }
    let worst = |f: fn(&Table1Row) -> Option<f64>| {
        rows.iter().filter_map(f).map(f64::abs).fold(0.0, f64::max)
    };
    s.push_str(&format!(
        "\nMean |ΔFK| = {:.1} % (worst {:.1} %), mean |ΔFR| = {:.1} % (worst {:.1} %); mean FK:FR = 1:{:.2} (paper 1:{:.2}).\n",
        100.0 * mean_abs(rows, Table1Row::fk_rel_diff),
        100.0 * worst(Table1Row::fk_rel_diff),
        100.0 * mean_abs(rows, Table1Row::fr_rel_diff),
        100.0 * worst(Table1Row::fr_rel_diff),
        mean_ratio(rows, |r| r.fk_n.zip(r.fr_n)),
        mean_ratio(rows, |r| Some((r.case.fk_paper_n, r.case.fr_paper_n))),
    ));
    s
}

/// Straight against wrapped lines of action, pose by pose: FK and FR with
/// `paper` paths and with `wrapped` paths, and the relative change.
pub fn table1_paths(paper: &[Table1Row], wrapped: &[Table1Row]) -> String {
    let mut s = String::new();
    s.push_str("| case | FK paper paths (N) | FK wrapped (N) | change | FR paper paths (N) | FR wrapped (N) | change |\n");
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    let num = |v: Option<f64>| v.map_or("no solution".to_string(), |v| format!("{v:.1}"));
    let change = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a > 0.0 => format!("{:+.1} %", (b - a) / a * 100.0),
        _ => "—".to_string(),
    };
    for (p, w) in paper.iter().zip(wrapped) {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            p.case.label,
            num(p.fk_n),
            num(w.fk_n),
            change(p.fk_n, w.fk_n),
            num(p.fr_n),
            num(w.fr_n),
            change(p.fr_n, w.fr_n)
        ));
    }
    s.push_str(&format!(
        "\nWith wrapped paths: mean |ΔFK| against the paper = {:.1} %, mean |ΔFR| = {:.1} %.\n",
        100.0 * mean_abs(wrapped, Table1Row::fk_rel_diff),
        100.0 * mean_abs(wrapped, Table1Row::fr_rel_diff),
    ));
    s
}

/// The one-at-a-time results as a Markdown table: every (pose, parameter,
/// result) that moves more than [`CRITICAL`], largest first, then per
/// result its largest effect anywhere.
pub fn one_at_a_time(setup: &StudySetup, effects: &[Effect]) -> String {
    let mut s = String::new();
    let mut rows: Vec<(f64, &Effect, usize)> = Vec::new();
    for e in effects {
        for o in 0..setup.outputs.len() {
            let size = e.size(o);
            if size > CRITICAL {
                rows.push((size, e, o));
            }
        }
    }
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    let _ = writeln!(
        s,
        "| pose | parameter | file value | result | base | −10 % | +10 % |\n| --- | --- | ---: | --- | ---: | ---: | ---: |"
    );
    for (_, e, o) in &rows {
        let p = &setup.params[e.param];
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} {} | {} | {:.1} N | {} | {} |",
            setup.poses[e.pose].0,
            p.name,
            p.base,
            p.unit,
            setup.outputs[*o],
            setup.base[e.pose][*o],
            e.low[*o].text(),
            e.high[*o].text()
        );
    }
    if rows.is_empty() {
        let _ = writeln!(
            s,
            "| — | no parameter moves a result by more than 10 % | | | | | |"
        );
    }
    let _ = writeln!(
        s,
        "\nLargest effect of one parameter on each result (any pose):\n"
    );
    let _ = writeln!(
        s,
        "| result | parameter | pose | change |\n| --- | --- | --- | ---: |"
    );
    for (o, name) in setup.outputs.iter().enumerate() {
        if let Some(e) = effects
            .iter()
            .max_by(|a, b| a.finite_size(o).total_cmp(&b.finite_size(o)))
        {
            let _ = writeln!(
                s,
                "| {name} | {} | {} | {:.1} % |",
                setup.params[e.param].name,
                setup.poses[e.pose].0,
                100.0 * e.finite_size(o)
            );
        }
    }
    s
}

/// The random study's spread as a Markdown table.
pub fn spread(setup: &StudySetup, spreads: &[Spread], samples: usize, invalid: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| pose | result | base | min | max | 5 % | 95 % | largest deviation | 95 % of samples within | solved |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    );
    for r in spreads {
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} N | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} % | {:.1} % | {}/{} |",
            setup.poses[r.pose].0,
            setup.outputs[r.output],
            r.base,
            r.min,
            r.max,
            r.p5,
            r.p95,
            100.0 * r.max_dev,
            100.0 * r.p95_dev,
            r.solved,
            samples
        );
    }
    if invalid > 0 {
        let _ = writeln!(s, "\n{invalid} of {samples} samples gave an invalid model file (a muscle point inside a wrap surface) and were not solved.");
    }
    s
}

/// The everyday grid of docs/model.md §Validity: per lines of action and
/// criterion, how many poses each label gets and how the criterion's
/// forces fare.
pub fn validity_grid(rows: &[crate::core::validity::GridSummary]) -> String {
    use std::fmt::Write;
    let mut s = String::from(
        "| lines | criterion | within the paper's poses | combined | beyond the muscles | no equilibrium | FR > 10 W | a muscle over capacity | unsolved |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let pct = |n: usize| format!("{n} ({:.0} %)", 100.0 * n as f64 / r.poses.max(1) as f64);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.options.paths.name(),
            r.options.criterion.name(),
            pct(r.by_label[0]),
            pct(r.by_label[1]),
            pct(r.by_label[2]),
            pct(r.by_label[3]),
            pct(r.fr_over_10w),
            pct(r.over_capacity),
            pct(r.unsolved),
        );
    }
    s
}

/// Which real muscles (003 Table B3) each line stands for, and those no
/// line stands for: the table of docs/model.md §Muscle capacity, made
/// from the model file.
pub fn muscle_mapping(model: &crate::core::Model) -> String {
    use std::fmt::Write;
    let mut s =
        String::from("| line | cm² | stands for (003 Table B3, cm²) |\n| --- | ---: | --- |\n");
    let mut seen: Vec<&str> = Vec::new();
    for (mi, m) in model.muscles.iter().enumerate() {
        let parts: Vec<String> = m
            .represents
            .iter()
            .map(|p| format!("{} {:.2}", p.muscle, p.cm2))
            .collect();
        let key = parts.join(" + ");
        // Mirror pairs share a row.
        let name = match model.mirror_muscle(crate::core::ids::MuscleId(mi)) {
            Some(o) if m.represents == model.muscles[o].represents => {
                if seen.contains(&model.muscles[o].name.as_str()) {
                    continue;
                }
                format!("{}, {}", m.name, model.muscles[o].name)
            }
            _ => m.name.clone(),
        };
        seen.push(&m.name);
        let cm2 = m.pcsa_cm2.map_or("—".to_string(), |v| format!("{v:.2}"));
        let _ = writeln!(
            s,
            "| {name} | {cm2} | {} |",
            if key.is_empty() { "—".into() } else { key }
        );
    }
    for p in &model.unrepresented {
        let _ = writeln!(
            s,
            "| not represented | {:.2} | {}: {} |",
            p.cm2,
            p.muscle,
            p.reason.as_deref().unwrap_or("")
        );
    }
    s
}
