"""Pictures from Python: the renderer of packsim render, into numpy arrays."""

import matplotlib.image
import numpy as np
import pytest

import packsim
from conftest import cli


def test_render_returns_the_pixels_packsim_render_writes(small_run_dir, tmp_path):
    cli("render", small_run_dir / "packing.dump", "--size", "160x120", "--view", "iso", "--color-by", "structure",
        "-o", tmp_path / "cli.png")
    frame = packsim.read_dump(small_run_dir / "packing.dump")
    image = packsim.render(frame, scenario=small_run_dir / "scenario.resolved.toml", size=(160, 120), view="iso",
                           color_by="structure", png=tmp_path / "py.png")
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    decoded = np.round(matplotlib.image.imread(tmp_path / "cli.png")[:, :, :3] * 255).astype(np.uint8)
    np.testing.assert_array_equal(image, decoded)


def test_a_run_renders_with_its_own_scenario(tmp_path):
    from conftest import HSP
    run = packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 10}), out=tmp_path / "r")
    image = packsim.render(run, size=(64, 48), view="top", supersample=1)
    assert image.shape == (48, 64, 3)
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 10  # spheres and walls, not a blank page


def test_structure_colours_are_computed_for_arrays_without_labels(small_run_dir, tmp_path):
    labelled = packsim.read_dump(small_run_dir / "packing.dump")
    scenario = small_run_dir / "scenario.resolved.toml"
    bare = packsim.render(labelled.positions, radii=labelled.radii, scenario=scenario, size=(96, 72),
                          color_by="structure", supersample=1)
    with_labels = packsim.render(labelled, scenario=scenario, size=(96, 72), color_by="structure", supersample=1)
    np.testing.assert_array_equal(bare, with_labels)


def test_structure_colours_without_labels_or_scenario_is_bad_input(small_run_dir):
    f = packsim.read_dump(small_run_dir / "packing.dump")
    with pytest.raises(packsim.InputError, match="structure"):
        packsim.render(f.positions, radii=f.radii, color_by="structure", size=(32, 32))


@pytest.mark.parametrize("kwargs, message", [
    ({"size": (8, 8)}, "16 ... 8192"),
    ({"view": "sideways"}, "sideways"),
    ({"supersample": 9}, "supersample must be 1 ... 4"),
    ({"clip": "q<1"}, "q<1"),
])
def test_bad_render_arguments_are_input_errors(small_run_dir, kwargs, message):
    f = packsim.read_dump(small_run_dir / "packing.dump")
    with pytest.raises(packsim.InputError) as e:
        packsim.render(f, **kwargs)
    assert message in str(e.value)
