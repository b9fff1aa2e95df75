//! `seqasub._seqasub`: the Python module (PyO3) over the same engine as the command line.
//!
//! Messages cross as JSON text, parsed and written by Python's own `json` module, so a run's
//! report is exactly the dict `seqasub run --format json` prints, and a Python backend sees exactly
//! the protocol's `execute` and `goal` messages and answers with its `observation` and `reached`.
//! The run itself happens with the interpreter detached from Python (the GIL released); Python is
//! attached again only to call a backend or `on_event`, which also checks for Ctrl-C.

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use seqasub::backend::protocol::{Reply, Request};
use seqasub::files::Disk;
use seqasub::load::LoadError;
use seqasub::log::{Event, JsonLines, Observer};
use seqasub::reopen::LogError;
use seqasub::{
    Backend, BackendError, GoalReport, Interpreter, Observation, Policy, RunConfig, RunMetadata, Simulator, TaskTree,
    Trajectory, draw_truth,
};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

create_exception!(
    _seqasub,
    CompileError,
    PyException,
    "A hierarchy that does not compile: `str()` is the rendered text of `seqasub check`, `.diagnostics` a list of dicts (`code`, `message`, `line`, `column`, `help`)."
);

/// A compiled hierarchy (`seqasub.compile`, `seqasub.load`).
#[pyclass(module = "seqasub", frozen)]
struct Tree {
    tree: TaskTree,
    source: String,
    file: String,
}

fn loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

fn dumps(value: &Bound<'_, PyAny>) -> PyResult<String> {
    value.py().import("json")?.call_method1("dumps", (value,))?.extract()
}

/// A `CompileError` whose `str()` is `rendered` (what `seqasub check` prints) and whose
/// `.diagnostics` lists the records of `seqasub check --format json`.
fn compile_error(
    py: Python<'_>,
    rendered: String,
    diagnostics: &[seqasub_lang::Diagnostic],
    name: &str,
    source: &str,
) -> PyErr {
    let err = CompileError::new_err(rendered);
    let records: Vec<serde_json::Value> = diagnostics
        .iter()
        .map(|d| serde_json::to_value(d.to_json(name, source)).unwrap_or_default())
        .collect();
    let list = serde_json::to_string(&records)
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))
        .and_then(|t| loads(py, &t).map(Bound::unbind));
    match list {
        Ok(list) => match err.value(py).setattr("diagnostics", list) {
            Ok(()) => err,
            Err(e) => e,
        },
        Err(e) => e,
    }
}

/// A hierarchy that could not be loaded, as the Python exception of its kind, with the message
/// the command line prints: `OSError` when a file cannot be read, `CompileError` for diagnostics.
fn load_error(py: Python<'_>, error: &LoadError) -> PyErr {
    match error {
        LoadError::File(_) => PyOSError::new_err(error.to_string()),
        LoadError::Diagnostics {
            name,
            text,
            diagnostics,
            ..
        } => compile_error(py, error.to_string(), diagnostics, name, text),
    }
}

/// A log that cannot be run again: `OSError` when it cannot be read, `CompileError` when its
/// hierarchy has diagnostics, `ValueError` otherwise (not a log, altered, diverged), with the
/// message the command line prints.
fn log_error(py: Python<'_>, error: &LogError) -> PyErr {
    match error {
        LogError::File(_) => PyOSError::new_err(error.to_string()),
        LogError::Diagnostics(e) => load_error(py, e),
        _ => PyValueError::new_err(error.to_string()),
    }
}

fn compile_tree(py: Python<'_>, source: String, path: Option<String>) -> PyResult<Tree> {
    let name = path.clone().unwrap_or_else(|| "<string>".to_string());
    let directory = path
        .as_deref()
        .map_or(Path::new(""), |p| seqasub::load::directory_of(Path::new(p)));
    let tree = seqasub::load::compile_at(&Disk, &source, &name, directory).map_err(|e| load_error(py, &e))?;
    Ok(Tree {
        tree,
        source,
        file: name,
    })
}

