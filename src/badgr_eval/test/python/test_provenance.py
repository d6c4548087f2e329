"""Provenance (badgr_eval.provenance): the git state of a checkout, lscpu parsing, the model files' sha256,
the run and method blocks, their merge over a summary's records, and their place in the runner's records
and the summary."""
import json
import subprocess

import pytest

from badgr_eval import provenance as P
from badgr_eval import summary as S

# sha256("abc"), the FIPS 180-2 example, and sha256("{}")
SHA_ABC = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
SHA_EMPTY_OBJECT = "44136fa355b3678a1146ad16f7e8649e94fb4fc21fe77e8310c060f61caaff8a"

LSCPU = """Architecture:                         x86_64
CPU op-mode(s):                       32-bit, 64-bit
CPU(s):                               2
On-line CPU(s) list:                  0,1
Vendor ID:                            AuthenticAMD
Model name:                           AMD EPYC 7B13
Thread(s) per core:                   2
NUMA node0 CPU(s):                    0,1
Flags:                                fpu sse2 avx2 avx512f avx512_bf16 avx512_vnni
"""


def test_lscpu_model_name_and_cpu_count():
    # "NUMA node0 CPU(s)" is another key: only the exact "CPU(s)" line counts
    assert P.parse_lscpu(LSCPU) == {"model": "AMD EPYC 7B13", "cores": 2, "bf16": True}
    assert P.parse_lscpu("") == {"model": None, "cores": None, "bf16": None}
    # an AVX2 machine: fp32 under the planner's precision auto
    assert P.parse_lscpu(LSCPU.replace(" avx512f avx512_bf16 avx512_vnni", ""))["bf16"] is False


def test_cpu_of_this_machine_has_a_model_and_cores():
    c = P.cpu()
    assert c["model"] and c["cores"] >= 1 and c["bf16"] in (True, False)


def _git(repo, *args):
    subprocess.run(["git", "-C", str(repo)] + list(args), check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)


