"""Success against each episode difficulty measure (scripts/plot_results --by-difficulty).

The measures are the last four columns of a bench's episodes.csv (geometry/episode_difficulty.h):
each method's success rate against each, in bins of equal episode counts that every method
shares (quantiles of the measure over the suite's episodes, ties kept in one bin).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Per-method line colours (plot_results takes them for its plots too).
COLORS = ["#1d3557", "#e76f51", "#9b5de5", "#2a9d8f", "#f4a261", "#457b9d"]

# episodes.csv's difficulty columns: (column, axis label).
DIFFICULTY_MEASURES = [
    ("obstacles_per_100m", "obstacles near the straight line per 100 m of it"),
    ("reference_over_straight", "reference path length / straight line"),
    ("blocked_fraction", "fraction of the straight line blocked (UAV radius)"),
    ("speed_over_uav", "fastest moving obstacle's speed / UAV speed limit"),
]


def difficulty_bins(values, count=6):
    """Edges of up to `count` bins of equal episode counts (ties kept in one bin)."""
    edges = np.unique(np.quantile(values, np.linspace(0, 1, count + 1)))
    return edges if len(edges) > 1 else np.array([edges[0], edges[0]])


def read_difficulty(bench_dir):
    """{method: [(measures dict, success)]} from episodes.csv (seeds pooled); None without the
    difficulty columns (a bench of older code)."""
    per_method = {}
    with open(os.path.join(bench_dir, "episodes.csv")) as f:
        reader = csv.DictReader(f)
        if not all(m in (reader.fieldnames or []) for m, _ in DIFFICULTY_MEASURES):
            return None
        for row in reader:
            method = row["method"].split("@seed")[0]
            measures = {m: float(row[m]) for m, _ in DIFFICULTY_MEASURES}
            per_method.setdefault(method, []).append((measures, row["outcome"] == "success"))
    return per_method


def plot_success_by_measure(ax, per_method, measure, label):
    """One measure on one axis: every method's success per bin (NaN values left out)."""
    pooled = [m[measure] for rows in per_method.values() for m, _ in rows if np.isfinite(m[measure])]
    if not pooled:
        ax.set_title(f"{label}: no values", fontsize=9)
        return
    edges = difficulty_bins(np.array(pooled))
    for k, (method, rows) in enumerate(per_method.items()):
        values = np.array([m[measure] for m, _ in rows])
        ok = np.array([s for _, s in rows])
        keep = np.isfinite(values)
        values, ok = values[keep], ok[keep]
        # Bin b holds edges[b] <= x < edges[b + 1] (the last bin includes its upper edge).
        index = np.clip(np.searchsorted(edges, values, side="right") - 1, 0, len(edges) - 2)
        xs, rates = [], []
        for b in range(len(edges) - 1):
            hits = ok[index == b]
            if len(hits):
                xs.append(values[index == b].mean())
                rates.append(100 * hits.mean())
        ax.plot(xs, rates, marker="o", ms=4, label=f"{method} ({len(values)})",
                color=COLORS[k % len(COLORS)], ls="-" if k < len(COLORS) else "--")
    ax.set_xlabel(label)
    ax.set_ylabel("success (% of the bin's episodes)")
    ax.set_ylim(0, 105)
    ax.grid(alpha=0.3)


def plot_success_by_difficulty(bench_dir, docs, prefix):
    """success_by_<measure>.png for each measure and success_by_difficulty.png with all four."""
    per_method = read_difficulty(bench_dir)
    if per_method is None:
        sys.exit(f"plot_results: {bench_dir}/episodes.csv has no difficulty columns "
                 "(rerun the bench with this build)")
    if not per_method:
        return
    episodes = max(len(rows) for rows in per_method.values())
    note = f"up to {episodes} episodes a method, 6 equal-count bins"
    for measure, label in DIFFICULTY_MEASURES:
        fig, ax = plt.subplots(figsize=(9, 4.5))
        plot_success_by_measure(ax, per_method, measure, label)
        ax.set_title(f"success against {measure} ({note})", fontsize=10)
        ax.legend(fontsize=8, loc="lower left")
        fig.tight_layout()
        fig.savefig(os.path.join(docs, f"{prefix}success_by_{measure}.png"), dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(2, 2, figsize=(14, 9))
    for ax, (measure, label) in zip(axes.flat, DIFFICULTY_MEASURES):
        plot_success_by_measure(ax, per_method, measure, label)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=8)
    fig.suptitle(f"success against each difficulty measure ({note})", fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 0.96))
    fig.savefig(os.path.join(docs, f"{prefix}success_by_difficulty.png"), dpi=100)
    plt.close(fig)


