#!/usr/bin/env python3
"""Prints, for each `cargo bench -p lwr` result, the mean and the best criterion sample (ns per
iteration). On a loaded machine the best sample is the fairer figure to compare with the best-of-R
repeats of pinocchio_bench.py. Usage: python3 criterion_min.py [CARGO_TARGET_DIR]"""
import json
import os
import sys

target = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("CARGO_TARGET_DIR", "target")
root = os.path.join(target, "criterion", "lwr")
for name in sorted(os.listdir(root)):
    path = os.path.join(root, name, "new", "sample.json")
    if not os.path.exists(path):
        continue
    s = json.load(open(path))
    per = [t / n for t, n in zip(s["times"], s["iters"])]
    print(f"{name:<14} mean {sum(per) / len(per):8.1f} ns   best {min(per):8.1f} ns")
