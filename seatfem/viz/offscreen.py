"""Off-screen rendering with pyvista on a machine without a display.

This module is the one place that prepares VTK for headless use. Importing it

1. chooses VTK's EGL render window (``VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow``) on Linux
   unless the variable is already set. VTK reads the variable when it makes its first window;
   without it, VTK first tries an X server and prints a "bad X server connection" warning;
2. sets ``pyvista.OFF_SCREEN = True``.

Rendering needs a system OpenGL library that this package cannot install from PyPI: on Linux,
Mesa's ``libEGL.so.1`` with a driver (Debian/Ubuntu: ``libegl1`` and ``libegl-mesa0``), or
``libOSMesa`` when ``VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow``, or ``libGL`` with a
display for X. When it is missing, VTK crashes the interpreter (segmentation fault) at the first
render; :func:`plotter` checks first, in a child process, and raises :class:`RenderUnavailable`
with the name of the missing library instead. Everything that does not render works without it.

Examples
--------
>>> from seatfem.viz.offscreen import plotter
>>> p = plotter((320, 240))   # doctest: +SKIP
"""

from __future__ import annotations

import ctypes.util
import os
import subprocess
import sys
from functools import lru_cache

_WINDOW_VARIABLE = "VTK_DEFAULT_OPENGL_WINDOW"
if sys.platform.startswith("linux"):
    os.environ.setdefault(_WINDOW_VARIABLE, "vtkEGLRenderWindow")

import pyvista as pv  # noqa: E402  (must follow the environment set-up above)

pv.OFF_SCREEN = True

# The system library each VTK window class loads, as (ctypes name, human name).
_LIBRARY_OF_WINDOW = {
    "vtkEGLRenderWindow": ("EGL", "libEGL.so.1 (Mesa EGL: apt install libegl1 libegl-mesa0)"),
    "vtkOSOpenGLRenderWindow": ("OSMesa", "libOSMesa.so (apt install libosmesa6)"),
    "vtkXOpenGLRenderWindow": ("GL", "libGL.so.1 and an X display (apt install libgl1)"),
}

_PROBE = (
    "import pyvista as pv\n"
    "p = pv.Plotter(off_screen=True, window_size=(8, 8))\n"
    "p.add_mesh(pv.Sphere())\n"
    "img = p.screenshot(return_img=True)\n"
    "p.close()\n"
    "print(int(img.shape[0] == 8 and img.shape[1] == 8))\n"
)


class RenderUnavailable(RuntimeError):
    """Off-screen rendering is impossible here; the message names the missing system library."""


@lru_cache(maxsize=None)
def render_problem() -> str | None:
    """Why rendering cannot work here, or None when a test render in a child process succeeds.

    Checked once per process: first that the window's system library can be found, then that a
    tiny render in a separate interpreter exits cleanly (so a VTK crash cannot take this one down).
    """
    window = os.environ.get(_WINDOW_VARIABLE, "")
    library, needed = _LIBRARY_OF_WINDOW.get(window, (None, None))
    if library is not None and ctypes.util.find_library(library) is None:
        return f"{window} needs the system library {needed}, which was not found"
    probe = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                           env=os.environ.copy(), timeout=120)
    if probe.returncode != 0 or probe.stdout.strip() != "1":
        last = (probe.stderr.strip().splitlines() or ["no message"])[-1]
        return (f"a test render with {window or 'the default VTK window'} failed "
                f"(exit code {probe.returncode}: {last}); off-screen rendering needs "
                f"{needed or 'a working system OpenGL library'}")
    return None


def require_rendering() -> None:
    """Raise :class:`RenderUnavailable` if :func:`render_problem` finds a reason."""
    problem = render_problem()
    if problem is not None:
        raise RenderUnavailable(problem)


def plotter(window_size: tuple[int, int] = (1600, 900), **kwargs) -> pv.Plotter:
    """An off-screen :class:`pyvista.Plotter` of ``window_size`` = (width, height) pixels.

    Raises
    ------
    RenderUnavailable
        When this machine cannot render (see the module docstring).
    """
    require_rendering()
    return pv.Plotter(off_screen=True, window_size=list(window_size), **kwargs)
