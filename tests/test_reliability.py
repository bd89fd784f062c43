"""Runs and results that never lie (issue #17): output paths, folder ownership, signals,
caches, operating-system errors, parser limits.  Each test names its oracle; each failure
listed in the issue is a test here that fails on the code before the fix."""

from __future__ import annotations

import contextlib
import errno
import os
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path

import h5py
import numpy as np
import pytest

import screwdyn
from screwdyn import results
from screwdyn.cli import main
from screwdyn.results.outdir import LOCK_NAME, OutputFolder, check_output_names

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "examples" / "quick.toml"
SHORT = ["--set", "integrator.t_end=2e-3", "--set", "integrator.dt=1e-5"]
CHILD_ENV = dict(os.environ, PYTHONPATH=str(Path(screwdyn.__file__).resolve().parents[1]))
CHILD_CLI = [sys.executable, *(["-P"] if sys.version_info >= (3, 11) else []), "-m",
             "screwdyn.cli"]


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CHILD_CLI, *args], capture_output=True, text=True, env=CHILD_ENV,
                          timeout=180, cwd=cwd)


def one_line_error(proc: subprocess.CompletedProcess[str], status: int) -> str:
    assert proc.returncode == status, (proc.returncode, proc.stderr)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("screwdyn: error: "), proc.stderr
    assert "Traceback" not in proc.stderr
    return lines[0]


# --------------------------------------------------------------------------- output paths

@pytest.mark.parametrize("name", ["run.csv", "response.png", "RUN.CSV", "../outside.txt",
                                  "/tmp/screwdyn-abs.h5", "sub/../../x.h5", ".hidden.h5"])
def test_output_names_that_would_destroy_data_are_refused(tmp_path: Path, name: str) -> None:
    # Oracle: the reproducers -- before the fix `outputs.results = "run.csv"` was
    # overwritten by the CSV (exit 0), "../outside.txt" replaced a file outside --out.  Now:
    # exit 2 with one line naming outputs.results, before anything runs (the folder stays
    # empty, the outside file keeps its bytes).
    outside = tmp_path / "outside.txt"
    outside.write_text("precious")
    out = tmp_path / "o3"
    proc = cli("run", str(QUICK), "--out", str(out), "--set", f'outputs.results="{name}"',
               *SHORT)
    msg = one_line_error(proc, 2)
    assert "outputs.results" in msg and repr(name) in msg
    assert outside.read_text() == "precious"
    assert not out.exists() or list(out.iterdir()) == []
    assert not Path("/tmp/screwdyn-abs.h5").exists()


def test_case_name_cannot_leave_the_results_folder(tmp_path: Path) -> None:
    # Oracle: `case.name = "../../x"` named the default --out results/../../x (outside the
    # working folder); now exit 2 naming case.name, nothing written.
    proc = cli("run", str(QUICK), "--set", 'case.name="../../x"', *SHORT, cwd=tmp_path)
    assert "case.name" in one_line_error(proc, 2)
    assert list(tmp_path.iterdir()) == []


def test_collisions_are_found_case_insensitively() -> None:
    # Oracle: the rule itself on hand-made names.
    check_output_names({"a": "run.h5", "b": "run.csv", "c": "sub/run.h5"})
    with pytest.raises(ValueError, match="same file"):
        check_output_names({"a": "Run.h5", "b": "run.H5"})
    with pytest.raises(ValueError, match="same file"):
        check_output_names({"a": "sub/run.h5", "b": "SUB/Run.H5"})
    with pytest.raises(ValueError, match="empty"):
        check_output_names({"a": "x//run.h5"})


def test_one_run_owns_an_output_folder(tmp_path: Path) -> None:
    # Oracle: behaviour -- while this process holds the folder, a second `run` into it is
    # refused (exit 2, one line naming this pid) and writes nothing; after release the lock
    # file is gone and a run succeeds.  Before the fix two runs could mix run.h5 and run.csv.
    with OutputFolder(tmp_path):
        proc = cli("run", str(QUICK), "--out", str(tmp_path), *SHORT)
        msg = one_line_error(proc, 2)
        assert f"pid {os.getpid()}" in msg
        assert sorted(p.name for p in tmp_path.iterdir()) == [LOCK_NAME]
    assert list(tmp_path.iterdir()) == []
    assert main(["run", str(QUICK), "--out", str(tmp_path), "-q", *SHORT]) == 0


