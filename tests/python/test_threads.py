"""A workspace per thread: the same numbers as one thread, and a workspace refuses other threads."""

import threading

import numpy as np
import pytest

import hexbench


def commands(hexapod, count, seed):
    rng = np.random.default_rng(seed)
    return hexapod.home_pose + rng.uniform(-1, 1, (count, 6)) * [3e-3, 3e-3, 3e-3, 0.003, 0.003, 0.003]


def sweep(hexapod, poses):
    """Solves and compensates each pose in a fresh workspace of this thread."""
    ws = hexbench.CompliantModel(hexapod).workspace()
    out = []
    for k, pose in enumerate(poses):
        s = ws.solve(pose, elevation_deg=30 + 10 * (k % 3))
        c = ws.compensate(pose, elevation_deg=60)
        out.append(np.concatenate([s.pose, c.motor_angles]))
    return np.array(out)


def test_two_threads_with_their_own_workspaces_give_what_one_thread_gives(hexapod):
    poses = [commands(hexapod, 12, 1), commands(hexapod, 12, 2)]
    alone = [sweep(hexapod, p) for p in poses]
    together = [None, None]

    def work(k):
        together[k] = sweep(hexapod, poses[k])

    threads = [threading.Thread(target=work, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # The same operations in the same order on separate Simbody systems: bit for bit.
    for k in (0, 1):
        np.testing.assert_array_equal(together[k], alone[k])


def test_a_workspace_refuses_a_thread_that_did_not_make_it(hexapod):
    ws = hexbench.CompliantModel(hexapod).workspace()
    ws.solve(hexapod.home_pose)
    caught = []

    def other():
        try:
            ws.solve(hexapod.home_pose)
        except hexbench.ThreadError as e:
            caught.append(str(e))

    t = threading.Thread(target=other)
    t.start()
    t.join()
    assert len(caught) == 1 and "belongs to the thread that made it" in caught[0]
    ws.solve(hexapod.home_pose)  # still its own thread's


def test_a_hexapod_is_shared_by_threads(hexapod):
    poses = commands(hexapod, 5000, 3)
    results = [None] * 4

    def work(k):
        results[k] = hexapod.ik(poses)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, hexapod.ik(poses))


def test_modes_may_be_read_by_any_thread(hexapod):
    modes = hexbench.CompliantModel(hexapod).workspace().modes()
    seen = []
    t = threading.Thread(target=lambda: seen.append(modes.compliance([10.0])[0, 0, 0]))
    t.start()
    t.join()
    assert seen[0] == modes.compliance([10.0])[0, 0, 0]
