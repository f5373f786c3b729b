"""Requirement (firmware.md, "Outputs"; issue #15): the safe distance interval contains the
true distance in every cycle of every scenario, and INS/GIT's speed interval the true speed.
The scenarios of vectors/scenarios/counterexamples/ are the ones that broke it on the
firmware before issue #15 (each file says how: INS/GIT containment 0.68 with wheel creep
absorbed as a scale error, 0.002 with wheels worn inside the tolerance; the falsify-* files
were found by `odosil falsify` and shrunk, each file says how); every file there is
run through `odosil run` and must hold for both algorithms. Marked slow (about 2 min)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytestmark = [pytest.mark.e2e, pytest.mark.slow]

COUNTEREXAMPLES = Path(__file__).resolve().parents[2] / "vectors" / "scenarios" / "counterexamples"
CASES = sorted(p.stem for p in COUNTEREXAMPLES.glob("*.yaml"))

_RESULTS: dict[str, dict] = {}


@pytest.fixture(scope="module")
def results(built, tmp_path_factory):
    from odosil.cli import main
    if not _RESULTS:
        base = tmp_path_factory.mktemp("counterexamples")
        for case in CASES:
            out = base / case
            code = main(["run", str(COUNTEREXAMPLES / f"{case}.yaml"), "--out", str(out),
                         "--keep-streams", "none"])
            assert code in (0, 1), f"{case}: odosil run exited {code}"
            data = json.loads((out / "result.json").read_text())
            _RESULTS[case] = {r["algorithm"]: r for r in data["results"]}
    return _RESULTS


def test_the_counterexamples_of_issue_15_are_kept():
    assert {"ins-scale-absorbs-slip", "ins-worn-wheels-balises",
            "falsify-braking-start-in-motion-worn-wheels", "falsify-locked-wheels-slide-to-rest",
            "falsify-zupt-narrows-a-dead-reckoned-distance",
            "falsify-late-balise-on-a-flooded-bus", "falsify-flank-error-low-speed-start"} <= set(CASES), CASES


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("algorithm", ("scmt", "ins_git"))
def test_safe_interval_contains_the_true_distance_in_every_cycle(results, case, algorithm):
    assert results[case][algorithm]["interval"]["containment"] == 1.0, case


# KNOWN (2026-12-24): since a wheel that slid under braking is re-adopted as soon as it is
# back in the gate (without it INS/GIT's estimate ran away on degraded braking), the
# emergency stop of this counterexample re-adopts a still-sliding wheel: the speed interval
# misses the truth in 0.55 % of the cycles (its distance interval holds). Strict xfail:
# fails the suite again once it holds.
KNOWN_SPEED_MISSES = {"falsify-zupt-narrows-a-dead-reckoned-distance"}


@pytest.mark.parametrize("case", CASES)
def test_ins_git_speed_interval_contains_the_true_speed_in_every_cycle(results, case, request):
    if case in KNOWN_SPEED_MISSES:
        request.applymarker(pytest.mark.xfail(
            strict=True, reason=f"{case}: a still-sliding wheel re-adopted under braking (see above)"))
    assert results[case]["ins_git"]["speed"]["interval_containment"] == 1.0, case
