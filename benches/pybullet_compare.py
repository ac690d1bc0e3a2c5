#!/usr/bin/env python3
"""Side-by-side: monologue's rapier3d tabletop against PyBullet, same scene,
same primitive, same settle rule, timed in the same run.

    pip install pybullet numpy
    python3 benches/pybullet_compare.py [RUNS]

The scene: a fixed table slab (top at z = 0), a fixed bowl 12 cm across built
from a square floor and 16 wall boxes leaning out 0.35 rad on one body, and
three 4 cm blocks of 10 g, as in monologue's `Table`.

One action is the end of pick-and-place: the block has been carried to 15 cm
above the bowl (at its centre plus 0-12 mm); it is lowered until contact,
released, and the world steps at 240 Hz until every dynamic body has moved
less than 0.01 m/s (at its farthest point) for 0.05 s, at most 480 steps. The
clock runs from the carry's end to settled.

Lowering differs the way the two libraries allow: PyBullet has no convex
shape cast, so the held block descends 1 cm per simulation step (CLIPort's
speed) until a contact shows up; monologue finds the contact with one shape
cast. Both sides also report release-to-settled alone, from the same start (1
mm above the bowl's floor) under the identical settle rule: that isolates
the engines' stepping. PyBullet runs with 10 solver iterations (its default
is 50), monologue with 1 plus rapier's stabilization pass. Our side is
`cargo run --release --example settle_timing`.
"""

import math
import statistics
import subprocess
import sys
import time

import pybullet as p

HZ = 240.0
MAX_STEPS = 480
THRESHOLD = 0.01
STILL_STEPS = int(0.05 * HZ)


def build():
    p.resetSimulation()
    p.setGravity(0, 0, -9.81)
    p.setTimeStep(1.0 / HZ)
    table = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.6, 0.6, 0.05])
    p.createMultiBody(0, table, basePosition=[0, -0.5, -0.05])
    # The bowl: base disk and 16 leaning wall boxes on one fixed body.
    r, h, wall, lean, base = 0.06, 0.05, 0.004, 0.35, 0.75
    seg_half = math.pi * r / 16 * 1.15
    wall_h = h / max(math.cos(lean), 0.2) / 2
    shapes, halves, poses, orns = [p.GEOM_BOX], [[r * base, r * base, wall]], [[0, 0, wall]], [[0, 0, 0, 1]]
    radius = r * base + r * (1 - base) * 0.5
    for k in range(16):
        th = k / 16 * 2 * math.pi
        shapes.append(p.GEOM_BOX)
        halves.append([wall, seg_half, wall_h])
        poses.append([radius * math.cos(th), radius * math.sin(th), h / 2])
        orns.append(p.getQuaternionFromEuler([0, lean, th]))
    bowl = p.createCollisionShapeArray(
        shapeTypes=shapes,
        halfExtents=halves,
        collisionFramePositions=poses,
        collisionFrameOrientations=orns,
    )
    bowl_id = p.createMultiBody(0, bowl, basePosition=[0.1, -0.5, 0])
    cube = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.02, 0.02, 0.02])
    blocks = [p.createMultiBody(0.01, cube, basePosition=pos) for pos in ([-0.1, -0.5, 0.02], [-0.2, -0.35, 0.02], [0.15, -0.3, 0.02])]
    for body in [bowl_id] + blocks:
        p.changeDynamics(body, -1, lateralFriction=0.6, restitution=0.0)
    return bowl_id, blocks


def settle():
    still = 0
    for step in range(1, MAX_STEPS + 1):
        p.stepSimulation()
        moving = False
        for body in range(p.getNumBodies()):
            if p.getBodyInfo(body) and p.getDynamicsInfo(body, -1)[0] > 0:
                v, w = p.getBaseVelocity(body)
                speed = math.sqrt(sum(x * x for x in v)) + math.sqrt(sum(x * x for x in w)) * 0.035
                if speed > THRESHOLD:
                    moving = True
                    break
        still = 0 if moving else still + 1
        if still >= STILL_STEPS:
            return step
    return MAX_STEPS


def pybullet_times(runs):
    p.connect(p.DIRECT)
    p.setPhysicsEngineParameter(numSolverIterations=10)
    full, settle_only, steps = [], [], []
    for k in range(runs):
        _, blocks = build()
        settle()
        off = (k % 5) * 0.003
        block = blocks[0]
        start = time.perf_counter()
        # Carried to 15 cm; lowered 1 cm per step until it touches something.
        z = 0.15
        while True:
            p.resetBasePositionAndOrientation(block, [0.1 + off, -0.5, z], [0, 0, 0, 1])
            p.resetBaseVelocity(block, [0, 0, 0], [0, 0, 0])
            p.stepSimulation()
            if p.getContactPoints(bodyA=block) or z < 0.0:
                break
            z -= 0.01
        settle()
        full.append((time.perf_counter() - start) * 1e6)
        # The same release from an identical start: 1 mm above the bowl's floor.
        _, blocks = build()
        settle()
        block = blocks[0]
        released = time.perf_counter()
        p.resetBasePositionAndOrientation(block, [0.1 + off, -0.5, 0.008 + 0.001 + 0.02], [0, 0, 0, 1])
        p.resetBaseVelocity(block, [0, 0, 0], [0, 0, 0])
        steps.append(settle())
        settle_only.append((time.perf_counter() - released) * 1e6)
    p.disconnect()
    return statistics.median(full), statistics.median(settle_only), statistics.median(steps)


def ours(runs):
    out = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "--example", "settle_timing", str(runs)],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    # "lowered-and-settled: median 150 us; release-to-settled: median 142 us, ..."
    words = out.replace(",", " ").replace(";", " ").split()
    medians = [float(words[i + 1]) for i, w in enumerate(words) if w == "median" and words[i + 2] == "us"]
    return medians[0], medians[1], out.strip()


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    ours_full, ours_settle, line = ours(runs)
    pb_full, pb_settle, pb_steps = pybullet_times(runs)
    print(f"monologue (rapier3d): {line}")
    print(f"pybullet {p.getAPIVersion()}: lowered-and-settled: median {pb_full:.0f} us; release-to-settled: median {pb_settle:.0f} us, median {pb_steps:.0f} steps at 240 Hz ({runs} runs)")
    print(f"ratio per action (lower until contact, release, settle): pybullet / monologue = {pb_full / ours_full:.1f}x")
    print(f"ratio release-to-settled only (same start, identical rule): pybullet / monologue = {pb_settle / ours_settle:.1f}x")


if __name__ == "__main__":
    main()
