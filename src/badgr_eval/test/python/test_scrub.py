"""badgr_eval.scrub: a results folder loses its machine paths, keeps everything else."""
import json
import os

import pytest

from badgr_eval import scrub


def test_scrub_dir_replaces_prefixes_longest_first_and_keeps_the_rest(tmp_path):
    run = tmp_path / "repo" / "out" / "urban"
    (run / "records").mkdir(parents=True)
    rec = {"episode": "e", "pair": 3, "world_digest": "abc",
           "command": "roslaunch badgr navigate.launch world:=%s/worlds/w.yaml model:=/data/rebuild/m.pt"
                      % run,
           "logs": ["%s/src/x.log" % (tmp_path / "repo")], "ok": True}
    (run / "records" / "e.json").write_text(json.dumps(rec))
    (run / "summary.md").write_text("model /data/rebuild/m.pt\n")
    (run / "clean.json").write_text(json.dumps({"a": 1}))
    mapping = {str(run): "RUN", str(tmp_path / "repo"): "REPO", "/data/rebuild/": "DATA"}
    assert scrub.scrub_dir(str(run), mapping) == 2
    out = json.loads((run / "records" / "e.json").read_text())
    # the run directory is inside the checkout: its own (longer) prefix wins
    assert out["command"] == "roslaunch badgr navigate.launch world:=RUN/worlds/w.yaml model:=DATA/m.pt"
    assert out["logs"] == ["REPO/src/x.log"]
    assert {k: out[k] for k in ("episode", "pair", "world_digest", "ok")} == \
        {"episode": "e", "pair": 3, "world_digest": "abc", "ok": True}
    assert list(out) == list(rec)   # key order kept
    assert (run / "summary.md").read_text() == "model DATA/m.pt\n"
    assert scrub.scrub_dir(str(run), mapping) == 0   # idempotent
    assert not any(p.endswith((".tmp", ".scrub")) or ".tmp." in p for p in os.listdir(run / "records"))


def test_scrub_refuses_relative_or_root_prefixes(tmp_path):
    with pytest.raises(ValueError, match="absolute"):
        scrub.scrub_dir(str(tmp_path), {"data": "D"})
    with pytest.raises(ValueError, match="absolute"):
        scrub.scrub_dir(str(tmp_path), {"/": "ROOT"})
    with pytest.raises(SystemExit):
        scrub.main([str(tmp_path), "--map", "nodelimiter"])
    assert scrub.main([str(tmp_path), "--map", "rel=X"]) == 2
