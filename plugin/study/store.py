"""The store of finished runs: what lets ``roadload sweep`` and ``roadload compare`` keep
what is done and resume.

``OUT/store/<key>.parquet`` holds one finished simulation: its table (a sweep run's
vehicles, a compare run's fleet trips) with a JSON document in the file's metadata
(what the run was, its other results). Each file is written atomically as its run
finishes, so an interrupted study (Ctrl-C, a lost node) keeps every run that finished,
and the same study started again runs only the others. The key is a hash of the run's
parameters (:func:`run_key`): a run of another study with the very same parameters is
found too. ``roadload compare`` adds the contents of the scenario's files to the key
(:func:`files_digest`), so that a changed network or route file is simulated anew;
``roadload sweep``'s keys name the files only: after changing a scenario file, give the
sweep a new ``--out`` (or delete its store).
"""

from __future__ import annotations

import hashlib
import json
import logging
from pathlib import Path

log = logging.getLogger(__name__)

#: The folder of the store inside a study's ``--out``.
STORE = "store"


def run_key(canonical) -> str:
    """The key of a run: a hash of its parameters (any JSON-able value; dict keys are
    sorted, so their order does not matter)."""
    text = json.dumps(canonical, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def files_digest(paths) -> str:
    """A hash of the contents of ``paths`` (in the order given; a missing file counts as
    its name alone)."""
    h = hashlib.sha256()
    for p in paths:
        p = Path(p)
        h.update(str(p).encode() + b"\0")
        if p.is_file():
            with open(p, "rb") as fh:
                for chunk in iter(lambda: fh.read(1 << 20), b""):
                    h.update(chunk)
    return h.hexdigest()[:20]


def stored_path(out, key: str) -> Path:
    return Path(out) / STORE / f"{key}.parquet"


def save(out, key: str, frame, info: dict, meta_key: bytes) -> None:
    """Write a finished run (a pandas DataFrame and a JSON-able dict) atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from roadload.io.outputs import atomic_file

    table = pa.Table.from_pandas(frame, preserve_index=False)
    table = table.replace_schema_metadata({**(table.schema.metadata or {}),
                                           meta_key: json.dumps({**info, "key": key}).encode()})
    with atomic_file(stored_path(out, key), flag="--out") as tmp:
        pq.write_table(table, tmp)


def load(out, key: str, meta_key: bytes):
    """A stored run as (DataFrame, info), or None if it is not stored (or unreadable,
    with a warning: it is run again)."""
    import pyarrow.parquet as pq

    path = stored_path(out, key)
    if not path.is_file():
        return None
    try:
        table = pq.read_table(path)
        info = json.loads(table.schema.metadata[meta_key])
    except Exception as exc:  # noqa: BLE001 - a damaged file is run again
        log.warning("%s: cannot read the stored run (%s); running it again", path, exc)
        return None
    if info.get("key") != key:
        return None
    return table.to_pandas(), info
