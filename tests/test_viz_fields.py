"""Field renders of the settled seat scene: size, content, the hottest spot at the IT, quiet VTK.

One coarse settle (mesh 0.03 m, SAF 6060) in a child process renders every picture, so a VTK
crash or warning cannot touch the test process and stderr can be checked to be empty.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

#: The start of each subprocess script: stop with "unavailable" where the machine cannot render.
RENDER_GUARD = r"""
from seatfem.viz.offscreen import RenderUnavailable, require_rendering
try:
    require_rendering()
except RenderUnavailable as error:
    print(json.dumps({"unavailable": str(error)}))
    sys.exit(0)
"""

RENDER_SCRIPT = r"""
import json, sys, time, warnings
from pathlib import Path
import numpy as np
from PIL import Image
""" + RENDER_GUARD + r"""from seatfem.study import build_seat_model
from seatfem.study.settle import settle
from seatfem.viz.cycle import record_cycle
from seatfem.viz.fields import render_field
from seatfem.viz.charts import render_pressure_chart, render_combined
from seatfem.viz.animation import write_animation
from seatfem.viz.frame import seat_frame

out = Path(sys.argv[1])
seat = build_seat_model(cushion="saf6060", mesh_size=0.03, frequency_hz=20.0)
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    settled = settle(seat)
frame = seat_frame(seat, settled)
result = {"it": frame.marker("IT").tolist(), "it_radius": seat.scene.it_radius_m, "renders": {}}
def keep(name, path, view=None, seconds=0.0):
    result["renders"][name] = {"path": str(path), "seconds": seconds, "view": None if view is None else
                               {"centre": view.centre, "half_height": view.half_height,
                                "viewport": view.viewport, "colour_bar": view.colour_bar}}
for name, options in [("mises", {}), ("mises_zoom", {"zoom_it": True}),
                      ("pressure", {"field": "contact_pressure_Pa"}),
                      ("displacement", {"field": "displacement_m", "scale": 0.5})]:
    start = time.perf_counter()
    path, view = render_field(frame, out / f"{name}.png", window_size=(640, 320), **options)
    keep(name, path, view, time.perf_counter() - start)
frames, history = record_cycle(seat, settled, cycles=0.25, frames_per_cycle=12)
keep("chart", render_pressure_chart(history, out / "chart.png", window_size=(480, 300),
                                    cursor_time=frames[1].time))
path, view = render_combined(frames[2], history, out / "combined.png", window_size=(900, 300))
keep("combined", path, view)
keep("gif", write_animation(frames, history, out / "cycle.gif", window_size=(600, 200), fps=5))
from seatfem.viz.animation import mp4_available
if mp4_available():
    keep("mp4", write_animation(frames, history, out / "cycle.mp4", window_size=(600, 200), fps=5))
result["n_frames"] = len(frames)

# a block with one hot cell at a known place: locates the cell through the View mapping
from seatfem.mesh import rectangle
from seatfem.viz.frame import FieldFrame
block = rectangle(0.4, 0.1, 20, 5)
values = np.full(block.n_cells, 1000.0)
hot = 63                                   # row 3, column 3 of the 20 x 5 cells
values[hot] = 5000.0
block_frame = FieldFrame(block, np.zeros((block.n_points, 2)), cell_fields={"von_mises_Pa": values},
                         title="block")
path, view = render_field(block_frame, out / "block.png", window_size=(800, 400), show_edges=False)
keep("block", path, view)
result["block_hot_centroid"] = block.centroids()[hot].tolist()
path, view = render_field(block_frame, out / "block_clipped.png", window_size=(800, 400),
                          show_edges=False, clim=(0.0, 2000.0))
keep("block_clipped", path, view)
print(json.dumps(result))
"""


def clean_env():
    return {k: v for k, v in os.environ.items() if k not in ("VTK_DEFAULT_OPENGL_WINDOW", "DISPLAY")}


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    directory = tmp_path_factory.mktemp("renders")
    out = subprocess.run([sys.executable, "-c", RENDER_SCRIPT, str(directory)], capture_output=True,
                         text=True, env=clean_env(), timeout=600)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if "unavailable" in result:
        pytest.skip(f"no off-screen rendering on this machine: {result['unavailable']}")
    result["stderr"] = out.stderr
    return result


def image(path):
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), dtype=float)


def test_vtk_stays_quiet(renders):
    assert "WARN" not in renders["stderr"] and "X server" not in renders["stderr"], renders["stderr"]
    assert renders["stderr"].strip() == "", renders["stderr"]


@pytest.mark.parametrize("name, size", [("mises", (640, 320)), ("mises_zoom", (640, 320)),
                                        ("block", (800, 400)),
                                        ("pressure", (640, 320)), ("displacement", (640, 320)),
                                        ("chart", (480, 300)), ("combined", (900, 300))])
def test_render_is_non_blank_png_of_requested_size(renders, name, size):
    img = image(renders["renders"][name]["path"])
    assert img.shape == (size[1], size[0], 3)
    assert img.std() > 10.0
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 20


def hottest_pixels(img, view_info):
    """Pixels of the colour map's top colour (value ≥ ~97 % of the range), outside the colour bar."""
    from matplotlib import colormaps

    from seatfem.viz.fields import COLOUR_MAP

    top = np.array(colormaps[COLOUR_MAP](np.linspace(0.97, 1.0, 8))[:, :3]) * 255.0
    distance = np.min(np.linalg.norm(img[:, :, None, :] - top[None, None], axis=-1), axis=-1)
    hot = distance < 12.0
    c0, r0, w, h = view_info["colour_bar"]
    hot[max(r0, 0): r0 + h, max(c0, 0): c0 + w] = False
    rows, cols = np.nonzero(hot)
    return np.column_stack([cols, rows]).astype(float)