/// Compile a hierarchy's text (`path` names it and is where its meshes are read from).
#[pyfunction]
#[pyo3(signature = (source, path = None))]
fn compile(py: Python<'_>, source: String, path: Option<String>) -> PyResult<Tree> {
    compile_tree(py, source, path)
}

/// Read and compile a hierarchy file and its mesh files, with the command line's limits.
#[pyfunction]
fn load(py: Python<'_>, path: PathBuf) -> PyResult<Tree> {
    let loaded = seqasub::load::load(&Disk, &path).map_err(|e| load_error(py, &e))?;
    Ok(Tree {
        tree: loaded.tree,
        source: loaded.text,
        file: path.display().to_string(),
    })
}

#[pymethods]
impl Tree {
    /// Each parameter: `name`, `prior` (`kind`, `mean`, `std`, `bounds`), `unit`, `doc`.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let list: Vec<serde_json::Value> = self
            .tree
            .params
            .iter()
            .map(|p| {
                serde_json::json!({
                    "name": p.name,
                    "prior": {
                        "kind": if p.uniform { "uniform" } else { "normal" },
                        "mean": p.mean,
                        "std": p.std,
                        "bounds": p.bounds.map(|(lo, hi)| vec![lo, hi]),
                    },
                    "unit": match p.dimension {
                        seqasub::tree::Dimension::Length => "m",
                        seqasub::tree::Dimension::Angle => "rad",
                        seqasub::tree::Dimension::Dimensionless => "",
                    },
                    "doc": p.doc,
                })
            })
            .collect();
        loads(py, &serde_json::Value::Array(list).to_string())
    }

    /// Each task: `name`, `kind` (`higher`, `lower`), `localizes`, `doc`, `root`.
    #[getter]
    fn tasks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let t = &self.tree;
        let list: Vec<serde_json::Value> = t
            .tasks
            .iter()
            .enumerate()
            .map(|(i, task)| {
                serde_json::json!({
                    "name": task.name,
                    "kind": if matches!(task.kind, seqasub::tree::TaskKind::Higher { .. }) { "higher" } else { "lower" },
                    "localizes": task.localizes.iter().map(|&p| t.params[p].name.clone()).collect::<Vec<_>>(),
                    "doc": task.doc,
                    "root": i == t.root,
                })
            })
            .collect();
        loads(py, &serde_json::Value::Array(list).to_string())
    }

    /// The compiled tree as `seqasub parse --emit json` prints it.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.tree).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    fn __repr__(&self) -> String {
        format!(
            "<seqasub.Tree {}: {} parameters, {} tasks>",
            self.file,
            self.tree.params.len(),
            self.tree.tasks.len()
        )
    }
}

/// The first Python exception raised by a backend or a callback, kept for the end of the run.
type Raised = Arc<Mutex<Option<PyErr>>>;

fn keep(raised: &Raised, err: PyErr) {
    if let Ok(mut slot) = raised.lock()
        && slot.is_none()
    {
        *slot = Some(err);
    }
}

/// A Python object with `execute(request) -> dict` and `reach(request) -> dict`.
struct PyBackend {
    object: Py<PyAny>,
    next_id: u64,
    raised: Raised,
    /// Where an `infeasible` reply said the probe is now, until the next request asks.
    moved: Option<[f64; 3]>,
}

impl PyBackend {
    /// Send a request, read the reply as the protocol's.
    fn call(&mut self, method: &str, request: &Request, at: &str) -> Result<Reply, BackendError> {
        let text = serde_json::to_string(request).map_err(|e| BackendError::Other(e.to_string()))?;
        let reply = Python::attach(|py| -> PyResult<String> {
            py.check_signals()?;
            let request = loads(py, &text)?;
            let reply = self.object.bind(py).call_method1(method, (request,))?;
            dumps(&reply)
        });
        let reply = match reply {
            Ok(r) => r,
            Err(e) => {
                let message = format!("the Python backend's `{method}` raised during {at}");
                keep(&self.raised, e);
                return Err(BackendError::Other(message));
            }
        };
        serde_json::from_str(&reply).map_err(|e| {
            BackendError::Protocol(format!("the Python backend's reply during {at} is not a message: {e}"))
        })
    }

