"""roadload.io.outputs: staged output folders and atomic files — success, nothing half-written
on an error, `--out .` under a read-only parent, and one UserError naming the path when
the destination cannot be written.

Read-only folders are made with chmod 555. Root ignores permission bits, so as root the
checks that need a read-only folder run in a child process without CAP_DAC_OVERRIDE
(``setpriv --bounding-set``); the child then obeys the bits like any user.
"""

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from roadload.errors import UserError
from roadload.io.outputs import STAGE_PREFIX, atomic_file, check_destination, staged_dir

ROOT = Path(__file__).resolve().parents[1]


def listing(folder):
    return sorted(p.name for p in Path(folder).iterdir())


def run_unprivileged(code, cwd):
    """Run Python ``code`` in ``cwd`` as a process that obeys file permission bits."""
    cmd = [sys.executable, "-c", textwrap.dedent(code)]
    if os.geteuid() == 0:
        setpriv = shutil.which("setpriv")
        if setpriv is None:
            pytest.skip("running as root without setpriv: cannot make a folder read-only")
        cmd = [setpriv, "--bounding-set=-dac_override,-dac_read_search,-fowner", *cmd]
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=120, env=env)


@pytest.fixture
def read_only(tmp_path):
    """A folder ``ro`` (mode 555) holding a writable folder ``ro/out``; restored afterwards."""
    ro = tmp_path / "ro"
    (ro / "out").mkdir(parents=True)
    ro.chmod(0o555)
    yield ro
    ro.chmod(0o755)


# ------------------------------------------------------------------ staged_dir
def test_new_folder_appears_with_the_files_and_no_staging_left(tmp_path):
    out = tmp_path / "a" / "b" / "out"  # missing parents are created
    with staged_dir(out) as stage:
        assert stage.parent == out.parent and stage.name.startswith(STAGE_PREFIX)
        assert not out.exists()  # nothing visible before the end of the block
        (stage / "x.csv").write_text("1\n")
        (stage / "y.json").write_text("{}\n")
    assert listing(out) == ["x.csv", "y.json"]
    assert (out / "x.csv").read_text() == "1\n"
    assert listing(out.parent) == ["out"]


def test_new_folder_mode_follows_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        with staged_dir(tmp_path / "out") as stage:
            (stage / "x").write_text("1")
    finally:
        os.umask(old)
    assert (tmp_path / "out").stat().st_mode & 0o777 == 0o755


