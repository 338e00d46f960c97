#!/usr/bin/env python3
"""Seed corpora for the fuzz targets (tests/fuzz/CMakeLists.txt), one folder per target.

Made at test time, not committed, from the real inputs: the OptiTrack take and CURI's joint
limits in ../shared/data (third-party: read there, never copied into the project), the golden
model blobs, and CAN traffic recorded by candump in the vcan tests (recordings/). The rest (a
canonical CSV and NPY file, a task, a leader trajectory) are small files in the documented
formats (docs/demonstrations.md), the NPY one written by numpy itself.
"""
import argparse
import io
import json
import pathlib
import re

import numpy as np

FRAMES_PER_SEED = 48


def motive_seeds(take_path):
    """The real take cut to its header and a few rows, its frame counts made to match."""
    lines = take_path.read_bytes().split(b"\r\n")
    data_start = next(i for i, line in enumerate(lines) if line.startswith(b"Frame,"))
    seeds = {}
    for rows in (3, 40):
        kept = lines[:data_start + 1 + rows]
        kept[0] = re.sub(rb"(Total (Exported )?Frames( in Take)?),\d+",
                         lambda m: m.group(1) + b"," + str(rows).encode(), kept[0])
        seeds[f"take_{rows}_rows.csv"] = b"\r\n".join(kept) + b"\r\n"
    # An occlusion: the right hand's cells empty for two frames.
    occluded = seeds["take_40_rows.csv"].split(b"\r\n")
    for row in (data_start + 10, data_start + 11):
        cells = occluded[row].split(b",")
        cells[21:28] = [b""] * 7
        occluded[row] = b",".join(cells)
    seeds["take_occluded.csv"] = b"\r\n".join(occluded)
    return seeds


def demonstration_table():
    """Two 3-D demonstrations of five samples with orientations and one object."""
    columns = ["demo", "time"]
    for body in ("left", "right", "cup"):
        columns += [f"{body}_{a}" for a in ("x", "y", "z", "qx", "qy", "qz", "qw")]
    rows = []
    for demo in range(2):
        for k in range(5):
            t = 0.1 * k
            row = [demo, t]
            for b, body in enumerate(("left", "right", "cup")):
                angle = 0.1 * k * (b + 1)
                row += [0.5 + t, 0.2 * (1 - 2 * (b % 2)), 0.9 + 0.1 * demo,
                        0.0, 0.0, np.sin(angle / 2), np.cos(angle / 2)]
            rows.append(row)
    return columns, rows


def csv_seeds():
    columns, rows = demonstration_table()
    full = ",".join(columns) + "\n" + "".join(",".join(repr(float(v)) if i > 0 else str(v)
                                                       for i, v in enumerate(r)) + "\n"
                                               for r in rows)
    planar = "demo,time,left_x,left_y,right_x,right_y\n0,0,0,0,1,1\n0,0.5,1,2,3,4\n0,1,2,2,4,4\n"
    return {"pouring.csv": full.encode(), "planar.csv": planar.encode()}


def npy_seeds():
    columns, rows = demonstration_table()
    dtype = [(c, "<i8" if c == "demo" else "<f8") for c in columns]
    records = np.array([tuple(r) for r in rows], dtype=dtype)
    seeds = {}
    for name, array, version in (("pouring.npy", records, (1, 0)),
                                 ("pouring_f4_v2.npy", records.astype(
                                     [(c, "<i4" if c == "demo" else "<f4") for c in columns]),
                                  (2, 0))):
        out = io.BytesIO()
        np.lib.format.write_array(out, array, version=version)
        seeds[name] = out.getvalue()
    return seeds


def task_seeds():
    pouring = {"dimension": 3,
               "start": {"left": [0.65, 0.19, 0.94], "right": [0.65, -0.27, 1.0]},
               "end": {"left": [0.79, 0.07, 1.03], "right": [0.79, -0.06, 1.2]},
               "objects": [{"name": "cup", "position": [0.62, 0.19, 0.9],
                            "orientation": [0, 0, 0.0406, 0.9992]}]}
    planar = {"dimension": 2, "start": {"left": [0, 0], "right": [10, 0]},
              "end": {"left": [5, 5], "right": [5, 5]}}
    return {"pouring.task.json": json.dumps(pouring, indent=1).encode(),
            "planar.task.json": json.dumps(planar).encode()}


def runtime_settings_seeds(config_path):
    """birp-runtime's files: the shipped configuration (first byte even) with a [task] filled in,
    and the task files (odd)."""
    config = config_path.read_bytes()
    task = (b"[task]\nstart_left = [0.5, 0.3, 1.0]\n"
            b"objects = [[0.7, 0.0, 0.9], [0.7, 0.0, 0.9, 0.0, 0.0, 0.7071068, 0.7071068]]\n")
    seeds = {"shipped.toml": b"\x00" + config,
             "task.toml": b"\x00" + config.replace(b"[task]\n", task, 1)}
    for name, text in task_seeds().items():
        seeds[name] = b"\x01" + text
    return seeds


