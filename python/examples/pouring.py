"""Pouring, from demonstrations to a motion: the right hand (the bottle) follows the left (the
cup) and pours from a fixed pose relative to it, wherever the cup is served.

    python3 pouring.py [OUT_DIR]    writes pouring.birp, pouring_motion.csv and pouring.svg there
"""
import sys

import matplotlib.pyplot as plt
import numpy as np

import birp

out = sys.argv[1] if len(sys.argv) > 1 else "."
demos = birp.synthesize("pouring", demos=6, seed=1)  # or birp.load_demonstrations("takes.csv")
# The follower learns in the cup's frame and relative to the leader; the leader from its own start
# and end. Four components and two frames: the robot's default build holds it.
model = birp.fit(demos, coordination="repr", left_frames="start,end", right_frames="cup,relative",
                 components=4, progress=lambda m, i, ll: print(f"\r{m} EM {i}", end=""))
print(f"\n{model}: {model.inspect()['right']['frames']}")
model.save(f"{out}/pouring.birp")

# Serve the cup 14 cm further away: the cup, and the leader's end, move.
task = model.task
shift = np.array([0.0, -0.14, 0.0])
task["end"]["left"] = np.array(task["end"]["left"]) + shift  # numpy arrays are fine here
task["objects"][0]["position"] = np.array(task["objects"][0]["position"]) + shift
original = birp.generate(model, mode="leader-follower")
moved = birp.generate(model, task, mode="leader-follower")
moved.save(f"{out}/pouring_motion.csv")

fig = plt.figure(figsize=(12, 5))
ax = fig.add_subplot(1, 2, 1, projection="3d")
for motion, style, name in [(original, ":", "mean task"), (moved, "-", "cup moved 14 cm")]:
    ax.plot(*motion.left[:, :3].T, "C0" + style, label=f"cup hand, {name}")
    ax.plot(*motion.right[:, :3].T, "C1" + style, label=f"bottle hand, {name}")
ax.legend(fontsize=7)
ax2 = fig.add_subplot(1, 2, 2)
for motion, style, name in [(original, ":", "mean task"), (moved, "-", "cup moved 14 cm")]:
    relative = motion.right[:, :3] - motion.left[:, :3]
    ax2.plot(motion.time, np.linalg.norm(relative, axis=1), "k" + style, label=name)
ax2.set_xlabel("time (s)")
ax2.set_ylabel("bottle to cup hand (m)")
ax2.legend()
fig.savefig(f"{out}/pouring.svg")
print(f"bottle-to-cup distance at the end: {np.linalg.norm(relative[-1]):.3f} m")
