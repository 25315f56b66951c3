"""Time PaperScene().build_mesh() at a few element sizes, quads and triangles.

Median of several repeats with time.perf_counter; prints one line per case, then (last line) a
JSON object with the figures: wall time in s, cells, nodes and µs per cell for each case, and the
cell-count ratio per halving of the size.

    python bench/mesh_build.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from seatfem.scene import PaperScene

SIZES_M = (0.024, 0.012, 0.006, 0.003)


def time_build(scene: PaperScene, size: float, element: str, repeats: int) -> tuple[float, int, int]:
    """Median build time (s), cells and nodes of ``scene.build_mesh(size, element)``."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        mesh = scene.build_mesh(mesh_size=size, element=element)
        times.append(time.perf_counter() - start)
    return statistics.median(times), mesh.n_cells, mesh.n_points


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    scene = PaperScene()
    figures = {"repeats": args.repeats, "default_mesh_size_m": scene.mesh_size_m}
    for element in ("quad", "tri"):
        cells = []
        for size in SIZES_M:
            wall, n_cells, n_nodes = time_build(scene, size, element, args.repeats)
            cells.append(n_cells)
            key = f"{element}_{size * 1000:g}mm"
            figures[f"{key}_wall_s"] = round(wall, 4)
            figures[f"{key}_cells"] = n_cells
            figures[f"{key}_nodes"] = n_nodes
            figures[f"{key}_us_per_cell"] = round(1e6 * wall / n_cells, 2)
            print(f"{element:4s} h = {size * 1000:5.1f} mm: {n_cells:6d} cells, {n_nodes:6d} nodes, "
                  f"{wall:7.3f} s (median of {args.repeats})")
        figures[f"{element}_cell_ratio_per_halving"] = [round(b / a, 3) for a, b in zip(cells, cells[1:])]
    wall, n_cells, n_nodes = time_build(scene, scene.mesh_size_m, "quad", args.repeats)
    figures.update(default_wall_s=round(wall, 4), default_cells=n_cells, default_nodes=n_nodes)
    print(f"default ({scene.mesh_size_m * 1000:g} mm, quad): {n_cells} cells, {n_nodes} nodes, {wall:.3f} s")
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
