"""Scoring against SUBSET-041 §5.3 (shared/spec/ertms-scoring.md).

Expected numbers are computed by hand from the standard's formulas, not by the code.
"""

import json
import math

import numpy as np
import pytest

from odosil import scoring

A = "algo"
T = 0.01  # firmware cycle (s)


def make_trace(n=101, v_mps=10.0, v_err_mps=0.0, d_err_m=0.0, half_m=1.0, age_s=0.05):
    """A train at constant speed, reports at t = k·T (k = 1..n)."""
    t = np.arange(1, n + 1) * T
    s = v_mps * t
    d_est = s + d_err_m
    v_est = np.full(n, v_mps + v_err_mps)
    return {
        "t_s": t,
        "s_true_m": s.copy(),
        "path_true_m": s.copy(),
        "v_true_mps": np.full(n, v_mps),
        f"{A}.d_est_m": d_est,
        f"{A}.d_min_m": d_est - half_m,
        f"{A}.d_max_m": d_est + half_m,
        f"{A}.v_est_mps": v_est,
        f"{A}.v_min_mps": v_est - 0.5,
        f"{A}.v_max_mps": v_est + 0.5,
        f"{A}.age_s": np.full(n, age_s),
    }


# --------------------------------------------------------------- §5.3.1.2 speed envelope


def test_allowed_speed_error_5_3_1_2_at_0_30_100_500_kmh():
    got = scoring.allowed_speed_error_kmh(np.array([0.0, 30.0, 100.0, 500.0]))
    assert got[0] == pytest.approx(2.0)
    assert got[1] == pytest.approx(2.0)
    assert got[2] == pytest.approx(2.0 + 70.0 * 10.0 / 470.0)  # 3.4893...
    assert got[2] == pytest.approx(3.48936, abs=1e-5)
    assert got[3] == pytest.approx(12.0)


def test_allowed_speed_error_5_3_1_2_below_30_is_2_and_above_500_held_at_12():
    got = scoring.allowed_speed_error_kmh(np.array([10.0, 29.999, 600.0, 1000.0]))
    assert got == pytest.approx([2.0, 2.0, 12.0, 12.0])


def test_allowed_speed_error_5_3_1_2_uses_speed_magnitude_and_propagates_nan():
    got = scoring.allowed_speed_error_kmh(np.array([-100.0, np.nan]))
    assert got[0] == pytest.approx(2.0 + 70.0 * 10.0 / 470.0)
    assert math.isnan(got[1])


# --------------------------------------------------------------- §5.3.1.1 distance envelope


def test_allowed_distance_error_5_3_1_1_at_0_and_1000_m():
    got = scoring.allowed_distance_error_m(np.array([0.0, 1000.0]))
    assert got == pytest.approx([5.0, 55.0])


def test_allowed_distance_error_5_3_1_1_negative_distance_is_not_computable():
    assert math.isnan(scoring.allowed_distance_error_m(np.array([-1.0]))[0])


# --------------------------------------------------------------- run record


def test_record_has_the_result_json_contract_and_is_json_safe():
    r = scoring.score_run(make_trace(), A, "nominal")
    assert set(r) == {"scenario", "algorithm", "pass", "duration_s", "distance_m", "speed",
                      "distance", "interval", "age", "clauses"}
    assert set(r["speed"]) == {"max_abs_error_kmh", "max_envelope_ratio", "time_outside_s",
                               "interval_containment", "pass"}
    assert set(r["distance"]) == {"max_abs_error_m", "max_envelope_ratio", "final_error_m",
                                  "pass"}
    assert set(r["interval"]) == {"containment", "max_halfwidth_ratio", "pass"}
    assert set(r["age"]) == {"max_age_s", "init_s", "pass"}
    assert r["scenario"] == "nominal" and r["algorithm"] == A
    assert r["pass"] is True
    json.dumps(r, allow_nan=False)
    # 101 cycles of 10 ms; 10 m/s during 1.01 s
    assert r["duration_s"] == pytest.approx(1.01)
    assert r["distance_m"] == pytest.approx(10.1)


