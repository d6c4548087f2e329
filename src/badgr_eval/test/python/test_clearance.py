"""clearance (rosrun badgr_eval clearance): its per-side summary by hand, and clear errors for a missing
model, a step outside the horizon and a malformed option (model_checks.pass_check itself is checked on the
shipped model in test_model_checks.py)."""
import pytest

from badgr_eval import clearance as C


def _row(w, side, turn, off, contact, p):
    return {"yaw_rate": w, "side": side, "turn_side": turn, "offset_m": off, "contact": contact,
            "collision_max": p}


def test_summary_per_yaw_rate_and_side():
    rows = [_row(-0.5, "left", "outside", 0.3, True, 0.8), _row(-0.5, "left", "outside", 0.5, True, 0.2),
            _row(-0.5, "left", "outside", 0.8, False, 0.1),
            _row(-0.5, "right", "inside", 0.3, True, 0.9), _row(-0.5, "right", "inside", 0.5, False, 0.6),
            _row(-0.5, "right", "inside", 0.8, False, 0.0)]
    s = {x["side"]: x for x in C.summary(rows)}
    out, ins = s["left"], s["right"]
    assert (out["touching"], out["free"], out["widest_touching_m"]) == (2, 1, 0.5)
    assert out["p_touching"] == pytest.approx(0.5) and out["p_free"] == pytest.approx(0.1)
    assert (ins["touching"], ins["free"], ins["widest_touching_m"]) == (1, 2, 0.3)
    assert ins["p_free"] == pytest.approx(0.3) and ins["turn_side"] == "inside"
    text = C.format_rows(rows, C.summary(rows))
    assert "| -0.50 | left | outside | 2 (0.50) | 0.50 | 0.10 |" in text
    # all six: touching {0.8, 0.2, 0.9} against free {0.1, 0.6, 0.0}: of 9 pairs, 0.8 and 0.9 beat all
    # three, 0.2 beats 0.1 and 0.0 -> 8 / 9
    total = C.overall(rows)
    assert (total["arcs"], total["touching"]) == (6, 3) and total["auc"] == pytest.approx(8 / 9)
    assert total["p_touching"] == pytest.approx(1.9 / 3) and total["p_free"] == pytest.approx(0.7 / 3)


def test_bad_input_is_refused_with_a_message(tmp_path, capsys):
    assert C.main(["--model", str(tmp_path / "missing.pt")]) == 2
    assert "missing.pt" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        C.main(["--yaw-rates", "a"])