def trajectory_seeds():
    lines = ["time,x,y,z,qx,qy,qz,qw"]
    for k in range(6):
        angle = 0.2 * k
        lines.append(f"{0.03 * k},{0.65 + 0.01 * k},0.19,0.94,0,0,{np.sin(angle / 2)!r},"
                     f"{np.cos(angle / 2)!r}")
    return {"leader.csv": ("\n".join(lines) + "\n").encode()}


def joint_limits_seeds(curi_path):
    """CURI's right arm: Panda limits and velocities, as birp-sim-arm --limits takes them."""
    joints = [j for j in json.loads(curi_path.read_text())["right"]
              if j["type"] == "revolute" and j["role"].startswith("arm joint")]
    lines = ["min,max,max_velocity,initial"]
    lines += [f"{j['lower']},{j['upper']},{j['velocity']},{(j['lower'] + j['upper']) / 2}"
              for j in joints]
    # The first byte is the target's joint count (1 + byte % 8).
    return {"curi_right.csv": bytes([len(joints) - 1]) + ("\n".join(lines) + "\n").encode()}


CANDUMP = re.compile(r"^\((\d+\.\d+)\) \S+ ([0-9A-F]{3})(##([0-9A-F])|#)([0-9A-F]*)$")


def candump_frames(path):
    """(time, id, fd, brs, data) of the standard frames of a candump -L style log."""
    for line in path.read_text().splitlines():
        m = CANDUMP.match(line)
        if m:
            flags = int(m.group(4), 16) if m.group(4) else 0
            yield (float(m.group(1)), int(m.group(2), 16), m.group(4) is not None,
                   bool(flags & 1), bytes.fromhex(m.group(5)))


def frame_source_bytes(frame):
    """One frame as tests/fuzz/frame_source.hpp decodes it: identifier and data taken as given."""
    _, can_id, fd, brs, data = frame
    flags = 0x20 | 0x40 | (0x02 if fd else 0) | (0x10 if brs else 0)
    return bytes([flags, can_id >> 8, can_id & 0xFF, len(data)]) + data


def bus_seeds(recordings, prefix, between):
    """Windows of recorded traffic: `prefix` bytes, then each frame and its `between` byte (or the
    milliseconds since the previous frame, for the targets that advance their clock by it)."""
    seeds = {}
    for log in sorted(recordings.glob("*.candump.log")):
        frames = list(candump_frames(log))
        for start in range(0, len(frames), FRAMES_PER_SEED):
            window = frames[start:start + FRAMES_PER_SEED]
            out = bytearray(prefix)
            for i, frame in enumerate(window):
                out += frame_source_bytes(frame)
                if between is None:
                    gap = frame[0] - window[i - 1][0] if i > 0 else 0.0
                    out.append(min(255, max(0, round(gap * 1000))))
                else:
                    out.append(between)
            seeds[f"{log.name.split('.')[0]}_{start:05d}"] = bytes(out)
    return seeds


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--shared", type=pathlib.Path, required=True)
    parser.add_argument("--golden", type=pathlib.Path, required=True)
    parser.add_argument("--recordings", type=pathlib.Path, required=True)
    parser.add_argument("--runtime-config", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    args = parser.parse_args()
    take = next((args.shared / "data" / "optitrack").glob("Take *.csv"))
    seeds = {
        "leader_pose_fuzz": bus_seeds(args.recordings, b"", None),
        "simulated_arm_fuzz": bus_seeds(args.recordings, b"", None),
        # Operation enabled (first byte odd), a master step after every frame (byte 0).
        "arm_master_fuzz": bus_seeds(args.recordings, b"\x01", 0),
        "leader_trajectory_fuzz": trajectory_seeds(),
        "joint_limits_fuzz": joint_limits_seeds(args.shared / "data" / "curi" / "curi_arms.json"),
        "model_blob_fuzz": {p.name: p.read_bytes() for p in sorted(args.golden.glob("*.birp"))},
        "csv_table_fuzz": csv_seeds(),
        "npy_table_fuzz": npy_seeds(),
        "motive_take_fuzz": motive_seeds(take),
        "task_json_fuzz": task_seeds(),
        "runtime_settings_fuzz": runtime_settings_seeds(args.runtime_config),
    }
    for target, files in seeds.items():
        folder = args.out / target
        folder.mkdir(parents=True, exist_ok=True)
        for old in folder.iterdir():
            old.unlink()
        for name, content in files.items():
            (folder / name).write_bytes(content)
        print(f"{target}: {len(files)} seeds")


if __name__ == "__main__":
    main()
