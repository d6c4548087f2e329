"""scripts/dataset_table: per-run sums of an export manifest, holdout rows from the training config."""
import os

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