def test_merge_replaces_same_names_and_keeps_other_files(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    (out / "x.csv").write_text("old")
    (out / "figs").mkdir()
    (out / "figs" / "stale.png").write_text("old")
    with staged_dir(out) as stage:
        assert stage.parent == out  # staged inside the existing folder
        (stage / "x.csv").write_text("new")
        (stage / "figs").mkdir()
        (stage / "figs" / "a.png").write_text("new")
    assert listing(out) == ["figs", "notes.txt", "x.csv"]
    assert (out / "notes.txt").read_text() == "mine"
    assert (out / "x.csv").read_text() == "new"
    assert listing(out / "figs") == ["a.png"]  # a folder replaces a folder as a whole


@pytest.mark.parametrize("marker", [None, "x.csv"], ids=["merge", "replace"])
def test_error_in_the_block_leaves_the_previous_content(tmp_path, marker):
    out = tmp_path / "out"
    out.mkdir()
    (out / "x.csv").write_text("old")
    with pytest.raises(ZeroDivisionError):
        with staged_dir(out, marker=marker) as stage:
            (stage / "x.csv").write_text("half")
            (stage / "y.csv").write_text("half")
            1 / 0
    assert listing(out) == ["x.csv"] and (out / "x.csv").read_text() == "old"


def test_error_in_the_block_creates_nothing(tmp_path):
    with pytest.raises(UserError, match="bad input"):
        with staged_dir(tmp_path / "out") as stage:
            (stage / "x.csv").write_text("half")
            raise UserError("bad input")
    assert listing(tmp_path) == []


def test_os_error_writing_into_the_stage_is_a_user_error_naming_out(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(UserError) as exc:
        with staged_dir(out) as stage:
            open(stage / "missing" / "x.csv", "w")
    assert str(exc.value).startswith(f"{out}: cannot write the results (")
    assert listing(tmp_path) == []


def test_os_error_elsewhere_propagates_unchanged(tmp_path):
    with pytest.raises(FileNotFoundError):
        with staged_dir(tmp_path / "out"):
            open(tmp_path / "no-such-input.csv")
    assert listing(tmp_path) == []


def test_destination_that_is_a_file(tmp_path):
    target = tmp_path / "taken"
    target.write_text("x")
    with pytest.raises(UserError, match="exists and is not a folder"):
        with staged_dir(target):
            pytest.fail("the block must not run")
    assert target.read_text() == "x" and listing(tmp_path) == ["taken"]


def test_replace_with_marker_leaves_only_the_new_files(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    for name in ("report.json", "PARTIAL.txt", "old.png"):
        (out / name).write_text("old")
    with staged_dir(out, marker="report.json") as stage:
        (stage / "report.json").write_text("new")
        (stage / "a.png").write_text("new")
    assert listing(out) == ["a.png", "report.json"]
    assert (out / "report.json").read_text() == "new"


def test_replace_keeps_the_entries_named_in_keep(tmp_path):
    """compare's store of finished runs survives a new report, and a folder holding only
    the store (a run killed before its first report) is not someone else's folder."""
    out = tmp_path / "out"
    (out / "store").mkdir(parents=True)
    (out / "store" / "run1.parquet").write_text("run")
    assert check_destination(out, marker="report.json", keep=("store",)) == out
    with pytest.raises(UserError):
        check_destination(out, marker="report.json")
    for k in range(2):
        with staged_dir(out, marker="report.json", keep=("store",)) as stage:
            (stage / "report.json").write_text(f"new{k}")
        assert listing(out) == ["report.json", "store"]
        assert listing(out / "store") == ["run1.parquet"]
    # a folder with other files besides a store is refused as before
    other = tmp_path / "other"
    (other / "store").mkdir(parents=True)
    (other / "thesis.tex").write_text("mine")
    with pytest.raises(UserError, match="is not an earlier output"):
        check_destination(other, marker="report.json", keep=("store",))


def test_replace_refuses_a_folder_that_is_not_an_earlier_output(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    with pytest.raises(UserError) as exc:
        check_destination(out, marker="report.json")
    assert str(exc.value).startswith(f"{out}: exists and is not an earlier output (no report.json)")
    with pytest.raises(UserError):
        with staged_dir(out, marker="report.json"):
            pytest.fail("the block must not run")
    assert listing(out) == ["thesis.tex"]
    # an empty folder is fine
    empty = tmp_path / "empty"
    empty.mkdir()
    assert check_destination(empty, marker="report.json") == empty


def test_out_dot_under_a_read_only_parent(read_only):
    """`--out .` in a folder whose parent is not writable (the bug of the old cycle_io)."""
    out = read_only / "out"
    (out / "notes.txt").write_text("mine")
    r = run_unprivileged("""
        from pathlib import Path
        from roadload.io.outputs import staged_dir
        with staged_dir(".") as stage:
            (stage / "x.csv").write_text("1")
        with staged_dir("sub") as stage:  # a new folder inside the writable one
            (stage / "y.csv").write_text("2")
        print("ok")
    """, cwd=out)
    assert r.returncode == 0, r.stderr
    assert listing(out) == ["notes.txt", "sub", "x.csv"]
    assert listing(out / "sub") == ["y.csv"]
    assert listing(read_only) == ["out"]


def test_cycle_cli_out_dot_under_a_read_only_parent(read_only):
    out = read_only / "out"
    r = run_unprivileged("""
        import sys
        from roadload.cli.main import main
        sys.exit(main(["-q", "cycle", "NEDC", "--out", "."]))
    """, cwd=out)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    assert {"NEDC.csv", "summary.json", "fig_4_18_force.png", "fig_4_19_power.png"} <= set(listing(out))
    assert not [n for n in listing(out) if n.startswith(".")]


def test_unwritable_destination_is_one_user_error_naming_it(read_only):
    r = run_unprivileged("""
        import sys
        from roadload.errors import UserError
        from roadload.io.outputs import atomic_file, staged_dir
        for make in (lambda: staged_dir(".", flag="--out"), lambda: staged_dir("new/deeper"),
                     lambda: atomic_file("net.xml", flag="-o/--output")):
            try:
                with make():
                    print("the block ran")
            except UserError as exc:
                print(exc)
    """, cwd=read_only)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines == [".: cannot write here (Permission denied); give another --out",
                     "new/deeper: cannot write here (Permission denied)",
                     "net.xml: cannot write here (Permission denied); give another -o/--output"]
    assert listing(read_only) == ["out"]


def test_cli_unwritable_out_exits_2_with_one_line(read_only):
    r = run_unprivileged("""
        import sys
        from roadload.cli.main import main
        sys.exit(main(["-q", "cycle", "NEDC", "--out", "."]))
    """, cwd=read_only)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    errors = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(errors) == 1 and ".: cannot write here (Permission denied)" in errors[0]


# ------------------------------------------------------------------ atomic_file
def test_atomic_file_success_keeps_suffix_and_replaces(tmp_path):
    path = tmp_path / "sub" / "road.net.xml"
    with atomic_file(path) as tmp:
        assert tmp.parent == path.parent and tmp.name.endswith(".net.xml") and tmp.exists()
        assert not path.exists()
        tmp.write_text("<net/>")
    assert path.read_text() == "<net/>" and listing(path.parent) == ["road.net.xml"]
    with atomic_file(path) as tmp:
        tmp.write_text("<net version='2'/>")
    assert path.read_text() == "<net version='2'/>" and listing(path.parent) == ["road.net.xml"]


def test_atomic_file_error_keeps_the_previous_file(tmp_path):
    path = tmp_path / "road.net.xml"
    path.write_text("old")
    with pytest.raises(UserError, match="netconvert failed"):
        with atomic_file(path) as tmp:
            tmp.write_text("half")
            raise UserError("netconvert failed")
    assert path.read_text() == "old" and listing(tmp_path) == ["road.net.xml"]


def test_atomic_file_on_a_folder(tmp_path):
    with pytest.raises(UserError, match="is a folder, not a file"):
        with atomic_file(tmp_path):
            pytest.fail("the block must not run")


def test_atomic_file_os_error_on_the_temporary_file_is_a_user_error(tmp_path):
    path = tmp_path / "road.net.xml"
    with pytest.raises(UserError) as exc:
        with atomic_file(path, flag="-o/--output") as tmp:
            os.rmdir(tmp)  # an OSError whose filename is the temporary file
    assert str(exc.value).startswith(f"{path}: cannot write the file (")
    assert str(exc.value).endswith("; give another -o/--output")
    assert listing(tmp_path) == []
    with pytest.raises(FileNotFoundError):  # an input's error is not the output's
        with atomic_file(path):
            open(tmp_path / "no-such-input.xml")
    assert listing(tmp_path) == []
