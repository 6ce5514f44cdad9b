#!/usr/bin/env python3
"""Training images/s of When2com at the cpu preset: the same network in PyTorch Python, side by side with
the C++ harness (`mapsim bench --stats`) on the same machine and thread count.

  /usr/bin/python3 scripts/bench_pytorch.py --mapsim build/apps/mapsim/mapsim --data DATASET [--threads 2]

Without --mapsim only the Python figure is printed. The layers mirror benchmark/src/network.cpp and
benchmark/src/methods/when2com.cpp (docs/benchmark.md); inputs are random, as only speed is measured.
"""
import argparse
import re
import subprocess
import sys
import tempfile
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


def scaled(channels, width):
    return max(4, int(round(channels * width)))


def conv3x3(cin, cout, stride=1, bias=False, dilation=1):
    return nn.Conv2d(cin, cout, 3, stride=stride, padding=dilation, dilation=dilation, bias=bias)


class ConvBnRelu(nn.Sequential):
    def __init__(self, cin, cout, stride=1):
        super().__init__(conv3x3(cin, cout, stride), nn.BatchNorm2d(cout), nn.ReLU())


class BasicBlock(nn.Module):
    def __init__(self, cin, cout, stride, dilation=1):
        super().__init__()
        self.conv1, self.bn1 = conv3x3(cin, cout, stride, dilation=dilation), nn.BatchNorm2d(cout)
        self.conv2, self.bn2 = conv3x3(cout, cout, dilation=dilation), nn.BatchNorm2d(cout)
        self.downsample = None
        if stride != 1 or cin != cout:
            self.downsample = nn.Sequential(nn.Conv2d(cin, cout, 1, stride=stride, bias=False), nn.BatchNorm2d(cout))

    def forward(self, x):
        y = self.bn2(self.conv2(F.relu(self.bn1(self.conv1(x)))))
        return F.relu(y + (self.downsample(x) if self.downsample is not None else x))


class ResNet18(nn.Module):
    def __init__(self, width, output_stride=32):  # 16 or 8: the last stages dilated, as network.cpp does
        super().__init__()
        c = [scaled(k, width) for k in (64, 128, 256, 512)]
        self.stem = nn.Sequential(nn.Conv2d(3, c[0], 7, stride=2, padding=3, bias=False), nn.BatchNorm2d(c[0]), nn.ReLU(),
                                  nn.MaxPool2d(3, stride=2, padding=1))
        layers, cin, stride, dilation = [], c[0], 4, 1
        for stage in range(4):
            step, first_dilation = (1 if stage == 0 else 2), dilation
            if step == 2 and stride == output_stride:
                dilation, step = dilation * 2, 1
            stride *= step
            layers += [BasicBlock(cin, c[stage], step, first_dilation), BasicBlock(c[stage], c[stage], 1, dilation)]
            cin = c[stage]
        self.layers = nn.Sequential(*layers)
        self.out_channels = c[3]

    def forward(self, x):
        return self.layers(self.stem(x))


class When2com(nn.Module):
    def __init__(self, agents, classes, size, width, query, key, output_stride):
        super().__init__()
        self.encoder = ResNet18(width, output_stride)
        c = self.encoder.out_channels
        self.squeezer = ConvBnRelu(c, c)
        self.decoder = nn.Sequential(conv3x3(2 * c, scaled(256, width), bias=True), nn.ReLU(),
                                     conv3x3(scaled(256, width), classes, bias=True))
        self.kq_trunk = ResNet18(width)
        half = c // 2
        self.kq_convs = nn.Sequential(ConvBnRelu(c, c), ConvBnRelu(c, half), ConvBnRelu(half, half, 2),
                                      ConvBnRelu(half, half), ConvBnRelu(half, half, 2))
        h = w = size
        for _ in range(7):
            h, w = (h - 1) // 2 + 1, (w - 1) // 2 + 1
        flat = half * h * w
        mlp = lambda out: nn.Sequential(nn.Linear(flat, 256), nn.ReLU(), nn.Linear(256, 128), nn.ReLU(), nn.Linear(128, out))
        self.query, self.key = mlp(query), mlp(key)
        self.match = nn.Linear(query, key)
        self.agents = agents

    def forward(self, images):  # (B, N, 3, H, W), soft (training) selection
        b, n, _, height, width = images.shape
        x = images.flatten(0, 1)
        f = self.squeezer(self.encoder(x))
        f = f.view(b, n, *f.shape[1:])  # (B, N, C, h, w)
        flat = self.kq_convs(self.kq_trunk(x)).flatten(1)
        q, k = self.query(flat).view(b, n, -1), self.key(flat).view(b, n, -1)
        m = torch.softmax(torch.bmm(self.match(q), k.transpose(1, 2)), 2)  # (B, N, N)
        fused = torch.einsum("bij,bjchw->bichw", m, f)
        logits = self.decoder(torch.cat([f, fused], 2).flatten(0, 1))
        logits = F.interpolate(logits, size=(height, width), mode="bilinear", align_corners=False)
        return logits.view(b, n, -1, height, width)