    fn check_id(&self, at: &str, want: u64, got: u64) -> Result<(), BackendError> {
        if want == got {
            Ok(())
        } else {
            Err(BackendError::Protocol(format!(
                "the Python backend answered request id {got} during {at}, expected {want}"
            )))
        }
    }
}

impl Backend for PyBackend {
    fn name(&self) -> &str {
        "python"
    }

    fn execute(&mut self, step: usize, t: &Trajectory) -> Result<Observation, BackendError> {
        let id = self.next_id;
        self.next_id += 1;
        let at = format!("step {step} (request id {id})");
        match self
            .call("execute", &Request::execute(id, step, t), &at)?
            .into_observation()
        {
            Ok((got, observation)) => {
                self.check_id(&at, id, got)?;
                Ok(observation)
            }
            Err(Reply::Infeasible {
                id: got,
                reason,
                at: moved,
            }) => {
                self.check_id(&at, id, got)?;
                // The robot moved before it refused: the interpreter checks the position.
                self.moved = moved;
                Err(BackendError::Infeasible(reason))
            }
            Err(Reply::Error { message, .. }) => Err(BackendError::Other(format!("the Python backend: {message}"))),
            Err(other) => Err(BackendError::Protocol(format!(
                "the Python backend answered {other:?} to an execute during {at}"
            ))),
        }
    }

    fn reach(&mut self, target: [f64; 3]) -> Result<GoalReport, BackendError> {
        let id = self.next_id;
        self.next_id += 1;
        let at = format!("the goal motion (request id {id})");
        match self.call("reach", &Request::Goal { id, target }, &at)? {
            Reply::Reached { id: got, reached } => {
                self.check_id(&at, id, got)?;
                if reached.iter().any(|v| !v.is_finite()) {
                    return Err(BackendError::Protocol(format!(
                        "the Python backend reported an impossible position during {at}"
                    )));
                }
                Ok(GoalReport { reached })
            }
            Reply::Infeasible { id: got, reason, .. } => {
                self.check_id(&at, id, got)?;
                Err(BackendError::Infeasible(reason))
            }
            Reply::Error { message, .. } => Err(BackendError::Other(format!("the Python backend: {message}"))),
            other => Err(BackendError::Protocol(format!(
                "the Python backend answered {other:?} to a goal during {at}"
            ))),
        }
    }

    fn position(&mut self, _step: usize) -> Result<Option<[f64; 3]>, BackendError> {
        Ok(self.moved.take())
    }
}

/// Hands every event to a Python callable (and checks for Ctrl-C at each), and keeps the
/// belief's summary before the first step and after each (`Run.history`).
struct PyObserver {
    callback: Option<Py<PyAny>>,
    raised: Raised,
    /// The step (0: the prior), and each parameter's mean and standard deviation.
    history: Vec<(usize, Vec<f64>, Vec<f64>)>,
}

impl Observer for PyObserver {
    fn event(&mut self, event: &Event) -> std::io::Result<()> {
        match event {
            Event::Header { prior, .. } => self.history.push((0, prior.mean.clone(), prior.std.clone())),
            Event::Action { step, belief, .. } => self.history.push((*step, belief.mean.clone(), belief.std.clone())),
            _ => {}
        }
        let text = match &self.callback {
            Some(_) => serde_json::to_string(event).map_err(std::io::Error::other)?,
            None => String::new(),
        };
        let outcome = Python::attach(|py| -> PyResult<()> {
            py.check_signals()?;
            if let Some(callback) = &self.callback {
                callback.bind(py).call1((loads(py, &text)?,))?;
            }
            Ok(())
        });
        outcome.map_err(|e| {
            keep(&self.raised, e);
            std::io::Error::other("a Python callback raised (or the run was interrupted)")
        })
    }
}

