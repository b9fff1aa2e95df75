//! One summary over several files' experiments (`seqasub experiment A.hier B.hier ... --out DIR`):
//! a row per file and policy (success, confident wrong answers, errors in mm and deg, touches,
//! collisions, time), the same rows as `files.csv`, and every file's error against the touches in
//! one figure. Each file's own experiment directory holds the rows these are computed from.

use super::stats::{median, quantile};
use super::svg::{Chart, PALETTE, Series, colour};
use super::{Results, RunRow};
use crate::interp::Policy;
use seqasub_lang::tree::{Dimension, TaskTree};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The most touches the figure's x axis shows.
const MAX_TOUCHES: usize = 60;

/// One file's experiment, under the name its rows show (its directory in the summary's).
pub struct Part<'a> {
    pub name: String,
    pub results: &'a Results,
    pub tree: &'a TaskTree,
    /// Runs that stopped at a fault (not in `results`).
    pub failed: usize,
}

/// One row of the summary: a file under a policy.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub file: String,
    pub policy: Policy,
    pub runs: usize,
    pub failed: usize,
    pub successes: usize,
    pub confidently_wrong: usize,
    pub goal_error_mm: Option<(f64, f64)>,
    /// The median over runs of the largest final angle error (deg); `None` without angles.
    pub angle_error_deg: Option<f64>,
    pub touches: Option<f64>,
    pub with_collisions: usize,
    /// The median planning time per run (s); `None` when not measured.
    pub plan_time_s: Option<f64>,
}

/// An angle's distance from zero, wrapped: in [0, pi].
fn wrapped(a: f64) -> f64 {
    let t = a.rem_euclid(std::f64::consts::TAU);
    t.min(std::f64::consts::TAU - t)
}

/// One run's errors: per step, the posterior mean's error in the length parameters (Euclidean,
/// m), and at the end the largest angle error (rad; `None` without angle parameters).
#[derive(Default)]
struct RunErrors {
    length: Vec<f64>,
    angle: Option<f64>,
}

/// Every run's errors, by policy and run, from one pass over the parameter rows.
fn errors(r: &Results, tree: &TaskTree) -> BTreeMap<(Policy, usize), RunErrors> {
    let dimension: BTreeMap<&str, Dimension> = tree.params.iter().map(|p| (p.name.as_str(), p.dimension)).collect();
    let mut squares: BTreeMap<(Policy, usize), Vec<f64>> = BTreeMap::new();
    // The last row of each angle parameter of each run (rows come in step order within a run).
    let mut last_angle: BTreeMap<(Policy, usize, &str), f64> = BTreeMap::new();
    for p in &r.params {
        match dimension.get(p.param.as_str()) {
            Some(Dimension::Length) => {
                let length = squares.entry((p.policy, p.run)).or_default();
                if length.len() <= p.step {
                    length.resize(p.step + 1, 0.0);
                }
                length[p.step] += (p.mean - p.truth).powi(2);
            }
            Some(Dimension::Angle) => {
                last_angle.insert((p.policy, p.run, p.param.as_str()), wrapped(p.mean - p.truth));
            }
            _ => {}
        }
    }
    let mut out: BTreeMap<(Policy, usize), RunErrors> = BTreeMap::new();
    for (key, length) in squares {
        out.entry(key).or_default().length = length.into_iter().map(f64::sqrt).collect();
    }
    for ((policy, run, _), e) in last_angle {
        let slot = &mut out.entry((policy, run)).or_default().angle;
        *slot = Some(slot.map_or(e, |a: f64| a.max(e)));
    }
    out
}

/// The rows: every file under each of its policies, in the order given (`errors` per part).
fn rows(parts: &[Part], errors: &[BTreeMap<(Policy, usize), RunErrors>]) -> Vec<Row> {
    let mut out = Vec::new();
    for (part, errors) in parts.iter().zip(errors) {
        let r = part.results;
        for &policy in &r.manifest.policies {
            let runs: Vec<&RunRow> = r.runs.iter().filter(|x| x.policy == policy).collect();
            let goal: Vec<f64> = runs.iter().map(|x| x.goal_error_m * 1000.0).collect();
            let angles: Vec<f64> = runs
                .iter()
                .filter_map(|x| errors.get(&(x.policy, x.run)).and_then(|e| e.angle))
                .map(f64::to_degrees)
                .collect();
            let touches: Vec<f64> = runs.iter().map(|x| x.primitive_actions as f64).collect();
            let times: Vec<f64> = runs.iter().map(|x| x.plan_time_s).collect();
            out.push(Row {
                file: part.name.clone(),
                policy,
                runs: runs.len(),
                failed: part.failed,
                successes: runs.iter().filter(|x| x.succeeded).count(),
                confidently_wrong: runs.iter().filter(|x| x.confidently_wrong()).count(),
                goal_error_mm: median(&goal).zip(quantile(&goal, 0.9)),
                angle_error_deg: median(&angles),
                touches: median(&touches),
                with_collisions: runs.iter().filter(|x| x.collisions > 0).count(),
                plan_time_s: if r.manifest.timing { median(&times) } else { None },
            });
        }
    }
    out
}

fn or_dash(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".to_string(), |v| format!("{v:.digits$}"))
}