def test_an_interrupted_command_leaves_no_temporary(tmp_path: Path) -> None:
    # Oracle: behaviour -- the race the random-signal test below once hit: a signal right
    # after tempfile.mkstemp, before atomic_path's clean-up guards the file, left
    # "..run.XXXXXXXX.tmp.h5.XXXXXXXX.tmp" (the atomic temporary of a staged output).  An
    # OutputFolder left without commit removes the temporaries of its folder and subfolders;
    # other files stay; after a commit nothing is touched.
    (tmp_path / "cases").mkdir()
    keep = tmp_path / "notes.txt"
    keep.write_text("mine")
    with pytest.raises(KeyboardInterrupt), OutputFolder(tmp_path, ("cases",)) as folder:
        staged = folder.stage("run.h5")
        (tmp_path / f".{staged.name}.j6_e4w6r.tmp").write_bytes(b"x")
        (tmp_path / "cases" / ".0123.h5.abcdefgh.tmp").write_bytes(b"x")
        raise KeyboardInterrupt
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cases", "notes.txt"]
    assert list((tmp_path / "cases").iterdir()) == []
    with OutputFolder(tmp_path) as folder:
        folder.stage("run.csv").write_text("a")
        folder.commit()
        (tmp_path / ".late.h5.abcdefgh.tmp").write_bytes(b"x")  # after the commit: untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == [".late.h5.abcdefgh.tmp", "cases",
                                                           "notes.txt", "run.csv"]


def test_stale_temporary_files_are_removed_by_the_next_run(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # Oracle: file names -- the temporaries an interrupted write leaves (atomic_path's
    # ".NAME.XXXXXXXX.tmp", the staged ".STEM.XXXXXXXX.tmp.SUFFIX") are removed by the next
    # run in that folder and by a sweep in its cases/ folder; other hidden files are kept.
    (tmp_path / "cases").mkdir()
    stale = [tmp_path / ".run.h5.ab12cd_9.tmp", tmp_path / ".response.k3j4h5g6.tmp.png",
             tmp_path / "cases" / ".0123456789abcdef.h5.zzzzzzzz.tmp"]
    for p in stale:
        p.write_bytes(b"x" * 1000)
    keep = tmp_path / ".keepme"
    keep.write_text("mine")
    assert main(["run", str(QUICK), "--out", str(tmp_path), "-q", *SHORT]) == 0
    assert all(p.exists() for p in stale[2:]) and not any(p.exists() for p in stale[:2])
    assert keep.exists()
    capsys.readouterr()
    assert main(["sweep", str(QUICK), "--out", str(tmp_path), "-q", *SHORT,
                 "--vary", "rotor.mass=2.0", "--workers", "1"]) == 0
    assert not stale[2].exists() and keep.exists()
    # reported as one warning line by the CLI
    assert "warning: " in capsys.readouterr().err


# --------------------------------------------------------------------------- OS errors

def test_out_naming_a_file_is_one_line_exit_2(tmp_path: Path) -> None:
    # Oracle: the reproducer (a traceback with exit 1 before).
    f = tmp_path / "afile"
    f.write_text("x")
    assert "not a directory" in one_line_error(cli("run", str(QUICK), "--out", str(f), *SHORT),
                                               2).lower()
    assert "not a directory" in one_line_error(
        cli("run", str(QUICK), "--out", str(f / "sub"), *SHORT), 2).lower()


@pytest.mark.parametrize("err,status", [(errno.ENOSPC, 3), (errno.EROFS, 2),
                                        (errno.EACCES, 2), (errno.EDQUOT, 3)])
def test_write_errors_are_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                   capsys: pytest.CaptureFixture[str], err: int,
                                   status: int) -> None:
    # Oracle: the documented exit codes (docs/cli.md: 2 input/permissions, 3 disk full).
    # The failure is injected where the results file is written (this process may run as
    # root, for which permissions do not fail), as h5py raises it (errno in the text only for
    # ENOSPC and EDQUOT, an OSError with errno otherwise); nothing is left in the folder.
    def fail(*a: object, **k: object) -> None:
        if err in (errno.ENOSPC, errno.EDQUOT):
            raise OSError(f"[Errno {err}] Can't write data (file write failed: errno = {err}, "
                          f"error message = '{os.strerror(err)}')")
        raise OSError(err, os.strerror(err), str(tmp_path / "run.h5"))

    monkeypatch.setattr(results.files, "_write_hdf5", fail)
    capsys.readouterr()
    assert main(["run", str(QUICK), "--out", str(tmp_path), "-q", *SHORT]) == status
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("screwdyn: error: "), lines
    assert os.strerror(err).split()[0] in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_deeply_nested_toml_is_one_line_exit_2(tmp_path: Path) -> None:
    # Oracle: the reproducer, a 5000-deep nested array (RecursionError before).
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 5000 + "]" * 5000 + "\n")
    for cmd in ("check", "run"):
        assert "deep.toml" in one_line_error(cli(cmd, str(deep)), 2)