/// Run a tree (`seqasub.run` wraps it): the report `seqasub run --format json` prints for the
/// same inputs, the final belief's parameter count, particles and weights (little-endian
/// float64 bytes), each step's number with the belief's means and standard deviations, and the
/// run's log (JSON Lines).
#[pyfunction]
#[pyo3(signature = (tree, *, backend = None, seed = None, truth = None, particles = None, policy = "hierarchical", log = None, on_event = None))]
#[allow(clippy::too_many_arguments)]
fn run<'py>(
    py: Python<'py>,
    tree: &Tree,
    backend: Option<Bound<'py, PyAny>>,
    seed: Option<u64>,
    truth: Option<HashMap<String, Bound<'py, PyAny>>>,
    particles: Option<usize>,
    policy: &str,
    log: Option<PathBuf>,
    on_event: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let t = &tree.tree;
    // As on the command line: the file's `belief { seed }` where no seed is given, else 0.
    let seed = seed.or(t.belief.seed).unwrap_or(0);
    let policy = Policy::parse(policy).map_err(PyValueError::new_err)?;
    let backend_object = match backend {
        None => None,
        Some(b) => match b.extract::<String>() {
            Ok(name) if name == "sim" => None,
            Ok(name) => {
                return Err(PyValueError::new_err(format!(
                    "backend `{name}`: give \"sim\" or an object with execute() and reach() (seqasub.replay replays a log)"
                )));
            }
            Err(_) => Some(b.unbind()),
        },
    };
    // The truth: the simulator's world (drawn from the prior with the seed where not given), or,
    // with a Python backend, only what the caller says.
    let mut values = draw_truth(t, seed);
    if let Some(given) = &truth {
        for (name, v) in given {
            let Some(i) = t.params.iter().position(|p| &p.name == name) else {
                return Err(PyValueError::new_err(format!(
                    "truth: the tree has no parameter `{name}`"
                )));
            };
            // A number in SI units, or a text with a unit as `--truth` takes it ("70 cm").
            values[i] = match (v.extract::<f64>(), v.extract::<String>()) {
                (Ok(_), _) if t.params[i].is_categorical() => {
                    return Err(PyValueError::new_err(format!(
                        "truth: `{name}` is a discrete parameter: give its value by name, such as \"{}\"",
                        t.params[i].categories.first().map_or("", |c| c.name.as_str())
                    )));
                }
                (Ok(x), _) if x.is_finite() && x.abs() <= seqasub_lang::MAX_COORDINATE => x,
                (Ok(x), _) => {
                    return Err(PyValueError::new_err(format!(
                        "truth: value {x} for `{name}` is not a finite number within the workspace bound of {} (SI units)",
                        seqasub_lang::MAX_COORDINATE
                    )));
                }
                (_, Ok(text)) => t.parse_value(i, &text).map_err(|why| {
                    PyValueError::new_err(format!("truth: value `{}` for `{name}` {why}", text.trim()))
                })?,
                _ => {
                    return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                        "truth: the value for `{name}` must be a number (SI units) or a text with a unit, such as \"70 cm\""
                    )));
                }
            };
        }
        t.check_constraints(&values)
            .map_err(|why| PyValueError::new_err(format!("truth: {why}")))?;
    }
    let known_truth = backend_object.is_none() || truth.is_some();
    let mut config = RunConfig::new(seed, particles.unwrap_or(t.belief.particles))
        .map_err(|e| PyValueError::new_err(e.to_string()))?
        .with_policy(policy)
        .with_final_belief(true);
    if known_truth {
        config = config.with_truth(values.clone());
    }
    let metadata = RunMetadata {
        file: tree.file.clone(),
        file_hash: seqasub::log::fingerprint(&tree.source),
        source: tree.source.clone(),
        overrides: Default::default(),
    };
    let mut log_file = match &log {
        Some(path) => Some(JsonLines::new(std::fs::File::create(path).map_err(|e| {
            PyOSError::new_err(format!("error: cannot create the log `{}`: {e}", path.display()))
        })?)),
        None => None,
    };
    let raised: Raised = Arc::new(Mutex::new(None));
    // The run's log, kept in memory for `seqasub.view(run)` and `Run._repr_html_`.
    let mut kept = JsonLines::new(Vec::<u8>::new());
    let mut observer = PyObserver {
        callback: on_event,
        raised: raised.clone(),
        history: Vec::new(),
    };
    let result = py.detach(|| {
        let mut sim;
        let mut python;
        let backend: &mut dyn Backend = match backend_object {
            None => {
                sim = Simulator::new(
                    t,
                    &values,
                    seqasub::seed::derive_seed(seed, seqasub::seed::STREAM_NOISE),
                );
                &mut sim
            }
            Some(object) => {
                python = PyBackend {
                    object,
                    next_id: 1,
                    raised: raised.clone(),
                    moved: None,
                };
                &mut python
            }
        };
        let mut observers: Vec<&mut dyn Observer> = vec![&mut observer, &mut kept];
        if let Some(l) = log_file.as_mut() {
            observers.push(l);
        }
        Interpreter::new(t, backend, observers, config, metadata)
            .and_then(Interpreter::run)
            .map_err(|e| e.to_string())
    });
    if let Ok(mut slot) = raised.lock()
        && let Some(err) = slot.take()
    {
        return Err(err);
    }
    let report = result.map_err(PyRuntimeError::new_err)?;
    let text = serde_json::to_string(&report).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    let belief = report.belief.unwrap_or_default();
    // The arrays as little-endian float64 bytes, for numpy.frombuffer.
    let bytes = |values: &[f64]| -> Vec<u8> { values.iter().flat_map(|v| v.to_le_bytes()).collect() };
    let steps: Vec<usize> = observer.history.iter().map(|h| h.0).collect();
    let means: Vec<f64> = observer.history.iter().flat_map(|h| h.1.iter().copied()).collect();
    let stds: Vec<f64> = observer.history.iter().flat_map(|h| h.2.iter().copied()).collect();
    let log_text = String::from_utf8_lossy(&kept.into_inner()).into_owned();
    let out = (
        loads(py, &text)?,
        belief.dim,
        pyo3::types::PyBytes::new(py, &bytes(&belief.particles)),
        pyo3::types::PyBytes::new(py, &bytes(&belief.weights)),
        steps,
        pyo3::types::PyBytes::new(py, &bytes(&means)),
        pyo3::types::PyBytes::new(py, &bytes(&stds)),
        log_text,
    );
    out.into_pyobject(py).map(|t| t.into_any())
}

