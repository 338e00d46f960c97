"""The paper's 2-D experiment: both hands meet at a new point, with each coordination method.

    python3 paper_2d.py [OUT_DIR]      writes OUT_DIR/paper_2d.svg
"""
import sys

import matplotlib.pyplot as plt

import birp

out = sys.argv[1] if len(sys.argv) > 1 else "."
demos = birp.synthesize("bezier2d")
fig, axes = plt.subplots(1, 4, figsize=(16, 4), sharex=True, sharey=True)
for ax, method in zip(axes, ["none", "repr", "ctrl", "all"]):
    model = birp.fit(demos, coordination=method, samples=50)
    task = model.task
    task["end"] = {"left": [5, 5], "right": [5, 5]}  # the new meeting point
    motion = birp.generate(model, task)
    for i in range(len(demos)):
        ax.plot(*demos[i]["left"].T, "C0", alpha=0.3)
        ax.plot(*demos[i]["right"].T, "C1", alpha=0.3)
    ax.plot(*motion.left[:, :2].T, "C0", lw=2, label="left")
    ax.plot(*motion.right[:, :2].T, "C1", lw=2, label="right")
    ax.plot(5, 5, "k*", ms=12)
    gap = birp.motion_metrics(motion, [5, 5], demos)["final_gap"]
    ax.set_title(f"{method}: final gap {gap:.3f}")
axes[0].legend()
fig.savefig(f"{out}/paper_2d.svg")
