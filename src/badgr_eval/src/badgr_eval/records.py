"""Episode records read back by the diagnosis tools (`collisions`, `probe`): one record, the world file it
names, the tools' comma-separated number options and their loop over record files.

A record is DIR/records/<episode>.json of `run`; its ``world_file`` is absolute or relative to DIR (the
runner saves DIR/worlds/<world>.yaml and names it so).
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


def write_rows(path, rows):
    """The rows as indented JSON in ``path`` (the tools' --json)."""
    with open(path, "w") as f:
        json.dump(rows, f, indent=1)