/// Run a log again against its own observations (as `seqasub replay` does, with the same
/// checks): its report, or `ValueError` naming the first event that differs.
#[pyfunction]
fn replay<'py>(py: Python<'py>, log_path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let reopened = seqasub::reopen::open(&Disk, &log_path, None).map_err(|e| log_error(py, &e))?;
    let verified = py.detach(|| reopened.verify());
    let report = verified.map_err(|e| log_error(py, &e))?.report;
    let text = serde_json::to_string(&report).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    loads(py, &text)
}

/// The files of the disk, and one log held in memory under `path`.
struct WithLog {
    path: PathBuf,
    text: Vec<u8>,
}

impl seqasub::files::Files for WithLog {
    fn read(&self, path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, seqasub::files::FileError> {
        if path == self.path {
            Ok(self.text.clone())
        } else {
            Disk.read(path, limit, what)
        }
    }

    fn read_below(
        &self,
        directory: &Path,
        relative: &str,
        limit: u64,
        what: &str,
    ) -> Result<Vec<u8>, seqasub::files::FileError> {
        Disk.read_below(directory, relative, limit, what)
    }
}

/// The viewer's page (`seqasub view`) of the log at `log_path`, or of `log_text` (a log held in
/// memory, such as a `Run`'s): the page's HTML, and why it shows no hypotheses when it does not.
#[pyfunction]
#[pyo3(signature = (log_path = None, log_text = None))]
fn view(py: Python<'_>, log_path: Option<PathBuf>, log_text: Option<String>) -> PyResult<(String, Option<String>)> {
    let reopened = match (log_path, log_text) {
        (Some(path), None) => seqasub::reopen::open(&Disk, &path, None),
        (None, Some(text)) => {
            let path = PathBuf::from("<run>");
            let files = WithLog {
                path: path.clone(),
                text: text.into_bytes(),
            };
            seqasub::reopen::open(&files, &path, None)
        }
        _ => {
            return Err(PyValueError::new_err(
                "view: give a log's path or a log's text, not both",
            ));
        }
    }
    .map_err(|e| log_error(py, &e))?;
    let viewed = py
        .detach(|| seqasub::view::page_of(&reopened))
        .map_err(PyRuntimeError::new_err)?;
    Ok((viewed.html, viewed.notice))
}

/// Many simulated runs of one file under several policies (`seqasub experiment`): the summary
/// (Markdown), every run's row, the failures, and the files written to `out` when given. With
/// `shard = (i, n)` only shard `i` of `n` runs (as `--shard i/n`), and `parts` holds its data
/// files by name, for `experiment_merge`.
#[pyfunction]
#[pyo3(signature = (path, *, policies = None, runs = 20, seed = 1, out = None, particles = None, budget = None, tolerance = 0.01, jobs = None, timing = true, shard = None))]
#[allow(clippy::too_many_arguments)]
fn experiment<'py>(
    py: Python<'py>,
    path: PathBuf,
    policies: Option<Vec<String>>,
    runs: usize,
    seed: u64,
    out: Option<PathBuf>,
    particles: Option<usize>,
    budget: Option<usize>,
    tolerance: f64,
    jobs: Option<usize>,
    timing: bool,
    shard: Option<(usize, usize)>,
) -> PyResult<Bound<'py, PyAny>> {
    let tree = load(py, path)?;
    if runs == 0 || runs > 100_000 {
        return Err(PyValueError::new_err("runs must be between 1 and 100000"));
    }
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(PyValueError::new_err("tolerance must be a positive length in metres"));
    }
    if let Some((i, n)) = shard {
        if i == 0 || i > n {
            return Err(PyValueError::new_err(format!(
                "shard ({i}, {n}) must be (i, n) with 1 <= i <= n"
            )));
        }
        if n > runs {
            return Err(PyValueError::new_err(format!(
                "shard (.., {n}) splits {runs} runs into more shards than runs"
            )));
        }
    }
    let policies: Vec<Policy> = match policies {
        Some(names) => names
            .iter()
            .map(|n| Policy::parse(n).map_err(PyValueError::new_err))
            .collect::<PyResult<_>>()?,
        // Every policy that can run on the file, as on the command line.
        None => Policy::ALL
            .into_iter()
            .filter(|p| p.check(&tree.tree).is_ok())
            .collect(),
    };
    let plan = seqasub::experiment::Plan {
        file: tree.file.clone(),
        source: tree.source.clone(),
        policies,
        runs,
        seed,
        particles,
        budget,
        tolerance_m: tolerance,
        timing,
        shard: shard.map(|(i, n)| [i, n]),
    };
    let jobs = jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let t = &tree.tree;
    let (results, failures) = py
        .detach(|| seqasub::experiment::run(t, &plan, jobs, &|_, _| {}))
        .map_err(PyValueError::new_err)?;
    let failed: Vec<serde_json::Value> = failures
        .iter()
        .map(|f| serde_json::json!({ "policy": f.policy.name(), "run": f.run, "seed": f.seed, "message": f.message }))
        .collect();
    let mut value = experiment_report(&results, t, out.as_deref(), failed)?;
    if shard.is_some() {
        let parts: serde_json::Map<String, serde_json::Value> = results
            .data_files(t)
            .map_err(PyRuntimeError::new_err)?
            .into_iter()
            .map(|(name, text)| (name.to_string(), serde_json::Value::String(text)))
            .collect();
        value["parts"] = serde_json::Value::Object(parts);
    }
    loads(py, &value.to_string())
}

