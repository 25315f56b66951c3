"""seatfem's static solver against FElupe on the same plane-strain foam block.

The problem, identical in both codes: a 0.5 m × 0.08 m block of SAF 6060 hyperfoam (elastic
part only: μ = (4.81, 3.6) kPa, α = 19.8, β = (0.0145, 0.0065); FElupe calls the model
``storakers``), meshed with the same structured Quad4 grid (100 × 16 and 200 × 32, 2 × 2 Gauss),
between frictionless platens: the bottom is held in y (one corner node also in x), the top is
pushed down by 40 % of the height in 10 equal steps, free to slide in x. Each step is solved
by Newton's method to a relative residual of 1e-8 (seatfem: force norm relative to the
reaction scale, and its energy test at 1e-12; FElupe: its default, the free-dof residual norm
over the reaction norm below √eps ≈ 1.5e-8).

BLAS runs single-threaded (``OPENBLAS_NUM_THREADS=1`` unless already set), for both codes in
the same process: on a small shared machine OpenBLAS worker threads spin on busy cores and made a
13k-dof sparse factorization up to three times slower and a dot product twenty times slower.

Printed: both wall times (median of the repeats, in one run), their ratio, the top reaction
force of each code after every step and their largest relative difference; the last line is
one JSON object. FElupe with its ``tensortrax`` autodiff backend (``pip install felupe
tensortrax``) is needed only here.

The runs take turns (seatfem, FElupe, seatfem, ...) and each time is the median of its turns.
``--force-only`` adds a seatfem run without Newton's energy test, to show what that test costs.

Run: ``python bench/static_vs_felupe.py [--repeats 3] [--meshes 100x16,200x32] [--force-only]``
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # before numpy loads; see the notes above

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from seatfem.elements import Quad4  # noqa: E402
from seatfem.integrators.static import Static  # noqa: E402
from seatfem.materials import saf6060_foam  # noqa: E402
from seatfem.mesh import rectangle  # noqa: E402
from seatfem.model import Dirichlet, Model, Ramp  # noqa: E402
from seatfem.model.body import Body  # noqa: E402

WIDTH, HEIGHT, STRAIN, STEPS = 0.5, 0.08, 0.4, 10
FOAM = saf6060_foam()                     # the elastic hyperfoam of the study, both codes use it


def seatfem_block(nx: int, ny: int, energy_tol: float = 1e-12) -> np.ndarray:
    """Top reaction force (N, per m depth, compression negative) after each step: (STEPS,)."""
    mesh = rectangle(WIDTH, HEIGHT, nx, ny, cell_type="quad4")
    body = Body(mesh, "block", Quad4(), FOAM)
    bottom, top = mesh.node_sets["bottom"], mesh.node_sets["top"]
    corner = bottom[np.argmin(mesh.points[bottom, 0])]
    model = Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(bottom, 1), Dirichlet([corner], 0),
        Dirichlet(top, 1, Ramp(0.0, 1.0, -STRAIN * HEIGHT))])
    top_dofs = 2 * np.searchsorted(model.dofs.free_nodes, top) + 1
    forces = []
    Static(model, STEPS, force_tol=1e-8, energy_tol=energy_tol).solve(
        1.0, on_increment=lambda t, q, s, r: forces.append(r[top_dofs].sum()))
    return np.array(forces)


def felupe_block(nx: int, ny: int) -> np.ndarray:
    """The same problem in FElupe: top reaction force after each step, (STEPS,)."""
    import felupe as fem
    import felupe.constitution.tensortrax as mat

    mesh = fem.Rectangle(a=(0.0, 0.0), b=(WIDTH, HEIGHT), n=(nx + 1, ny + 1))
    field = fem.FieldContainer([fem.FieldPlaneStrain(fem.RegionQuad(mesh), dim=2)])
    x, y = mesh.points.T
    bounds = {"bottom": fem.Boundary(field[0], fy=0.0, skip=(1, 0)),
              "corner": fem.Boundary(field[0], mask=(x == 0.0) & (y == 0.0), skip=(0, 1)),
              "move": fem.Boundary(field[0], fy=HEIGHT, skip=(1, 0))}
    foam = mat.Hyperelastic(mat.models.hyperelastic.storakers, mu=list(FOAM.mu),
                            alpha=list(FOAM.alpha), beta=list(FOAM.beta))
    solid = fem.SolidBody(foam, field)
    top = np.isclose(y, HEIGHT)
    forces = []
    for move in np.linspace(0.0, -STRAIN * HEIGHT, STEPS + 1)[1:]:
        bounds["move"].update(move)
        dof0, dof1 = fem.dof.partition(field, bounds)
        ext0 = fem.dof.apply(field, bounds, dof0)
        res = fem.newtonraphson(items=[solid], dof1=dof1, dof0=dof0, ext0=ext0, verbose=0)
        forces.append(res.fun.reshape(-1, 2)[top, 1].sum())
    return np.array(forces)


def interleaved(runs: dict, repeats: int) -> dict:
    """Median wall time (s) and last result of each ``name: callable``, the calls taking turns
    (a, b, a, b, ...) so that a change of machine load hits all of them alike."""
    times = {name: [] for name in runs}
    results = {}
    for _ in range(repeats):
        for name, run in runs.items():
            start = time.perf_counter()
            results[name] = run()
            times[name].append(time.perf_counter() - start)
    return {name: (float(np.median(t)), results[name]) for name, t in times.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--meshes", default="100x16,200x32")
    parser.add_argument("--force-only", action="store_true",
                        help="also time seatfem with Newton's energy test switched off")
    args = parser.parse_args()
    figures = {}
    for spec in args.meshes.split(","):
        nx, ny = (int(n) for n in spec.split("x"))
        felupe_block(4, 2), seatfem_block(4, 2)                     # warm-up (imports, caches)
        runs = {"seatfem": lambda: seatfem_block(nx, ny),
                "felupe": lambda: felupe_block(nx, ny)}
        if args.force_only:
            runs["seatfem_force_only"] = lambda: seatfem_block(nx, ny, energy_tol=np.inf)
        timing = interleaved(runs, args.repeats)
        (t_seat, f_seat), (t_fe, f_fe) = timing["seatfem"], timing["felupe"]
        rel = float(np.max(np.abs(f_seat - f_fe) / np.abs(f_fe)))
        print(f"mesh {spec} Quad4 ({nx * ny} elements), {STEPS} steps to {STRAIN:.0%} compression")
        print(f"  seatfem {t_seat:8.3f} s   FElupe {t_fe:8.3f} s   FElupe/seatfem = "
              f"{t_fe / t_seat:5.2f}")
        print(f"  top reaction after the last step: seatfem {f_seat[-1]:.10g} N, "
              f"FElupe {f_fe[-1]:.10g} N; max relative difference over steps {rel:.2e}")
        figures[f"{spec}_seatfem_s"] = t_seat
        figures[f"{spec}_felupe_s"] = t_fe
        figures[f"{spec}_speedup"] = t_fe / t_seat
        figures[f"{spec}_reaction_N"] = float(f_seat[-1])
        figures[f"{spec}_reaction_rel_diff"] = rel
        if args.force_only:
            t_force, f_force = timing["seatfem_force_only"]
            rel_force = float(np.max(np.abs(f_force - f_fe) / np.abs(f_fe)))
            print(f"  seatfem with the force test only (energy_tol = inf): {t_force:.3f} s, "
                  f"FElupe/seatfem = {t_fe / t_force:5.2f}, reaction difference {rel_force:.2e}")
            figures[f"{spec}_seatfem_force_only_s"] = t_force
            figures[f"{spec}_speedup_force_only"] = t_fe / t_force
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
