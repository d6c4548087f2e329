"""The value checks of badgr_eval's YAML files (experiments and improve loops): reading the file, numbers,
mappings and their keys, paths, names. Each check raises ``error`` (ExperimentError or a subclass, the
caller's) with one line naming the key: ``where: what``.
"""
import math
import os
import re

import yaml

#: experiment, world and method names: they become file names (records, world YAMLs, run directories)
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


class ExperimentError(ValueError):
    """An experiment description that cannot be run; str() is one line naming the bad key."""


def fail(where, what, error=ExperimentError):
    """Raise ``error("where: what")``."""
    raise error("%s: %s" % (where, what))


def read_yaml(path, error=ExperimentError):
    """The parsed YAML file at ``path``; raises ``error(message)`` when it cannot be read or is not YAML."""
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise error("%s: cannot read: %s" % (path, e.strerror))
    except yaml.YAMLError as e:
        raise error("%s: not YAML: %s" % (path, " ".join(str(e).split())))


def number(where, v, lo=None, hi=None, integer=False, lo_open=False, error=ExperimentError):
    """A finite number (int with integer=True) within [lo, hi] (lo excluded with lo_open)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or \
            (isinstance(v, float) and not math.isfinite(v)):
        fail(where, "expected a number, got %r" % (v,), error)
    if integer and int(v) != v:
        fail(where, "expected an integer, got %r" % (v,), error)
    if lo is not None and (v < lo or (lo_open and v == lo)):
        fail(where, "must be %s %g, got %r" % (">" if lo_open else ">=", lo, v), error)
    if hi is not None and v > hi:
        fail(where, "must be <= %g, got %r" % (hi, v), error)
    return int(v) if integer else float(v)


def unknown_keys(where, d, allowed, error=ExperimentError):
    """Refuse the first key of mapping ``d`` not in ``allowed`` (the message lists the known ones)."""
    for k in d:
        if k not in allowed:
            fail("%s.%s" % (where, k) if where else str(k),
                 "unknown key (known: %s)" % ", ".join(sorted(allowed)), error)


def mapping(where, v, allowed, error=ExperimentError):
    """``v`` itself if it is a mapping holding only keys in ``allowed``."""
    if not isinstance(v, dict):
        fail(where, "expected a mapping, got %r" % (v,), error)
    unknown_keys(where, v, allowed, error)
    return v


def non_empty_list(where, v, of, error=ExperimentError):
    """``v`` itself if it is a non-empty list (``of``: what its items are, for the message)."""
    if not isinstance(v, list) or not v:
        fail(where, "expected a non-empty list of %s" % of, error)
    return v


def name(where, v, error=ExperimentError):
    """``v`` as a name of letters, digits, _ . - (it becomes part of file names)."""
    v = str(v)
    if not NAME_RE.match(v):
        fail(where, "use letters, digits, _ . - only, got %r" % v, error)
    return v


def unique(where, v, seen, what, error=ExperimentError):
    """Refuse ``v`` if it is in the set ``seen`` (``what``: world, method), else add it."""
    if v in seen:
        fail(where, "%s name %r is used twice" % (what, v), error)
    seen.add(v)
    return v


def path(where, v, base_dir, must_exist=True, kind="file", error=ExperimentError):
    """The absolute path of ``v`` (``~`` expanded; relative to ``base_dir``), an existing file (or with
    kind="dir", directory) when must_exist."""
    if not isinstance(v, str) or not v:
        fail(where, "expected a path, got %r" % (v,), error)
    p = os.path.abspath(os.path.join(base_dir, os.path.expanduser(v)))
    if must_exist and not (os.path.isfile(p) if kind == "file" else os.path.isdir(p)):
        fail(where, "no such %s: %s" % ("file" if kind == "file" else "directory", p), error)
    return p
