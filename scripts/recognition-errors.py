#!/usr/bin/python3
"""Where the recogniser goes wrong: per hand, the general-movement confusion matrix and the
most frequent errors with their context (the true action before the frame's segment, the one
after it, the other hand's true action), and how much of the idle after an assemble (the hand
hovering at the tower) is decoded as assemble, by the length of that idle.

Usage: scripts/recognition-errors.py DATASET_DIR DECODED_DIR
DECODED_DIR holds one actions.csv per trajectory CSV of DATASET_DIR that was decoded, under
the same name (handgrid decode --input DATASET_DIR/X.csv --out DECODED_DIR/X.csv); the
trajectory CSVs without one are left out. Needs numpy (Debian's /usr/bin/python3).
"""
import os
import sys

import numpy as np

MOVEMENTS = ["idle", "take_cube", "take_bolt", "assemble"]
HOVER_BINS_S = [(0, 0.5), (0.5, 1), (1, 2), (2, 4), (4, 1e9)]


def movement(action):
    if action.endswith("_cube"):
        return "take_cube"
    if action.endswith("_bolt"):
        return "take_bolt"
    return action


def read_column(path, column):
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
    return [movement(str(a)) for a in table[column]]


def runs(labels):
    out, begin = [], 0
    for t in range(1, len(labels) + 1):
        if t == len(labels) or labels[t] != labels[begin]:
            out.append((begin, t, labels[begin]))
            begin = t
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    dataset, decoded = sys.argv[1], sys.argv[2]
    names = sorted(n for n in os.listdir(decoded) if n.endswith(".csv")
                   and os.path.exists(os.path.join(dataset, n)))
    if not names:
        sys.exit(f"{decoded}: no decoded CSV matches a trajectory CSV in {dataset}")
    for hand, other in (("left", "right"), ("right", "left")):
        confusion = np.zeros((4, 4), dtype=int)
        contexts = {}
        hover = np.zeros((len(HOVER_BINS_S), 2), dtype=int)  # wrong, all
        for name in names:
            truth = read_column(os.path.join(dataset, name), hand + "_action")
            other_truth = read_column(os.path.join(dataset, name), other + "_action")
            guess = read_column(os.path.join(decoded, name), hand + "_action")
            segments = runs(truth)
            for k, (begin, end, label) in enumerate(segments):
                before = segments[k - 1][2] if k > 0 else "START"
                after = segments[k + 1][2] if k + 1 < len(segments) else "END"
                for t in range(begin, end):
                    confusion[MOVEMENTS.index(label), MOVEMENTS.index(guess[t])] += 1
                    if guess[t] != label:
                        key = (label, guess[t], before, after, other_truth[t])
                        contexts[key] = contexts.get(key, 0) + 1
                if label == "idle" and before == "assemble":
                    seconds = (end - begin) / 60.0
                    b = next(i for i, (lo, hi) in enumerate(HOVER_BINS_S) if lo <= seconds < hi)
                    hover[b, 0] += sum(guess[t] == "assemble" for t in range(begin, end))
                    hover[b, 1] += end - begin
        print(f"{hand} hand: general-movement accuracy "
              f"{np.trace(confusion) / confusion.sum():.4f} over {confusion.sum()} frames")
        print("  truth x decoded, " + " ".join(MOVEMENTS))
        for i, row in enumerate(confusion):
            print(f"  {MOVEMENTS[i]:>9} " + " ".join(f"{v:8d}" for v in row))
        print("  most frequent errors: frames (truth, decoded, before, after, other hand)")
        for key, count in sorted(contexts.items(), key=lambda kv: -kv[1])[:8]:
            print(f"    {count:7d} {key}")
        print("  idle after assemble decoded as assemble, by the idle's length:")
        for (lo, hi), (wrong, total) in zip(HOVER_BINS_S, hover):
            span = f"{lo}-{hi} s" if hi < 1e9 else f">= {lo} s"
            print(f"    {span:>9}: {wrong:6d} of {total:6d} frames")


if __name__ == "__main__":
    main()
