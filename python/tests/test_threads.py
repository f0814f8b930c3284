# Two objects on two Python threads give the sequential results, and the GIL is released
# while they compute (a Python thread keeps running meanwhile); calls on one object from two
# threads are serialized, not corrupted.
import contextlib
import threading
import time

import numpy as np

import isometric_shape_interpolation as isi
from conftest import bent_tube

TIMES = np.linspace(-0.25, 1.25, 13)


def key_frames(seed):
    V0, F = bent_tube(24, 48, bend=0.3 * seed)
    V1, _ = bent_tube(24, 48, bend=1.0 + 0.5 * seed, twist=0.2 * seed)
    return F, V0, V1


def sequence(F, V0, V1, **options):
    interpolation = isi.Interpolation(F, [V0, V1], **options)
    shapes = [interpolation.interpolate(t) for t in TIMES]
    interpolation.precompute_reduced_model()
    shapes += [interpolation.interpolate(t) for t in TIMES]
    return shapes


@contextlib.contextmanager
def python_thread_counting(period):
    """A Python thread that counts every `period` seconds while the block runs; yields the count
    (a one-element list), which only grows while no call holds the GIL."""
    ticks = [0]
    done = threading.Event()

    def counter():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(period)

    thread = threading.Thread(target=counter)
    thread.start()
    try:
        yield ticks
    finally:
        done.set()
        thread.join()


def test_two_objects_on_two_threads_match_the_sequential_runs():
    inputs = [key_frames(1), key_frames(2)]
    options = [dict(), dict(frame_solver="direct", polish_iterations=2)]
    sequential = [sequence(*inputs[i], **options[i]) for i in range(2)]
    results = [None, None]
    errors = []

    def work(i):
        try:
            results[i] = sequence(*inputs[i], **options[i])
        except Exception as e:  # reported below: an assertion in a thread is lost
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    with python_thread_counting(0.001) as ticks:
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    assert not errors, errors
    for i in range(2):
        for a, b in zip(results[i], sequential[i]):
            assert np.array_equal(a, b)
    # A Python thread ran while the two computed: they did not hold the GIL throughout.
    assert ticks[0] > 5


def test_one_object_shared_by_threads_is_serialized():
    F, V0, V1 = key_frames(1)
    interpolation = isi.Interpolation(F, [V0, V1])
    expected = {t: interpolation.interpolate(t) for t in TIMES}
    failures = []

    def work():
        for t in TIMES:
            V = interpolation.interpolate(t)
            if not np.array_equal(V, expected[t]):
                failures.append(t)
            interpolation.report  # read while the other thread may write it

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures


def test_a_python_thread_runs_during_one_long_call():
    """Within one call (the reduced model's precomputation: many full solves), another Python
    thread keeps running: the call does not hold the GIL."""
    V0, F = bent_tube(40, 80)
    V1, _ = bent_tube(40, 80, bend=2.0)
    interpolation = isi.Interpolation(F, [V0, V1])
    with python_thread_counting(0.0005) as ticks:
        time.sleep(0.01)
        before, start = ticks[0], time.perf_counter()
        interpolation.precompute_reduced_model(tolerance=1e-9)  # one call, the whole sample budget
        during, seconds = ticks[0] - before, time.perf_counter() - start
    # Holding the GIL, the counter would get at most a tick per switch interval (5 ms).
    assert during > 3 * seconds / 0.005 or during > 50, (during, seconds)
