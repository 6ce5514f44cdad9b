#!/usr/bin/python3
"""Read a MAPSim dataset (docs/dataset-format.md) with numpy alone.

    from read_dataset import load_frame
    agents = load_frame("out/ds", 0)   # one dict per agent: rgb, depth, labels, instances, K, world_from_camera

    /usr/bin/python3 scripts/read_dataset.py out/ds --frame 0    # prints a JSON summary of the frame

Images are decoded by the small PNG reader below (zlib + numpy), so nothing beyond numpy is needed.
"""
import argparse
import json
import os
import struct
import sys
import zlib

import numpy as np

_CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # PNG colour type -> samples per pixel


def _unfilter(raw, height, stride, bpp):
    """Undo the per-row PNG filters; rows are (filter byte, stride bytes)."""
    out = np.zeros((height, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.int32)
    pos = 0
    for y in range(height):
        kind = raw[pos]
        row = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=pos + 1).astype(np.int32)
        pos += stride + 1
        if kind == 0:
            cur = row
        elif kind == 2:  # Up
            cur = (row + prev) & 0xFF
        elif kind == 1:  # Sub: a running sum per byte lane
            cur = row.copy()
            for lane in range(bpp):
                cur[lane::bpp] = np.cumsum(row[lane::bpp]) & 0xFF
        else:  # Average (3) and Paeth (4) depend on the left neighbour: byte by byte
            cur = row.copy()
            for i in range(stride):
                a = int(cur[i - bpp]) if i >= bpp else 0
                b = int(prev[i])
                if kind == 3:
                    cur[i] = (row[i] + ((a + b) >> 1)) & 0xFF
                else:
                    c = int(prev[i - bpp]) if i >= bpp else 0
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                    cur[i] = (row[i] + pred) & 0xFF
        out[y] = cur
        prev = cur
    return out


def read_png(path):
    """A non-interlaced 8- or 16-bit grey, RGB or RGBA PNG as (H, W) or (H, W, C) uint8 / uint16."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if interlace or depth not in (8, 16) or colour not in _CHANNELS:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    channels = _CHANNELS[colour]
    bpp = channels * depth // 8
    rows = _unfilter(zlib.decompress(b"".join(idat)), height, width * bpp, bpp)
    image = rows.view(">u2").astype(np.uint16) if depth == 16 else rows
    image = image.reshape(height, width, channels)
    return image[:, :, 0] if channels == 1 else image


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