@pytest.mark.parametrize("name", ["mises", "mises_zoom"])
def test_hottest_von_mises_lies_at_the_it(renders, name):
    # The IT carries 27 kg into the tissue: the muscle round it is the most strained. The
    # hottest pixels must lie within 8 mm of the IT surface (the coarse mesh's elements there
    # are ~5 mm), located through the camera's known world-to-pixel mapping.
    render = renders["renders"][name]
    info = render["view"]
    view = view_of(info)
    hot = hottest_pixels(image(render["path"]), info)
    assert len(hot) >= 4, "no pixel of the colour map's top colour"
    centre = view.to_pixel(np.array(renders["it"]))[0]
    mm = 1e3 * view.metres_per_pixel() * np.linalg.norm(hot - centre, axis=1)
    surface_mm = mm - 1e3 * renders["it_radius"]
    assert np.median(surface_mm) < 8.0, np.percentile(surface_mm, [0, 50, 100])
    assert np.max(surface_mm) < 12.0


def view_of(info):
    from seatfem.viz.fields import View

    return View(tuple(info["centre"]), info["half_height"], tuple(info["viewport"]),
                tuple(info["colour_bar"]))


def test_view_mapping_finds_a_known_hot_cell(renders):
    # one 20 mm × 20 mm cell at 5 kPa in a 1 kPa block: its pixels' centre must map to the
    # cell's centroid within 1 mm (2 pixels at this zoom) and their extent to its 20 mm
    render = renders["renders"]["block"]
    view = view_of(render["view"])
    hot = hottest_pixels(image(render["path"]), render["view"])
    centre = view.to_pixel(np.array(renders["block_hot_centroid"]))[0]
    error_mm = 1e3 * view.metres_per_pixel() * np.linalg.norm(hot.mean(axis=0) - centre)
    assert error_mm < 1.0
    extent_mm = 1e3 * view.metres_per_pixel() * (hot.max(axis=0) - hot.min(axis=0) + 1)
    assert extent_mm == pytest.approx([20.0, 20.0], abs=1.5)


def test_values_above_a_fixed_range_get_the_above_colour(renders):
    from matplotlib.colors import to_rgb

    from seatfem.viz.fields import ABOVE_COLOUR

    render = renders["renders"]["block_clipped"]
    img = image(render["path"])
    above = np.linalg.norm(img - 255.0 * np.array(to_rgb(ABOVE_COLOUR)), axis=-1) < 10.0
    c0, r0, w, h = render["view"]["colour_bar"]
    inside = above.copy()
    inside[r0: r0 + h, c0: c0 + w] = False
    view = view_of(render["view"])
    area_mm2 = inside.sum() * (1e3 * view.metres_per_pixel()) ** 2
    assert area_mm2 == pytest.approx(400.0, rel=0.1)        # the hot cell only, 20 mm × 20 mm


def test_combined_frame_has_field_left_and_chart_right(renders):
    render = renders["renders"]["combined"]
    img = image(render["path"])
    c0, r0, w, h = render["view"]["viewport"]
    assert (c0, w, h) == (0, 540, 300)
    left, right = img[:, :w], img[:, w:]
    # the field uses the colour map (saturated colours), the chart is lines on white
    saturation = lambda a: (a.max(axis=-1) - a.min(axis=-1)).mean()
    assert saturation(left) > 2 * saturation(right)
    assert (right > 245).all(axis=-1).mean() > 0.6


def test_gif_has_every_frame(renders):
    import imageio.v3 as iio

    frames = iio.imread(renders["renders"]["gif"]["path"])
    assert frames.shape == (renders["n_frames"], 200, 600, 3)
    # the picture changes during the cycle: the cursor and the field move
    assert np.abs(frames[0].astype(float) - frames[-1].astype(float)).mean() > 0.5


def test_mp4_has_every_frame(renders):
    import imageio.v3 as iio

    if "mp4" not in renders["renders"]:
        pytest.skip("MP4 needs the imageio-ffmpeg package, not installed here")
    frames = iio.imread(renders["renders"]["mp4"]["path"], index=None)
    assert frames.shape == (renders["n_frames"], 200, 600, 3)



FIGURES_SCRIPT = r"""
import json, sys
""" + RENDER_GUARD + r"""from seatfem.viz.settled_figures import settled_field_figures
print(json.dumps({"paths": [str(p) for p in settled_field_figures(sys.argv[1], quick=True)]}))
"""


@pytest.mark.slow
def test_settled_field_figures_quick(tmp_path):
    out = subprocess.run([sys.executable, "-c", FIGURES_SCRIPT, str(tmp_path)], capture_output=True,
                         text=True, env=clean_env(), timeout=600)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout.strip().splitlines()[-1])
    if "unavailable" in result:
        pytest.skip(f"no off-screen rendering on this machine: {result['unavailable']}")
    assert out.stderr.strip() == "", out.stderr
    names = [p.rsplit("/", 1)[-1] for p in result["paths"]]
    assert names == [f"settled_{field}_{c}.png" for field in ("mises", "pressure")
                     for c in ("saf6060", "elastic15000", "elastic20000")]
    for path in result["paths"]:
        img = image(path)
        assert img.shape[1] == 1600 and img.std() > 10.0
