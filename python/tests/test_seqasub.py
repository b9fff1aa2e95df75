"""The Python package against the command line it shares its engine with."""

import json
import math
import os
import pathlib
import random
import subprocess

import pytest

import seqasub

ROOT = pathlib.Path(__file__).resolve().parents[2]
PEG = ROOT / "hierarchies" / "peg_in_hole.hier"


def cli(*args):
    """The `seqasub` binary of this checkout (SEQASUB_BIN, else target/release/seqasub)."""
    binary = os.environ.get("SEQASUB_BIN", str(ROOT / "target" / "release" / "seqasub"))
    assert os.path.exists(binary), f"no seqasub binary at {binary}: build it (cargo build --release)"
    return subprocess.run([binary, *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout


def canonical(report):
    return json.dumps(report, sort_keys=True)


def test_compile_errors_carry_the_diagnostics_of_check():
    source = PEG.read_text().replace("until std(z) < 5 mm", "until std(h) < 5 mm")
    with pytest.raises(seqasub.CompileError) as error:
        seqasub.compile(source, "peg.hier")
    d = error.value.diagnostics
    assert len(d) == 1
    assert d[0]["code"] == "seqasub::unknown_parameter"
    line = source.splitlines()[d[0]["line"] - 1]
    assert line[d[0]["column"] - 1] == "h"
    assert "help" in d[0]
    assert "unknown parameter `h`" in str(error.value)
    assert "peg.hier:" in str(error.value)


def test_a_tree_lists_its_parameters_and_tasks():
    tree = seqasub.load(str(PEG))
    w = tree.parameters[0]
    assert w["name"] == "w" and w["unit"] == "m" and w["doc"] == "Table width along x."
    assert w["prior"] == {"kind": "normal", "mean": 0.8, "std": 0.1, "bounds": [0.4, 1.5]}
    names = [t["name"] for t in tree.tasks]
    assert names == ["Root", "Detect_Z", "Detect_E"]
    assert tree.tasks[2]["localizes"] == ["x", "y", "w", "l"]
    assert json.loads(tree.to_json())["params"][0]["name"] == "w"


def test_a_sim_run_is_the_command_lines_json():
    tree = seqasub.load(str(PEG))
    for seed in (1, 3):
        ours = seqasub.run(tree, seed=seed)
        theirs = json.loads(cli("run", "hierarchies/peg_in_hole.hier", "--seed", str(seed), "--format", "json"))
        assert canonical(ours) == canonical(theirs)
    # No seed: the file's, as on the command line.
    assert canonical(seqasub.run(tree)) == canonical(json.loads(cli("run", "hierarchies/peg_in_hole.hier", "--format", "json")))
    # A truth with a unit, as --truth takes it; a wrong unit is a ValueError, a wrong type a TypeError.
    assert canonical(seqasub.run(tree, seed=2, truth={"x": "5 cm"})) == canonical(seqasub.run(tree, seed=2, truth={"x": 0.05}))
    with pytest.raises(ValueError, match="is an angle"):
        seqasub.run(tree, truth={"x": "5 deg"})
    with pytest.raises(TypeError, match="must be a number"):
        seqasub.run(tree, truth={"x": [1]})
    ours = seqasub.run(tree, seed=2, truth={"x": 0.05}, particles=400, policy="flat")
    theirs = json.loads(cli("run", "hierarchies/peg_in_hole.hier", "--seed", "2", "--truth", "x=0.05",
                            "--particles", "400", "--policy", "flat", "--format", "json"))
    assert canonical(ours) == canonical(theirs)


def test_a_run_is_its_report_with_the_final_belief_and_its_history_as_arrays():
    import numpy as np

    tree = seqasub.load(str(PEG))
    run = seqasub.run(tree, seed=4)
    assert isinstance(run, dict) and isinstance(run, seqasub.Run)
    assert json.loads(json.dumps(run)) == json.loads(cli("run", "hierarchies/peg_in_hole.hier", "--seed", "4", "--format", "json"))
    names = [p["name"] for p in tree.parameters]
    assert run.names == names
    assert run.particles.shape == (1000, len(names)) and run.particles.dtype == np.float64
    assert run.weights.shape == (1000,) and math.isclose(run.weights.sum(), 1.0, rel_tol=1e-9)
    # The arrays are the report's belief: its weighted means and spreads.
    mean = run.weights @ run.particles
    std = np.sqrt(run.weights @ (run.particles - mean) ** 2)
    for i, name in enumerate(names):
        assert math.isclose(mean[i], run["posterior"][name]["mean"], rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(std[i], run["posterior"][name]["std"], rel_tol=1e-6, abs_tol=1e-12)
    # The history: the prior, then each primitive action, the last the final belief's.
    h = run.history
    assert list(h["step"]) == list(range(run["primitive_actions"] + 1))
    assert h["mean"].shape == h["std"].shape == (len(h["step"]), len(names))
    assert (h["std"][-1] < h["std"][0]).all(), "every spread shrank"
    assert "localised" in repr(run)


def test_the_viewer_of_a_run_is_the_command_lines_page(tmp_path, monkeypatch):
    # The page names the file as the run was given it: relative to the checkout, as below.
    monkeypatch.chdir(ROOT)
    log = tmp_path / "run.jsonl"
    cli("run", "hierarchies/peg_in_hole.hier", "--seed", "2", "--log", str(log), "--quiet")
    page = tmp_path / "run.html"
    cli("view", str(log), "-o", str(page))
    expected = page.read_text()
    # Of a log on the disk, and of a Run (its log kept in memory): the same bytes.
    assert seqasub.view(str(log)) == expected
    run = seqasub.run(seqasub.load("hierarchies/peg_in_hole.hier"), seed=2)
    assert seqasub.view(run) == expected
    inline = run._repr_html_()
    assert inline.startswith("<iframe srcdoc=") and "&lt;!DOCTYPE html&gt;" in inline
    with pytest.raises(OSError):
        seqasub.view(str(tmp_path / "missing.jsonl"))


def test_the_package_documents_itself():
    assert "numpy" in seqasub.run.__doc__ and "truth" in seqasub.run.__doc__
    assert len(seqasub.run.__doc__.splitlines()) > 10
    assert seqasub.Run.__doc__ and seqasub.Backend.__doc__


def test_a_discrete_truth_is_given_by_name_as_on_the_command_line():
    tree = seqasub.load(str(ROOT / "hierarchies" / "which_object.hier"))
    ours = seqasub.run(tree, seed=4, truth={"kind": "bracket", "x": "1 cm"})
    theirs = json.loads(cli("run", "hierarchies/which_object.hier", "--seed", "4", "--truth", "kind=bracket,x=1cm",
                            "--format", "json"))
    assert canonical(ours) == canonical(theirs)
    assert ours["truth"]["kind"] == "bracket"
    assert ours["posterior"]["kind"]["mode"] == "bracket"
    assert list(ours["posterior"]["kind"]["probabilities"]) == ["mug", "can", "bracket"]
    with pytest.raises(ValueError, match="not one of its values"):
        seqasub.run(tree, truth={"kind": "cup"})
    with pytest.raises(ValueError, match="give its value by name"):
        seqasub.run(tree, truth={"kind": 1})


class Table:
    """A table seen through the protocol's messages: a ball of 1 cm touching down on its top and
    sliding off its edges, with 2 mm of Gaussian noise on every distance."""

    def __init__(self, x, y, z, w, l, seed=0, fail_at=None):
        self.x, self.y, self.z, self.w, self.l = x, y, z, w, l
        self.rng = random.Random(seed)
        self.fail_at = fail_at
        self.requests = []

    def execute(self, request):
        self.requests.append(request)
        assert request["type"] == "execute"
        if self.fail_at is not None and request["step"] == self.fail_at:
            raise RuntimeError("the arm's controller stopped")
        m = request["motion"]
        start, d, length = m["start"], m["direction"], m["max_length"]
        if m["guard"] == "contact":
            inside = abs(start[0] - self.x) <= self.w / 2 and abs(start[1] - self.y) <= self.l / 2
            distance = start[2] - (self.z + 0.01) if inside else None
        else:
            # Leaving the top's outline: the first side the horizontal ray crosses.
            ts = []
            for k, (c, half) in enumerate(((self.x, self.w / 2), (self.y, self.l / 2))):
                if abs(d[k]) > 1e-12:
                    for side in (c - half, c + half):
                        t = (side - start[k]) / d[k]
                        if t > 0:
                            ts.append(t)
            distance = min(ts) if ts else None
        if distance is None or distance > length:
            end = [start[i] + d[i] * length for i in range(3)]
            return {"type": "observation", "id": request["id"], "fired": False, "end": end}
        noisy = min(max(distance + self.rng.gauss(0.0, 0.002), 0.0), length)
        end = [start[i] + d[i] * distance for i in range(3)]
        return {"type": "observation", "id": request["id"], "fired": True, "distance": noisy, "end": end}

    def reach(self, request):
        assert request["type"] == "goal"
        return {"type": "reached", "id": request["id"], "reached": request["target"]}


def test_a_python_backend_localises_the_table():
    tree = seqasub.load(str(PEG))
    truth = {"x": 0.03, "y": -0.04, "z": 0.72, "w": 0.85, "l": 1.15}
    for seed in (1, 2):
        table = Table(seed=seed, **truth)
        report = seqasub.run(tree, backend=table, seed=seed)
        assert table.requests, "the backend was asked"
        for name, value in truth.items():
            assert abs(report["posterior"][name]["mean"] - value) < 0.01, (name, report["posterior"])
        assert report["truth"] is None, "a Python backend's world is not known"


def test_an_exception_in_the_backend_ends_the_run_with_it_and_keeps_the_log(tmp_path):
    tree = seqasub.load(str(PEG))
    log = tmp_path / "run.jsonl"
    table = Table(0.0, 0.0, 0.7, 0.8, 1.2, fail_at=2)
    with pytest.raises(RuntimeError, match="controller stopped") as error:
        seqasub.run(tree, backend=table, log=str(log))
    assert any(entry.name == "execute" for entry in error.traceback), "the backend's frame is kept"
    events = [json.loads(line) for line in log.read_text().splitlines()]
    assert events[0]["event"] == "header"
    assert [e["step"] for e in events if e["event"] == "action"] == [1]


def test_on_event_sees_every_logged_event_and_an_exception_there_stops_the_run(tmp_path):
    tree = seqasub.load(str(PEG))
    log = tmp_path / "run.jsonl"
    seen = []
    seqasub.run(tree, seed=1, log=str(log), on_event=seen.append)
    logged = [json.loads(line) for line in log.read_text().splitlines()]
    assert seen == logged

    def interrupt(event):
        if event["event"] == "action":
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        seqasub.run(tree, seed=1, on_event=interrupt)


def test_a_log_written_by_the_command_line_replays(tmp_path):
    log = tmp_path / "cli.jsonl"
    theirs = json.loads(cli("run", "hierarchies/peg_in_hole.hier", "--seed", "4", "--log", str(log), "--format", "json"))
    assert canonical(seqasub.replay(str(log))) == canonical(theirs)
    lines = log.read_text().splitlines()
    action = next(i for i, line in enumerate(lines) if '"event":"action"' in line)
    lines[action] = lines[action].replace('"fired":true', '"fired":false', 1)
    tampered = tmp_path / "tampered.jsonl"
    tampered.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError, match="diverged"):
        seqasub.replay(str(tampered))
    assert not math.isnan(theirs["goal_error_m"])


def test_an_experiment_writes_what_the_command_line_writes(tmp_path, monkeypatch):
    # The manifest records the file's path as given: give both the same.
    monkeypatch.chdir(ROOT)
    ours = seqasub.experiment("hierarchies/peg_in_hole.hier", policies=["hierarchical", "flat"], runs=2, seed=5,
                              out=str(tmp_path / "py"), timing=False)
    cli("experiment", "hierarchies/peg_in_hole.hier", "--policies", "hierarchical,flat", "--runs", "2",
        "--seed", "5", "--no-timing", "--out", str(tmp_path / "cli"))
    assert "summary.md" in ours["files"] and "index.html" in ours["files"]
    for name in ours["files"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert ours["summary"] == (tmp_path / "cli" / "summary.md").read_text()
    assert [(r["policy"], r["run"]) for r in ours["runs"]] == [("hierarchical", 1), ("hierarchical", 2), ("flat", 1), ("flat", 2)]
    assert ours["failures"] == []


def one_machine(tmp_path, **options):
    """The experiment the sharded tests split: run here, its files written under `whole`."""
    return seqasub.experiment("hierarchies/peg_in_hole.hier", out=str(tmp_path / "whole"), **options)


def same_files(tmp_path, ours, name):
    assert ours["files"], "no files written"
    for file in ours["files"]:
        assert (tmp_path / name / file).read_bytes() == (tmp_path / "whole" / file).read_bytes(), file


SHARDED = dict(policies=["hierarchical", "random"], runs=5, seed=3, timing=False)


def test_an_experiment_on_an_executor_is_one_machines_byte_for_byte(tmp_path, monkeypatch):
    import concurrent.futures
    import multiprocessing

    monkeypatch.chdir(ROOT)
    whole = one_machine(tmp_path, **SHARDED)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        threads = seqasub.experiment("hierarchies/peg_in_hole.hier", out=str(tmp_path / "threads"),
                                     executor=pool, shards=3, **SHARDED)
    assert threads == whole
    same_files(tmp_path, threads, "threads")
    # Processes: each shard pickled to a fresh interpreter that imports seqasub itself.
    spawn = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=spawn) as pool:
        processes = seqasub.experiment("hierarchies/peg_in_hole.hier", out=str(tmp_path / "processes"),
                                       executor=pool, **SHARDED)
    assert processes == whole
    same_files(tmp_path, processes, "processes")


def test_a_failed_shard_or_a_bad_shard_count_is_reported(tmp_path, monkeypatch):
    import concurrent.futures

    monkeypatch.chdir(ROOT)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        with pytest.raises(ValueError, match="shards must be a positive whole number"):
            seqasub.experiment("hierarchies/peg_in_hole.hier", executor=pool, shards=0, **SHARDED)
        with pytest.raises(ValueError, match="policy"):
            seqasub.experiment("hierarchies/peg_in_hole.hier", executor=pool, policies=["nonsense"], runs=2)
        with pytest.raises(OSError):
            seqasub.experiment("hierarchies/no_such_file.hier", executor=pool, runs=2)
    with pytest.raises(ValueError, match="shards needs an executor"):
        seqasub.experiment("hierarchies/peg_in_hole.hier", shards=2, runs=2)
    # Shards of two different experiments are refused, naming what differs.
    a = seqasub._seqasub.experiment("hierarchies/peg_in_hole.hier", runs=4, seed=1, shard=(1, 2), timing=False)
    b = seqasub._seqasub.experiment("hierarchies/peg_in_hole.hier", runs=4, seed=2, shard=(2, 2), timing=False)
    with pytest.raises(ValueError, match="seed differs"):
        seqasub._seqasub.experiment_merge([a["parts"], b["parts"]], [])
    with pytest.raises(ValueError, match="runs 3, 4 are in none"):
        seqasub._seqasub.experiment_merge([a["parts"]], [])


def test_an_experiment_on_a_dask_cluster_is_one_machines_byte_for_byte(tmp_path, monkeypatch):
    distributed = pytest.importorskip("distributed", reason="needs dask's `distributed` (.ci/run installs it)")
    monkeypatch.chdir(ROOT)
    whole = one_machine(tmp_path, **SHARDED)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            ours = seqasub.experiment("hierarchies/peg_in_hole.hier", out=str(tmp_path / "dask"),
                                      executor=client, **SHARDED)
    assert ours == whole
    same_files(tmp_path, ours, "dask")


def test_ctrl_c_interrupts_a_run_and_keeps_its_log(tmp_path):
    import signal
    import sys
    import time

    log = tmp_path / "run.jsonl"
    script = (
        "import seqasub\n"
        f"tree = seqasub.load({str(PEG)!r})\n"
        f"seqasub.run(tree, seed=1, particles=200000, log={str(log)!r})\n"
    )
    # A shell's background job starts with SIGINT ignored, and Python then keeps it ignored: give
    # the child the default disposition, so that it installs its own handler as a terminal's would.
    child = subprocess.Popen(
        [sys.executable, "-c", script],
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.time() + 60
    while time.time() < deadline and (not log.exists() or '"event":"action"' not in log.read_text()):
        time.sleep(0.05)
    assert log.exists(), "the run started"
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=120)
    assert child.returncode != 0
    assert "KeyboardInterrupt" in err, err
    events = [json.loads(line) for line in log.read_text().splitlines()]
    assert events[0]["event"] == "header"
    assert any(e["event"] == "action" for e in events)
    assert all(e["event"] != "goal" for e in events), "it stopped before the end"


def cli_refuses(*args):
    """The exit code and stderr of a `seqasub` command that must fail."""
    binary = os.environ.get("SEQASUB_BIN", str(ROOT / "target" / "release" / "seqasub"))
    done = subprocess.run([binary, *args], cwd=ROOT, capture_output=True, text=True, env={**os.environ, "NO_COLOR": "1"})
    assert done.returncode != 0, done.stdout
    return done.returncode, done.stderr.rstrip("\n")


TETRAHEDRON = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
WITH_MESH = (
    "world {\n  param z ~ normal(0.7 m, 10 cm)\n  mesh part { file \"assets/part.obj\" center [0, 0, z] }\n}\n"
    "probe { ball 1 cm noise 2 mm home [0, 0, 1.3 m] }\n"
    "root task Only { localizes z actions 3 { start at [0, 0, 1.2 m] move down until contact within 1.3 m }"
    " goal reach [0, 0, z] }\n"
)


def hierarchy_with_linked_mesh(tmp_path, target):
    (tmp_path / "case" / "assets").mkdir(parents=True)
    hier = tmp_path / "case" / "h.hier"
    hier.write_text(WITH_MESH)
    (tmp_path / "case" / "assets" / "part.obj").symlink_to(target)
    return hier


@pytest.mark.parametrize("where", ["outside", "dev_zero"])
def test_a_mesh_linked_out_of_the_directory_is_refused_as_by_the_command_line(tmp_path, where):
    if where == "outside":
        (tmp_path / "elsewhere.obj").write_text(TETRAHEDRON)
        target = tmp_path / "elsewhere.obj"
    else:
        target = pathlib.Path("/dev/zero")
    hier = hierarchy_with_linked_mesh(tmp_path, target)
    code, theirs = cli_refuses("check", str(hier))
    assert code == 1
    for call in (lambda: seqasub.load(str(hier)), lambda: seqasub.compile(WITH_MESH, str(hier))):
        with pytest.raises(seqasub.CompileError) as error:
            call()
        assert str(error.value) == theirs
        assert error.value.diagnostics[0]["code"] == "seqasub::asset_unusable"
        assert "is a link to" in error.value.diagnostics[0]["message"]


def test_dev_zero_is_refused_as_a_hierarchy_and_as_a_log_as_by_the_command_line():
    code, theirs = cli_refuses("check", "/dev/zero")
    assert code == 2 and "larger than 8 MiB" in theirs
    with pytest.raises(OSError) as error:
        seqasub.load("/dev/zero")
    assert str(error.value) == theirs
    code, theirs = cli_refuses("replay", "/dev/zero")
    assert code == 2 and "larger than 256 MiB" in theirs
    with pytest.raises(OSError) as error:
        seqasub.replay("/dev/zero")
    assert str(error.value) == theirs


@pytest.mark.parametrize("edit", ["file_hash", "source"])
def test_a_log_with_an_edited_hash_or_source_is_refused_as_by_the_command_line(tmp_path, edit):
    log = tmp_path / "run.jsonl"
    cli("run", "hierarchies/hand_table.hier", "--seed", "2", "--quiet", "--log", str(log))
    lines = log.read_text().splitlines()
    header = json.loads(lines[0])
    if edit == "file_hash":
        header["file_hash"] = "0123456789abcdef"
    else:
        header["source"] = header["source"].replace("home", "home ")
    lines[0] = json.dumps(header)
    log.write_text("\n".join(lines) + "\n")
    code, theirs = cli_refuses("replay", str(log))
    assert code == 1 and "the log was altered" in theirs
    with pytest.raises(ValueError) as error:
        seqasub.replay(str(log))
    assert str(error.value) == theirs