def test_every_figure_names_its_subset041_clause():
    r = scoring.score_run(make_trace(), A, "nominal")
    assert r["clauses"]["speed.max_envelope_ratio"] == "SUBSET-041 §5.3.1.2"
    assert r["clauses"]["distance.max_envelope_ratio"] == "SUBSET-041 §5.3.1.1"
    assert r["clauses"]["interval.containment"] == "SUBSET-041 §5.3.1.1"
    assert r["clauses"]["interval.max_halfwidth_ratio"] == "SUBSET-041 §5.3.1.1"
    assert r["clauses"]["age.max_age_s"] == "SUBSET-041 §5.3.1.3"
    for fid in scoring.FIGURES:
        section, key = fid.split(".")
        assert key in r[section], fid
        assert r["clauses"][fid] == scoring.FIGURES[fid].clause
    assert set(scoring.CRITERIA) <= set(scoring.FIGURES)


def test_speed_5_3_1_2_constant_error_gives_hand_computed_ratio():
    # true 100 km/h, error +1 m/s = 3.6 km/h; allowed(100) = 2 + 70·10/470 km/h
    v = 100.0 / 3.6
    r = scoring.score_run(make_trace(v_mps=v, v_err_mps=1.0), A, "s")
    allowed = 2.0 + 70.0 * 10.0 / 470.0
    assert r["speed"]["max_abs_error_kmh"] == pytest.approx(3.6)
    assert r["speed"]["max_envelope_ratio"] == pytest.approx(3.6 / allowed)  # 1.0317...
    assert r["speed"]["pass"] is False
    assert r["pass"] is False
    # every one of the 101 cycles (10 ms each) is outside
    assert r["speed"]["time_outside_s"] == pytest.approx(101 * 0.01)


def test_speed_5_3_1_2_error_within_envelope_passes_with_no_time_outside():
    # 20 km/h true, error −1.8 km/h = −0.5 m/s; allowed 2 km/h -> ratio 0.9
    r = scoring.score_run(make_trace(v_mps=20.0 / 3.6, v_err_mps=-0.5), A, "s")
    assert r["speed"]["max_envelope_ratio"] == pytest.approx(1.8 / 2.0)
    assert r["speed"]["time_outside_s"] == 0.0
    assert r["speed"]["pass"] is True


def test_speed_5_3_1_2_time_outside_sums_durations_of_cycles_outside():
    tr = make_trace(n=100, v_mps=10.0)  # 36 km/h: allowed 2 + 6·10/470 km/h
    tr[f"{A}.v_est_mps"] = tr[f"{A}.v_est_mps"].copy()
    tr[f"{A}.v_est_mps"][40:65] += 1.0  # 25 cycles, 3.6 km/h error each
    r = scoring.score_run(tr, A, "s")
    assert r["speed"]["time_outside_s"] == pytest.approx(25 * 0.01)
    assert r["speed"]["max_envelope_ratio"] == pytest.approx(3.6 / (2.0 + 6.0 * 10.0 / 470.0))


def test_speed_interval_containment_is_reported_but_not_pass_gating():
    tr = make_trace()
    tr[f"{A}.v_max_mps"] = tr[f"{A}.v_max_mps"].copy()
    tr[f"{A}.v_max_mps"][:10] = 9.0  # v_true 10 above v_max in 10 of 101 cycles
    r = scoring.score_run(tr, A, "s")
    assert r["speed"]["interval_containment"] == pytest.approx(91 / 101)
    assert r["speed"]["pass"] is True


# --------------------------------------------------------------- §5.3.1.1 distance


def test_distance_5_3_1_1_constant_offset_gives_hand_computed_ratio():
    # error 6 m at s = 0.1 m: allowed 5 + 0.05·0.1 = 5.005 m -> ratio 6/5.005
    r = scoring.score_run(make_trace(d_err_m=6.0, half_m=7.0), A, "s")
    assert r["distance"]["max_abs_error_m"] == pytest.approx(6.0)
    assert r["distance"]["max_envelope_ratio"] == pytest.approx(6.0 / 5.005)
    assert r["distance"]["final_error_m"] == pytest.approx(6.0)
    assert r["distance"]["pass"] is False
    assert r["interval"]["containment"] == 1.0


