#!/usr/bin/python3
"""An independent CANopen master, written with python3-can only (no project code), brings up
birp-sim-arm: NMT, SDO configuration of the PDO mapping, cyclic synchronous position confirmed,
the CiA 402 enable sequence over RPDO/TPDO on SYNC, a small motion, and an orderly shutdown."""
import argparse
import os
import struct
import subprocess
import sys
import time

import can

NODES = range(1, 8)


class Master:
    def __init__(self, channel):
        self.bus = can.Bus(interface="socketcan", channel=channel, receive_own_messages=False)

    def send(self, can_id, data):
        self.bus.send(can.Message(arbitration_id=can_id, data=bytes(data), is_extended_id=False))

    def wait_for(self, accept, timeout=2.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            msg = self.bus.recv(timeout=deadline - time.monotonic())
            if msg is not None and not msg.is_error_frame and accept(msg):
                return msg
        raise TimeoutError("no answer")

    def nmt(self, command, node):
        self.send(0x000, [command, node])

    def sdo(self, node, index, sub, value=None, size=None):
        """Expedited download (value given) or upload; returns (value or None, abort code)."""
        if value is None:
            request = [0x40, index & 0xFF, index >> 8, sub, 0, 0, 0, 0]
        else:
            request = [0x23 | ((4 - size) << 2), index & 0xFF, index >> 8, sub]
            request += list(value.to_bytes(4, "little", signed=value < 0))
        self.send(0x600 + node, request)
        answer = self.wait_for(lambda m: m.arbitration_id == 0x580 + node)
        d = answer.data
        if (d[1] | d[2] << 8, d[3]) != (index, sub):
            raise RuntimeError(f"node {node}: answer for another object {d.hex()}")
        if d[0] == 0x80:
            return None, struct.unpack_from("<I", d, 4)[0]
        if value is None:
            n = 4 - ((d[0] >> 2) & 3) if d[0] & 1 else 4
            return int.from_bytes(d[4:4 + n], "little"), 0
        if d[0] != 0x60:
            raise RuntimeError(f"node {node}: bad download answer {d.hex()}")
        return value, 0

    def write(self, node, index, sub, value, size):
        _, abort = self.sdo(node, index, sub, value, size)
        if abort:
            raise RuntimeError(f"node {node}: {index:04X}:{sub} aborted {abort:08X}")


def expect(condition, what):
    if not condition:
        raise AssertionError(what)


def configure(master, node):
    master.nmt(0x82, node)
    master.wait_for(lambda m: m.arbitration_id == 0x700 + node and m.data[0] == 0)
    device, _ = master.sdo(node, 0x1000, 0)
    expect(device == 0x00020192, f"node {node}: device type {device:#x}")
    _, abort = master.sdo(node, 0x2000, 0)
    expect(abort == 0x06020000, f"node {node}: reading 0x2000 gave abort {abort:#x}")
    master.write(node, 0x1017, 0, 50, 2)
    for comm, mapping, cob, entries in ((0x1400, 0x1600, 0x200, (0x60400010, 0x607A0020)),
                                        (0x1800, 0x1A00, 0x180, (0x60410010, 0x60640020))):
        master.write(node, comm, 1, 0x80000000 | (cob + node), 4)
        master.write(node, comm, 2, 1, 1)
        master.write(node, mapping, 0, 0, 1)
        for sub, entry in enumerate(entries, 1):
            master.write(node, mapping, sub, entry, 4)
        master.write(node, mapping, 0, len(entries), 1)
        master.write(node, comm, 1, cob + node, 4)
    master.write(node, 0x60C2, 1, 10, 1)
    master.write(node, 0x60C2, 2, 0xFD, 1)  # 10 * 10^-3 s
    master.write(node, 0x6060, 0, 8, 1)
    mode, _ = master.sdo(node, 0x6061, 0)
    expect(mode == 8, f"node {node}: 0x6061 = {mode}")


def cycle(master, controlwords, targets):
    """RPDOs, SYNC, then the TPDO of every node: {node: (statusword, actual)}."""
    for node in NODES:
        master.send(0x200 + node, struct.pack("<Hi", controlwords[node], targets[node]))
    master.send(0x080, [])
    feedback = {}
    while len(feedback) < len(NODES):
        m = master.wait_for(lambda m: 0x180 < m.arbitration_id <= 0x187)
        feedback[m.arbitration_id - 0x180] = struct.unpack("<Hi", m.data)
    return feedback


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sim", required=True)
    args = parser.parse_args()
    channel = os.environ["BIRP_CAN_IF"]
    master = Master(channel)
    sim = subprocess.Popen([args.sim, "--interface", channel])
    try:
        seen = set()
        deadline = time.monotonic() + 20
        while seen != set(NODES) and time.monotonic() < deadline:
            m = master.bus.recv(timeout=0.5)
            if m is not None and 0x700 < m.arbitration_id <= 0x707 and m.data[0] == 0:
                seen.add(m.arbitration_id - 0x700)
        expect(seen == set(NODES), f"boot-ups from {sorted(seen)}")
        for node in NODES:
            configure(master, node)
        master.nmt(0x01, 0)
        feedback = cycle(master, {n: 0 for n in NODES}, {n: 0 for n in NODES})
        targets = {n: feedback[n][1] for n in NODES}  # target := actual before enabling
        for word, state in ((0x06, 0x21), (0x07, 0x23), (0x0F, 0x27)):
            feedback = cycle(master, {n: word for n in NODES}, targets)
            feedback = cycle(master, {n: word for n in NODES}, targets)
            for n in NODES:
                expect(feedback[n][0] & 0x6F == state, f"node {n}: statusword {feedback[n][0]:#x}")
        for k in range(1, 101):  # 100 counts per cycle: far below any velocity limit
            sent = {n: targets[n] + 100 * k * (1 if n % 2 else -1) for n in NODES}
            feedback = cycle(master, {n: 0x0F for n in NODES}, sent)
            for n in NODES:
                expect(feedback[n][1] == sent[n], f"node {n}: actual {feedback[n][1]} != {sent[n]}")
        # Heartbeats: every node operational (state 5), at the 50 ms we configured.
        beats = {}
        deadline = time.monotonic() + 2
        while len(beats) < len(NODES) and time.monotonic() < deadline:
            m = master.bus.recv(timeout=0.2)
            if m is not None and 0x700 < m.arbitration_id <= 0x707:
                beats[m.arbitration_id - 0x700] = m.data[0]
        expect(beats == {n: 5 for n in NODES}, f"heartbeats {beats}")
        for word, state in ((0x07, 0x23), (0x06, 0x21), (0x00, 0x40)):
            feedback = cycle(master, {n: word for n in NODES}, sent)
            feedback = cycle(master, {n: word for n in NODES}, sent)
            for n in NODES:
                mask = 0x4F if state == 0x40 else 0x6F
                expect(feedback[n][0] & mask == state, f"node {n}: statusword {feedback[n][0]:#x}")
        master.nmt(0x80, 0)
        print("python_master: 7 drives configured, enabled, moved and shut down")
    except (AssertionError, TimeoutError, RuntimeError) as problem:
        print(f"python_master: FAILED: {problem}")
        return 1
    finally:
        sim.terminate()
        code = sim.wait(timeout=20)
        master.bus.shutdown()
    if code != 0:
        print(f"python_master: birp-sim-arm exited with {code}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
