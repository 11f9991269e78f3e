"""evaluate(): the engine's records for given points, equal to a campaign's for the same points,
the same on 1 and 2 threads, faster on 2, and with the GIL released while it works."""
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import tumbledock
from conftest import assert_table_equals_journal, campaign_study

# A batch on 2 threads must turn a third of the machine's extra capacity into speed:
# speed-up ≥ 1 + (capacity − 1) / 3, capacity (at most 2) being what two independent one-thread
# processes get at the same moment (≈ 2 on 2 free cores: then ≥ 1.33; 2.00 was measured there).
# The load of a shared machine changes between measurements, so each attempt measures both
# (each time the best of two: 1 thread against 1 thread read as 1.09 once) and one good attempt
# of ATTEMPTS passes; an attempt below CAPACITY_TO_TELL (other sessions
# busy: Linux shares the CPU per session) cannot tell, and if none can the test says so.
CAPACITY_TO_TELL = 1.5
ATTEMPTS = 3
SPEED_STUDY_DURATION_S = 100
SPEED_POINTS = 8


def campaign_points(cases):
    return {"debris_spin_deg_s": cases["parameters.debris_spin_deg_s"],
            "misalignment_mm": cases["parameters.misalignment_mm"]}


def test_evaluate_equals_campaign_records(campaign_dir):
    cases = tumbledock.read(campaign_dir).cases
    got = tumbledock.evaluate(campaign_study(), campaign_points(cases), threads=2)
    assert_table_equals_journal(got, campaign_dir / "cases.jsonl")


def speed_points():
    n = SPEED_POINTS
    return {"debris_spin_deg_s": np.linspace(2, 20, n), "misalignment_mm": np.linspace(0, 4, n),
            "misalignment_direction": np.tile([0.0, 0.0, 1.0], (n, 1))}


def timed(study, points, threads):
    start = time.perf_counter()
    table = tumbledock.evaluate(study, points, threads=threads)
    return time.perf_counter() - start, table


# One process of the capacity probe: the same batch on one thread, started at an agreed time.
PROBE = """
import sys, time
import numpy as np
import tumbledock
sys.path.insert(0, {here!r})
from conftest import campaign_study
from evaluate_test import SPEED_STUDY_DURATION_S, speed_points
study = tumbledock.Study.from_dict(campaign_study(duration_s=SPEED_STUDY_DURATION_S))
start_at = float(sys.argv[1])
while time.time() < start_at:
    time.sleep(0.001)
t = time.perf_counter()
tumbledock.evaluate(study, speed_points(), threads=1)
print(time.perf_counter() - t)
"""


def two_process_time():
    """The slower of two one-thread processes running the batch at the same time [s]."""
    code = PROBE.format(here=str(Path(__file__).parent))
    start_at = time.time() + 1.5  # both imported and waiting by then
    children = [subprocess.Popen([sys.executable, "-c", code, str(start_at)],
                                 stdout=subprocess.PIPE, text=True) for _ in range(2)]
    return max(float(c.communicate()[0]) for c in children)


def test_same_numbers_and_faster_on_two_threads():
    study = tumbledock.Study.from_dict(campaign_study(duration_s=SPEED_STUDY_DURATION_S))
    points = speed_points()
    seen = []
    for _ in range(ATTEMPTS):
        t1, table1 = timed(study, points, 1)
        t2, table2 = timed(study, points, 2)
        assert table1.keys() == table2.keys()
        for name in table1:
            np.testing.assert_array_equal(table1[name], table2[name], err_msg=name)
        t2 = min(t2, timed(study, points, 2)[0])
        pair = two_process_time()
        one = min(t1, timed(study, points, 1)[0])  # around the pair: the load moves
        capacity = min(2.0, 2 * one / pair)
        speed_up = one / t2
        seen.append(f"1 thread {one:.3f} s, 2 threads {t2:.3f} s: speed-up {speed_up:.2f} at "
                    f"capacity {capacity:.2f}")
        print(f"evaluate {SPEED_POINTS} points: {seen[-1]}")
        if capacity >= CAPACITY_TO_TELL and speed_up >= 1 + (capacity - 1) / 3:
            return
    if all(float(s.rsplit(" ", 1)[1]) < CAPACITY_TO_TELL for s in seen):
        pytest.skip("the machine was too busy for a speed-up to show: " + "; ".join(seen))
    raise AssertionError("2 threads not faster than 1 where the machine had room: " + "; ".join(seen))


def test_gil_is_released_while_evaluating():
    study = tumbledock.Study.from_dict(campaign_study(duration_s=150))
    points = {"debris_spin_deg_s": np.linspace(5.0, 15.0, 4)}
    took = []

    def work():
        start = time.perf_counter()
        tumbledock.evaluate(study, points, 1)
        took.append(time.perf_counter() - start)

    ticks = 0
    worker = threading.Thread(target=work)
    worker.start()
    while worker.is_alive():
        ticks += 1  # runs only while the worker does not hold the GIL
        time.sleep(0.001)
    worker.join()
    # Held, the main thread waits for the whole batch: one tick (seen: 1). Released, one per
    # ≈ 1 ms of the batch, fewer on a busy machine: 10 leaves room for a slow scheduler.
    assert took[0] > 0.05, "the batch is too short to tell"
    assert ticks >= 10, (ticks, took)


def test_bad_points_name_the_parameter():
    study = campaign_study()
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.evaluate(study, {"spin": [1.0]})
    assert caught.value.pointer == "/spin"
    assert "debris_spin_deg_s" in str(caught.value)  # the list of what is expected
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.evaluate(study, {"misalignment_direction": [1.0, 0.0, 0.0]})
    assert caught.value.pointer == "/misalignment_direction"
    with pytest.raises(tumbledock.StudyError):
        tumbledock.evaluate(study, {"debris_spin_deg_s": [1.0, 2.0], "misalignment_mm": [1.0]})


def test_a_point_the_model_cannot_take_is_a_record_not_a_crash():
    got = tumbledock.evaluate(campaign_study(duration_s=10), {"inertia_ratio": [0.1]})
    assert got["status"][0] == "error"
    assert got["message"][0]


def test_thread_count_is_checked():
    with pytest.raises(tumbledock.StudyError) as caught:
        tumbledock.evaluate(campaign_study(), {"debris_spin_deg_s": [1.0]}, threads=-1)
    assert "worker threads" in str(caught.value)
