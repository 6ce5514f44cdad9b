#!/usr/bin/python3
"""Read a MAPSim dataset (docs/dataset-format.md) with Debian's numpy and Pillow.

    from read_dataset import load_frame
    agents = load_frame("out/ds", 0)   # one dict per agent: rgb, depth, labels, instances, K, world_from_camera

    /usr/bin/python3 scripts/read_dataset.py out/ds --frame 0    # prints a JSON summary of the frame

Nothing of MAPSim needs to be installed; for training, `mapsim.Dataset` (python/, README "Python") gives
the frames as the reference loader prepares them.
"""
import argparse
import json
import os
import sys

import numpy as np
from PIL import Image


def read_png(path):
    """A PNG as (H, W) or (H, W, C) uint8, or (H, W) uint16 for 16-bit grey, decoded by Pillow."""
    with Image.open(path) as image:
        values = np.asarray(image)
        # Pillow opens 16-bit grey as 32-bit integers.
        return values.astype(np.uint16) if image.mode in ("I", "I;16") else values


def read_meta(dataset):
    with open(os.path.join(dataset, "meta.json")) as f:
        return json.load(f)


def read_frames(dataset):
    with open(os.path.join(dataset, "frames.jsonl")) as f:
        return [json.loads(line) for line in f]


def load_frame(dataset, index):
    """Every agent of frame `index` (0-based line of frames.jsonl) with its images, K and pose."""
    meta = read_meta(dataset)
    frames = read_frames(dataset)
    if not 0 <= index < len(frames):
        raise IndexError(f"{dataset}: frame {index} is not in 0..{len(frames) - 1}")
    K = np.array(meta["K"], dtype=np.float64)  # (3, 3)
    agents = []
    for agent in frames[index]["agents"]:
        path = lambda key: os.path.join(dataset, agent[key])
        agents.append({
            "name": agent["name"],
            "rgb": read_png(path("rgb")),                 # (H, W, 3) uint8, sRGB
            "depth": np.load(path("depth")),              # (H, W) float32 planar metres, inf = sky
            "labels": read_png(path("labels")),           # (H, W) uint8 class ids
            "instances": read_png(path("instances")),     # (H, W) uint16
            "K": K,
            "world_from_camera": np.array(agent["world_from_camera"], dtype=np.float64),  # (4, 4)
        })
    return agents


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset")
    parser.add_argument("--frame", type=int, default=0)
    args = parser.parse_args()
    try:
        agents = load_frame(args.dataset, args.frame)
    except (OSError, ValueError, IndexError, KeyError) as e:
        print(f"read_dataset: error: {e}", file=sys.stderr)
        return 1
    summary = []
    for a in agents:
        finite = np.isfinite(a["depth"])
        summary.append({
            "name": a["name"],
            "rgb_shape": list(a["rgb"].shape),
            "depth_shape": list(a["depth"].shape),
            "labels_shape": list(a["labels"].shape),
            "instances_shape": list(a["instances"].shape),
            "rgb_sum": int(a["rgb"].astype(np.int64).sum()),
            "instances_sum": int(a["instances"].astype(np.int64).sum()),
            "depth_finite_sum": float(a["depth"][finite].astype(np.float64).sum()),
            "label_histogram": np.bincount(a["labels"].ravel(), minlength=11).tolist(),
            "K": a["K"].tolist(),
            "world_from_camera": a["world_from_camera"].tolist(),
        })
    json.dump({"frame": args.frame, "agents": summary}, sys.stdout)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
