//! The experiment's figures, rendered from its rows alone (see `docs/experiments.md`):
//! `uncertainty.svg` (the paper's Fig. 4), `typical_runs.svg` (Fig. 3), `truths.svg` (Fig. 5a, or
//! per-parameter errors for larger problems) and `topview.svg` (Fig. 6).

use super::svg::{Chart, Panel, Series, Shape, colour, panels};
use super::{Results, stats};
use crate::interp::Policy;
use crate::world::World;
use seqasub_lang::tree::{Dimension, TaskTree, eval_vec};

/// The most primitive actions a figure's x axis shows.
const MAX_STEPS: usize = 60;

/// A curve over primitive actions: `(mean, low, high)` at k = 0, 1, ...
pub type Curve = Vec<(f64, f64, f64)>;

/// Per policy, the mean relative uncertainty reduction after `k` primitive actions (k = 0, 1, ...)
/// with its 95% interval, clipped to [0, 1]; a run that ended keeps its last value.
pub fn uncertainty_curves(r: &Results) -> Vec<(Policy, Curve)> {
    let longest = r.steps.iter().map(|s| s.step).max().unwrap_or(0).min(MAX_STEPS);
    let mut out = Vec::new();
    for &p in &r.manifest.policies {
        let runs: Vec<usize> = r.runs.iter().filter(|x| x.policy == p).map(|x| x.run).collect();
        if runs.is_empty() {
            continue;
        }
        let per_run: Vec<Vec<f64>> = runs
            .iter()
            .map(|&run| {
                let mut curve = vec![0.0; longest + 1];
                let mut last = 0.0;
                let mut steps = r.steps.iter().filter(|s| s.policy == p && s.run == run).peekable();
                for (k, value) in curve.iter_mut().enumerate() {
                    while let Some(s) = steps.next_if(|s| s.step <= k) {
                        last = s.uncertainty_reduction;
                    }
                    *value = last;
                }
                curve
            })
            .collect();
        let curve = (0..=longest)
            .map(|k| {
                let values: Vec<f64> = per_run.iter().map(|c| c[k]).collect();
                let (mean, half) = stats::mean_ci(&values).unwrap_or((0.0, 0.0));
                (mean, (mean - half).max(0.0), (mean + half).min(1.0))
            })
            .collect();
        out.push((p, curve));
    }
    out
}

fn uncertainty(r: &Results) -> String {
    let series = uncertainty_curves(r)
        .into_iter()
        .enumerate()
        .map(|(k, (p, curve))| {
            let mut s = Series::line(p.name(), colour(k), Vec::new());
            s.width = (4.0 - 0.6 * k as f64).max(1.2);
            for (step, (mean, lo, hi)) in curve.into_iter().enumerate() {
                s.points.push((step as f64, mean));
                s.band.push((step as f64, lo, hi));
            }
            s
        })
        .collect();
    Chart {
        title: format!(
            "Relative uncertainty reduction ({}, mean and 95% CI over {} runs)",
            short(&r.manifest.file),
            r.manifest.runs
        ),
        x_label: "primitive actions".into(),
        y_label: "relative uncertainty reduction".into(),
        series,
        x_range: None,
        y_range: Some((0.0, 1.0)),
        x_integer: true,
    }
    .render(760.0, 460.0)
}

fn short(file: &str) -> String {
    std::path::Path::new(file)
        .file_name()
        .map_or(file.to_string(), |n| n.to_string_lossy().into_owned())
}

/// A run's parameter vectors (truth, and the mean after each step) from `params.csv`'s rows.
struct Track {
    truth: Vec<f64>,
    /// `(step, mean vector)`
    means: Vec<(usize, Vec<f64>)>,
}

fn track(r: &Results, tree: &TaskTree, policy: Policy, run: usize) -> Option<Track> {
    let d = tree.params.len();
    let rows: Vec<_> = r.params.iter().filter(|p| p.policy == policy && p.run == run).collect();
    if rows.is_empty() || d == 0 {
        return None;
    }
    let mut truth = vec![0.0; d];
    let mut means: Vec<(usize, Vec<f64>)> = Vec::new();
    for row in rows {
        let i = tree.param_by_name(&row.param)?;
        truth[i] = row.truth;
        if means.last().is_none_or(|(s, _)| *s != row.step) {
            means.push((row.step, vec![0.0; d]));
        }
        if let Some((_, m)) = means.last_mut() {
            m[i] = row.mean;
        }
    }
    Some(Track { truth, means })
}

