"""The stage engine of multi-stage tools (badgr_learning's recipe, badgr_eval's improve loop): each stage's
manifest (DIR/<key>.stage.json, with its inputs' and outputs' sha256), and whether a stage is skipped (done
with the same inputs, its output files intact), resumed (interrupted) or started over (its inputs changed)."""
import datetime
import os
import shutil
import sys
import time

from badgr_learning.fileio import read_json, sha256_file, sha256_json, write_json_atomic


def file_ref(path):
    """An input or output file: its absolute path and sha256 (checked before a stage is skipped)."""
    path = os.path.abspath(path)
    return {"path": path, "sha256": sha256_file(path)}


def _refs(obj):
    """Every {'path', 'sha256'} (or {'path', 'size'}) mapping inside obj."""
    if isinstance(obj, dict):
        if "path" in obj and ("sha256" in obj or "size" in obj) and isinstance(obj["path"], str):
            yield obj
        for v in obj.values():
            yield from _refs(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _refs(v)


def refs_intact(obj):
    """None if every file reference in obj still exists with its checksum / size, else the first problem."""
    for r in _refs(obj):
        if not os.path.isfile(r["path"]):
            return "%s is missing" % r["path"]
        if "size" in r and os.path.getsize(r["path"]) != r["size"]:
            return "%s changed size" % r["path"]
        if "sha256" in r and sha256_file(r["path"]) != r["sha256"]:
            return "%s changed (sha256)" % r["path"]
    return None


def _now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


class StageContext:
    """What a stage callable gets: its inputs, its work directory, whether it resumes, a log function."""

    def __init__(self, key, inputs, work_dir, resume, log):
        self.key, self.inputs, self.work_dir, self.resume, self.log = key, inputs, work_dir, resume, log


class StageRunner:
    """Runs a stage unless its manifest says it is done with the same inputs; records its manifest."""

    def __init__(self, out_dir, log=None, prog="stages"):
        """``log(msg)`` gets one line per stage event; by default it goes to stderr as ``prog: msg``."""
        self.out_dir = os.path.abspath(out_dir)
        self.log = log or (lambda msg: print("%s: %s" % (prog, msg), file=sys.stderr, flush=True))
        self.ran, self.skipped = [], []

    def manifest_path(self, key):
        return os.path.join(self.out_dir, key + ".stage.json")

    def manifest(self, key):
        return read_json(self.manifest_path(key))

    def _write(self, key, manifest):
        write_json_atomic(self.manifest_path(key), manifest, sort_keys=True)

    def run(self, key, inputs, fn, before=None, wipe_on_change=True, label=None):
        """Returns the stage's outputs (a JSON-able dict). ``before()`` runs only when the stage will run
        (the disk check of a collection round); ``fn(ctx)`` does the work."""
        label = label or key
        digest = sha256_json(inputs)
        work = os.path.join(self.out_dir, key)
        m = self.manifest(key)
        if m and m.get("status") == "done" and m.get("inputs_sha256") == digest:
            problem = refs_intact(m.get("outputs"))
            if problem is None:
                self.log("%s: done before, skipped" % label)
                self.skipped.append(key)
                return m["outputs"]
            self.log("%s: done before, but %s: running it again" % (label, problem))
            resume = True
        elif m and m.get("inputs_sha256") == digest:
            resume = True
            self.log("%s: was interrupted (started %s): resuming" % (label, m.get("started")))
        else:
            resume = False
            if m:
                self.log("%s: its inputs changed since the recorded run: starting over" % label)
                if wipe_on_change and os.path.isdir(work):
                    shutil.rmtree(work)
        if before is not None:
            before()
        os.makedirs(work, exist_ok=True)
        started = _now()
        self._write(key, {"stage": key, "status": "running", "started": started, "inputs": inputs,
                          "inputs_sha256": digest})
        self.log("%s: %s" % (label, "resuming" if resume else "starting"))
        t0 = time.time()
        outputs = fn(StageContext(key, inputs, work, resume, self.log))
        wall = time.time() - t0
        self._write(key, {"stage": key, "status": "done", "started": started, "wall_s": round(wall, 1),
                          "finished": _now(), "inputs": inputs, "inputs_sha256": digest, "outputs": outputs})
        self.log("%s: done in %.1f s" % (label, wall))
        self.ran.append(key)
        return outputs
