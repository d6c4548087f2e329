"""scripts/dataset_table: per-run sums of an export manifest, holdout rows from the training config."""
import json
import os

import h5py
from learning_fixtures import load_executable

HERE = os.path.dirname(os.path.abspath(__file__))
dt = load_executable(os.path.join(HERE, "..", "..", "scripts", "dataset_table"), "dataset_table")


def test_rows_sum_the_splits_of_a_run_and_match_the_longest_name():
    plan = {"runs": [{"name": "urban_s1", "world": "urban", "seed": 1, "detector": "lidar"},
                     {"name": "urban_s10", "world": "urban", "seed": 10, "detector": "lidar"},
                     {"name": "offroad_s2", "world": "offroad", "seed": 2, "detector": "imu"}]}
    files = [("urban_s1_2026-01-01-00-00-00_1_0.h5", 100, 3, 40),
             ("urban_s1_2026-01-01-00-00-00_1_1.h5", 5, 1, 2),
             ("urban_s10_2026-01-01-00-10-00_2_0.h5", 50, 2, 10),
             ("offroad_s2_2026-01-01-00-20-00_3_0.h5", 70, 0, 7),
             ("stray_2026-01-01_0.h5", 9, 9, 9)]
    manifest = {"files": [{"file": f, "steps": n, "stats": {"collisions": c, "bumpy": b}}
                          for f, n, c, b in files]}
    text, unmatched = dt.table(manifest, plan, holdout=["offroad_s2_2026-01-01-00-20-00_3_0"])
    lines = text.splitlines()
    # sorted by world then seed; urban_s10's file is not counted under urban_s1 (longest prefix wins)
    assert lines[2] == "| offroad (2) | IMU | 70 | 0 | 7 | holdout |"
    assert lines[3] == "| urban (1) | LIDAR | 105 | 4 | 42 | train |"
    assert lines[4] == "| urban (10) | LIDAR | 50 | 2 | 10 | train |"
    assert lines[5] == "| total | | 225 | 6 | 59 | |"
    assert unmatched == ["stray_2026-01-01_0.h5"]


def test_several_plans_are_merged(tmp_path, capsys):
    import json
    import yaml
    files = [("urban_s1_2026-01-01-00-00-00_1_0.h5", 10, 1, 2),
             ("offroad_thick_s1_2026-01-01-00-00-00_2_0.h5", 20, 3, 4)]
    (tmp_path / "manifest.json").write_text(json.dumps({"files": [
        {"file": f, "steps": n, "stats": {"collisions": c, "bumpy": b}} for f, n, c, b in files]}))
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    run_a = {"name": "urban_s1", "world": "urban", "seed": 1, "detector": "lidar"}
    run_b = {"name": "offroad_thick_s1", "world": "offroad_thick", "seed": 1, "detector": "imu"}
    a.write_text(yaml.safe_dump({"runs": [run_a]}))
    b.write_text(yaml.safe_dump({"runs": [run_b]}))
    assert dt.main([str(tmp_path), "--plan", str(a), "--plan", str(b)]) == 0
    out = capsys.readouterr()
    assert "| offroad_thick (1) | IMU | 20 | 3 | 4 | train |" in out.out
    assert "| total | | 30 | 4 | 6 | |" in out.out and "match no run" not in out.err


def test_holdout_rows_follow_the_trainers_shell_patterns():
    # default_model.yaml names its holdout worlds as `offroad_s6_*`: every split of that run is holdout, as
    # split_by_bag holds them out; a bare prefix (no pattern) matches no file there, so it marks none here.
    plan = {"runs": [{"name": "offroad_s6", "world": "offroad", "seed": 6, "detector": "imu"},
                     {"name": "offroad_s60", "world": "offroad", "seed": 60, "detector": "imu"},
                     {"name": "urban_s1", "world": "urban", "seed": 1, "detector": "lidar"}]}
    files = ["offroad_s6_2026-01-01-00-00-00_1_0.h5", "offroad_s6_2026-01-01-00-00-00_1_1.h5",
             "offroad_s60_2026-01-01-00-10-00_2_0.h5", "urban_s1_2026-01-01-00-20-00_3_0.h5"]
    manifest = {"files": [{"file": f, "steps": 10, "stats": {}} for f in files]}
    text, _ = dt.table(manifest, plan, holdout=["offroad_s6_*", "urban_s1"])
    lines = text.splitlines()
    assert lines[2] == "| offroad (6) | IMU | 20 | 0 | 0 | holdout |"
    assert lines[3] == "| offroad (60) | IMU | 10 | 0 | 0 | train |"   # offroad_s6_* does not match s60_
    assert lines[4] == "| urban (1) | LIDAR | 10 | 0 | 0 | train |"    # `urban_s1` is no stem of its files


