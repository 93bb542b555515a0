"""Numbers of the transient pages computed from the run folders' series.

Resolution sensitivity of a solver (one number per scene): the two finest completed resolutions
dx1 < dx2, the coarser gauge series interpolated linearly onto the finer one's samples where
both exist,
    S = sqrt(mean over every gauge and common sample of (eta_dx1 - eta_dx2)^2) / max |eta_dx1|,
the maximum taken over every gauge and sample of the finer run; per gauge the same with that
gauge's samples and maximum."""
import numpy as np


def common_samples(t1, e1, t2, e2):
    """e1 and e2 (interpolated onto t1) where both are finite and t1 lies within t2's range."""
    ok2 = np.isfinite(e2)
    if ok2.sum() < 2:
        return np.array([]), np.array([])
    e2i = np.interp(t1, t2[ok2], e2[ok2], left=np.nan, right=np.nan)
    ok = np.isfinite(e1) & np.isfinite(e2i)
    return e1[ok], e2i[ok]


def resolution_sensitivity(fine, coarse, gauges):
    """fine, coarse: gauge series dicts (read_series). Returns (S, {gauge: S_g}) or (None, {})."""
    diffs, peaks, per_gauge = [], [], {}
    for g in gauges:
        if g not in fine or g not in coarse:
            continue
        a, b = common_samples(fine["time_s"], fine[g], coarse["time_s"], coarse[g])
        if len(a) == 0:
            continue
        peak = np.max(np.abs(a))
        rms = float(np.sqrt(np.mean((a - b) ** 2)))
        per_gauge[g] = rms / peak if peak > 0 else None
        diffs.append(a - b)
        peaks.append(peak)
    if not diffs or max(peaks) <= 0:
        return None, per_gauge
    d = np.concatenate(diffs)
    return float(np.sqrt(np.mean(d ** 2)) / max(peaks)), per_gauge
