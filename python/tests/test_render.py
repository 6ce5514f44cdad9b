"""mapsim.render: the same bits as `mapsim render`, one scene for many cameras, the GIL released, and the
CLI's messages for bad input."""
import json
import threading
import time

import numpy as np
import pytest
from PIL import Image

import mapsim
from conftest import run_mapsim

CAMERA = dict(eye=(-40.0, -55.0, 35.0), look_at=(5.0, 10.0, 0.0), width=96, height=64, fov=75.0)


def read_u16(path):
    """A 16-bit grey PNG, which Pillow opens as 32-bit integers."""
    with Image.open(path) as image:
        assert image.mode in ("I", "I;16"), image.mode
        values = np.asarray(image)
    assert values.min() >= 0 and values.max() < 65536
    return values.astype(np.uint16)


def cli_render(binary, out, backend):
    c = CAMERA
    result = run_mapsim(binary, "render", "--backend", backend, "--eye", ",".join(map(str, c["eye"])),
                        "--look-at", ",".join(map(str, c["look_at"])), "--width", c["width"], "--height",
                        c["height"], "--fov", c["fov"], "--out", out)
    assert result.returncode == 0, result.stderr
    camera = json.loads((out / "camera.json").read_text())
    return {
        "rgb": np.asarray(Image.open(out / "rgb.png")),
        "depth": np.load(out / "depth.npy"),
        "labels": np.asarray(Image.open(out / "labels.png")),
        "instances": read_u16(out / "instances.png"),
        "camera": camera,
    }


@pytest.mark.parametrize("backend", ["embree", "osmesa"])
def test_render_agrees_with_the_cli_to_the_bit(mapsim_binary, tmp_path, backend):
    cli = cli_render(mapsim_binary, tmp_path / "cli", backend)
    view = mapsim.render(None, backend=backend, **CAMERA)
    assert view["rgb"].shape == (64, 96, 3) and view["rgb"].dtype == np.uint8
    assert view["depth"].dtype == np.float32 and view["instances"].dtype == np.uint16
    for key in ("rgb", "depth", "labels", "instances"):
        assert view[key].shape == cli[key].shape, key
        assert view[key].dtype == cli[key].dtype, key
        assert np.array_equal(view[key], cli[key]), key  # inf == inf for the sky
    assert np.array_equal(view["K"], np.array(cli["camera"]["K"]))
    assert np.array_equal(view["world_from_camera"], np.array(cli["camera"]["world_from_camera"]))
    assert len(np.unique(view["labels"])) > 3  # a view of the city, not of the sky


def test_one_scene_renders_many_cameras():
    scene = mapsim.default_scene()
    assert scene.triangle_count > 0 and scene.object_count > 0
    low, high = scene.bounds
    assert all(a < b for a, b in zip(low, high))
    first = mapsim.render(scene, **CAMERA)
    again = mapsim.render(scene, **CAMERA)
    other = mapsim.render(scene, **{**CAMERA, "eye": (50.0, 40.0, 30.0)})
    assert np.array_equal(first["rgb"], again["rgb"])
    assert not np.array_equal(first["rgb"], other["rgb"])
    framed = mapsim.render(scene, frame_from=(0, 0, 1), width=32, height=32)
    assert (framed["labels"][0, :] == 4).all()  # the border of a whole-scene view is sky (class 4)


def test_the_gil_is_released_while_rendering():
    scene = mapsim.default_scene()
    took = []

    def work():
        start = time.perf_counter()
        mapsim.render(scene, eye=(-40, -55, 35), look_at=(5, 10, 0), width=512, height=512, threads=1,
                      supersampling=2)
        took.append(time.perf_counter() - start)

    worker = threading.Thread(target=work)
    gaps, last = [], time.perf_counter()
    worker.start()
    while worker.is_alive():  # Python keeps running here only if the render let go of the GIL
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
        time.sleep(0.001)
    worker.join()
    assert took[0] > 0.05, "the render is too short to tell"
    assert max(gaps) < took[0] / 2, (max(gaps), took[0])


# Each case: the CLI arguments (in a folder holding bad.yaml) and the Python call that must fail alike.
BAD_INPUT = {
    "missing scene file": (["--scene", "nope.yaml"], lambda: mapsim.load_scene("nope.yaml")),
    "unknown key in a scene file": (["--scene", "bad.yaml"], lambda: mapsim.load_scene("bad.yaml")),
    "unknown backend": (["--backend", "vulkan"], lambda: mapsim.render(None, backend="vulkan", **CAMERA)),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUT))
def test_bad_input_raises_the_message_the_cli_prints(mapsim_binary, tmp_path, monkeypatch, case):
    (tmp_path / "bad.yaml").write_text("sun: {elevation_deg: 40}\nsky_colour: [1, 2, 3]\n")
    args, call = BAD_INPUT[case]
    result = run_mapsim(mapsim_binary, "render", *args, "--eye", "-40,-55,35", "--look-at", "5,10,0",
                        "--width", "8", "--height", "8", "--out", "view", cwd=tmp_path)
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("mapsim: error: "), result.stderr
    monkeypatch.chdir(tmp_path)
    with pytest.raises(mapsim.Error) as raised:
        call()
    assert str(raised.value) == lines[0].removeprefix("mapsim: error: ")
    assert isinstance(raised.value, RuntimeError)