# --------------------------------------------------------------------------- caches

def _profile_case(tmp_path: Path) -> Path:
    """A profile file (its content is opaque to the key)."""
    prof = tmp_path / "male.txt"
    prof.write_text("1 2 3\n")
    return prof


def test_case_key_covers_input_file_content(tmp_path: Path) -> None:
    # Oracle: the key's definition -- same case, same file content: same key; the profile
    # file's bytes changed in place (same path): a different key.  Other string fields that
    # happen to name files (a description) are not inputs.
    from screwdyn.workflows.sweep import case_key

    prof = _profile_case(tmp_path)
    case = {"geometry": {"male_profile": "male.txt", "female_profile": str(prof)},
            "case": {"description": str(prof)}}
    k0 = case_key(case, tmp_path)
    assert case_key(case, tmp_path) == k0
    prof.write_text("1 2 4\n")
    k1 = case_key(case, tmp_path)
    assert k1 != k0
    assert case_key({"case": {"description": str(prof)}}, tmp_path) == \
        case_key({"case": {"description": str(prof)}}, tmp_path / "elsewhere")


def _sweep(out: Path) -> list[str]:
    from screwdyn.config.casefile import load_case
    from screwdyn.workflows.sweep import run_sweep

    cfg = load_case(QUICK).with_values({"integrator.t_end": 2e-3, "integrator.dt": 1e-5})
    res = run_sweep(cfg, {"rotor.mass": [2.0, 2.5]}, out, workers=1)
    return [c.status for c in res.cases]


@pytest.mark.parametrize("damage", ["random-bytes", "nan"])
def test_damaged_saved_case_is_recomputed_and_named(tmp_path: Path, damage: str) -> None:
    # Oracle: the checksum -- bytes written into a saved case's data (random or a NaN) are
    # found on resume: that case is recomputed (status ok, not cached) with a CacheWarning
    # naming its file, the other is reused, and the recomputed data equal the original
    # (deterministic engine).  Before: random bytes loaded as valid, a NaN aborted resume.
    assert _sweep(tmp_path) == ["ok", "ok"]
    files = sorted((tmp_path / "cases").glob("*.h5"))
    victim = files[0]
    before = results.load_run(victim).displacement.copy()
    with h5py.File(victim, "r+") as h5:
        d = h5["displacement"]
        row = d[5]
        row[0] = np.nan if damage == "nan" else np.frombuffer(os.urandom(8), dtype="<f8")[0]
        d[5] = row
    with pytest.raises(ValueError, match="checksum"):
        results.load_run(victim)
    with pytest.warns(screwdyn.CacheWarning, match=victim.name):
        status = _sweep(tmp_path)
    assert sorted(status) == ["cached", "ok"]
    np.testing.assert_array_equal(results.load_run(victim).displacement, before)


# --------------------------------------------------------------------------- signals

def _group_alive(pgid: int) -> list[int]:
    pids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                pids.append(int(d.name))
    return pids


def _wait_gone(pgid: int, timeout: float = 5.0) -> list[int]:
    end = time.monotonic() + timeout
    while (left := _group_alive(pgid)) and time.monotonic() < end:
        time.sleep(0.05)
    return left