def test_git_state_commit_and_dirty_tree(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    _git(repo, "init", "-q")
    (repo / "a.txt").write_text("1\n")
    _git(repo, "add", "a.txt")
    _git(repo, "-c", "user.email=t@t", "-c", "user.name=t", "commit", "-q", "-m", "one")
    head = subprocess.run(["git", "-C", str(repo), "rev-parse", "HEAD"], stdout=subprocess.PIPE,
                          universal_newlines=True, check=True).stdout.strip()
    assert P.git_state(str(repo)) == {"commit": head, "dirty": False}
    (repo / "new.txt").write_text("untracked\n")               # untracked files do not make it dirty
    assert P.git_state(str(repo))["dirty"] is False
    (repo / "a.txt").write_text("2\n")                         # a changed tracked file does
    assert P.git_state(str(repo)) == {"commit": head, "dirty": True}


def test_a_published_results_folder_does_not_make_the_tree_dirty(tmp_path):
    # `make experiments` publishes results/urban before offroad runs: offroad's code is still the commit's.
    repo = tmp_path / "repo"
    res = repo / P.RESULTS_PATHS[0] / "urban"
    code = repo / "src" / "badgr_eval" / "src"
    res.mkdir(parents=True)
    code.mkdir(parents=True)
    (res / "summary.json").write_text("{}\n")
    (code / "x.py").write_text("1\n")
    _git(repo, "init", "-q")
    _git(repo, "add", ".")
    _git(repo, "-c", "user.email=t@t", "-c", "user.name=t", "commit", "-q", "-m", "one")
    (res / "summary.json").write_text('{"new": 1}\n')
    (res / "gone.md").write_text("x\n")
    assert P.git_state(str(code))["dirty"] is False           # asked from a subfolder, as the module does
    (code / "x.py").write_text("2\n")
    assert P.git_state(str(code))["dirty"] is True


def test_git_state_outside_a_checkout_is_unknown(tmp_path):
    g = P.git_state(str(tmp_path))
    assert g["commit"] is None and g["dirty"] is None and g["reason"].startswith("unknown")


def test_model_files_hash_model_pt_and_the_model_json_beside_it(tmp_path):
    (tmp_path / "model.pt").write_bytes(b"abc")
    (tmp_path / "model.json").write_text("{}")
    m = P.model_files(str(tmp_path / "model.pt"))
    assert m == {"model": str(tmp_path / "model.pt"), "model_sha256": SHA_ABC,
                 "model_json_sha256": SHA_EMPTY_OBJECT}
    assert P.model_files(str(tmp_path / "missing.pt"))["model_sha256"] is None


def test_method_block_hashes_only_a_learned_policy(tmp_path):
    (tmp_path / "model.pt").write_bytes(b"abc")
    badgr = P.method_block({"name": "b", "policy": "badgr", "planner": {"alpha_bumpy": 0.0}},
                           str(tmp_path / "model.pt"))
    assert badgr["model_sha256"] == SHA_ABC and badgr["model_json_sha256"] is None
    assert badgr["planner"] == {"alpha_bumpy": 0.0}
    lidar = P.method_block({"name": "lidar", "policy": "lidar", "planner": {}}, str(tmp_path / "model.pt"))
    assert lidar["model"] is None and lidar["model_sha256"] is None and lidar["planner"] == {}


def test_run_block_lockstep_defaults_and_the_yaml_hash(tmp_path):
    (tmp_path / "e.yaml").write_bytes(b"abc")
    run = P.run_block({"name": "e"}, str(tmp_path / "e.yaml"), repo_dir=str(tmp_path))
    assert run["experiment_sha256"] == SHA_ABC
    assert run["lockstep"] is False and run["latency_s"] is None          # until an experiment sets them
    assert run["git"]["commit"] is None
    run = P.run_block({"lockstep": True, "latency_s": 0.05}, None, repo_dir=str(tmp_path))
    assert run["lockstep"] is True and run["latency_s"] == 0.05 and run["experiment_sha256"] is None


def _block(commit="c1", method="m", sha="s1", date="2026-12-23T10:00:00Z"):
    run = {"git": {"commit": commit, "dirty": False}, "experiment_sha256": "y", "lockstep": False,
           "latency_s": None, "cpu": {"model": "cpu", "cores": 2}}
    return P.episode_block(run, {"name": method, "policy": "badgr", "planner": {}, "model": "/m",
                                 "model_sha256": sha, "model_json_sha256": "j"}, date)


def test_merge_keeps_one_value_reports_mixed_ones_and_the_date_range():
    recs = [{"provenance": _block(date="2026-12-23T10:00:00Z")},
            {"provenance": _block(date="2026-12-23T09:00:00Z")},
            {"provenance": _block(commit="c2", method="n", sha="s2", date="2026-12-23T11:00:00Z")},
            {"episode": "old"}]                                             # a record made before provenance
    m = P.merge(recs, date_utc="2026-12-23T12:00:00Z")
    assert m["date_utc"] == "2026-12-23T12:00:00Z" and m["records_without_provenance"] == 1
    assert m["git"] == {"mixed": [{"commit": "c1", "dirty": False}, {"commit": "c2", "dirty": False}]}
    assert m["experiment_sha256"] == "y" and m["cpu"] == {"model": "cpu", "cores": 2}
    assert list(m["methods"]) == ["m", "n"]
    assert m["methods"]["m"]["model_sha256"] == "s1" and m["methods"]["n"]["model_sha256"] == "s2"
    assert m["episodes_utc"] == ["2026-12-23T09:00:00Z", "2026-12-23T11:00:00Z"]


def test_merge_of_records_without_provenance_says_unknown():
    m = P.merge([{"episode": "a"}, {"episode": "b", "provenance": None}])
    assert m["records_without_provenance"] == 2 and m["git"] is None and m["methods"] == {}
    assert m["reason"].startswith("unknown")


def test_summary_carries_and_prints_the_merged_block():
    recs = [dict(_rec(i), provenance=_block()) for i in range(2)]
    s = S.summarize(recs)
    assert s["provenance"]["git"] == {"commit": "c1", "dirty": False}
    assert s["provenance"]["methods"]["m"]["model_sha256"] == "s1"
    md = S.markdown(json.loads(json.dumps(s)))
    assert "## Provenance" in md and "- code: c1" in md and "| m | s1 | j | - |" in md


def _rec(i):
    return {"episode": "e%d" % i, "method": "m", "world": "w", "outcome": "goal", "experiment": "x",
            "time_to_goal_s": 10.0}


def test_runner_puts_each_methods_block_into_its_records(tmp_path):
    from badgr_eval import runner
    from test_eval_core import SIM, check, minimal
    from badgr_eval import experiment as X
    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "model.pt").write_bytes(b"abc")
    (tmp_path / "e.yaml").write_text("name: e\n")
    model = str(tmp_path / "m" / "model.pt")
    exp = check(minimal(methods=[{"name": "nb", "policy": "badgr", "model": model,
                                  "planner": {"alpha_bumpy": 0.0}}, {"name": "naive", "policy": "naive"}]))
    prov = runner.method_provenance(exp, str(tmp_path / "e.yaml"))
    assert prov["nb"]["method"]["model_sha256"] == SHA_ABC
    assert prov["nb"]["method"]["planner"] == {"alpha_bumpy": 0.0}
    assert prov["naive"]["method"]["model"] is None
    assert prov["nb"]["lockstep"] is False and prov["nb"]["git"] == prov["naive"]["git"]
    files = runner.prepare(exp, str(tmp_path / "out"))
    ep = next(e for e in X.episodes(exp) if e["method"] == "nb")
    spec = runner.build_spec(exp, ep, str(tmp_path / "out"), files, "tok", SIM, provenance=prov)
    assert spec["record"]["provenance"] == prov["nb"]
    bare = runner.build_spec(exp, ep, str(tmp_path / "out"), files, "tok", SIM)
    assert bare["record"]["provenance"] is None


def test_the_shipped_model_is_hashed_and_named_default(tmp_path, monkeypatch):
    from badgr_eval import experiment as X
    from badgr_eval import runner
    from test_eval_core import check, minimal
    (tmp_path / "model.pt").write_bytes(b"abc")
    monkeypatch.setattr(X, "default_model", lambda: str(tmp_path / "model.pt"))
    exp = check(minimal(methods=[{"name": "badgr", "policy": "badgr"}]))
    m = runner.method_provenance(exp, None)["badgr"]["method"]
    assert m["model"] == "default" and m["model_sha256"] == SHA_ABC     # not this machine's path


if __name__ == "__main__":
    raise SystemExit(pytest.main([__file__, "-q"]))
