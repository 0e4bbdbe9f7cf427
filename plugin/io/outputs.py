"""Writing outputs so that nothing is ever half-written (pure file-system I/O).

Two context managers serve every command:

* :func:`staged_dir` — a command that writes several files into an output folder
  (``--out``) writes them into a staging folder and they are moved into place only
  when the ``with`` block ends without an error.
* :func:`atomic_file` — a command that writes one file (``-o/--output``) writes a
  temporary file next to it and renames it over the destination at the end.

Semantics of :func:`staged_dir`
-------------------------------
Where the staging folder is made
    Inside the destination when it already is a folder (a hidden
    ``.roadload-staging-*`` folder), else next to it, in its parent. So ``--out .`` or
    ``--out existing/`` needs write access to that folder only, never to its parent.
    Missing parents of a new destination are created (like ``mkdir -p``).
A destination that does not exist yet
    The staging folder is renamed to it in one step: the folder appears complete or
    not at all.
An existing destination, default (``marker=None``): merge
    Each file the command wrote replaces the file of the same name (one
    :func:`os.replace` per file, so each file switches atomically); every other file
    in the folder is left alone. A user may point ``--out`` at a folder that holds
    their own files.
An existing destination with ``marker="name"``: replace
    For commands whose report is a whole (a stale file of an earlier run would
    mislead, e.g. a ``PARTIAL.txt``). The folder must be empty or hold ``marker``,
    the file that marks an earlier output of the same command (else a
    :class:`UserError` before anything is written — call :func:`check_destination`
    early to fail before a long computation). On success the earlier contents are
    removed and only what the command wrote is left.
When the block raises
    Nothing is moved and the staging folder is removed: the destination keeps its
    previous content, or is not created. The exception propagates unchanged, except
    an :class:`OSError` on a path inside the staging folder (disk full, quota), which
    becomes a :class:`UserError` naming the destination.
What a user sees on an error of the outputs themselves
    One :class:`UserError` naming the destination: it exists and is not a folder; the
    folder cannot be written (with the system's reason, e.g. "Permission denied"); or
    (with ``marker``) it holds files that are not an earlier output.

The moves are renames inside one file system, so each is atomic; a reader looking at
an existing folder while a merge is committed may see some files new and some old for
that moment, never a half-written file.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
from pathlib import Path

from roadload.errors import UserError

#: Name prefix of the hidden staging folders (inside or next to the destination).
STAGE_PREFIX = ".roadload-staging-"


def _fresh_dir(base: Path, prefix: str) -> Path:
    """Create a new, uniquely named folder in ``base`` (mode from the umask, unlike mkdtemp)."""
    while True:
        path = base / f"{prefix}{secrets.token_hex(4)}"
        try:
            path.mkdir()
            return path
        except FileExistsError:
            continue


def _fresh_file(base: Path, prefix: str, suffix: str) -> Path:
    """Create a new, empty, uniquely named file in ``base`` (mode from the umask)."""
    while True:
        path = base / f"{prefix}{secrets.token_hex(4)}{suffix}"
        try:
            os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
            return path
        except FileExistsError:
            continue


def _cannot(exc: OSError, what: str, where: Path, flag: str | None) -> UserError:
    hint = f"; give another {flag}" if flag else ""
    return UserError(f"{what} ({exc.strerror or exc}){hint}", where=str(where))


@contextlib.contextmanager
def _user_error(what: str, where: Path, flag: str | None, *, about=None):
    """Turn an OSError in the block into one UserError naming ``where``; with ``about``,
    only an OSError on a path inside that folder or equal to that file (others propagate)."""
    try:
        yield
    except OSError as exc:
        if about is not None and not _concerns(exc.filename, about):
            raise
        raise _cannot(exc, what, where, flag) from None


def _concerns(filename, target: Path) -> bool:
    """Whether an OSError's filename is ``target`` or lies inside it."""
    if not filename:
        return False
    try:
        return Path(os.fsdecode(filename)).absolute().is_relative_to(target.absolute())
    except (OSError, ValueError, TypeError):
        return False


