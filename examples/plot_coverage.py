#!/usr/bin/env python3
"""Plan a scenario with the placecover Python module and plot coverage against placements.

    PYTHONPATH=build/python /usr/bin/python3 examples/plot_coverage.py --out coverage.png

Left: coverage (%) against the number of placements in the final solution (bars: what each
placement adds), and as the progress callback reported it while planning (before redundant
placements are pruned). Right: the target points seen from above, coloured by the placement that
covers them first, with the chosen base poses (triangles, arrows: base x axis).
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import placecover as pc  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=str(ROOT / "scenarios/small_humanoid/scenario.yaml"))
    parser.add_argument("--seed", type=int, default=None, help="default: the scenario's")
    parser.add_argument("--threads", type=int, default=0, help="0: all cores")
    parser.add_argument("--out", default="coverage.png")
    args = parser.parse_args()

    scenario = pc.Scenario.load(args.scenario)
    reported = []  # (placements, coverage, seconds) after each partial solution

    def progress(solution):
        reported.append((len(solution.partial_solutions), solution.coverage, solution.total_s))
        print(f"placement {reported[-1][0]}: coverage {100 * solution.coverage:.1f} %", flush=True)

    sol = pc.plan(scenario, seed=args.seed, threads=args.threads, progress=progress)
    print(f"{scenario.name}: {len(sol.partial_solutions)} placements, coverage "
          f"{100 * sol.coverage:.1f} %, tool path {sol.path_length_m:.2f} m, {sol.total_s:.2f} s")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    placements = np.arange(1, len(sol.partial_solutions) + 1)
    total = [100 * p.covered_total / sol.target_count for p in sol.partial_solutions]
    left.bar(placements, np.diff([0] + total), color="tab:blue", alpha=0.35,
             label="added by the placement")
    left.plot(np.r_[0, placements], np.r_[0, total], "o-", color="tab:blue",
              label="coverage (final solution)")
    left.plot([n for n, _, _ in reported], [100 * c for _, c, _ in reported], "x", color="tab:red",
              ms=9, label="reported while planning")
    left.set(xlabel="placements", ylabel="coverage [%]", ylim=(0, 105),
             title=f"{scenario.name}, seed {sol.config['seed']}")
    left.xaxis.get_major_locator().set_params(integer=True)
    left.grid(alpha=0.3)
    left.legend(loc="center right")

    points = sol.target_points
    first = np.zeros(len(points), dtype=int)  # 1-based placement covering a point first, 0: none
    for k, part in reversed(list(enumerate(sol.partial_solutions))):
        first[part.covered_points] = k + 1
    right.scatter(points[first == 0, 0], points[first == 0, 1], c="lightgray", s=12,
                  label="not covered")
    cmap = plt.get_cmap("viridis", max(1, len(placements)))
    scatter = right.scatter(points[first > 0, 0], points[first > 0, 1], c=first[first > 0],
                            cmap=cmap, vmin=0.5, vmax=len(placements) + 0.5, s=14)
    for k, part in enumerate(sol.partial_solutions):
        x, y, yaw = part.base_xyyaw
        right.plot(x, y, "^", color=cmap(k), mec="k", ms=10)
        right.annotate(f"{k + 1}", (x, y), textcoords="offset points", xytext=(7, 5))
        right.arrow(x, y, 0.1 * np.cos(yaw), 0.1 * np.sin(yaw), color="k", width=0.004)
    if len(placements):
        fig.colorbar(scatter, ax=right, ticks=placements, label="first covering placement")
    right.set(xlabel="x [m]", ylabel="y [m]", title="targets (top view) and base poses")
    right.set_aspect("equal", adjustable="datalim")
    right.legend(loc="upper right", fontsize="small")

    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
