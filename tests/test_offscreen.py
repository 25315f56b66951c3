"""Off-screen rendering: a clean render with no VTK warning, a clear error when GL is missing."""

import ctypes.util
import json
import os
import subprocess
import sys

import numpy as np
import pytest

RENDER_SCRIPT = """
import json, sys
import numpy as np
from seatfem.scene import PaperScene
from seatfem.viz.model_figures import model_mesh_figure
from seatfem.viz.offscreen import RenderUnavailable
from PIL import Image
try:
    path = model_mesh_figure(sys.argv[1], PaperScene(), mesh_size=0.03, window_size=(640, 300))
except RenderUnavailable as error:
    print(json.dumps({"unavailable": str(error)}))
    sys.exit(0)
img = np.asarray(Image.open(path).convert("RGB"), dtype=float)
print(json.dumps({"shape": list(img.shape), "std": float(img.std()),
                  "n_colours": int(len(np.unique(img.reshape(-1, 3), axis=0)))}))
"""


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("VTK_DEFAULT_OPENGL_WINDOW", "DISPLAY")}
    env.update(extra)
    return env


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the EGL set-up is Linux-only")
def test_mesh_render_is_a_non_blank_png_and_vtk_stays_quiet(tmp_path):
    out = subprocess.run([sys.executable, "-c", RENDER_SCRIPT, str(tmp_path / "mesh.png")],
                         capture_output=True, text=True, env=clean_env(), timeout=300)
    assert out.returncode == 0, out.stderr
    figures = json.loads(out.stdout.strip().splitlines()[-1])
    if "unavailable" in figures:
        pytest.skip(f"no off-screen rendering on this machine: {figures['unavailable']}")
    assert "WARN" not in out.stderr and "X server" not in out.stderr, out.stderr
    assert out.stderr.strip() == "", out.stderr
    assert figures["shape"] == [300, 640, 3]              # height × width of the requested window
    assert figures["std"] > 10.0 and figures["n_colours"] > 20


@pytest.mark.skipif(ctypes.util.find_library("OSMesa") is not None, reason="OSMesa is installed here")
def test_missing_gl_library_gives_one_clear_error():
    script = ("from seatfem.viz.offscreen import plotter, RenderUnavailable\n"
              "try:\n    plotter((64, 64))\nexcept RenderUnavailable as e:\n    print('RenderUnavailable:', e)\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         env=clean_env(VTK_DEFAULT_OPENGL_WINDOW="vtkOSOpenGLRenderWindow"), timeout=120)
    assert out.returncode == 0, out.stderr                 # no segmentation fault in this process
    assert "RenderUnavailable: vtkOSOpenGLRenderWindow needs the system library libOSMesa" in out.stdout


def test_offscreen_module_sets_up_pyvista():
    import pyvista as pv

    import seatfem.viz.offscreen  # noqa: F401

    assert pv.OFF_SCREEN is True
    if sys.platform.startswith("linux"):
        assert os.environ["VTK_DEFAULT_OPENGL_WINDOW"]


def test_geometry_figure_is_written(tmp_path):
    from PIL import Image

    from seatfem.viz.model_figures import model_geometry_figure

    path = model_geometry_figure(tmp_path / "geometry.png")
    img = np.asarray(Image.open(path).convert("RGB"), dtype=float)
    assert img.shape[0] > 500 and img.shape[1] > 1000 and img.std() > 10.0