def check_destination(out, *, marker: str | None = None, keep: tuple = ()) -> Path:
    """Check that ``out`` can receive a staged output folder; return it as a :class:`Path`.

    Raises :class:`UserError` when ``out`` exists and is not a folder, or, with
    ``marker``, when it is a non-empty folder without the file ``marker`` (files that
    the replace would remove but that are not an earlier output of this command).
    Write access is checked when the staging folder is made. The entries named in
    ``keep`` (e.g. a store of finished runs) do not count as such files.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError("exists and is not a folder", where=str(out))
    if marker is not None and out.is_dir():
        others = [p for p in out.iterdir()
                  if not p.name.startswith(STAGE_PREFIX) and p.name not in keep]
        if others and not (out / marker).exists():
            raise UserError(f"exists and is not an earlier output (no {marker}); its files would be "
                            "replaced, give a new or empty folder", where=str(out))
    return out


@contextlib.contextmanager
def staged_dir(out, *, marker: str | None = None, flag: str | None = None, keep: tuple = ()):
    """Stage an output folder; move its files into ``out`` when the block succeeds.

    Parameters
    ----------
    out : str or Path
        The destination folder (``--out``).
    marker : str, optional
        Replace instead of merge: the name of the file that marks ``out`` as an earlier
        output of the same command (see the module notes). Default: merge.
    flag : str, optional
        The option that named ``out`` (e.g. ``"--out"``), added to a write error as a hint.
    keep : tuple of str, optional
        With ``marker``: entries of ``out`` that the replace leaves where they are
        (``compare``'s store of finished runs), unless the block writes one of that name.

    Yields
    ------
    Path
        The staging folder: write every output file into it.
    """
    out = check_destination(out, marker=marker, keep=keep)
    existed = out.is_dir()
    base = out if existed else out.absolute().parent
    with _user_error("cannot write here", out, flag):
        base.mkdir(parents=True, exist_ok=True)
        stage = _fresh_dir(base, STAGE_PREFIX)
    try:
        with _user_error("cannot write the results", out, flag, about=stage):
            yield stage
        with _user_error("cannot move the results into place", out, flag):
            _commit(stage, out, existed, replace=marker is not None, keep=keep)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _commit(stage: Path, out: Path, existed: bool, *, replace: bool, keep: tuple = ()) -> None:
    if not existed:
        try:
            os.rename(stage, out)  # the whole folder appears at once
            return
        except OSError:
            if not out.is_dir():  # anything but "someone made it meanwhile"
                raise
            stage = stage.rename(out / stage.name)  # made meanwhile: merge into it
    trash = None
    try:
        if replace:
            trash = _fresh_dir(out, STAGE_PREFIX)
            for old in out.iterdir():
                if old not in (stage, trash) and (old.name not in keep
                                                  or (stage / old.name).exists()):
                    os.replace(old, trash / old.name)
        for item in sorted(stage.iterdir()):
            dest = out / item.name
            if dest.is_dir() and not dest.is_symlink():  # a folder replaces a folder as a whole
                trash = trash or _fresh_dir(out, STAGE_PREFIX)
                os.replace(dest, trash / dest.name)
            os.replace(item, dest)
    finally:
        if trash is not None:
            shutil.rmtree(trash, ignore_errors=True)
        if stage.parent == out:
            shutil.rmtree(stage, ignore_errors=True)


@contextlib.contextmanager
def atomic_file(path, *, flag: str | None = None, default_suffix: str = ""):
    """Yield a temporary path next to ``path``; rename it over ``path`` when the block succeeds.

    The temporary file exists (empty) and has the same suffixes as ``path`` (tools that
    pick the format from the name, e.g. netconvert or pandas, see the right one), or
    ``default_suffix`` when ``path`` has none. Missing
    parent folders are created. If the block raises, the temporary file is removed and
    ``path`` keeps its previous content (or is not created); an :class:`OSError` on the
    temporary file becomes a :class:`UserError` naming ``path``, as does a folder that
    cannot be written.

    Parameters
    ----------
    path : str or Path
        The destination file.
    flag : str, optional
        The option that named ``path`` (e.g. ``"-o/--output"``), added to a write error.
    default_suffix : str, optional
        Suffix of the temporary file when ``path`` has none (e.g. ``".xml"``).
    """
    path = Path(path)
    if path.is_dir():
        raise UserError("is a folder, not a file", where=str(path))
    with _user_error("cannot write here", path, flag):
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = _fresh_file(path.parent, f".{path.name}.", "".join(path.suffixes) or default_suffix)
    try:
        with _user_error("cannot write the file", path, flag, about=tmp):
            yield tmp
        with _user_error("cannot move the file into place", path, flag):
            os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
