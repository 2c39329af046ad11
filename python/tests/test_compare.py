"""ggk compare's signed-rank test against scipy.stats.wilcoxon on the per-trial differences of a
small experiment: exact below 51 nonzero differences, the normal approximation (with scipy's tie
correction, no continuity correction) above."""
import csv
import json

import pytest

from conftest import run_ggk

scipy_stats = pytest.importorskip("scipy.stats")


def experiment(tmp_path, maze_path, trials, walks=6, length=150, sigma_b=1, kernels=6):
    config = tmp_path / f"c{trials}.json"
    config.write_text(json.dumps({
        "name": f"sr{trials}", "domain": f"maze:{maze_path}", "walks": walks, "length": length,
        "trials": trials, "seed": 3,
        "methods": [{"name": "GGK", "basis": "ggk", "sigma": [5], "kernels": [kernels]},
                    {"name": "OGK", "basis": "ogk", "sigma": [sigma_b], "kernels": [kernels]}]}))
    out = tmp_path / f"r{trials}"
    run_ggk("experiment", config, "--jobs", 2, "--out", out)
    return out


def differences(folder, metric):
    by = {}
    with open(folder / "trials.csv", newline="") as f:
        for r in csv.DictReader(f):
            by.setdefault(int(r["trial"]), {})[r["method"]] = float(r[metric])
    return [v["GGK"] - v["OGK"] for _, v in sorted(by.items())]


def signed_rank(folder, metric):
    out = json.loads(run_ggk("compare", folder, "--a", "GGK", "--b", "OGK", "--metric", metric, "--json"))
    return out["rows"][0]["signed_rank"]


def test_exact_signed_rank_matches_scipy(tmp_path, maze_path):
    # Enough samples that no two trials' MSE differences tie (scipy's exact path needs that).
    folder = experiment(tmp_path, maze_path, 20, walks=10, length=200, sigma_b=5, kernels=8)
    d = differences(folder, "mse")
    assert len(set(abs(x) for x in d)) == len(d) and 0.0 not in d  # no ties: scipy's exact path
    ours = signed_rank(folder, "mse")
    theirs = scipy_stats.wilcoxon(d, zero_method="wilcox", method="exact")
    assert ours["exact"] is True
    assert ours["n"] == 20
    # scipy's statistic is min(W+, W-) for the two-sided test.
    assert min(ours["w_plus"], 210 - ours["w_plus"]) == pytest.approx(theirs.statistic)
    assert ours["p_value"] == pytest.approx(theirs.pvalue, rel=1e-9)


@pytest.mark.parametrize("metric", ["mse", "fraction_optimal"])
def test_normal_approximation_matches_scipy(tmp_path, maze_path, metric):
    folder = experiment(tmp_path, maze_path, 80)
    d = differences(folder, metric)
    nonzero = [x for x in d if x != 0.0]
    ours = signed_rank(folder, metric)
    assert ours["n"] == len(nonzero)
    assert len(nonzero) > 50, f"{metric}: {len(nonzero)} nonzero differences, not the normal path"
    if metric == "fraction_optimal":
        assert len(set(abs(x) for x in nonzero)) < len(nonzero)  # ties: the correction is exercised
    theirs = scipy_stats.wilcoxon(nonzero, zero_method="wilcox", correction=False, method="approx")
    assert ours["exact"] is False
    # fraction_optimal ties heavily: the tie correction of the variance matters there.
    assert ours["p_value"] == pytest.approx(theirs.pvalue, rel=1e-9)
