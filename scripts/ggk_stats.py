"""The t-intervals of the figure scripts (plot-arm, plot-khepera): one copy of the table and the rule;
the equivalence rule, and splice, which replaces a generated table's block in a report (the three
verdict scripts share it).

The C++ side (validation/statistics.h, `ggk compare`) is the reference; these scripts judge
claims that need per-run files ggk compare does not read (trajectories, probes)."""
import json
import math
import os
import subprocess
import sys

# Two-sided 95% Student t quantiles for df = 1..30; beyond, the normal 1.96.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060,
       2.056, 2.052, 2.048, 2.045, 2.042]


def mean_ci(x):
    """(mean, 95% half-width, n); the half-width is NaN for fewer than two values."""
    n = len(x)
    if n == 0:
        return float("nan"), float("nan"), 0
    m = sum(x) / n
    if n < 2:
        return m, float("nan"), n
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (n - 1))
    t = T95[n - 2] if n - 1 <= len(T95) else 1.96
    return m, t * sd / math.sqrt(n), n


Z95 = 1.959963984540054


def wilson(k, n):
    """(low, high) of the 95% Wilson score interval for k successes in n trials."""
    if n < 1 or not 0 <= k <= n:
        raise ValueError(f"wilson: {k} of {n} is not a proportion")
    p = k / n
    z2 = Z95 * Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def equivalence(low, high, band_low, band_high):
    """The equivalence rule of validation/statistics.h (EquivalenceVerdict): "reproduced" when the
    interval [low, high] lies inside the band, "not reproduced" when they do not overlap,
    "inconclusive" otherwise; with a 95% interval, two one-sided tests (TOST) at 0.025 each."""
    if not (low <= high and band_low <= band_high):
        raise ValueError(f"equivalence: [{low}, {high}] in [{band_low}, {band_high}]")
    if low >= band_low and high <= band_high:
        return "reproduced"
    if high < band_low or low > band_high:
        return "not reproduced"
    return "inconclusive"


def _fail(message):
    print(f"{os.path.basename(sys.argv[0])}: {message}", file=sys.stderr)
    sys.exit(2)


def splice(reports, sections):
    """Replaces each section's block in the reports that have it; a section no report has fails."""
    texts = {}
    for report in reports:
        try:
            with open(report) as f:
                texts[report] = f.read()
        except OSError as e:
            _fail(f"{report}: cannot read ({e.strerror})")
    for name, table in sections.items():
        begin, end = f"<!-- verdicts:{name} -->", f"<!-- /verdicts:{name} -->"
        found = False
        for report, text in texts.items():
            i, j = text.find(begin), text.find(end)
            if i < 0 or j < i:
                continue
            texts[report] = text[:i + len(begin)] + "\n" + table + text[j:]
            found = True
        if not found:
            _fail(f"{', '.join(reports)}: no block {begin} ... {end}")
    for report, text in texts.items():
        temporary = report + ".tmp"
        with open(temporary, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, report)


def combine(verdicts):
    """Several verdicts into one: all reproduced: reproduced; any not reproduced: not reproduced;
    otherwise (or none at all) inconclusive."""
    if verdicts and all(v == "reproduced" for v in verdicts):
        return "reproduced"
    if any(v == "not reproduced" for v in verdicts):
        return "not reproduced"
    return "inconclusive"


def compare(ggk, table, a, b, metric, expect=None, goal=None, pool=False, margin=None, metric_b=None):
    """The rows of `ggk compare TABLE --a A --b B --metric METRIC ... --json`: the one statistics
    implementation (validation/statistics.h) behind every paired verdict of the scripts."""
    command = [ggk, "compare", table, "--a", a, "--b", b, "--metric", metric, "--json"]
    if goal:
        command += ["--goal", goal]
    if metric_b:
        command += ["--metric-b", metric_b]
    if pool:
        command.append("--pool")
    if expect:
        command += ["--expect", expect]
    if margin:
        command += ["--margin", margin]
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        _fail(f"{' '.join(command)}: {run.stderr.strip()}")
    return json.loads(run.stdout)["rows"]


def interval(row, spec=".3g"):
    """A ggk compare row's difference and 95% interval in the number format `spec`, or its exact
    statement when the differences are one number."""
    if row.get("constant"):
        return f"{row['difference']:+{spec}} ({row['statement']})"
    return f"{row['difference']:+{spec}} [{row['low']:{spec}}, {row['high']:{spec}}]"
