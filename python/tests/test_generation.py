import json

import numpy as np
import pytest

import birp


@pytest.fixture
def fitted(cli, tmp_path):
    """bezier2d fitted by the CLI with every coordination: model path per method."""
    cli("synth", "bezier2d", "-o", "b.csv")
    for method in ("none", "repr", "ctrl", "all"):
        cli("fit", "b.csv", "-o", f"{method}.birp", "--coordination", method, "--samples", "50")
    return tmp_path


@pytest.mark.parametrize("method,mode", [
    ("none", "independent"), ("repr", "synergistic"), ("ctrl", "coordinated"), ("all", "all"),
    ("repr", "leader-follower"),
])
def test_motions_are_the_clis(cli, fitted, method, mode):
    cli("generate", f"{method}.birp", "--task", f"{method}.task.json", "--mode", mode,
        "--end-left", "5,5", "--end-right", "5,5", "-o", "cli.csv")
    task = json.loads((fitted / f"{method}.task.json").read_text())
    task["end"] = {"left": [5, 5], "right": [5, 5]}
    motion = birp.generate(birp.load(fitted / f"{method}.birp"), task, mode=mode)
    motion.save(fitted / "py.csv")
    assert (fitted / "py.csv").read_bytes() == (fitted / "cli.csv").read_bytes()
    cli_motion = birp.load_demonstrations(fitted / "cli.csv")[0]
    np.testing.assert_allclose(motion.left[:, :2], cli_motion["left"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(motion.time, cli_motion["time"], rtol=0, atol=1e-12)
    assert motion.mode == mode and motion.converged and motion.compute_seconds > 0
    assert motion.left.shape == (50, 4) and motion.right.shape == (50, 4)


def test_a_leader_trajectory_without_times_is_sampled_every_model_step(fitted):
    model = birp.load(fitted / "repr.birp")
    task = str(fitted / "repr.task.json")
    leader = np.stack([np.linspace(0, 5, 50), np.linspace(1, 5, 50)], axis=1)
    implicit = birp.generate(model, task, mode="leader-follower", leader_trajectory=leader)
    timed = birp.generate(model, task, mode="leader-follower", leader_trajectory=leader,
                          leader_time=np.arange(50) * implicit.time_step)
    np.testing.assert_array_equal(implicit.right, timed.right)
    np.testing.assert_allclose(implicit.left[:, :2], leader, atol=1e-12)  # the leader is given


def test_a_given_leader_trajectory_is_followed_as_by_the_cli(cli, fitted):
    leader = np.stack([np.linspace(0, 5, 40), np.linspace(1, 5, 40)], axis=1)
    demo = birp.Demonstrations([{"time": np.linspace(0, 1.9, 40), "left": leader,
                                 "right": leader}], dimension=2)
    demo.save(fitted / "leader.csv")
    cli("generate", "repr.birp", "--task", "repr.task.json", "--mode", "leader-follower",
        "--leader-trajectory", "leader.csv", "-o", "cli.csv")
    model = birp.load(fitted / "repr.birp")
    motion = birp.generate(model, str(fitted / "repr.task.json"), mode="leader-follower",
                           leader_trajectory=leader, leader_time=np.linspace(0, 1.9, 40))
    motion.save(fitted / "py.csv")
    assert (fitted / "py.csv").read_bytes() == (fitted / "cli.csv").read_bytes()


def test_bad_requests_are_refused():
    model = birp.fit(birp.synthesize("bezier2d"), samples=50)
    with pytest.raises(ValueError, match="the task is 3-D, the model 2-D"):
        birp.generate(model, {"dimension": 3, "start": {"left": [0, 0, 0], "right": [0, 0, 0]},
                              "end": {"left": [1, 1, 1], "right": [1, 1, 1]}, "objects": []})
    with pytest.raises(ValueError, match="leader-follower"):
        birp.generate(model, leader_trajectory=np.zeros((10, 2)), mode="synergistic")
    with pytest.raises(ValueError, match="mode"):
        birp.generate(model, mode="telekinesis")
    with pytest.raises(ValueError, match="leader: 'middle' is not one of left, right"):
        birp.generate(model, leader="middle")
    with pytest.raises(ValueError, match=r"leader_trajectory: expected shape \(n, 2\)"):
        birp.generate(model, leader_trajectory=np.zeros((10, 3)), mode="leader-follower")
    path = np.zeros((10, 2))
    with pytest.raises(ValueError, match="sample 3: time is not finite and strictly increasing"):
        birp.generate(model, leader_trajectory=path, leader_time=[0, 1, 2, 2, 4, 5, 6, 7, 8, 9],
                      mode="leader-follower")
    path[4, 1] = np.nan
    with pytest.raises(ValueError, match="sample 4: non-finite position"):
        birp.generate(model, leader_trajectory=path, mode="leader-follower")
    with pytest.raises(ValueError, match="tolerance must be a finite number"):
        birp.generate(model, tolerance=float("nan"))
    far = model.task
    far["end"]["left"] = [1e9, 0]
    with pytest.raises(birp.Error, match="generation") as error:
        birp.generate(model, far)
    assert error.value.status in (birp.Status.InvalidArgument, birp.Status.NonFinite)
    with pytest.raises(ValueError, match="give a task"):
        birp.generate(birp.Model.from_bytes(model.blob))


METRICS = ("final_gap", "meet_error_left", "meet_error_right", "relative_rms")


def test_the_metrics_are_the_papers(cli, tmp_path):
    cli("paper", "--out", "paper")
    reported = json.loads((tmp_path / "paper" / "paper.json").read_text())["experiments"]
    for row in reported:
        mine = birp.paper_experiment(row["name"], row["method"])
        for key in METRICS:
            assert mine[key] == pytest.approx(row[key], rel=1e-12, abs=1e-12), (row["name"], key)
        assert mine["iterations"] == row["iterations"]
    # The same numbers along the Python path: fit, generate for the new meeting point, measure.
    for dimension, meet in ((2, [5, 5]), (3, [5, 8, 5])):
        demos = birp.synthesize(f"bezier{dimension}d")
        for row in (r for r in reported if r["name"] == f"bezier{dimension}d"):
            model = birp.fit(demos, coordination=row["method"], samples=50)
            task = model.task
            task["end"] = {"left": meet, "right": meet}
            metrics = birp.motion_metrics(birp.generate(model, task), meet, demos)
            for key in METRICS:
                assert metrics[key] == pytest.approx(row[key], rel=1e-12, abs=1e-12), (row, key)
    with pytest.raises(ValueError, match="unknown experiment"):
        birp.paper_experiment("bezier4d", "all")
    with pytest.raises(ValueError, match="leader_follower_2d is run with none, repr, not ctrl"):
        birp.paper_experiment("leader_follower_2d", "ctrl")


def test_motion_metrics_measure_a_motion_against_its_demonstrations():
    demos = birp.synthesize("bezier2d")
    model = birp.fit(demos, samples=50, coordination="ctrl")
    task = model.task
    task["end"] = {"left": [5, 5], "right": [5, 5]}
    motion = birp.generate(model, task)
    m = birp.motion_metrics(motion, [5, 5], demos)
    left, right = motion.left[:, :2], motion.right[:, :2]
    assert m["final_gap"] == pytest.approx(np.linalg.norm(left[-1] - right[-1]), abs=1e-14)
    assert m["meet_error_left"] == pytest.approx(np.linalg.norm(left[-1] - [5, 5]), abs=1e-14)
    assert m["meet_error_right"] == pytest.approx(np.linalg.norm(right[-1] - [5, 5]), abs=1e-14)
    # The demonstrations are on the motion's grid already (50 samples each): their mean
    # displacement needs no resampling.
    demonstrated = np.mean([demos[i]["left"] - demos[i]["right"] for i in range(len(demos))],
                           axis=0)
    error = (left - right) - demonstrated
    expected = np.sqrt(np.mean(np.sum(error**2, axis=1)))
    assert m["relative_rms"] == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ValueError, match=r"meet: expected shape \(2,\)"):
        birp.motion_metrics(motion, [5, 5, 5], demos)


def test_accelerated_sweeps_reach_the_plain_sweeps_motion():
    """Synergistic generation, Anderson-accelerated (the default) and plain: the same motion to
    the tolerance's scale, in a fraction of the sweeps; a memory beyond the cap is refused."""
    demos = birp.synthesize("bezier2d")
    model = birp.fit(demos, coordination="repr", samples=50)
    task = model.task
    task["end"] = {"left": [5, 5], "right": [5, 5]}
    fast = birp.generate(model, task, tolerance=1e-9)
    plain = birp.generate(model, task, tolerance=1e-9, acceleration=0)
    assert 5 * fast.iterations < plain.iterations
    assert np.max(np.abs(fast.left[:, :2] - plain.left[:, :2])) < 3e-7
    assert np.max(np.abs(fast.right[:, :2] - plain.right[:, :2])) < 3e-7
    with pytest.raises(birp.Error):
        birp.generate(model, task, acceleration=101)
