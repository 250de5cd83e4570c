#!/usr/bin/python3
"""FE2 scaling on paper (docs/fe2.md, "Scaling on paper"): a cost model of an FE2 run, fitted to
this machine's measurements, that predicts the wall time and parallel efficiency of a large run.
A simulation, not a measurement.

    /usr/bin/python3 scripts/fe2_cost_model.py [--points 1e5] [--particles 1000] ... [--output PNG]

Per Newton iterate, every rank evaluates its points' RVEs, then the ranks solve together:

    T_iterate = max over ranks (DEM work of its points) / rate + T_solver + T_reductions

- DEM work of a point in DEM: particles x steps per increment (the tangent adds a share);
  rate: particle-steps per second of one core (measured, docs/performance.md and docs/fe2.md).
- Points come in cells (points per cell quadrature points), and deal.II/p4est partitions cells:
  a rank holds ceil(cells / ranks) cells at most, so the busiest rank carries
  ceil(cells / ranks) / (cells / ranks) times the mean (the partition's granularity).
- Adaptivity (a share f of the points in DEM, the others answered without DEM) clustered in a
  region of the component, distributed three ways: "by cells, equal counts" (today's partition:
  the busiest rank's points may all be in DEM), "by cells, weighted" (deal.II's cell weights:
  the DEM work spread over the ranks, still in whole cells) and "by points" (the RVE work spread
  over the ranks independently of the FE partition).
- T_solver, T_reductions: the macro solve and the collective reductions per iterate (stated
  assumptions: a parallel AMG-CG solve of the mesh's dofs, latency-bound at this size, and
  ~10 reductions of alpha log2(ranks)); both are far below the RVEs' seconds.
"""
import argparse
import math


def per_iterate(args, ranks, dem_share=1.0, distribution="by cells, equal counts"):
    cells = args.points / args.points_per_cell
    work_per_point = args.particles * args.steps * (1 + args.tangent_share) / args.rate
    if distribution == "by cells, equal counts":
        # the DEM points are clustered in a region: the busiest rank's cells all lie in it
        busiest_cells = min(math.ceil(cells / ranks), math.ceil(dem_share * cells))
        busiest = busiest_cells * args.points_per_cell * work_per_point
    elif distribution == "by cells, weighted":
        dem_cells = dem_share * cells
        busiest = math.ceil(dem_cells / ranks) * args.points_per_cell * work_per_point
    else:  # by points
        busiest = math.ceil(dem_share * args.points / ranks) * work_per_point
    solver = args.solver_seconds
    reductions = 10 * args.latency * math.log2(max(ranks, 2))
    ideal = dem_share * args.points * work_per_point / ranks
    return busiest + solver + reductions, ideal


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=float, default=1e5, help="quadrature points (RVEs)")
    p.add_argument("--points-per-cell", type=float, default=8, help="8: Q1 hexahedra")
    p.add_argument("--particles", type=float, default=1000, help="per RVE")
    p.add_argument("--steps", type=float, default=1000, help="DEM steps per increment")
    p.add_argument("--tangent-share", type=float, default=0.003,
                   help="tangent cost per update (contact network: 0.3 %%)")
    p.add_argument("--rate", type=float, default=7.5e6,
                   help="particle-steps/s of one core (1000 spheres: 1693 instructions each)")
    p.add_argument("--iterations", type=float, default=5, help="Newton iterates per load step")
    p.add_argument("--load-steps", type=float, default=100)
    p.add_argument("--solver-seconds", type=float, default=0.1, help="per iterate (assumed)")
    p.add_argument("--latency", type=float, default=5e-6, help="MPI latency [s] (assumed)")
    p.add_argument("--dem-share", type=float, default=0.3,
                   help="share of points in DEM with adaptivity")
    p.add_argument("--cores", type=int, nargs="+", default=[1000, 10000])
    p.add_argument("--output", help="PNG of the efficiency against the cores")
    args = p.parse_args()

    print(f"{args.points:.0f} RVEs of {args.particles:.0f} particles, {args.steps:.0f} DEM steps "
          f"per increment, {args.iterations:g} iterates per step, {args.load_steps:g} steps, "
          f"{args.rate:.3g} particle-steps/s per core")
    serial, _ = per_iterate(args, 1)
    print(f"one core: {serial:.4g} s per iterate, "
          f"{serial * args.iterations * args.load_steps / 3600:.4g} h for the run\n")
    print("| cores | mode | distribution | per iterate | run | efficiency |")
    print("|---|---|---|---|---|---|")
    for ranks in args.cores:
        cases = [("full FE2", 1.0, "by cells, equal counts")] + [
            (f"adaptive, {100 * args.dem_share:.0f} % in DEM", args.dem_share, d)
            for d in ("by cells, equal counts", "by cells, weighted", "by points")]
        for mode, share, distribution in cases:
            t, ideal = per_iterate(args, ranks, share, distribution)
            run = t * args.iterations * args.load_steps
            efficiency = ideal / t  # against the same DEM work spread perfectly
            print(f"| {ranks} | {mode} | {distribution} | {t:.3g} s | {run / 3600:.3g} h | "
                  f"{100 * efficiency:.0f} % |")
    if args.output:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        grid = sorted({int(round(10 ** (2 + k / 20))) for k in range(0, 61)})
        for mode, share, distribution, style in (
                ("full FE2", 1.0, "by cells, equal counts", "-"),
                ("adaptive", args.dem_share, "by cells, equal counts", "--"),
                ("adaptive", args.dem_share, "by cells, weighted", "-."),
                ("adaptive", args.dem_share, "by points", ":")):
            eff = []
            for ranks in grid:
                t, ideal = per_iterate(args, ranks, share, distribution)
                eff.append(100 * ideal / t)
            ax.semilogx(grid, eff, style, label=f"{mode}, {distribution}")
        ax.set_xlabel("cores (one RVE thread each)")
        ax.set_ylabel("parallel efficiency [%]")
        ax.set_title(f"model: {args.points:.0e} RVEs of {args.particles:.0f} particles "
                     f"({100 * args.dem_share:.0f} % in DEM when adaptive)", fontsize=9)
        ax.set_ylim(0, 105)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.output, dpi=130)


if __name__ == "__main__":
    main()
