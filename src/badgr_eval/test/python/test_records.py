"""records: a record's world file, the number-list options and the loop over record files, through the
`collisions` tool on a run directory written here."""
import argparse
import json
import os

import pytest
import yaml

from badgr_eval import collision_view, records as R


def test_world_path_is_taken_against_the_run_directory():
    rec = {"world_file": "worlds/w.yaml"}
    # DIR/records/e.json -> DIR/worlds/w.yaml
    assert R.world_path(rec, os.path.join("/runs", "d", "records", "e.json")) == \
        os.path.join("/runs", "d", "worlds", "w.yaml")
    assert R.world_path({"world_file": "/abs/w.yaml"}, "/runs/d/records/e.json") == "/abs/w.yaml"


def test_number_list():
    assert R.number_list("106,170") == [106.0, 170.0]
    assert R.number_list("1.6, 2.4,") == [1.6, 2.4]          # blanks and a trailing comma skipped
    with pytest.raises(argparse.ArgumentTypeError):
        R.number_list("1,x")


def test_rows_of_stops_at_the_first_bad_record(capsys):
    assert R.rows_of("t", ["a", "b"], lambda p: [p, p]) == ["a", "a", "b", "b"]

    def fail_on_b(p):
        if p == "b":
            raise KeyError("world_file")
        return [p]
    assert R.rows_of("t", ["a", "b", "c"], fail_on_b) is None
    assert capsys.readouterr().err == "t: b: 'world_file'\n"


def _run_dir(tmp_path):
    """A run directory with one collision record: the robot along y = 0 to x = 2 m, a pole at (2.8, 0.1)."""
    (tmp_path / "records").mkdir()
    (tmp_path / "worlds").mkdir()
    pole = {"name": "pole", "kind": "tree", "shape": "cylinder", "pos": [2.8, 0.1, 1.0], "size": [0.2, 1.0]}
    (tmp_path / "worlds" / "w.yaml").write_text(yaml.safe_dump({"obstacles": [pole]}))
    rec = {"episode": "e", "outcome": "collision", "world_file": "worlds/w.yaml",
           "path": [[round(0.1 * k, 2), 0.0] for k in range(21)],
           "collisions": [{"geom": "pole", "x": 2.0, "y": 0.0}]}
    path = tmp_path / "records" / "e.json"
    path.write_text(json.dumps(rec))
    return str(path)


def test_collisions_reads_the_records_world_and_writes_its_rows(tmp_path, capsys):
    path = _run_dir(tmp_path)
    out = str(tmp_path / "rows.json")
    assert collision_view.main([path, "--fov-deg", "106", "--json", out]) == 0
    (row,) = json.load(open(out))
    # camera at (2.25, 0): the pole's axis 0.55 m ahead, 0.1 m left -> atan2(0.1, 0.55) = 10.3 deg, in view
    assert row["bearing_deg"] == pytest.approx(10.3, abs=0.05) and row["in_view_106"]
    assert "1 of 1 collisions with the obstacle in a 106-degree view" in capsys.readouterr().out


def test_collisions_names_a_record_whose_world_is_missing(tmp_path, capsys):
    path = _run_dir(tmp_path)
    os.remove(str(tmp_path / "worlds" / "w.yaml"))
    assert collision_view.main([path]) == 2
    assert capsys.readouterr().err.startswith("collisions: %s: " % path)