/// `summary.md` of the whole: the settings, the table, the figure.
fn summary(parts: &[Part], rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Experiments over {} files\n", parts.len());
    if let Some(first) = parts.first() {
        let m = &first.results.manifest;
        let _ = writeln!(
            s,
            "{} runs per file and policy, seed {}; success: goal error at most {} mm. A confident \
             wrong answer is a run that called itself localised (every threshold met, consistent) \
             with its goal more than {} mm off. Errors are medians over the runs (goal error: \
             median [90th percentile]; angle: the largest error of the file's angles at the end). \
             Each file's own summary, CSV files and figures are in its directory.\n",
            m.runs,
            m.seed,
            m.tolerance_m * 1000.0,
            m.tolerance_m * 1000.0
        );
    }
    let _ = writeln!(
        s,
        "| file | policy | runs | success | confident wrong | goal error (mm) | angle error (deg) | touches | runs with a collision | plan time per run (s) |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for row in rows {
        let failed = if row.failed > 0 {
            format!(" ({} failed)", row.failed)
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "| `{}` | {} | {}{failed} | {}/{} | {} | {} | {} | {} | {} | {} |",
            row.file,
            row.policy,
            row.runs,
            row.successes,
            row.runs,
            row.confidently_wrong,
            row.goal_error_mm
                .map_or("-".to_string(), |(m, q)| format!("{m:.1} [{q:.1}]")),
            or_dash(row.angle_error_deg, 2),
            or_dash(row.touches, 1),
            row.with_collisions,
            row.plan_time_s
                .map_or("not measured".to_string(), |t| format!("{t:.3}")),
        );
    }
    let _ = writeln!(
        s,
        "\nThe error of the posterior mean in each file's length parameters against the touches \
         (median over runs; a run that ended keeps its last value): `error_against_touches.svg`."
    );
    s
}

/// `files.csv`: the summary's rows, one per file and policy.
fn csv(rows: &[Row]) -> String {
    let mut s = String::from(
        "file,policy,runs,failed,successes,confidently_wrong,median_goal_error_mm,p90_goal_error_mm,median_angle_error_deg,median_touches,runs_with_collisions,median_plan_time_s\n",
    );
    let num = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    for row in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            row.file.replace(',', "_"),
            row.policy,
            row.runs,
            row.failed,
            row.successes,
            row.confidently_wrong,
            num(row.goal_error_mm.map(|e| e.0)),
            num(row.goal_error_mm.map(|e| e.1)),
            num(row.angle_error_deg),
            num(row.touches),
            row.with_collisions,
            num(row.plan_time_s),
        );
    }
    s
}

/// `error_against_touches.svg`: per file and policy, the median over runs of the length
/// parameters' error (mm) after k touches.
fn figure(parts: &[Part], errors: &[BTreeMap<(Policy, usize), RunErrors>]) -> String {
    let mut series = Vec::new();
    let several = parts.iter().any(|p| p.results.manifest.policies.len() > 1);
    for (part, errors) in parts.iter().zip(errors) {
        let r = part.results;
        for &policy in &r.manifest.policies {
            let curves: Vec<&Vec<f64>> = r
                .runs
                .iter()
                .filter(|x| x.policy == policy)
                .filter_map(|x| errors.get(&(x.policy, x.run)).map(|e| &e.length))
                .filter(|c| !c.is_empty())
                .collect();
            let longest = curves.iter().map(|c| c.len()).max().unwrap_or(0).min(MAX_TOUCHES + 1);
            if longest == 0 {
                continue;
            }
            let points: Vec<(f64, f64)> = (0..longest)
                .filter_map(|k| {
                    let at: Vec<f64> = curves.iter().map(|c| c[k.min(c.len() - 1)] * 1000.0).collect();
                    median(&at).map(|m| (k as f64, m))
                })
                .collect();
            let name = if several {
                format!("{} ({policy})", part.name)
            } else {
                part.name.clone()
            };
            // Past the palette's colours the lines are dashed, so that every series differs.
            let mut line = Series::line(&name, colour(series.len()), points);
            line.dashed = (series.len() / PALETTE.len()) % 2 == 1;
            series.push(line);
        }
    }
    Chart {
        title: "Error against touches (median over runs)".into(),
        x_label: "touches (primitive actions)".into(),
        y_label: "error of the length parameters (mm)".into(),
        series,
        x_range: None,
        y_range: None,
        x_integer: true,
    }
    .render(860.0, 480.0)
}

/// Every file of the whole's directory, by name: `summary.md`, `files.csv`,
/// `error_against_touches.svg` and `index.html` (the summary and the figure on one page).
pub fn files(parts: &[Part]) -> Vec<(&'static str, String)> {
    let errors: Vec<_> = parts.iter().map(|p| errors(p.results, p.tree)).collect();
    let rows = rows(parts, &errors);
    let summary = summary(parts, &rows);
    let figure = figure(parts, &errors);
    let index = super::index::page(
        &format!("Experiments over {} files", parts.len()),
        &summary,
        &[("error_against_touches.svg", figure.clone())],
    );
    vec![
        ("summary.md", summary),
        ("files.csv", csv(&rows)),
        ("error_against_touches.svg", figure),
        ("index.html", index),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_errors_wrap() {
        let tau = std::f64::consts::TAU;
        assert!((wrapped(0.1) - 0.1).abs() < 1e-12);
        assert!((wrapped(tau - 0.1) - 0.1).abs() < 1e-12);
        assert!((wrapped(-0.1) - 0.1).abs() < 1e-12);
        assert!((wrapped(std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
    }
}