def test_interval_containment_5_3_1_1_counts_a_single_cycle_outside():
    tr = make_trace(n=200)
    tr[f"{A}.d_max_m"] = tr[f"{A}.d_max_m"].copy()
    tr[f"{A}.d_max_m"][123] = tr["s_true_m"][123] - 0.001  # true position above d_max
    r = scoring.score_run(tr, A, "s")
    assert r["interval"]["containment"] == pytest.approx(199 / 200)
    assert r["interval"]["pass"] is False
    assert r["pass"] is False
    assert r["distance"]["pass"] is True


def test_interval_halfwidth_ratio_5_3_1_1_hand_computed():
    # half-width 3 m (upper) / 4 m (lower) at s = 0.1 m: 4/5.005
    tr = make_trace()
    tr[f"{A}.d_min_m"] = tr[f"{A}.d_est_m"] - 4.0
    tr[f"{A}.d_max_m"] = tr[f"{A}.d_est_m"] + 3.0
    r = scoring.score_run(tr, A, "s")
    assert r["interval"]["max_halfwidth_ratio"] == pytest.approx(4.0 / 5.005)
    assert r["interval"]["pass"] is True
    tr[f"{A}.d_min_m"] = tr[f"{A}.d_est_m"] - 5.1
    assert scoring.score_run(tr, A, "s")["interval"]["pass"] is False


def test_distance_5_3_1_1_s_is_absolute_path_errors_signed_positions_when_reversing():
    # forward 100 m then back 40 m: s_true 60 m, path 140 m; estimate 2 m short
    n = 140
    t = np.arange(1, n + 1) * 1.0
    path = np.arange(1, n + 1) * 1.0
    s_true = np.where(path <= 100, path, 200 - path)
    tr = make_trace(n=n)
    tr.update({"t_s": t, "s_true_m": s_true, "path_true_m": path,
               f"{A}.d_est_m": s_true - 2.0, f"{A}.d_min_m": s_true - 5.0,
               f"{A}.d_max_m": s_true + 1.0})
    r = scoring.score_run(tr, A, "rev")
    # worst ratio at the first cycle: 2 / (5 + 0.05·1)
    assert r["distance"]["max_envelope_ratio"] == pytest.approx(2.0 / 5.05)
    assert r["distance"]["final_error_m"] == pytest.approx(-2.0)
    # half-width 3 m around the estimate, worst at path 1 m
    assert r["interval"]["max_halfwidth_ratio"] == pytest.approx(3.0 / 5.05)
    assert r["distance_m"] == pytest.approx(140.0)


def test_reset_index_5_3_1_1_resets_s_and_distances_at_a_balise():
    # 10 m/s for 2 s; the estimate drifts 1 % (0.1 m/s) from the start; a balise at
    # cycle 100 (t = 1.01 s) resets the interval.
    n = 200
    tr = make_trace(n=n, v_mps=10.0)
    t = tr["t_s"]
    drift = 0.1 * t
    tr[f"{A}.d_est_m"] = tr["s_true_m"] + drift
    tr[f"{A}.d_min_m"] = tr[f"{A}.d_est_m"] - 1.0
    tr[f"{A}.d_max_m"] = tr[f"{A}.d_est_m"] + 1.0
    tr[f"{A}.reset_index"] = np.array([100])
    rel = scoring.distance_since_reset(tr, A)
    assert rel["s"][100] == 0.0
    assert rel["s"][150] == pytest.approx(5.0)  # 50 cycles × 10 m/s × 10 ms
    assert rel["d_true"][150] == pytest.approx(5.0)
    assert rel["d_est"][150] == pytest.approx(5.0 + 0.1 * 0.5)
    assert rel["s"][99] == pytest.approx(10.0 * 1.0)  # before the reset: from the start
    r = scoring.score_run(tr, A, "balise")
    # error at the end since the reset: 0.1 m/s × 0.99 s
    assert r["distance"]["final_error_m"] == pytest.approx(0.1 * 0.99)
    # worst error is just before the reset: 0.1 × 1.0 m at s = 10 m -> 0.1/5.5
    assert r["distance"]["max_abs_error_m"] == pytest.approx(0.1)
    assert r["distance"]["max_envelope_ratio"] == pytest.approx(0.1 / 5.5)