/// The probe's height per time step of one run, ending with the goal motion.
fn heights(r: &Results, tree: &TaskTree, policy: Policy, run: usize) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = r
        .steps
        .iter()
        .filter(|s| s.policy == policy && s.run == run)
        .map(|s| (s.step as f64, s.probe[2]))
        .collect();
    if let (Some(goal), Some(t)) = (tree.tasks[tree.root].goal(), track(r, tree, policy, run))
        && let Some((_, last)) = t.means.last()
    {
        points.push((points.len() as f64, eval_vec(goal, last)[2]));
    }
    points
}

fn true_goal_height(r: &Results, tree: &TaskTree, policy: Policy, run: usize) -> Option<f64> {
    let goal = tree.tasks[tree.root].goal()?;
    Some(eval_vec(goal, &track(r, tree, policy, run)?.truth)[2])
}

fn typical_runs(r: &Results, tree: &TaskTree) -> String {
    let mut series = Vec::new();
    let mut longest: f64 = 1.0;
    for (k, &p) in r.manifest.policies.iter().enumerate() {
        let Some(run) = r.runs.iter().find(|x| x.policy == p).map(|x| x.run) else {
            continue;
        };
        let points = heights(r, tree, p, run);
        longest = longest.max(points.len() as f64 - 1.0);
        let mut s = Series::line(p.name(), colour(k), points);
        // Wider lines first, so that policies that move alike stay visible.
        s.width = (4.5 - 0.8 * k as f64).max(1.2);
        series.push(s);
    }
    let first = r.runs.first();
    if let Some(g) = first.and_then(|x| true_goal_height(r, tree, x.policy, x.run)) {
        let mut s = Series::line("true goal height", "#000000", vec![(0.0, g), (longest, g)]);
        s.dashed = true;
        s.width = 1.2;
        series.push(s);
    }
    let run = first.map_or(1, |x| x.run);
    Chart {
        title: format!(
            "Typical runs ({}, run {run}): probe height per time step",
            short(&r.manifest.file)
        ),
        x_label: "time step (primitive actions, then the goal motion)".into(),
        y_label: "probe height z (m)".into(),
        series,
        x_range: Some((0.0, longest)),
        y_range: None,
        x_integer: true,
    }
    .render(760.0, 460.0)
}