/// Merge shards' `parts` (from `experiment(..., shard=(i, n))`) into the experiment they split,
/// as `seqasub experiment merge` does: the summary, the rows, and the files written to `out`.
/// `failures` are passed through, in the shards' order.
#[pyfunction]
#[pyo3(signature = (parts, failures, *, out = None))]
fn experiment_merge<'py>(
    py: Python<'py>,
    parts: Vec<HashMap<String, String>>,
    failures: Bound<'py, PyAny>,
    out: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut shards = Vec::new();
    for (k, files) in parts.iter().enumerate() {
        let name = format!("shard {}", k + 1);
        let read = |path: &Path| {
            let file = path.file_name().and_then(|f| f.to_str()).unwrap_or_default();
            files
                .get(file)
                .cloned()
                .ok_or_else(|| format!("{name} has no `{file}`"))
        };
        let results = seqasub::experiment::Results::read(Path::new(&name), read).map_err(PyValueError::new_err)?;
        shards.push((name, results));
    }
    let merged = seqasub::experiment::merge(shards).map_err(|e| PyValueError::new_err(format!("cannot merge: {e}")))?;
    let file = merged.manifest.file.clone();
    let directory = seqasub::load::directory_of(Path::new(&file));
    let tree =
        seqasub::load::compile_at(&Disk, &merged.manifest.source, &file, directory).map_err(|e| load_error(py, &e))?;
    let failed: Vec<serde_json::Value> = serde_json::from_str(&dumps(&failures)?)
        .map_err(|e| PyValueError::new_err(format!("failures must be a list of dicts: {e}")))?;
    let value = experiment_report(&merged, &tree, out.as_deref(), failed)?;
    loads(py, &value.to_string())
}

