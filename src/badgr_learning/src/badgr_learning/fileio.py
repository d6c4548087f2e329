"""File hashing and atomic JSON: the one copy the stack's dataset, model, episode and loop code uses."""
import hashlib
import json
import os


def sha256_file(path, bufsize=1 << 20):
    """Hex sha256 of a file's bytes, read in ``bufsize`` blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(bufsize), b""):
            h.update(block)
    return h.hexdigest()


def sha256_json(obj):
    """Hex sha256 of an object's canonical JSON (sorted keys, no spaces; non-JSON values as str)."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)
                          .encode()).hexdigest()


def write_json_atomic(path, obj, sort_keys=False):
    """Write ``obj`` as indented JSON to ``path`` through a temporary file and a rename, fsynced first, so a
    reader sees the old file or the new one, never half of one. Creates the parent directory."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=sort_keys, default=str)
        f.write("\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def read_json(path):
    """The JSON object in ``path``, or None when the file is missing or unreadable."""
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
