#!/usr/bin/python3
"""Checks a candump -L recording of an arm bring-up, stream and shutdown, independently of the
project's decoders: identifiers, lengths, the SDO configuration, NMT, the SYNC count, the
controlword sequence, the streamed targets, and that each drive's feedback follows them."""
import argparse
import csv
import re
import struct
import sys
from collections import defaultdict

LINE = re.compile(r"^\((\d+\.\d+)\) (\S+) ([0-9A-F]+)#(#?)([0-9A-F]*)$")
MARKERS = (0x1BADCAFE, 0x1BADCAFF)  # the recording's start and end (candump_recording.hpp)
EXPECTED_LENGTH = {"nmt": 2, "sync": 0, "emcy": 8, "tpdo": 6, "rpdo": 6, "sdo_tx": 8, "sdo_rx": 8,
                   "heartbeat": 1}
# What our master must configure on every drive (index, subindex) -> value.
REQUIRED_WRITES = {(0x1600, 1): 0x60400010, (0x1600, 2): 0x607A0020, (0x1A00, 1): 0x60410010,
                   (0x1A00, 2): 0x60640020, (0x1600, 0): 2, (0x1A00, 0): 2, (0x6060, 0): 8,
                   (0x1400, 2): 1, (0x1800, 2): 1}


def kind_of(can_id, nodes):
    if can_id == 0x000:
        return "nmt", 0
    if can_id == 0x080:
        return "sync", 0
    for name, base in (("emcy", 0x080), ("tpdo", 0x180), ("rpdo", 0x200), ("sdo_tx", 0x580),
                       ("sdo_rx", 0x600), ("heartbeat", 0x700)):
        if base < can_id <= base + nodes:
            return name, can_id - base
    return None, 0


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--log", required=True)
    parser.add_argument("--targets", required=True)
    parser.add_argument("--nodes", type=int, required=True)
    parser.add_argument("--syncs", type=int, required=True)
    args = parser.parse_args()
    problems = []

    frames = []  # (kind, node, bytes)
    with open(args.log) as log:
        for number, line in enumerate(log, 1):
            match = LINE.match(line.strip())
            if not match:
                problems.append(f"line {number}: not a candump -L line: {line.strip()}")
                continue
            _, _, ident, fd, data = match.groups()
            can_id = int(ident, 16)
            if len(ident) == 8 and can_id in MARKERS:
                continue
            if fd or len(ident) != 3:
                problems.append(f"line {number}: unexpected FD or extended frame {ident}")
                continue
            payload = bytes.fromhex(data)
            kind, node = kind_of(can_id, args.nodes)
            if kind is None:
                problems.append(f"line {number}: unexpected identifier {can_id:03X}")
                continue
            if len(payload) != EXPECTED_LENGTH[kind]:
                problems.append(f"line {number}: {kind} of node {node} has {len(payload)} bytes")
                continue
            frames.append((kind, node, payload))

    # SDO: every request answered without abort; the required mapping written on every node.
    written = defaultdict(dict)
    for kind, node, p in frames:
        if kind == "sdo_rx" and p[0] & 0xE0 == 0x20:
            size = 4 - ((p[0] >> 2) & 3) if p[0] & 1 else 4
            index, sub = struct.unpack_from("<HB", p, 1)
            written[node][(index, sub)] = int.from_bytes(p[4:4 + size], "little")
        if kind == "sdo_tx" and p[0] == 0x80:
            problems.append(f"node {node} aborted an SDO: {p.hex()}")
    for node in range(1, args.nodes + 1):
        for key, value in REQUIRED_WRITES.items():
            if written[node].get(key) != value:
                problems.append(f"node {node}: {key[0]:04X}:{key[1]} = {written[node].get(key)}, "
                                f"expected {value:#x}")
        if written[node].get((0x1017, 0), 0) == 0:
            problems.append(f"node {node}: no heartbeat configured")

    # NMT: reset communication, start, and pre-operational at the end, for every node.
    nmt = [(p[0], p[1]) for kind, _, p in frames if kind == "nmt"]
    for node in range(1, args.nodes + 1):
        commands = [c for c, n in nmt if n in (0, node)]
        if commands[:1] != [0x82] or 0x01 not in commands or commands[-1:] != [0x80]:
            problems.append(f"node {node}: NMT sequence {[hex(c) for c in commands]}")

    syncs = sum(1 for kind, _, _ in frames if kind == "sync")
    if syncs != args.syncs:
        problems.append(f"{syncs} SYNC frames recorded, the master sent {args.syncs}")

    # Controlwords: switch on in the CiA 402 order, shut down in the reverse one.
    for node in range(1, args.nodes + 1):
        words = [struct.unpack_from("<H", p)[0] for kind, n, p in frames
                 if kind == "rpdo" and n == node]
        changes = [w for i, w in enumerate(words) if i == 0 or w != words[i - 1]]
        if changes != [0x0000, 0x0006, 0x0007, 0x000F, 0x0007, 0x0006, 0x0000]:
            problems.append(f"node {node}: controlword changes {[hex(w) for w in changes]}")

    # Targets: the streamed ones appear in order in the RPDOs, and each drive's next TPDO after
    # a SYNC reports the target it got before that SYNC (CSP within the limits).
    wanted = defaultdict(list)
    with open(args.targets) as f:
        for row in csv.DictReader(f):
            wanted[int(row["node"])].append(int(row["target_counts"]))
    for node in range(1, args.nodes + 1):
        sent = [struct.unpack_from("<Hi", p)[1] for kind, n, p in frames
                if kind == "rpdo" and n == node]
        w = wanted[node]
        if not any(sent[i:i + len(w)] == w for i in range(len(sent) - len(w) + 1)):
            problems.append(f"node {node}: the {len(w)} streamed targets are not in the RPDOs")
        # Each SYNC while the drive is NMT operational yields exactly one TPDO of it (type 1),
        # so the i-th TPDO answers the i-th SYNC after the start, however late it comes.
        started = max(i for i, (kind, n, p) in enumerate(frames)
                      if kind == "nmt" and p[0] == 0x01 and p[1] in (0, node))
        stopped = min([i for i, (kind, n, p) in enumerate(frames)
                       if i > started and kind == "nmt" and p[0] == 0x80 and p[1] in (0, node)]
                      + [len(frames)])
        commanded, feedback, last = [], [], (0, None)
        for kind, n, p in frames[started:stopped]:
            if kind == "rpdo" and n == node:
                last = struct.unpack_from("<Hi", p)
            elif kind == "sync":
                commanded.append(last)
        for kind, n, p in frames[started:]:
            if kind == "tpdo" and n == node:
                feedback.append(struct.unpack_from("<Hi", p))
        if len(feedback) != len(commanded):
            problems.append(f"node {node}: {len(feedback)} TPDOs for {len(commanded)} SYNCs")
        checked = 0
        for (cw, target), (status, actual) in zip(commanded, feedback):
            if cw == 0x000F and status & 0x6F == 0x27:  # enabled, and the drive says so
                checked += 1
                if actual != target:
                    problems.append(f"node {node}: actual {actual} after target {target}")
                    break
        if checked < len(w) - 5:
            problems.append(f"node {node}: only {checked} feedback samples checked")

    for p in problems[:30]:
        print("check_candump:", p)
    print(f"check_candump: {len(frames)} frames, {syncs} SYNCs, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
