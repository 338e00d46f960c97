#!/usr/bin/python3
"""Checks a candump -L recording of a birp-runtime run against the runtime's own log,
independently of the project's decoders: NMT and controlword sequences (bring-up, then an
orderly shutdown, or with --fault-node the drive's EMCY and the others quick-stopped), every
drive enabled, the RPDO target positions of every controlled cycle in the
log found in order on the bus, and the last enabled targets written out in radians."""
import argparse
import csv
import math
import re
import struct
import sys
from collections import defaultdict

LINE = re.compile(r"^\((\d+\.\d+)\) (\S+) ([0-9A-F]+)#(#?)([0-9A-F]*)$")
# CURI's documented map (drivers/README.md): 2^19 increments per motor turn, 100:1 gear.
COUNTS_PER_RAD = 2 ** 19 * 100 / (2 * math.pi)
CONTROLLED = ("tracking", "finished", "waiting for the leader", "holding: leader stale")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--candump", required=True)
    parser.add_argument("--runtime-log", required=True)
    parser.add_argument("--nodes", type=int, default=7)
    parser.add_argument("--final-out", required=True, help="last enabled targets, rad, one line")
    parser.add_argument("--fault-node", type=int, default=0, help="the drive that raised EMCY")
    args = parser.parse_args()
    problems = []
    nodes = range(1, args.nodes + 1)

    nmt = []                   # (command, node) in order
    rpdo = defaultdict(list)   # node -> [(controlword, target counts)]
    enabled_seen = set()       # nodes whose statusword said operation enabled
    syncs = 0
    emcy = set()               # nodes that sent an EMCY
    vectors = []               # per SYNC: each node's latest RPDO before it
    latest = {}
    with open(args.candump) as log:
        for line in log:
            match = LINE.match(line.strip())
            if not match:
                problems.append(f"not a candump -L line: {line.strip()}")
                continue
            _, _, ident, fd, data = match.groups()
            if len(ident) != 3 or fd:
                continue  # the recording's marker (extended) and anything not CANopen classic
            can_id, payload = int(ident, 16), bytes.fromhex(data)
            if can_id == 0x000 and len(payload) == 2:
                nmt.append((payload[0], payload[1]))
            elif 0x080 < can_id <= 0x080 + args.nodes and len(payload) == 8:
                emcy.add(can_id - 0x080)
            elif can_id == 0x080:
                syncs += 1
                if len(latest) == args.nodes:
                    vectors.append(tuple(latest[n] for n in nodes))
            elif 0x200 < can_id <= 0x200 + args.nodes and len(payload) == 6:
                word, target = struct.unpack("<Hi", payload)
                rpdo[can_id - 0x200].append((word, target))
                latest[can_id - 0x200] = (word, target)
            elif 0x180 < can_id <= 0x180 + args.nodes and len(payload) == 6:
                if struct.unpack_from("<H", payload)[0] & 0x6F == 0x27:
                    enabled_seen.add(can_id - 0x180)

    for node in nodes:
        commands = [c for c, n in nmt if n in (0, node)]
        if commands[:1] != [0x82] or 0x01 not in commands or commands[-1:] != [0x80]:
            problems.append(f"node {node}: NMT sequence {[hex(c) for c in commands]}")
        words = [w for w, _ in rpdo[node]]
        changes = [w for i, w in enumerate(words) if i == 0 or w != words[i - 1]]
        bring_up = [0x0000, 0x0006, 0x0007, 0x000F]
        if not args.fault_node:
            ok = changes == bring_up + [0x0007, 0x0006, 0x0000]
        elif node == args.fault_node:
            ok = changes[:4] == bring_up
        else:
            ok = changes[:4] == bring_up and changes[-1:] == [0x0002]  # quick stop
        if not ok:
            problems.append(f"node {node}: controlword changes {[hex(w) for w in changes]}")
        if node not in enabled_seen:
            problems.append(f"node {node}: never reported operation enabled")

    if args.fault_node and emcy != {args.fault_node}:
        problems.append(f"EMCY from nodes {sorted(emcy)}, expected node {args.fault_node}")
    if not args.fault_node and emcy:
        problems.append(f"EMCY from nodes {sorted(emcy)}")

    # The log's controlled cycles, in order, among the enabled per-SYNC target vectors (the
    # runtime rounds radians to counts; 1 count of slack for the last digit of the log).
    with open(args.runtime_log) as f:
        rows = [r for r in csv.DictReader(f)
                if r["arm_phase"] == "operation enabled" and r["status"] in CONTROLLED]
    logged = [[float(r[f"target_q{j}"]) * COUNTS_PER_RAD for j in nodes] for r in rows]
    enabled = [[t for _, t in v] for v in vectors if all(w == 0x000F for w, _ in v)]
    found, i = 0, 0
    for want in logged:
        while i < len(enabled) and any(abs(c - w) > 1.0 for c, w in zip(enabled[i], want)):
            i += 1
        if i == len(enabled):
            break
        found += 1
    if not logged:
        problems.append("the runtime log has no controlled cycle")
    elif found != len(logged):
        problems.append(f"only {found} of the log's {len(logged)} controlled cycles' targets "
                        f"are on the bus in order")
    if not enabled:
        problems.append("no SYNC with every drive enabled")
    else:
        with open(args.final_out, "w") as out:
            out.write(",".join(f"{c / COUNTS_PER_RAD:.9f}" for c in enabled[-1]) + "\n")

    for p in problems[:30]:
        print("check_runtime_candump:", p)
    print(f"check_runtime_candump: {syncs} SYNCs, {len(enabled)} with every drive enabled, "
          f"{found}/{len(logged)} logged cycles matched, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