def test_reset_index_5_3_1_1_envelope_restarts_from_5_m_after_reset():
    # an error of 6 m is within the envelope at s = 100 m (10 m), outside after a reset
    # if it persists relative to the reset point
    n = 101
    tr = make_trace(n=n, v_mps=10.0)
    tr.update({"t_s": np.arange(1, n + 1) * 1.0, "s_true_m": np.arange(n) * 10.0,
               "path_true_m": np.arange(n) * 10.0})
    est = tr["s_true_m"] + np.where(np.arange(n) >= 10, 6.0, 0.0)
    tr[f"{A}.d_est_m"], tr[f"{A}.d_min_m"], tr[f"{A}.d_max_m"] = est, est - 1, est + 1
    r0 = scoring.score_run(tr, A, "x")
    assert r0["distance"]["max_envelope_ratio"] == pytest.approx(6.0 / (5 + 0.05 * 100))
    tr[f"{A}.reset_index"] = [50]  # error no longer counted after the reset
    r1 = scoring.score_run(tr, A, "x")
    assert r1["distance"]["final_error_m"] == pytest.approx(0.0)
    tr[f"{A}.reset_index"] = [5]  # reset before the 6 m step: 6 m at s = 50 m
    r2 = scoring.score_run(tr, A, "x")
    assert r2["distance"]["max_envelope_ratio"] == pytest.approx(6.0 / (5 + 0.05 * 50))


def test_reset_index_out_of_range_is_rejected_with_the_key():
    tr = make_trace(n=10)
    tr[f"{A}.reset_index"] = [10]
    with pytest.raises(ValueError, match="reset_index"):
        scoring.score_run(tr, A, "x")


# --------------------------------------------------------------- §5.3.1.3 age


def test_age_5_3_1_3_must_be_below_1_s():
    assert scoring.score_run(make_trace(age_s=0.99), A, "s")["age"]["pass"] is True
    r = scoring.score_run(make_trace(age_s=1.0), A, "s")
    assert r["age"]["max_age_s"] == 1.0
    assert r["age"]["pass"] is False and r["pass"] is False


# --------------------------------------------------------------- NaN never passes


@pytest.mark.parametrize("key,section,figure", [
    ("v_est_mps", "speed", "max_envelope_ratio"),
    ("d_est_m", "distance", "max_envelope_ratio"),
    ("d_min_m", "interval", "max_halfwidth_ratio"),
    ("d_max_m", "interval", "max_halfwidth_ratio"),
    ("age_s", "age", "max_age_s"),
])
def test_nan_in_an_estimate_fails_the_figure(key, section, figure):
    tr = make_trace()
    tr[f"{A}.{key}"] = tr[f"{A}.{key}"].copy()
    tr[f"{A}.{key}"][37] = np.nan
    r = scoring.score_run(tr, A, "nan")
    assert r[section][figure] is None
    assert r[section]["pass"] is False
    assert r["pass"] is False
    json.dumps(r, allow_nan=False)  # no NaN in the output


def test_nan_speed_counts_as_time_outside_and_inf_also_fails():
    tr = make_trace()
    tr[f"{A}.v_est_mps"] = tr[f"{A}.v_est_mps"].copy()
    tr[f"{A}.v_est_mps"][5] = np.nan
    tr[f"{A}.v_est_mps"][6] = np.inf
    r = scoring.score_run(tr, A, "nan")
    assert r["speed"]["time_outside_s"] == pytest.approx(0.02)
    assert r["speed"]["max_abs_error_kmh"] is None
    assert r["speed"]["pass"] is False


def test_nan_in_distance_bounds_counts_as_not_contained():
    tr = make_trace()
    tr[f"{A}.d_min_m"] = tr[f"{A}.d_min_m"].copy()
    tr[f"{A}.d_min_m"][0] = np.nan
    r = scoring.score_run(tr, A, "nan")
    assert r["interval"]["containment"] == pytest.approx(100 / 101)
    assert r["interval"]["pass"] is False


def test_nan_final_distance_error_is_null():
    tr = make_trace()
    tr[f"{A}.d_est_m"] = tr[f"{A}.d_est_m"].copy()
    tr[f"{A}.d_est_m"][-1] = np.nan
    r = scoring.score_run(tr, A, "nan")
    assert r["distance"]["final_error_m"] is None


def test_empty_trace_fails_and_is_json_safe():
    tr = {k: np.zeros(0) for k in make_trace()}
    r = scoring.score_run(tr, A, "empty")
    assert r["pass"] is False
    json.dumps(r, allow_nan=False)


