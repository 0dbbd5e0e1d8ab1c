#!/usr/bin/python3
"""Plot of the study `fem-convergence`: the deal.II ladders.

    postprocess/plot_fem_convergence.py RESULTS_DIR

reads RESULTS_DIR/summary.json and writes RESULTS_DIR/plots/convergence.{png,pdf}: the straight
channel's errors against the exact parabola (at round-off: Q2 holds a parabola exactly) and the
contraction's flow-rate and probe differences to the finest mesh, against the unknowns, log-log.
"""
import os
import sys

from plotting import plt, save
import rbc_results


def main(results):
    data = rbc_results.load(results)
    summary = data.summary
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    straight = summary["straight"]["levels"]
    n = [level["solver"]["unknowns"] for level in straight]
    axes[0].loglog(n, [level["max_velocity_error_over_U_max"] for level in straight], "o-", label="max |u - u_exact| / U_max")
    axes[0].loglog(n, [level["flow_rate_relative_error"] for level in straight], "s-", label="|Q - Q_exact| / Q_exact")
    axes[0].set_title("straight channel: deal.II against the exact parabola", fontsize=9)
    contraction = summary["contraction"]["levels"][:-1]  # the finest is the reference
    n = [level["solver"]["unknowns"] for level in contraction]
    axes[1].loglog(n, [level["flow_rate_difference_to_finest_relative"] for level in contraction], "o-",
                   label="|Q - Q_finest| / Q_finest")
    axes[1].loglog(n, [level["max_probe_difference_to_finest_over_U_throat"] for level in contraction], "s-",
                   label="max probe |u - u_finest| / U_throat")
    axes[1].set_title("contraction: deal.II against its finest mesh "
                      f"({summary['contraction']['levels'][-1]['solver']['unknowns']} unknowns)", fontsize=9)
    for axis in axes:
        axis.set_xlabel("unknowns")
        axis.set_ylabel("relative error")
        axis.grid(alpha=0.3, which="both")
        axis.legend(fontsize=7)
    save(figure, os.path.join(results, "plots"), "convergence")
    print(f"plots in {os.path.join(results, 'plots')}: convergence.png (and .pdf)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
