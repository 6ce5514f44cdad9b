"""mapsim.Dataset: a MAPSim dataset, or AirSim-MAP roots, as a torch Dataset of frames."""
import os

import numpy as np
import torch
from PIL import Image

from . import _mapsim

# The reference's per-channel means, BGR order (SPEC section 7), subtracted as mapsim bench does.
MEAN_BGR = np.array([103.939, 116.779, 123.68], dtype=np.float32)
SPLITS = ("train", "val", "test")


class Dataset(torch.utils.data.Dataset):
    """The frames of one split; a sample is one frame, all N agents together:

    images      (N, 3, H, W) float32: BGR, (value - mean) / 255, as the reference loader prepares them
    labels      segmentation cases (N, H, W) int64 class ids; 3D shapes (N,) int64 ModelNet40 class ids
    degraded    (N,) bool: the agent's own view is degraded
    link        (N,) int64: the agent holding the view it needs (its own index when none does)
    supporters  (N, N) bool: [i, j] = agent j holds a view agent i needs (both mates on 3D shapes)
    frame       the frame's index in the dataset

    A DataLoader stacks them to (B, N, ...). `root` is a dataset folder (meta.json) or a folder holding
    airsim-<case>-data and airsim-<case>-noise-data; `case`, when given, must be the one it holds.
    `noisy` gives what each agent holds in the degraded experiment, else every agent's own clean view.
    `width`/`height` resize (images area-averaged, labels nearest); by default the stored size.
    """

    def __init__(self, root, split="train", case=None, noisy=True, width=None, height=None):
        if split not in SPLITS:
            raise ValueError(f"split '{split}': expected one of {', '.join(SPLITS)}")
        index = _mapsim.read_dataset(os.fspath(root))
        if case is not None and case != index["case"]:
            raise _mapsim.Error(f"case {case}: {os.fspath(root)} holds the '{index['case']}' case")
        self.case = index["case"]
        self.task = index["task"]
        self.num_classes = index["num_classes"]
        self.agents = index["agents"]
        self.scored = index["scored"]  # the agents scored: only the target where the case says so
        self.noisy = noisy
        self.size = (width or index["width"], height or index["height"])
        self.frames = [f for f in index["frames"] if f["split"] == split]
        if not self.frames:
            raise _mapsim.Error(f"{os.fspath(root)}: no frames in the '{split}' split")

    def __len__(self):
        return len(self.frames)

    def __getitem__(self, i):
        frame = self.frames[i]
        agents = frame["agents"]
        held = "noisy" if self.noisy else "clean"
        n = len(agents)
        images = np.stack([self._image(a[held + "_rgb"]) for a in agents])  # (N, 3, H, W)
        supporters = np.zeros((n, n), dtype=bool)                             # (N, N)
        for k, agent in enumerate(agents):
            supporters[k, agent["supporters"]] = True
        if self.task == "segmentation":
            labels = np.stack([self._labels(a[held + "_labels"]) for a in agents])  # (N, H, W)
        else:
            labels = np.array([a["class_id"] for a in agents])                      # (N,)
        return {
            "images": torch.from_numpy(images),
            "labels": torch.from_numpy(labels.astype(np.int64)),
            "degraded": torch.tensor([a["degraded"] for a in agents], dtype=torch.bool),
            "link": torch.tensor([a["link"] for a in agents], dtype=torch.int64),
            "supporters": torch.from_numpy(supporters),
            "frame": frame["index"],
        }

    def _image(self, path):
        rgb = _read(path).convert("RGB")
        if rgb.size != self.size:
            rgb = rgb.resize(self.size, Image.BOX)
        bgr = np.asarray(rgb, dtype=np.float32)[:, :, ::-1]
        return np.ascontiguousarray(((bgr - MEAN_BGR) / 255.0).transpose(2, 0, 1))

    def _labels(self, path):
        # A grey PNG, or an RGB one with the id in every channel (the AirSim-MAP segmentation_decoded).
        image = _read(path)
        if image.mode not in ("L", "RGB", "RGBA"):
            raise _mapsim.Error(f"{path}: labels must be 8-bit")
        ids = image.getchannel(0)
        if ids.size != self.size:
            ids = ids.resize(self.size, Image.NEAREST)
        return np.asarray(ids)


def _read(path):
    """The decoded image; an unreadable one raises mapsim.Error naming the file."""
    try:
        image = Image.open(path)
        image.load()
        return image
    except (OSError, ValueError, Image.DecompressionBombError) as e:
        raise _mapsim.Error(f"{path}: not a readable image ({e})") from e