def _start(args: list[str]) -> subprocess.Popen[str]:
    return subprocess.Popen([*CHILD_CLI, *args], env=CHILD_ENV, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def _handlers_installed(pid: int) -> bool:
    """The process catches SIGINT and SIGTERM (SigCgt of /proc/PID/status): the CLI runs."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("SigCgt:"):
                mask = int(line.split()[1], 16)
                return all(mask >> (s - 1) & 1 for s in (signal.SIGINT, signal.SIGTERM))
    except OSError:
        pass
    return False


def _check_outcome(proc: subprocess.Popen[str], sig: int, out: Path, names: list[str],
                   t_sig: float, started: bool) -> str:
    try:
        _, err = proc.communicate(timeout=15)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert time.monotonic() - t_sig < 10.0, "did not end within a few seconds"
    left = _wait_gone(proc.pid)
    assert not left, f"processes of the group still alive: {left}"
    present = sorted(p.name for p in out.iterdir()) if out.exists() else []
    if not started and all(name in present for name in names):
        # no handlers because the command had already committed its outputs and was tearing
        # down (handlers restored): complete outputs, whatever the signal did afterwards
        return "finished"
    if not started:  # Python still starting: the interpreter's own handling of the signal
        assert proc.returncode != 0, (proc.returncode, err)
        assert present == [], present
        return "before start"
    assert "Traceback" not in err, err
    if proc.returncode == 0:  # the signal came after the outputs were committed
        for name in names:
            assert name in present
        return "finished"
    assert proc.returncode == 128 + sig, (proc.returncode, err)
    # nothing that looks complete, nothing half-written
    assert not [p for p in present if p in names or ".tmp" in p], present
    return "interrupted"


def test_signals_at_random_moments_end_run_and_sweep(tmp_path: Path) -> None:
    # Oracle: behaviour, many times (bounded at ~40 s): SIGINT or SIGTERM sent to the whole
    # process group at moments spread over a run's and a sweep's life (start-up, solve,
    # writes) ends the command within a few seconds with 130/143 (or 0 if it had already
    # committed), no traceback, no results file or temporary left, and no process of the
    # group alive (the sweep's workers included).  Before: hangs, swallowed interrupts,
    # Ctrl-C ignored during the HDF5 write.
    rng = np.random.default_rng(17)
    run_args = ["run", str(QUICK), "--set", "integrator.t_end=0.05", "--set",
                "integrator.dt=2e-6"]
    sweep_args = ["sweep", str(QUICK), "--set", "integrator.t_end=4e-3", "--set",
                  "integrator.dt=1e-5", "--vary", "rotor.mass=1.5:3:200", "--workers", "2"]
    outcomes: dict[str, int] = {}
    t_start = time.monotonic()
    i = 0
    while time.monotonic() - t_start < 38.0 or i < 4:
        kind = ("run", "sweep")[i % 2]
        sig = (signal.SIGINT, signal.SIGTERM)[(i // 2) % 2]
        out = tmp_path / f"{kind}{i}"
        args = [*(run_args if kind == "run" else sweep_args), "--out", str(out), "-q"]
        names = ["run.h5", "run.csv"] if kind == "run" else ["sweep.h5", "sweep.csv"]
        proc = _start(args)
        delay = float(rng.uniform(-0.5, 6.0))  # < 0: during start-up
        end = time.monotonic() + 30
        while delay >= 0 and not _handlers_installed(proc.pid) and time.monotonic() < end:
            time.sleep(0.02)
        time.sleep(max(delay, 0.1))
        t_sig = time.monotonic()
        started = _handlers_installed(proc.pid)
        if proc.poll() is None:
            os.killpg(proc.pid, sig)
        else:
            started = True  # it had finished: the outputs must be complete (exit 0)
        res = _check_outcome(proc, sig, out, names, t_sig, started)
        outcomes[res] = outcomes.get(res, 0) + 1
        i += 1
        if i >= 16:
            break
    print(outcomes)
    assert outcomes.get("interrupted", 0) >= 2, outcomes


def test_killed_sweep_takes_its_workers_with_it(tmp_path: Path) -> None:
    # Oracle: the kernel's process table -- kill -9 of the sweep's main process alone (not its
    # group) leaves no worker alive (PR_SET_PDEATHSIG); before, workers lived on with parent 1.
    # The next sweep in that folder resumes (cases saved before the kill are reused).
    proc = _start(["sweep", str(QUICK), "--set", "integrator.t_end=4e-3", "--set",
                   "integrator.dt=1e-5", "--vary", "rotor.mass=1.5:3:200", "--workers", "2",
                   "--out", str(tmp_path), "-q"])
    try:
        end = time.monotonic() + 60
        while len(_group_alive(proc.pid)) < 3 and time.monotonic() < end:
            time.sleep(0.1)
        assert len(_group_alive(proc.pid)) >= 3, "workers did not start"
        time.sleep(1.0)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        assert not _wait_gone(proc.pid), "workers outlived their parent"
    finally:
        if _group_alive(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.stderr.close()
    assert not (tmp_path / "sweep.h5").exists()


def test_interrupt_swallowed_during_the_hdf5_write_still_ends_the_run(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    # Oracle: the documented contract (130, no files) in the case the issue saw 5 of 5 times:
    # SIGINT arrives while h5py writes, and its KeyboardInterrupt is raised inside a finaliser,
    # where Python prints "Exception ignored" and drops it (reproduced here by a __del__).
    # The remembered signal is acted on before the outputs are committed.
    original = results.files._write_hdf5

    from screwdyn import interrupts

    swallowed: list[int | None] = []

    class Finaliser:
        def __del__(self) -> None:
            try:
                os.kill(os.getpid(), signal.SIGINT)
                for _ in range(1000):  # the handler runs here, inside __del__
                    time.sleep(0.001)
            finally:  # the Interrupted leaves __del__: Python drops it
                swallowed.append(interrupts.pending())

    def write(*a: object, **k: object) -> None:
        original(*a, **k)
        f = Finaliser()
        del f

    monkeypatch.setattr(results.files, "_write_hdf5", write)
    status = main(["run", str(QUICK), "--out", str(tmp_path), "-q", *SHORT])
    assert swallowed == [signal.SIGINT]  # the signal arrived inside the finaliser
    assert status == 130
    assert "interrupted" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- memory

sys.path.insert(0, str(ROOT / "benchmarks"))
import bench_memory  # noqa: E402


@pytest.mark.slow
def test_memory_per_simulated_second() -> None:
    # Oracle: the documented bound (README "Memory", screwdyn.results.memory): simulate peaks
    # at SIMULATE_COPIES x the recorded bytes per sample, 8 (1 + 10 + 5 n_supports) = 208 B
    # for three supports, counted by hand from the arrays; measured by the benchmark's own
    # routine (peak RSS difference of two run lengths), within 15 %.  record_every = 10 cuts
    # it in proportion (before the fix it cut less, and dropped the end of the run).
    from screwdyn.results.memory import SIMULATE_COPIES, bytes_per_sample

    assert bytes_per_sample(3) == 208
    full = bench_memory.per_simulated_second(0.1, 0.3)
    # within the documented bound (2 copies; a zero-copy binding gets closer to 1), and at
    # least the recorded bytes themselves
    assert 0.85 * 208 * 1e6 <= full <= 1.15 * SIMULATE_COPIES * 208 * 1e6
    tenth = bench_memory.per_simulated_second(1.0, 3.0, every=10)  # same samples as above
    assert tenth == pytest.approx(full / 10, rel=0.2)


@pytest.mark.slow
def test_run_command_memory_is_within_its_bound() -> None:
    # Oracle: the bound the up-front refusal uses (RUN_COPIES x 208 B per sample), measured
    # on `screwdyn run` with all four plots.
    from screwdyn.results.memory import RUN_COPIES

    assert bench_memory.run_per_simulated_second(1e-4, 0.2) <= RUN_COPIES * 208 * 1e6


@pytest.mark.slow
def test_sweep_memory_is_flat() -> None:
    # Oracle: behaviour -- the main process's resident set after the first quarter of a
    # 120-case sweep grows by less than 5 MB (the issue saw 1.14 GB after 4,560 cases).
    assert bench_memory.sweep_memory(120)["growth_after_first_quarter"] < 5e6


def test_a_run_that_cannot_fit_is_refused_up_front(tmp_path: Path) -> None:
    # Oracle: arithmetic -- t_end = 1000 s at dt = 1 us is 1e9 samples of 208 B, ~1.2 TB
    # with the bound, more than any test machine: exit 3 at once (no allocation traceback
    # after minutes), one line with the estimate and a record_every that would fit.
    t0 = time.monotonic()
    proc = cli("run", str(QUICK), "--out", str(tmp_path), "--set", "integrator.t_end=1000",
               "--set", "integrator.dt=1e-6")
    msg = one_line_error(proc, 3)
    assert "would need about" in msg and "record_every" in msg
    assert time.monotonic() - t0 < 30
    assert list(tmp_path.iterdir()) == []
    from screwdyn.results.memory import InsufficientMemory, check_fits

    assert check_fits(0.1, 1e-6, 1, "average-acceleration", 3, 2.0, available=10**9) == \
        (100001 * 208 * 2)
    with pytest.raises(InsufficientMemory, match=r"record_every = \d+") as e:
        check_fits(1.0, 1e-6, 1, "average-acceleration", 3, 2.0, available=10**8)
    k = int(str(e.value).split("record_every = ")[1].split()[0])
    assert check_fits(1.0, 1e-6, k, "average-acceleration", 3, 2.0, available=10**8) < 10**8


# --------------------------------------------------------------------------- numerics

def test_pulse_shorter_than_a_few_steps_warns() -> None:
    # Oracle: the measurement -- a 1e-7 s pulse at dt = 1e-6 delivered an impulse that
    # grew with dt (peak 1.1e-8 m against 2.5e-9 converged), silently.  Now a NumericsWarning
    # naming the duration; the paper's 2 us pulse at dt = 1 us (edges on the grid, integrated
    # exactly) and CVODE (stops at the edges) stay silent -- their responses agree with a
    # finer step (the oracle of "exact").
    from screwdyn import cases

    s = cases.paper1997_system()
    short = screwdyn.PulseLoad(cases.PAPER1997_IMPULSE, duration=1e-7)
    with pytest.warns(screwdyn.NumericsWarning, match="PulseLoad duration = 1e-07"):
        s.simulate(short, t_end=2e-4, dt=1e-6)
    with warnings_as_errors():
        a = s.simulate(cases.paper1997_impulse(), t_end=2e-4, dt=1e-6)
        b = s.simulate(cases.paper1997_impulse(), t_end=2e-4, dt=2.5e-7, record_every=4)
        s.simulate(short, t_end=2e-4, dt=1e-6, method="cvode-bdf")
    peak = np.abs(b.displacement[:, 0]).max()
    assert np.abs(a.displacement[:, 0] - b.displacement[:, 0]).max() < 0.05 * peak


@contextlib.contextmanager
def warnings_as_errors() -> Iterator[None]:
    """A ScrewdynWarning is an error here (the "silent" half of a test)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", screwdyn.ScrewdynWarning)
        yield


def test_step_that_cannot_resolve_the_highest_mode_or_the_load_period_warns() -> None:
    # Oracle: the system's own highest natural frequency (16.2 kHz for the paper case under
    # the Table 3 load) -- dt = 1e-4 s leaves 0.6 steps per period; a periodic load of 1 kHz
    # at dt = 1e-4 s has 10 steps per period (< 20).  dt = 1e-6 s is silent.
    from screwdyn import cases

    s = cases.paper1997_system()
    fmax = s.natural_frequencies(cases.PAPER1997_IMPULSE).max()
    assert 1e4 < fmax < 3e4
    with pytest.warns(screwdyn.NumericsWarning, match="highest natural frequency"):
        s.simulate(screwdyn.PulseLoad(cases.PAPER1997_IMPULSE, duration=1e-3), t_end=2e-3,
                   dt=1e-4, method="average-acceleration-newton")
    table = np.tile(cases.PAPER1997_IMPULSE, (8, 1)) * np.linspace(0.5, 1.5, 8)[:, None]
    angle = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    periodic = screwdyn.PeriodicLoad(angle, table, speed=2 * np.pi * 1000, period=2 * np.pi)
    with pytest.warns(screwdyn.NumericsWarning) as caught:
        s.simulate(periodic, t_end=2e-3, dt=1e-4, method="cvode-bdf")
    assert any("lobe-passing" in str(w.message) for w in caught)
    with warnings_as_errors():
        s.simulate(periodic, t_end=2e-3, dt=1e-6)


def test_frequency_from_a_record_shorter_than_a_few_periods_warns(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # Oracle: the case -- t_end = 5e-4 s gave f_z = 1894 Hz against 433 Hz with a
    # record of less than one period; now a one-line warning from the CLI naming the
    # frequencies and the record length.  A 20 ms record (8+ periods of every metric) is
    # silent.
    assert main(["run", str(QUICK), "--out", str(tmp_path / "a"), "-q", "--set",
                 "integrator.t_end=5e-4", "--set", "integrator.dt=1e-6",
                 "--set", "outputs.plots=[]"]) == 0
    err = capsys.readouterr().err
    assert "warning: the record is 0.0005 s long" in err and "f_z" in err
    assert main(["run", str(QUICK), "--out", str(tmp_path / "b"), "-q", "--set",
                 "integrator.t_end=2e-2", "--set", "integrator.dt=2e-6",
                 "--set", "outputs.plots=[]"]) == 0
    assert "warning" not in capsys.readouterr().err


_HALF_MADE = """
import screwdyn as sd
from screwdyn.model.mounting import BearingPair, FacingBearing, ThrustOnlyBearing
cases = [lambda: BearingPair(sd.bearings.qj205(), 0.0),
         lambda: FacingBearing(sd.bearings.qj205(), "up"),
         lambda: ThrustOnlyBearing(None),
         lambda: sd.PulseLoad([1, 2, 3, 4, 5], -1.0),
         lambda: sd.UnbalanceLoad(float("nan")),
         lambda: sd.PeriodicLoad([0.0, 1.0], [[0.0] * 5] * 3, 10.0)]
for make in cases:
    try:
        make()
    except (TypeError, ValueError) as exc:
        tb, seen = exc.__traceback__, []
        while tb is not None:
            obj = tb.tb_frame.f_locals.get("self")
            if obj is not None:
                seen.append(repr(obj))
            tb = tb.tb_next
        print(seen)
    else:
        raise SystemExit("no error")
"""


def test_half_made_engine_objects_repr_without_reading_the_engine() -> None:
    # Oracle: the process's own fate.  A wrapper whose engine constructor raised is still
    # visible as `self` in the traceback (pytest prints it); its repr used to read
    # uninitialised engine memory (garbage numbers, and a segfault for BearingPair).  In a
    # child process so that a crash fails this test instead of killing the worker.
    out = subprocess.run([sys.executable, "-c", _HALF_MADE], capture_output=True, text=True,
                         timeout=120, env=CHILD_ENV)  # the screwdyn this test imported
    assert out.returncode == 0, out.stderr[-2000:]
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("[")]
    assert len(lines) == 6
    for ln in lines:
        assert "not constructed" in ln, ln


def test_mountings_copy_and_pickle_to_working_objects() -> None:
    # Oracle: the original object - a copy, deep copy and pickle round trip of every mounting
    # (and of a nested one whose inner wrapper the caller dropped, which the engine hands back
    # as its base type) gives the same repr and the same loads and stiffness at a displacement.
    # copy.copy used to build the wrapper around an engine object that was never constructed.
    import copy
    import pickle

    from screwdyn.model.mounting import BearingPair, FacingBearing, ThrustOnlyBearing

    qj = screwdyn.bearings.qj205()
    items = [FacingBearing(qj, "-z"), ThrustOnlyBearing(qj),
             BearingPair(qj, "face-to-face", spacing=0.02, preload=50.0),
             ThrustOnlyBearing(FacingBearing(qj, -1))]
    d = np.array([2e-6, -1e-6, 3e-6, 1e-4, -2e-4])
    for b in items:
        for twin in (copy.copy(b), copy.deepcopy(b), pickle.loads(pickle.dumps(b))):
            assert type(twin) is type(b) and repr(twin) == repr(b)
            assert "not constructed" not in repr(twin)
            np.testing.assert_array_equal(twin.loads(d, 0.1), b.loads(d, 0.1))
            np.testing.assert_array_equal(twin.stiffness(d, 0.1), b.stiffness(d, 0.1))