fn truths(r: &Results, tree: &TaskTree) -> String {
    let Some(&policy) = r.manifest.policies.first() else {
        return String::new();
    };
    let runs: Vec<usize> = r.runs.iter().filter(|x| x.policy == policy).map(|x| x.run).collect();
    if tree.params.len() == 1 {
        let mut series = Vec::new();
        let mut longest: f64 = 1.0;
        for (k, &run) in runs.iter().take(10).enumerate() {
            let points = heights(r, tree, policy, run);
            longest = longest.max(points.len() as f64 - 1.0);
            let truth = track(r, tree, policy, run).map_or(f64::NAN, |t| t.truth[0]);
            let name = format!("run {run}: {} = {truth:.3}", tree.params[0].name);
            series.push(Series::line(&name, colour(k), points));
            if let Some(g) = true_goal_height(r, tree, policy, run) {
                let mut s = Series::line("", colour(k), vec![(0.0, g), (longest.max(2.0), g)]);
                s.dashed = true;
                s.width = 1.0;
                s.unlisted = true;
                series.push(s);
            }
        }
        return Chart {
            title: format!("{policy}: ten runs with different truths (dashed: each run's true goal height)"),
            x_label: "time step (primitive actions, then the goal motion)".into(),
            y_label: "probe height z (m)".into(),
            series,
            x_range: None,
            y_range: None,
            x_integer: true,
        }
        .render(860.0, 480.0);
    }
    // Larger problems: the median absolute error of every parameter over the runs.
    let tracks: Vec<Track> = runs.iter().filter_map(|&run| track(r, tree, policy, run)).collect();
    let longest = tracks
        .iter()
        .filter_map(|t| t.means.last().map(|m| m.0))
        .max()
        .unwrap_or(0)
        .min(MAX_STEPS);
    let angles = tree.params.iter().any(|p| p.dimension == Dimension::Angle);
    let mut series = Vec::new();
    for (i, p) in tree.params.iter().enumerate() {
        let scale = match p.dimension {
            Dimension::Angle => 1f64.to_degrees(),
            Dimension::Length => 1000.0,
            _ => 1.0,
        };
        let mut points = Vec::new();
        for k in 0..=longest {
            let mut errors: Vec<f64> = tracks
                .iter()
                .map(|t| {
                    let m = t
                        .means
                        .iter()
                        .take_while(|(s, _)| *s <= k)
                        .last()
                        .map_or(0.0, |(_, m)| m[i]);
                    (m - t.truth[i]).abs() * scale
                })
                .collect();
            errors.sort_by(f64::total_cmp);
            let median = if errors.is_empty() {
                0.0
            } else {
                errors[errors.len() / 2]
            };
            points.push((k as f64, median));
        }
        series.push(Series::line(&p.name, colour(i), points));
    }
    Chart {
        title: format!("{policy}: median error of every parameter over {} runs", tracks.len()),
        x_label: "primitive actions".into(),
        y_label: if angles {
            "absolute error (mm; deg for angles)"
        } else {
            "absolute error (mm)"
        }
        .into(),
        series,
        x_range: None,
        y_range: None,
        x_integer: true,
    }
    .render(760.0, 460.0)
}

/// Outlines of a world's solids projected on two axes (closed polygons).
fn footprints(tree: &TaskTree, params: &[f64], axes: [usize; 2]) -> Vec<Vec<(f64, f64)>> {
    World::new(tree, params)
        .solids
        .iter()
        .map(|s| s.outline_on(axes).iter().map(|p| (p[0], p[1])).collect())
        .collect()
}

/// The world seen from above (`axes` `[0, 1]`) or from the side (`[0, 2]`), a panel per stage of
/// the first run: the hypotheses, the truth, the probe's path.
fn view(r: &Results, tree: &TaskTree, axes: [usize; 2]) -> Option<String> {
    let policy = *r.manifest.policies.first()?;
    let hypotheses: Vec<_> = r.hypotheses.iter().filter(|h| h.policy == policy).collect();
    let run = hypotheses.first()?.run;
    let t = track(r, tree, policy, run)?;
    let truth = footprints(tree, &t.truth, axes);
    if truth.is_empty() {
        return None;
    }
    let path: Vec<(usize, (f64, f64))> = r
        .steps
        .iter()
        .filter(|s| s.policy == policy && s.run == run)
        .map(|s| (s.step, (s.probe[axes[0]], s.probe[axes[1]])))
        .collect();
    let stages = hypotheses.iter().map(|h| h.stage).max()? + 1;
    let focus = focus(tree, &t.truth, &hypotheses, &path, axes);
    let mut list = Vec::new();
    for stage in 0..stages {
        let members: Vec<_> = hypotheses.iter().filter(|h| h.stage == stage).collect();
        let Some(first) = members.first() else { continue };
        let mut shapes = Vec::new();
        for h in &members {
            for outline in footprints(tree, &h.values, axes) {
                shapes.push(Shape {
                    points: outline,
                    closed: true,
                    colour: colour(0).into(),
                    width: 1.0,
                    opacity: 0.3,
                    dashed: false,
                    markers: false,
                });
            }
        }
        for outline in &truth {
            shapes.push(Shape {
                points: outline.clone(),
                closed: true,
                colour: "#000000".into(),
                width: 2.0,
                opacity: 1.0,
                dashed: true,
                markers: false,
            });
        }
        let mut probe: Vec<(f64, f64)> = path.iter().filter(|(s, _)| *s <= first.step).map(|(_, p)| *p).collect();
        if stage + 1 == stages
            && let Some(goal) = tree.tasks[tree.root].goal()
        {
            // The last panel ends with the goal motion, and marks the true goal.
            if let Some((_, last)) = t.means.last() {
                let g = eval_vec(goal, last);
                probe.push((g[axes[0]], g[axes[1]]));
            }
            let g = eval_vec(goal, &t.truth);
            shapes.push(Shape {
                points: vec![(g[axes[0]], g[axes[1]])],
                closed: false,
                colour: "#000000".into(),
                width: 1.0,
                opacity: 1.0,
                dashed: false,
                markers: true,
            });
        }
        shapes.push(Shape {
            points: probe,
            closed: false,
            colour: colour(1).into(),
            width: 2.0,
            opacity: 1.0,
            dashed: false,
            markers: true,
        });
        let title = if first.label == "start" {
            "prior".to_string()
        } else {
            let plural = if first.step == 1 { "" } else { "s" };
            format!("after {} ({} action{plural})", first.label, first.step)
        };
        list.push(Panel { title, shapes });
    }
    let entries = vec![
        ("hypotheses (40 by weight)".to_string(), colour(0).to_string(), false),
        ("truth (dot: its goal)".to_string(), "#000000".to_string(), true),
        (
            "probe path (last panel: to the goal)".to_string(),
            colour(1).to_string(),
            false,
        ),
    ];
    let (seen, vertical) = if axes == [0, 1] {
        ("seen from above", "y (m)")
    } else {
        ("seen from the side (looking along +y)", "z (m)")
    };
    Some(panels(
        &format!("{policy}, run {run}: the world {seen}"),
        "x (m)",
        vertical,
        &list,
        &entries,
        focus,
    ))
}

