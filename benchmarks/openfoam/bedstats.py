"""Bubbling-bed statistics with the definitions of ktgf's harness/src/run/bubbling_common.cpp, so the
OpenFOAM peer run (postprocess.py) and a ktgf tfm_bubbling_bed run (compare.py) are reduced alike.
Pure Python (no numpy on the benchmark machine)."""
import cmath
import math

LEVEL_ALPHA = 0.1        # bubbling_common.cpp add_shared_defaults: bed_level_alpha
SOLIDS_FRACTION = 0.95   # bubbling_common.cpp kSolidsFractionOfBed
BATCHES = 20             # stats.hpp batch_means_sem default
WINDOWS = 5              # sub-windows taken as independent runs for the scatter of a statistic


def bed_height_level(rows, dy, level=LEVEL_ALPHA):
    """Highest y where the row means cross `level` going up, linear between row centres
    (bubbling_common.cpp bed_height)."""
    ny = len(rows)
    for j in range(ny - 1, -1, -1):
        a = rows[j]
        if a >= level:
            if j + 1 == ny:
                return ny * dy
            an = rows[j + 1]
            return (j + 0.5 + (a - level) / (a - an)) * dy
    return 0.0


def bed_height_solids_fraction(rows, dy, fraction=SOLIDS_FRACTION):
    """Height below which `fraction` of the solids lie, solids uniform within a row
    (bubbling_common.cpp bed_height_solids_fraction)."""
    total = sum(rows)
    if not total > 0:
        return 0.0
    target = fraction * total
    acc = 0.0
    for j, a in enumerate(rows):
        if a > 0 and acc + a >= target:
            return (j + (target - acc) / a) * dy
        acc += a
    return len(rows) * dy


def mean_std(xs):
    n = len(xs)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(xs) / n
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / max(n - 1, 1))


def batch_means_sem(xs, batches=BATCHES):
    """Standard error of the mean from equal batches (stats.cpp batch_means_sem)."""
    batches = min(batches, len(xs) // 2)
    if batches < 2:
        return 0.0
    ln = len(xs) // batches
    b = [sum(xs[i * ln:(i + 1) * ln]) / ln for i in range(batches)]
    return mean_std(b)[1] / math.sqrt(batches)


def dominant_frequency(xs, dt):
    """Periodogram peak [Hz] of a series sampled every dt (stats.cpp dominant_frequency), by a DFT."""
    n = len(xs)
    if n < 4 or not dt > 0:
        return 0.0
    m = sum(xs) / n
    d = [x - m for x in xs]
    best, kbest = 0.0, 0
    for k in range(1, n // 2 + 1):
        w = -2j * math.pi * k / n
        p = abs(sum(v * cmath.exp(w * i) for i, v in enumerate(d))) ** 2
        if p > best:
            best, kbest = p, k
    return kbest / (n * dt) if best > 0 else 0.0


def window_scatter(xs, stat, windows=WINDOWS):
    """The scatter of `stat` over the whole series estimated from `windows` consecutive sub-windows
    taken as independent runs: std of the window values / sqrt(windows)."""
    ln = len(xs) // windows
    if ln < 2:
        return float("nan")
    vals = [stat(xs[i * ln:(i + 1) * ln]) for i in range(windows)]
    return mean_std(vals)[1] / math.sqrt(windows)


def series_summary(xs, dt):
    """mean, std, batch-means uncertainty of the mean, window scatter of the std, and (for dt) the
    dominant frequency with its resolution."""
    m, s = mean_std(xs)
    out = {"mean": m, "std": s, "uncertainty_of_mean": batch_means_sem(xs),
           "std_scatter": window_scatter(xs, lambda w: mean_std(w)[1]), "samples": len(xs)}
    if dt:
        thin = max(1, len(xs) // 2000)  # the DFT is O(n^2) in pure Python
        out["dominant_frequency_hz"] = dominant_frequency(xs[::thin], dt * thin)
        out["frequency_resolution_hz"] = 1.0 / (len(xs) * dt) if xs else float("nan")
    return out