def test_bad_trace_is_rejected_naming_the_key():
    tr = make_trace()
    del tr[f"{A}.age_s"]
    with pytest.raises(ValueError, match=r"algo\.age_s"):
        scoring.score_run(tr, A, "x")
    tr = make_trace()
    tr[f"{A}.v_min_mps"] = tr[f"{A}.v_min_mps"][:-1]
    with pytest.raises(ValueError, match=r"algo\.v_min_mps"):
        scoring.score_run(tr, A, "x")


# --------------------------------------------------------------- messages and summaries


def test_failure_message_names_value_limit_and_clause():
    assert (scoring.failure_message("speed.max_envelope_ratio", 1.37)
            == "speed envelope ratio 1.37 > 1 (SUBSET-041 §5.3.1.2)")
    msg = scoring.failure_message("interval.containment", 0.99995)
    assert "0.99995" in msg and "§5.3.1.1" in msg
    assert "not computable" in scoring.failure_message("age.max_age_s", None)


def test_summarise_statistics_per_figure_and_algorithm_with_worst_runs():
    results = []
    for i, err in enumerate([0.0, 0.5, 1.0, 2.0]):  # speed errors in m/s at 36 km/h
        r = scoring.score_run(make_trace(v_err_mps=err), A, f"run{i}")
        r["run"] = f"id{i}"
        results.append(r)
    nan_tr = make_trace()
    nan_tr[f"{A}.v_est_mps"] = np.full(101, np.nan)
    results.append({**scoring.score_run(nan_tr, A, "runnan"), "run": "idnan"})
    other_tr = {k.replace(f"{A}.", "other."): v for k, v in make_trace().items()}
    other = scoring.score_run(other_tr, "other", "run0")
    results.append(other)
    s = scoring.summarise(results)
    json.dumps(s, allow_nan=False)
    assert s["records"] == 6
    assert s["algorithms"][A] == {"records": 5, "passed": 2, "failed": 3}
    st = s["figures"]["speed.max_envelope_ratio"][A]
    allowed = 2.0 + 6.0 * 10.0 / 470.0
    assert st["n"] == 5 and st["not_computable"] == 1 and st["failed"] == 3
    assert st["min"] == pytest.approx(0.0)
    assert st["max"] == pytest.approx(7.2 / allowed)
    assert st["p50"] == pytest.approx((1.8 + 3.6) / 2 / allowed)
    assert [w["run"] for w in st["worst"][:3]] == ["idnan", "id3", "id2"]
    assert s["figures"]["speed.max_envelope_ratio"]["other"]["n"] == 1
    assert s["clauses"]["SUBSET-041 §5.3.1.2"][A]["failed"] == 3
    assert s["clauses"]["SUBSET-041 §5.3.1.1"][A]["failed"] == 0
    assert s["figures"]["speed.max_abs_error_kmh"][A]["failed"] is None


# ------------------------------------------------- power-up: no speed measurement yet


def _with_init(n_init, n=101, v_mps=50.0):
    """Constant 50 m/s; the firmware's first n_init reports say "no speed measurement
    since power-up" (mode bit 0x80) and give v_est = 0 with a wide interval."""
    tr = make_trace(n=n, v_mps=v_mps)
    mode = np.zeros(n, dtype=np.int64)
    mode[:n_init] = 0x80
    tr[f"{A}.mode"] = mode
    tr[f"{A}.v_est_mps"][:n_init] = 0.0
    tr[f"{A}.v_min_mps"][:n_init] = -150.0
    tr[f"{A}.v_max_mps"][:n_init] = 150.0
    return tr


def test_power_up_cycles_without_measurement_are_left_out_of_the_speed_figures():
    r = scoring.score_run(_with_init(3), A, "s")
    assert r["speed"]["max_abs_error_kmh"] == pytest.approx(0.0)
    assert r["speed"]["time_outside_s"] == 0.0
    assert r["age"]["init_s"] == pytest.approx(3 * T)
    # the initialisation counts as an age: 0.03 s, below the 0.05 s reports' age here
    assert r["age"]["max_age_s"] == pytest.approx(0.05)
    assert r["pass"] is True


