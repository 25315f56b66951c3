"""The material figures are written as PNG images."""

import matplotlib.image as mpimg

from seatfem.viz.material_plots import material_figures


def test_material_figures_are_written(tmp_path):
    paths = material_figures(tmp_path)
    assert [p.name for p in paths] == ["material_compression.png", "material_relaxation.png",
                                      "material_drucker.png"]
    for path in paths:
        image = mpimg.imread(path)
        assert image.shape[0] > 400 and image.shape[1] > 900
        assert image[..., :3].std() > 0.05            # not a blank canvas
