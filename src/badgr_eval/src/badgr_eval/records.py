"""Episode records read back by the diagnosis tools (`collisions`, `probe`, `clearance`): one record, the
world it ran in, the tools' comma-separated number options, their loop over record files, and what they
print of the model against ground truth (`separation`, `fmt2`).

A record is DIR/records/<episode>.json of `run`; its ``world_file`` is absolute or relative to DIR (the
runner saves DIR/worlds/<world>.yaml and names it so). A published folder (experiments/results/) keeps the
records without worlds/: a generated world (``world_source`` type and seed) is then built again and
checked against the record's ``world_digest``.
"""
import argparse
import json
import os
import sys


def load(path):
    """The record in ``path`` (a dict)."""
    with open(path) as f:
        return json.load(f)


def world_path(record, record_path):
    """The absolute path of the world file the record at ``record_path`` names (records/<episode>.json:
    a relative name is taken against the run directory above records/)."""
    f = record["world_file"]
    if os.path.isabs(f):
        return f
    return os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(record_path))), f)


def load_world(record, record_path, validate=True):
    """The world description the record ran in: its world file (checked by badgr_sim unless not
    ``validate``: `collisions` reads only its obstacles), else (a published folder keeps no worlds/) the
    generated world of its ``world_source`` when that has the record's ``world_digest``.
    OSError naming the file when neither is there; ValueError when the rebuilt world is another."""
    from badgr_eval.experiment import world_digest
    from badgr_sim import world as W
    path = world_path(record, record_path)
    if os.path.exists(path):
        if validate:
            return W.load(path)
        import yaml
        with open(path) as f:
            return yaml.safe_load(f)
    src = record.get("world_source") or {}
    if "type" not in src or "seed" not in src:
        raise OSError("no world file %s, and the record's world (%s) is not a generated one to build again"
                      % (path, src.get("world", "?")))
    world = W.generate(src["type"], src["seed"])
    if record.get("world_digest") and world_digest(world) != record["world_digest"]:
        raise ValueError("no world file %s, and %s seed %s built today is not the world the episode ran in "
                         "(digest %s, the record's %s): badgr_sim's generator changed since"
                         % (path, src["type"], src["seed"], world_digest(world), record["world_digest"]))
    return world


def number_list(text):
    """argparse ``type`` of an option of numbers separated by commas ("106,170" -> [106.0, 170.0])."""
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("expected numbers separated by commas, got %r" % text)


def rows_of(prog, record_paths, rows_fn, errors=(OSError, KeyError, ValueError)):
    """The rows of ``rows_fn(record_path)`` (a list each) over ``record_paths`` in order; None once one of
    them raises one of ``errors``, after printing "prog: path: error" to stderr."""
    rows = []
    for path in record_paths:
        try:
            rows += rows_fn(path)
        except errors as e:
            print("%s: %s: %s" % (prog, path, e), file=sys.stderr)
            return None
    return rows


def separation(p_coll, contact):
    """How well collision probabilities ``p_coll`` separate the arcs with a ground-truth ``contact`` from
    the free ones: (contact arcs, mean p on them, mean p on the free ones, AUC); a mean or the AUC is None
    where a side is empty (AUC 1: every contact arc above every free one, 0.5: blind)."""
    import numpy as np
    from badgr_learning.train import auc
    p = np.asarray(p_coll, float)
    hit = np.asarray(contact, bool)
    both = hit.any() and (~hit).any()
    return (int(hit.sum()), float(p[hit].mean()) if hit.any() else None,
            float(p[~hit].mean()) if (~hit).any() else None, auc(p, hit) if both else None)


def fmt2(v):
    """A figure of the tools' tables: two decimals, "-" for None."""
    return "-" if v is None else "%.2f" % v


def write_rows(path, rows):
    """The rows as indented JSON in ``path`` (the tools' --json)."""
    with open(path, "w") as f:
        json.dump(rows, f, indent=1)
