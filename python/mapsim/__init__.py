"""MAPSim from Python: render any scene MAPSim reads, and read its datasets as torch Datasets.

    import mapsim
    scene = mapsim.load_scene("city.yaml")    # or mapsim.default_scene(): built once, for any number of cameras
    view = mapsim.render(scene, eye=(0, -60, 40), look_at=(0, 0, 0), width=256, height=256, fov=90)
    view["rgb"]                               # (H, W, 3) uint8; also depth, labels, instances, K, ...

    data = mapsim.Dataset("out/mrms", split="train")   # a torch.utils.data.Dataset (python3-torch)

What goes wrong with the user's input raises mapsim.Error with the message `mapsim` prints.
"""
import os

from . import _mapsim
from ._mapsim import Error, Scene, __version__, backends, default_scene

__all__ = ["Dataset", "Error", "Scene", "__version__", "backends", "default_scene", "load_scene", "render"]


def load_scene(path, mesh_up=None):
    """A scene file (.yaml, docs/scene-format.md) or any mesh assimp reads; `mesh_up` ("y" or "z") is a
    bare mesh's up axis, as `mapsim render --mesh-up`."""
    return _mapsim.load_scene(os.fspath(path), mesh_up)


def render(scene=None, *, eye=None, look_at=None, frame_from=None, width=512, height=512, fov=None, K=None,
           up=(0, 0, 1), backend="embree", supersampling=1, shadows=True, normals=False, threads=0):
    """One pinhole camera's images, as `mapsim render` writes them, in a dict of numpy arrays:

    rgb (H, W, 3) uint8 sRGB; depth (H, W) float32 planar metres (+inf = sky); depth_range (H, W) float32
    along the ray; labels (H, W) uint8 class ids; instances (H, W) uint16; normals (H, W, 3) float32 when
    asked; K (3, 3) and world_from_camera (4, 4) float64 (OpenCV camera frame, world z up).

    `scene`: a Scene (reused: its backends are built once), a path (loaded for this call) or None (the
    built-in city). The camera is `eye` and `look_at`, or `frame_from`, a direction from which the whole
    scene is in view. `fov` is the horizontal field of view in degrees (default 90); `K` = (fx, fy, cx, cy)
    in pixels instead. The GIL is released while rendering.
    """
    if scene is None:
        scene = default_scene()
    elif not isinstance(scene, Scene):
        scene = load_scene(scene)
    return _mapsim.render(scene, width=width, height=height, fov=fov, K=K, eye=eye, look_at=look_at,
                          frame_from=frame_from, up=up, backend=backend, supersampling=supersampling,
                          shadows=shadows, normals=normals, threads=threads)


def __getattr__(name):
    # Dataset imports torch, which render does not need.
    if name == "Dataset":
        from .dataset import Dataset
        return Dataset
    raise AttributeError(f"module 'mapsim' has no attribute '{name}'")