def python_images_per_s(args):
    torch.manual_seed(1337)
    model = When2com(args.agents, 11, args.size, args.width, args.query, args.key, args.output_stride)
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)
    images = torch.randn(args.batch, args.agents, 3, args.size, args.size)
    labels = torch.randint(0, 11, (args.batch, args.agents, args.size, args.size))
    timed, count = 0.0, 0
    for step in range(args.steps):
        start = time.perf_counter()
        logits = model(images)
        loss = F.cross_entropy(logits.flatten(0, 1), labels.flatten(0, 1))
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        loss.item()
        if step >= 2:  # the first steps allocate and tune, as in the C++ harness
            timed += time.perf_counter() - start
            count += args.batch * args.agents
    return count / timed


def cpp_images_per_s(args):
    with tempfile.TemporaryDirectory() as tmp:
        config = f"{tmp}/bench.yaml"
        with open(config, "w") as f:
            f.write(f"iterations: {args.steps}\neval_every: {args.steps}\ncheckpoint_every: {args.steps}\nval_frames: 2\n"
                    f"test_frames: 2\ninput_width: {args.size}\ninput_height: {args.size}\nwidth: {args.width}\n"
                    f"output_stride: {args.output_stride}\n"
                    f"batch: {args.batch}\nquery_size: {args.query}\nkey_size: {args.key}\n")
        out = subprocess.run([args.mapsim, "bench", "--data", args.data, "--split", "mrms", "--methods", "when2com",
                              "--preset", "cpu", "--config", config, "--out", f"{tmp}/run", "--threads", str(args.threads),
                              "--quiet", "--stats"], capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"bench_pytorch: mapsim bench failed: {out.stderr.strip()}")
        match = re.search(r"^when2com\s+([0-9.]+) training images/s", out.stdout, re.M)
        return float(match.group(1))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mapsim", help="the mapsim binary, to time the C++ harness too")
    p.add_argument("--data", help="an MRMS dataset for the C++ harness")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--steps", type=int, default=30)
    # The cpu preset (benchmark/src/config.cpp).
    p.add_argument("--size", type=int, default=128)
    p.add_argument("--width", type=float, default=0.125)
    p.add_argument("--output-stride", type=int, default=8, choices=(8, 16, 32))
    p.add_argument("--batch", type=int, default=2)
    p.add_argument("--agents", type=int, default=6)
    p.add_argument("--query", type=int, default=32)
    p.add_argument("--key", type=int, default=256)
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    py = python_images_per_s(args)
    print(f"PyTorch {torch.__version__} Python: {py:.1f} training images/s ({args.threads} threads, {args.steps} steps)")
    if args.mapsim:
        if not args.data:
            sys.exit("bench_pytorch: --mapsim needs --data")
        cpp = cpp_images_per_s(args)
        print(f"MAPSim C++ LibTorch:   {cpp:.1f} training images/s ({args.threads} threads, {args.steps} steps)")
        print(f"C++ / Python: {cpp / py:.2f}")


if __name__ == "__main__":
    main()
