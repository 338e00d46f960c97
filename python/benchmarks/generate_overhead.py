"""What calling birp.generate (and a Controller cycle) from Python costs beyond the C++ itself.

    PYTHONPATH=build/python python3 python/benchmarks/generate_overhead.py [--cli build/python/bin/birp]

Per case: the median wall time of birp.generate over many calls, the median of the time the C++
generation itself took in the same calls (Motion.compute_seconds, measured inside the binding
around the same function `birp generate` calls), the median of their per-call difference (the binding's overhead:
argument conversion, the task dict through JSON, copying the states into numpy), and, with --cli,
the wall time of the `birp generate` process for the same model and task (process start, file
reading and writing included). Then the same for birp.Controller.cycle on the pouring model:
the wall time of a call against the cycle's own compute time (compute_ns).
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import birp


def cases():
    bezier = birp.synthesize("bezier2d")
    for method in ("none", "ctrl", "all"):
        model = birp.fit(bezier, coordination=method, samples=50)
        task = model.task
        task["end"] = {"left": [5, 5], "right": [5, 5]}
        yield f"bezier2d {method}", model, task, {}
    pouring = birp.fit(birp.synthesize("pouring"), coordination="repr", left_frames="start,end",
                       right_frames="cup,relative", components=4)
    yield "pouring leader-follower", pouring, pouring.task, {"mode": "leader-follower"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", help="the birp program, to time `birp generate` beside")
    parser.add_argument("--calls", type=int, default=200)
    args = parser.parse_args()
    print(f"{'case':26} {'python call':>12} {'C++ inside':>11} {'overhead':>10} {'CLI process':>12}")
    with tempfile.TemporaryDirectory() as tmp:
        for name, model, task, options in cases():
            wall, inside = [], []
            for _ in range(args.calls):
                begin = time.perf_counter()
                motion = birp.generate(model, task, **options)
                wall.append(time.perf_counter() - begin)
                inside.append(motion.compute_seconds)
            w, c = statistics.median(wall), statistics.median(inside)
            overhead = statistics.median(a - b for a, b in zip(wall, inside))
            process = ""
            if args.cli:
                model.save(os.path.join(tmp, "m.birp"))
                with open(os.path.join(tmp, "t.json"), "w") as f:
                    json.dump(task, f)
                command = [args.cli, "generate", "m.birp", "--task", "t.json", "-o", "o.csv"]
                if "mode" in options:
                    command += ["--mode", options["mode"]]
                runs = []
                for _ in range(20):
                    begin = time.perf_counter()
                    subprocess.run(command, cwd=tmp, check=True, capture_output=True)
                    runs.append(time.perf_counter() - begin)
                process = f"{statistics.median(runs) * 1e3:9.2f} ms"
            print(f"{name:26} {w * 1e3:9.3f} ms {c * 1e3:8.3f} ms {(w - c) * 1e6:7.1f} us "
                  f"{process:>12}")
    controller_overhead(args.calls * 10)


def controller_overhead(cycles):
    model = birp.fit(birp.synthesize("pouring"), coordination="repr", left_frames="start,end",
                     right_frames="cup,relative", components=4)
    task = model.task
    leader = birp.generate(model, task, mode="leader-follower").left[:, :3]
    controller = birp.Controller(model, task)
    q = birp.ik(task["start"]["right"], arm="right")["q"]
    controller.start(right=q)
    wall, inside = [], []
    for i in range(cycles):
        pose = {"position": leader[min(i // 30, len(leader) - 1)], "sequence": i, "stamp": i * 1e-3}
        begin = time.perf_counter()
        out = controller.cycle(i * 1e-3, leader=pose, right=q)
        wall.append(time.perf_counter() - begin)
        inside.append(out["compute_ns"] * 1e-9)
        q = out["right"]["joint_targets"]
    w, c = statistics.median(wall), statistics.median(inside)
    overhead = statistics.median(a - b for a, b in zip(wall, inside))
    print(f"{'Controller.cycle (pouring)':26} {w * 1e6:9.1f} us {c * 1e6:8.1f} us "
          f"{overhead * 1e6:7.1f} us")


if __name__ == "__main__":
    main()
