"""aerowrench.run against the CLI: same scenario and seed, the same log bit for bit."""

import csv
import subprocess

import numpy as np

import aerowrench

SHORT = {"duration_s": 3.0}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(header)}


def test_run_matches_cli_bit_for_bit(cli, case_b, tmp_path):
    subprocess.run([cli, "run", case_b, "--out", str(tmp_path / "cli"), "--set", "duration_s=3",
                    "--set", "seed=7"], check=True, capture_output=True)
    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 3, "seed": 7})
    summary, log = aerowrench.run(scenario)
    expected = read_csv(tmp_path / "cli" / "log.csv")
    assert list(log) == list(expected)
    assert len(log["t_s"]) == len(expected["t_s"]) == 300
    for name, column in expected.items():
        np.testing.assert_array_equal(log[name], column, err_msg=name)
    assert summary["status"] == "ok"
    assert summary["seed"] == 7
    assert summary["scenario"] == "case_b_pendulum"


def test_no_compensation_is_the_cli_flag(cli, case_b, tmp_path):
    subprocess.run([cli, "run", case_b, "--out", str(tmp_path), "--set", "duration_s=3",
                    "--no-compensation"], check=True, capture_output=True)
    summary, log = aerowrench.run(aerowrench.load_scenario(case_b, overrides=SHORT),
                                  compensation=False)
    assert summary["compensation"] is False
    np.testing.assert_array_equal(log["p_x_W_m"], read_csv(tmp_path / "log.csv")["p_x_W_m"])


def test_seeds_give_different_noise_and_the_same_seed_the_same_log(case_b):
    scenario = aerowrench.load_scenario(case_b, overrides=SHORT)
    _, first = aerowrench.run(scenario)
    _, again = aerowrench.run(scenario)
    scenario.seed = 2
    _, other = aerowrench.run(scenario)
    np.testing.assert_array_equal(first["f_hat_x_W_N"], again["f_hat_x_W_N"])
    assert not np.array_equal(first["f_hat_x_W_N"], other["f_hat_x_W_N"])


def test_out_dir_writes_the_cli_files(case_b, tmp_path):
    summary, _ = aerowrench.run(aerowrench.load_scenario(case_b, overrides=SHORT),
                                out_dir=tmp_path)  # a pathlib.Path
    assert (tmp_path / "log.csv").is_file()
    assert (tmp_path / "summary.json").is_file()
    assert summary["real_time_factor"] > 0


def test_batch_runs_a_sweep(source_dir, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(
        f"name: py_sweep\nbase: {source_dir}/experiments/paper/case_b_pendulum.yaml\n"
        "set: {duration_s: 1.0}\n"
        "axes:\n  - key: estimator.natural_frequency_radps\n    values: [3, 15]\n")
    result = aerowrench.batch(str(sweep), str(tmp_path / "out"), jobs=2)
    assert result["total"] == 2 and result["ran"] == 2 and result["failed"] == 0
    results = result["results"]
    assert list(results["status"]) == ["ok", "ok"]
    np.testing.assert_array_equal(results["estimator.natural_frequency_radps"], [3.0, 15.0])


def test_the_gil_is_released_while_the_run_is_in_cpp(case_b):
    """A Python thread keeps running in the middle of run(): with the GIL held it could not.

    60 s of case B take about 0.2 s (rtf ~300), so the middle half of the run is ~0.1 s: 10
    ticks need the thread to get the GIL back within 10 ms of each 0.5 ms sleep, on a loaded
    machine too. With the GIL held it would tick at most once, before run() took it.
    """
    import threading
    import time

    scenario = aerowrench.load_scenario(case_b, overrides={"duration_s": 60.0})
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)

    thread = threading.Thread(target=tick)
    thread.start()
    start = time.perf_counter()
    aerowrench.run(scenario)
    end = time.perf_counter()
    stop.set()
    thread.join()
    middle = [t for t in ticks if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    assert len(middle) >= 10, (len(middle), end - start)
