"""mapsim.Dataset over the ci dataset: a DataLoader with workers, the reference preparation of each
frame, AirSim-MAP roots alone, and bad input."""
import json
import os

import numpy as np
import pytest
import torch
from PIL import Image

import mapsim

MEAN_BGR = np.array([103.939, 116.779, 123.68], dtype=np.float32)


def frames_jsonl(root):
    return [json.loads(line) for line in (root / "frames.jsonl").read_text().splitlines()]


def test_a_dataloader_with_two_workers_iterates_the_ci_dataset(ci_dataset):
    data = mapsim.Dataset(ci_dataset, split="train")
    assert data.case == "mrms" and len(data.agents) == 6 and len(data) > 0
    loader = torch.utils.data.DataLoader(data, batch_size=2, num_workers=2)
    seen = []
    for batch in loader:
        b, n, c, h, w = batch["images"].shape  # (B, N, 3, H, W)
        assert (n, c) == (6, 3) and batch["images"].dtype == torch.float32
        assert batch["labels"].shape == (b, n, h, w) and batch["labels"].dtype == torch.int64
        assert batch["degraded"].shape == (b, n) and batch["supporters"].shape == (b, n, n)
        seen += batch["frame"].tolist()
    assert sorted(seen) == sorted(f["index"] for f in frames_jsonl(ci_dataset) if f["split"] == "train")


def test_a_frame_is_what_the_reference_loader_prepares(ci_dataset):
    data = mapsim.Dataset(ci_dataset, split="train")
    line = {f["index"]: f for f in frames_jsonl(ci_dataset)}
    degraded_frames = 0
    for sample in data:
        frame = line[sample["frame"]]
        for k, agent in enumerate(frame["agents"]):
            rgb = np.asarray(Image.open(ci_dataset / agent["noise"]["rgb"]), dtype=np.float32)
            expected = ((rgb[:, :, ::-1] - MEAN_BGR) / 255.0).transpose(2, 0, 1)
            assert np.array_equal(sample["images"][k].numpy(), expected)
            labels = np.asarray(Image.open(ci_dataset / agent["noise"]["segmentation"]))[:, :, 0]
            assert np.array_equal(sample["labels"][k].numpy(), labels)
            assert bool(sample["degraded"][k]) == agent["degraded"]
            assert int(sample["link"][k]) == agent["link"]
            held_by = agent["link"] if agent["link"] != k else None
            assert sample["supporters"][k].nonzero().flatten().tolist() == ([held_by] if held_by is not None else [])
        degraded_frames += bool(sample["degraded"].any())
    assert degraded_frames > 0  # the check above saw communication truth, not only clean frames


def test_airsim_map_roots_alone_give_the_same_frames(ci_dataset, tmp_path):
    roots = tmp_path / "airsim"
    roots.mkdir()
    for name in ("airsim-mrms-data", "airsim-mrms-noise-data"):
        os.symlink(ci_dataset / name, roots / name)
    native = {}
    for split in ("train", "val", "test"):
        try:
            native.update({s["frame"]: s for s in mapsim.Dataset(ci_dataset, split=split)})
        except mapsim.Error:
            pass  # a split the ci preset leaves empty
    read = 0
    for split in ("train", "val", "test"):
        try:
            data = mapsim.Dataset(roots, split=split, case="mrms")
        except mapsim.Error:
            continue
        for sample in data:
            twin = native[sample["frame"]]
            for key in ("images", "labels", "degraded", "link", "supporters"):
                assert torch.equal(sample[key], twin[key]), key
            read += 1
    assert read == len(native)


def test_resized_frames_keep_their_shapes(ci_dataset):
    sample = mapsim.Dataset(ci_dataset, split="train", width=32, height=24, noisy=False)[0]
    assert sample["images"].shape == (6, 3, 24, 32) and sample["labels"].shape == (6, 24, 32)


def test_bad_input_raises_mapsim_error(ci_dataset, tmp_path):
    with pytest.raises(mapsim.Error, match="no such dataset folder"):
        mapsim.Dataset(tmp_path / "nope")
    with pytest.raises(mapsim.Error, match="holds the 'mrms' case"):
        mapsim.Dataset(ci_dataset, case="srms")
    with pytest.raises(ValueError, match="expected one of train, val, test"):
        mapsim.Dataset(ci_dataset, split="everything")