def test_initialisation_longer_than_1_s_fails_the_age_clause_5_3_1_3():
    r = scoring.score_run(_with_init(120, n=300), A, "s")
    assert r["age"]["init_s"] == pytest.approx(1.2)
    assert r["age"]["max_age_s"] == pytest.approx(1.2)
    assert r["age"]["pass"] is False and r["pass"] is False


def test_no_motion_data_after_a_measurement_is_not_initialisation():
    tr = _with_init(0)
    tr[f"{A}.mode"][10:13] = 0x80           # not leading: scored like any cycle
    tr[f"{A}.v_est_mps"][10:13] = 0.0
    r = scoring.score_run(tr, A, "s")
    assert r["age"]["init_s"] == 0.0
    assert r["speed"]["max_abs_error_kmh"] == pytest.approx(50.0 * 3.6)
    assert r["speed"]["time_outside_s"] == pytest.approx(3 * T)


def test_distance_interval_is_scored_in_the_initialisation_too():
    tr = _with_init(3)
    tr[f"{A}.d_max_m"][1] = tr["s_true_m"][1] - 0.1  # truth above the interval once
    r = scoring.score_run(tr, A, "s")
    assert r["interval"]["containment"] == pytest.approx(100 / 101)
    assert r["interval"]["pass"] is False


# --------------------------------------------------------------- scoring in chunks
# (issue #9: the harness reads a long run CHUNK rows at a time; the figures must be the
# hand-computed ones whatever the chunk boundaries, including a reset, the power-up
# cycles and a non-finite value that fall across them)


@pytest.mark.parametrize("chunk", [1, 7, 100, 1 << 16])
def test_chunked_scoring_gives_the_hand_computed_figures_across_chunk_boundaries(
        monkeypatch, chunk):
    monkeypatch.setattr(scoring, "CHUNK", chunk)
    # balise reset at cycle 100 (see test_reset_index_5_3_1_1_...): 1 % drift from the start
    tr = make_trace(n=200, v_mps=10.0)
    drift = 0.1 * tr["t_s"]
    tr[f"{A}.d_est_m"] = tr["s_true_m"] + drift
    tr[f"{A}.d_min_m"] = tr[f"{A}.d_est_m"] - 1.0
    tr[f"{A}.d_max_m"] = tr[f"{A}.d_est_m"] + 1.0
    tr[f"{A}.reset_index"] = np.array([100])
    r = scoring.score_run(tr, A, "balise")
    assert r["distance"]["final_error_m"] == pytest.approx(0.1 * 0.99)
    assert r["distance"]["max_abs_error_m"] == pytest.approx(0.1)
    assert r["distance"]["max_envelope_ratio"] == pytest.approx(0.1 / 5.5)
    assert r["duration_s"] == pytest.approx(200 * T)
    assert r["interval"]["containment"] == 1.0
    # 10 power-up cycles (no motion data), then 3 cycles 2 m/s (7.2 km/h) off among 300,
    # at 180 km/h where 2 + 150·10/470 = 5.19 km/h is allowed; the interval is ±0.5 m/s
    tr = _with_init(10, n=300)
    for k in ("v_est_mps", "v_min_mps", "v_max_mps"):
        tr[f"{A}.{k}"][150:153] += 2.0
    r = scoring.score_run(tr, A, "init")
    assert r["age"]["init_s"] == pytest.approx(10 * T)
    assert r["speed"]["max_abs_error_kmh"] == pytest.approx(7.2)
    assert r["speed"]["max_envelope_ratio"] == pytest.approx(7.2 / (2 + 150 * 10 / 470))
    assert r["speed"]["time_outside_s"] == pytest.approx(3 * T)
    assert r["speed"]["interval_containment"] == pytest.approx(287 / 290)
    # one NaN report late in the run: its figures are not computable, the run fails
    tr = make_trace(n=150)
    tr[f"{A}.d_est_m"][140] = np.nan
    r = scoring.score_run(tr, A, "nan")
    assert r["distance"]["max_abs_error_m"] is None and r["pass"] is False
    assert r["interval"]["max_halfwidth_ratio"] is None
    assert r["speed"]["max_abs_error_kmh"] == 0.0  # the speed figures are untouched
    # time going backwards across a boundary is refused
    tr = make_trace(n=50)
    tr["t_s"][20] = tr["t_s"][19]
    with pytest.raises(ValueError, match="strictly increasing"):
        scoring.score_run(tr, A, "t")
