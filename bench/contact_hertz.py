"""Hertz line contact under mesh refinement: errors in a and p0, and the cost of each solve.

Rigid cylinder (R = 0.1 m) on an elastic layer (E = 1 MPa, ν = 0.3), half model, Static with
Newton; 5, 10, 20 and 40 cells across the Hertz half-width. The last line is one JSON object.
"""

from __future__ import annotations

import json
import time

from seatfem.verification.contact_hertz import hertz_line_contact


def main():
    figures = {}
    for n in (5, 10, 20, 40):
        start = time.perf_counter()
        r = hertz_line_contact(n)
        wall = time.perf_counter() - start
        err_a = r["a"] / r["a_hertz"] - 1.0
        err_p0 = r["p0"] / r["p0_hertz"] - 1.0
        figures[f"a_error_n{n}"] = err_a
        figures[f"p0_error_n{n}"] = err_p0
        figures[f"wall_s_n{n}"] = wall
        print(f"{n:3d} cells/a: a = {1e3 * r['a']:.4f} mm (Hertz {1e3 * r['a_hertz']:.4f}, "
              f"{100 * err_a:+.2f} %), p0 = {r['p0']:.1f} Pa (Hertz {r['p0_hertz']:.1f}, "
              f"{100 * err_p0:+.2f} %), P = {r['P']:.2f} N/m, {wall:.2f} s")
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
