"""World YAML paths given relatively are the user's: resolved against the caller's directory (roslaunch
runs nodes in ROS_HOME), and a missing file names the absolute path tried."""
import os

import pytest

from badgr_sim import world as W


def test_relative_path_is_taken_against_the_caller_dir(tmp_path, monkeypatch):
    (tmp_path / "worlds").mkdir()
    w = W.generate("wall", 4)
    W.save(w, str(tmp_path / "worlds" / "foo.yaml"))
    elsewhere = tmp_path / "ros_home"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)                       # the node's cwd is not the user's
    assert W.from_spec("worlds/foo.yaml", caller_dir=str(tmp_path)) == w
    assert W.from_spec("./worlds/../worlds/foo.yaml", caller_dir=str(tmp_path)) == w
    # an absolute path ignores the caller dir
    assert W.from_spec(str(tmp_path / "worlds" / "foo.yaml"), caller_dir="/nonexistent") == w
    # no caller dir: the current directory
    monkeypatch.chdir(tmp_path)
    assert W.from_spec("worlds/foo.yaml") == w


def test_missing_file_names_the_absolute_path_tried(tmp_path):
    with pytest.raises(W.WorldError) as e:
        W.from_spec("worlds/nope.yaml", caller_dir=str(tmp_path))
    assert os.path.join(str(tmp_path), "worlds", "nope.yaml") in str(e.value)
    assert "relative to %s" % tmp_path in str(e.value)


def test_resolve_path():
    assert W.resolve_path("a/b.yaml", "/x/y") == "/x/y/a/b.yaml"
    assert W.resolve_path("/a/b.yaml", "/x/y") == "/a/b.yaml"
    assert W.resolve_path("~/b.yaml", "/x") == os.path.join(os.path.expanduser("~"), "b.yaml")
    assert W.resolve_path("b.yaml", "") == os.path.join(os.getcwd(), "b.yaml")


def test_type_names_are_not_paths():
    assert W.from_spec("wall", 2)["seed"] == 2
    with pytest.raises(W.WorldError, match="unknown world type"):
        W.from_spec("worlds/foo")                      # no .yaml: a type name, and not a known one
