"""evaluate(): the engine's records for given points, equal to a campaign's for the same points,
the same on 1 and 2 threads, faster on 2, and with the GIL released while it works."""
import threading
import time

import numpy as np
import pytest

import tumbledock
from conftest import assert_table_equals_journal, campaign_study

# 2 threads on 2 cores: ideal 2×; a shared CI machine gives less. At least this much faster, else
# the batch is not running in parallel (measured ≈ 1.8–1.9× here, docs/python.md).
MIN_SPEED_UP = 1.25


def campaign_points(cases):
    return {"debris_spin_deg_s": cases["parameters.debris_spin_deg_s"],
            "misalignment_mm": cases["parameters.misalignment_mm"]}


def test_evaluate_equals_campaign_records(campaign_dir):
    cases = tumbledock.read(campaign_dir).cases
    got = tumbledock.evaluate(campaign_study(), campaign_points(cases), threads=2)
    assert_table_equals_journal(got, campaign_dir / "cases.jsonl")


def timed(study, points, threads):
    start = time.perf_counter()
    table = tumbledock.evaluate(study, points, threads=threads)
    return time.perf_counter() - start, table


def test_same_numbers_and_faster_on_two_threads():
    study = tumbledock.Study.from_dict(campaign_study(duration_s=100))
    n = 8
    points = {"debris_spin_deg_s": np.linspace(2, 20, n), "misalignment_mm": np.linspace(0, 4, n),
              "misalignment_direction": np.tile([0.0, 0.0, 1.0], (n, 1))}
    # Best of three: another job on the machine can slow any one measurement.
    one = two = float("inf")
    for _ in range(3):
        t1, table1 = timed(study, points, 1)
        t2, table2 = timed(study, points, 2)
        one, two = min(one, t1), min(two, t2)
        assert table1.keys() == table2.keys()
        for name in table1:
            np.testing.assert_array_equal(table1[name], table2[name], err_msg=name)
        if one / two >= MIN_SPEED_UP:
            break
    print(f"evaluate {n} points: 1 thread {one:.3f} s, 2 threads {two:.3f} s, "
          f"speed-up {one / two:.2f}")
    assert one / two >= MIN_SPEED_UP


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
    # Held, the main thread would wait for the whole batch: one tick. Released, one per ≈ 1 ms.
    assert took[0] > 0.05, "the batch is too short to tell"
    assert ticks > 0.2 * took[0] / 0.001, (ticks, took)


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
