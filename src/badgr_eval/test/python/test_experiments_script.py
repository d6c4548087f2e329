"""scripts/experiments (`make experiments`): it writes exactly results/<experiment>/ per committed YAML
(summary, figures, experiment.yaml, records; nothing left of the previous content), none for a shard or a
failed run. Run on a copy of the script in a scratch tree, with `rosrun` and `rospack` stubbed."""
import json
import os
import shutil
import stat
import subprocess

import pytest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "experiments")

# `rosrun badgr_eval run YAML --out DIR ...`: writes what the runner writes; exits 1 for a YAML named fail
FAKE_ROSRUN = """#!/usr/bin/env bash
yaml="$3"; out="$5"
case "$yaml" in *fail.yaml) exit 1;; esac
mkdir -p "$out/records" "$out/work"
echo '{}' > "$out/summary.json"; echo '# s' > "$out/summary.md"; cp "$yaml" "$out/experiment.yaml"
touch "$out/fig_w.png"
printf '{"episode": "e1", "command": "world:=%s/worlds/w.yaml"}' "$out" > "$out/records/e1.json"
echo log > "$out/work/x.log"
echo "$@" > "$out/args"
"""


def _exe(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "pkg" / "scripts").mkdir(parents=True)
    shutil.copy(SCRIPT, str(tmp_path / "pkg" / "scripts" / "experiments"))
    shutil.copy(os.path.join(os.path.dirname(SCRIPT), "publish_results.sh"),
                str(tmp_path / "pkg" / "scripts"))
    exp = tmp_path / "pkg" / "experiments"
    (exp / "results" / "urban").mkdir(parents=True)
    (exp / "results" / "urban" / "fig_old.png").write_text("from an earlier run")
    (exp / "urban.yaml").write_text("name: urban\n")
    (exp / "fail.yaml").write_text("name: fail\n")
    (tmp_path / "bin").mkdir()
    _exe(tmp_path / "bin" / "rosrun", FAKE_ROSRUN)
    _exe(tmp_path / "bin" / "rospack", "#!/usr/bin/env bash\necho /x\n")
    return tmp_path


def run(tree, *names, **env):
    e = {k: v for k, v in os.environ.items() if k != "SHARD"}
    e.update(PATH="%s:%s" % (tree / "bin", os.environ["PATH"]), EXPERIMENTS_OUT=str(tree / "out"), **env)
    return subprocess.run([str(tree / "pkg" / "scripts" / "experiments")] + list(names), env=e,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)


def test_writes_exactly_the_canonical_folder(tree):
    p = run(tree, "urban")
    assert p.returncode == 0, p.stdout
    res = tree / "pkg" / "experiments" / "results"
    assert sorted(os.listdir(str(res / "urban"))) == [                         # fig_old.png is gone
        "experiment.yaml", "fig_w.png", "records", "summary.json", "summary.md"]
    assert os.listdir(str(res / "urban" / "records")) == ["e1.json"]
    assert sorted(os.listdir(str(res))) == ["urban"]                            # no staging folder left
    # the run directory's path (this machine's) is scrubbed from the published record
    with open(str(res / "urban" / "records" / "e1.json")) as f:
        assert json.load(f) == {"episode": "e1", "command": "world:=RUN/worlds/w.yaml"}


def test_a_failed_run_writes_no_folder_the_others_run_and_the_status_says_so(tree):
    p = run(tree)                                # every YAML: fail.yaml fails, urban.yaml runs
    assert p.returncode == 1
    res = tree / "pkg" / "experiments" / "results"
    assert sorted(os.listdir(str(res))) == ["urban"] and (res / "urban" / "records" / "e1.json").exists()


def test_a_shard_writes_no_canonical_folder(tree):
    p = run(tree, "urban", SHARD="1/2")
    assert p.returncode == 0, p.stdout
    assert (tree / "pkg" / "experiments" / "results" / "urban" / "fig_old.png").exists()
    assert "--shard 1/2" in (tree / "out" / "urban" / "args").read_text()


def test_an_unknown_experiment_is_refused(tree):
    p = run(tree, "nope")
    assert p.returncode == 2 and "no experiment" in p.stdout


def test_publish_scrubs_the_extra_folders_it_is_given(tmp_path):
    # self_improvement publishes with --map OUT=SELF_IMPROVEMENT_OUT: its models' paths leave no trace
    run_dir, models = tmp_path / "run", tmp_path / "made" / "models"
    (run_dir / "records").mkdir(parents=True)
    for f in ("summary.json", "summary.md", "experiment.yaml", "fig_w.png"):
        (run_dir / f).write_text("{}" if f.endswith(".json") else "x")
    (run_dir / "records" / "e1.json").write_text(json.dumps(
        {"model": "%s/zero_shot/model.pt" % models, "world": "%s/worlds/w.yaml" % run_dir}))
    dst = tmp_path / "results" / "self_improvement"
    dst.parent.mkdir()
    lib = os.path.join(os.path.dirname(SCRIPT), "publish_results.sh")
    p = subprocess.run(["bash", "-c", '. "$0"; publish "$1" "$2" --map "$3=SELF_IMPROVEMENT_OUT"', lib,
                        str(run_dir), str(dst), str(tmp_path / "made")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    assert p.returncode == 0, p.stdout
    with open(str(dst / "records" / "e1.json")) as f:
        assert json.load(f) == {"model": "SELF_IMPROVEMENT_OUT/models/zero_shot/model.pt",
                                "world": "RUN/worlds/w.yaml"}