def test_seed_ranges():
    assert dt.seed_ranges([8, 1, 2, 3, 5, 7, 3]) == "1-3, 5, 7-8"
    assert dt.seed_ranges([200]) == "200"


def test_by_type_groups_generated_runs_by_world_type_and_sums_hours():
    # generate records each file's run; world_seed (several runs of one world) counts the world's seed
    def entry(name, world, seed, steps, coll, bumpy, dur=300.0, **run):
        return {"file": name + ".h5", "steps": steps, "stats": {"collisions": coll, "bumpy": bumpy},
                "run": dict(dict(name=name, world=world, seed=seed, detector="lidar" if world == "urban" else
                                 "imu", duration_s=dur, camera="fisheye"), **run)}
    manifest = {"files": [entry("urban_s200", "urban", 200, 900, 10, 450),
                          entry("urban_s201", "urban", 201, 900, 12, 450),
                          entry("urban_s203", "urban", 203, 1800, 20, 900, dur=600.0),
                          entry("offroad_dense_w9_s0", "offroad_dense", 0, 1440, 5, 144, dur=480.0,
                                world_seed=9)]}
    text, unmatched = dt.by_type(manifest, holdout=["urban_s203"])
    lines = text.splitlines()
    assert unmatched == []
    # 3600 labelled steps x 0.25 s = 0.25 h of urban; 1200 s of sim = 0.33 h; bumpy 1800 / 3600
    assert lines[2] == "| offroad_dense | 9 | IMU | fisheye 170 deg | 1 | 0.1 | 0.1 | 5 | 0.10 | 0 |"
    assert lines[3] == "| urban | 200-201, 203 | LIDAR | fisheye 170 deg | 3 | 0.3 | 0.2 | 42 | 0.50 | 1 |"
    assert lines[4] == "| total | | | | 4 | 0.5 | 0.3 | 47 | 0.39 | 1 |"   # 1944 bumpy of 5040 steps


def test_label_settings_name_the_thresholds_each_file_was_labelled_with(tmp_path):
    # generate's files record their detectors' thresholds; an older file says it does not; a file labelled
    # without the quiet rule (quiet_gyro_radps 0) is a set of its own
    quiet = {"quiet_gyro_radps": 0.06, "quiet_window_s": 1.0, "moving_gyro_radps": 0.15,
             "quiet_accel_mps2": 0.0}
    imu = {"imu_collision_detector": dict(quiet, impact_speed_drop_mps=0.3, impact_window_s=0.1,
                                          stall_speed_ratio=0.3, stall_time_s=0.7, flip_tilt_rad=1.0472,
                                          impact_hold_s=1.0),
           "bumpiness_labeller": {"threshold_radps": 0.1}}
    no_quiet = {"imu_collision_detector": dict(imu["imu_collision_detector"], quiet_gyro_radps=0.0),
                "bumpiness_labeller": {"threshold_radps": 0.1}}
    for name, det in (("offroad_s1", imu), ("offroad_s2", imu), ("offroad_s3", no_quiet), ("urban_s1", None)):
        with h5py.File(str(tmp_path / (name + ".h5")), "w") as h:
            h.attrs["settings"] = json.dumps({"bumpy_threshold_radps": 0.12, "stuck_onset_s": 0.0})
            if det is not None:
                h.attrs["detectors"] = json.dumps(det)
    names = ("offroad_s1", "offroad_s2", "offroad_s3", "urban_s1")
    manifest = {"files": [{"file": n + ".h5"} for n in names]}
    common = ("imu_collision_detector impact_speed_drop_mps 0.3, impact_window_s 0.1, stall_speed_ratio 0.3, "
              "stall_time_s 0.7, flip_tilt_rad 1.0472, quiet_gyro_radps %s, quiet_window_s 1, "
              "moving_gyro_radps 0.15, quiet_accel_mps2 0")
    assert dt.label_settings(str(tmp_path), manifest) == [
        "- labels: bumpy_threshold_radps 0.12; stuck_onset_s 0.0 (4 files, e.g. offroad_s1.h5)",
        "- detectors: %s (2 files, e.g. offroad_s1.h5)" % (common % "0.06"),
        "- detectors: %s (1 files, e.g. offroad_s3.h5)" % (common % "0"),
        "- detectors: not recorded in the file (badgr_drivers config/detectors.yaml of the commit that made "
        "it) (1 files, e.g. urban_s1.h5)"]