/// What a view zooms on: the solids that differ between particles (in the truth and every
/// hypothesis shown) and the probe's touches, with a margin; `None` (everything) when every solid
/// is fixed or the region would be most of the view anyway.
fn focus(
    tree: &TaskTree,
    truth: &[f64],
    hypotheses: &[&super::HypothesisRow],
    path: &[(usize, (f64, f64))],
    axes: [usize; 2],
) -> Option<((f64, f64), (f64, f64))> {
    let moving: Vec<_> = tree
        .shapes
        .iter()
        .filter(|s| !tree.is_fixed(s) && !matches!(s, seqasub_lang::tree::Shape::Floor { .. }))
        .cloned()
        .collect();
    if moving.len()
        == tree
            .shapes
            .iter()
            .filter(|s| !matches!(s, seqasub_lang::tree::Shape::Floor { .. }))
            .count()
    {
        return None;
    }
    let sub = TaskTree {
        shapes: moving,
        ..tree.clone()
    };
    let mut points: Vec<(f64, f64)> = footprints(&sub, truth, axes).into_iter().flatten().collect();
    for h in hypotheses {
        points.extend(footprints(&sub, &h.values, axes).into_iter().flatten());
    }
    if points.is_empty() {
        return None;
    }
    // The touches (every step's end but the run's start).
    points.extend(path.iter().filter(|(step, _)| *step > 0).map(|(_, p)| *p));
    let bound = |pick: fn(&(f64, f64)) -> f64| {
        points
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
    };
    let (x, y) = (bound(|p| p.0), bound(|p| p.1));
    // A margin of a quarter of the larger side, at least 2 cm.
    let pad = (0.25 * (x.1 - x.0).max(y.1 - y.0)).max(0.02);
    Some(((x.0 - pad, x.1 + pad), (y.0 - pad, y.1 + pad)))
}

/// Every figure, by file name.
pub fn all(r: &Results, tree: &TaskTree) -> Vec<(&'static str, String)> {
    let mut out = vec![
        ("uncertainty.svg", uncertainty(r)),
        ("typical_runs.svg", typical_runs(r, tree)),
        ("truths.svg", truths(r, tree)),
    ];
    if let Some(s) = view(r, tree, [0, 1]) {
        out.push(("topview.svg", s));
    }
    if let Some(s) = view(r, tree, [0, 2]) {
        out.push(("sideview.svg", s));
    }
    out
}
