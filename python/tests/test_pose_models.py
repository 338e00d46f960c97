"""Pose models from Python: the same fit, blob and generation as `birp fit --orientation on` and
`birp generate`, the hands' orientations as (T, 4) quaternion arrays, and what a pose model cannot
do refused with the reason."""
import json

import numpy as np
import pytest

import birp

FIT = {"components": 3, "left_frames": "start,end,cup", "right_frames": "start,end,relative,cup"}


@pytest.fixture
def pour(cli, tmp_path):
    """The synthetic pour fitted with orientation by the CLI: (demonstrations, folder)."""
    cli("synth", "pouring", "--demos", "4", "--seed", "3", "-o", "pour.csv")
    cli("fit", "pour.csv", "-o", "cli.birp", "--orientation", "on", "--components", "3",
        "--left-frames", FIT["left_frames"], "--right-frames", FIT["right_frames"])
    return birp.load_demonstrations(tmp_path / "pour.csv"), tmp_path


def test_a_pose_fit_is_the_clis(pour):
    demos, folder = pour
    model = birp.fit(demos, orientation="on", **FIT)
    assert model.blob == (folder / "cli.birp").read_bytes()
    assert model.poses and model.dimension == 3
    assert "poses" in repr(model)
    summary = model.inspect(components=True)
    assert summary["format"] == "2.0" and summary["state"] == "poses"
    assert set(model.fit_report) == {"left", "right"}
    # auto is on for demonstrations with quaternions; off fits positions, as the CLI's default.
    assert birp.fit(demos, orientation="auto", **FIT).blob == model.blob
    assert birp.Model.from_bytes(model.blob).poses
    positions = birp.fit(demos, **FIT)
    assert not positions.poses and positions.inspect()["state"] == "positions"
    motion = birp.generate(positions)
    assert not motion.poses and motion.left.shape[1] == 6
    assert motion.left_orientation is None and motion.right_angular_velocity is None


def test_a_loaded_pose_model_generates_what_the_cli_writes(cli, pour):
    _, folder = pour
    cli("generate", "cli.birp", "--task", "cli.task.json", "--mode", "synergistic", "-o", "cli.csv")
    model = birp.load(folder / "cli.birp")
    assert model.poses
    motion = birp.generate(model, str(folder / "cli.task.json"), mode="synergistic")
    motion.save(folder / "py.csv")
    assert (folder / "py.csv").read_bytes() == (folder / "cli.csv").read_bytes()
    assert motion.poses and motion.converged
    T = motion.time.shape[0]
    for q in (motion.left_orientation, motion.right_orientation):
        assert q.shape == (T, 4)
        np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-9)
    assert motion.right_angular_velocity.shape == (T, 3)
    assert motion.left.shape == (T, 6)
    # The bottle hand tilts by more than a radian to pour (the synthetic demonstrations).
    assert abs(motion.right_orientation[-1, 3]) < np.cos(0.5)
    cli_motion = birp.load_demonstrations(folder / "cli.csv")[0]
    np.testing.assert_allclose(motion.right_orientation, cli_motion["right_orientation"],
                               rtol=0, atol=1e-12)


def test_a_given_leader_with_orientations_is_followed_as_by_the_cli(cli, pour):
    demos, folder = pour
    leader = demos[0]
    birp.Demonstrations([{"time": leader["time"], "left": leader["left"],
                          "right": leader["right"], "left_orientation": leader["left_orientation"],
                          "right_orientation": leader["right_orientation"]}],
                        dimension=3).save(folder / "leader.csv")
    cli("generate", "cli.birp", "--task", "cli.task.json", "--mode", "leader-follower",
        "--leader-trajectory", "leader.csv", "-o", "cli.csv")
    motion = birp.generate(birp.load(folder / "cli.birp"), str(folder / "cli.task.json"),
                           mode="leader-follower", leader_trajectory=leader["left"],
                           leader_orientation=leader["left_orientation"],
                           leader_time=leader["time"])
    motion.save(folder / "py.csv")
    assert (folder / "py.csv").read_bytes() == (folder / "cli.csv").read_bytes()


def test_what_a_pose_model_cannot_do_is_refused(pour):
    demos, folder = pour
    model = birp.load(folder / "cli.birp")
    task = json.loads((folder / "cli.task.json").read_text())
    with pytest.raises(ValueError, match="orientation must be auto, on or off, not 'sometimes'"):
        birp.fit(demos, orientation="sometimes")
    with pytest.raises(ValueError, match="ctrl and all are positional"):
        birp.fit(demos, orientation="on", coordination="ctrl")
    with pytest.raises(ValueError, match="carry no hand orientations"):
        birp.fit(birp.synthesize("bezier2d"), orientation="on")
    with pytest.raises(ValueError, match="coordination in control is positional"):
        birp.generate(model, task, mode="coordinated")
    with pytest.raises(ValueError, match="not accelerated"):
        birp.generate(model, task, mode="synergistic", acceleration=2)
    leader = demos[0]
    with pytest.raises(ValueError, match="leader_orientation: no orientations: a pose model's "
                                         "leader needs them"):
        birp.generate(model, task, mode="leader-follower", leader_trajectory=leader["left"],
                      leader_time=leader["time"])
    with pytest.raises(ValueError, match=r"leader_orientation: 3 quaternions for \d+ samples"):
        birp.generate(model, task, mode="leader-follower", leader_trajectory=leader["left"],
                      leader_orientation=leader["left_orientation"][:3],
                      leader_time=leader["time"])
    tilted = np.array(leader["left_orientation"]) * 1.1
    with pytest.raises(ValueError, match="leader_trajectory and leader_orientation sample 0: "
                                         "orientation is not a unit"):
        birp.generate(model, task, mode="leader-follower", leader_trajectory=leader["left"],
                      leader_orientation=tilted, leader_time=leader["time"])
    with pytest.raises(ValueError, match="leader_orientation needs leader_trajectory"):
        birp.generate(model, task, leader_orientation=leader["left_orientation"])
    positions = birp.fit(demos, **FIT)
    with pytest.raises(ValueError, match="positions only"):
        birp.generate(positions, task, mode="leader-follower", leader_trajectory=leader["left"],
                      leader_orientation=leader["left_orientation"], leader_time=leader["time"])
    bare = {k: v for k, v in task.items() if k not in ("start_orientation", "end_orientation")}
    with pytest.raises(ValueError, match="a pose model needs the hands' orientations"):
        birp.generate(model, bare)
    with pytest.raises(ValueError, match="runs position models"):
        birp.Controller(model, task, mode="leader-follower", follower="right")