/// What `experiment` returns: the summary, every run's row, the failures, and the names of the
/// files written to `out` (none when it is not given).
fn experiment_report(
    results: &seqasub::experiment::Results,
    tree: &TaskTree,
    out: Option<&Path>,
    failures: Vec<serde_json::Value>,
) -> PyResult<serde_json::Value> {
    let files = match out {
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .map_err(|e| PyOSError::new_err(format!("cannot create `{}`: {e}", dir.display())))?;
            let mut written = Vec::new();
            for (name, text) in results.files(tree).map_err(PyRuntimeError::new_err)? {
                let file = dir.join(name);
                std::fs::write(&file, text)
                    .map_err(|e| PyOSError::new_err(format!("cannot write `{}`: {e}", file.display())))?;
                written.push(name.to_string());
            }
            written
        }
        None => Vec::new(),
    };
    let rows: Vec<serde_json::Value> = results
        .runs
        .iter()
        .map(|r| {
            serde_json::json!({
                "policy": r.policy.name(),
                "run": r.run,
                "seed": r.seed,
                "primitive_actions": r.primitive_actions,
                "total_cost": r.total_cost,
                "goal_error_m": r.goal_error_m,
                "succeeded": r.succeeded,
                "plan_time_s": r.plan_time_s,
                "localised": r.localised,
                "collisions": r.collisions,
            })
        })
        .collect();
    Ok(serde_json::json!({
        "summary": results.summary(tree),
        "runs": rows,
        "failures": failures,
        "files": files,
    }))
}

#[pymodule]
fn _seqasub(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("CompileError", m.py().get_type::<CompileError>())?;
    m.add_class::<Tree>()?;
    m.add_function(wrap_pyfunction!(compile, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(replay, m)?)?;
    m.add_function(wrap_pyfunction!(view, m)?)?;
    m.add_function(wrap_pyfunction!(experiment, m)?)?;
    m.add_function(wrap_pyfunction!(experiment_merge, m)?)?;
    Ok(())
}
