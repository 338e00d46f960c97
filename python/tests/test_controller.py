import numpy as np
import pytest

import birp


@pytest.fixture(scope="module")
def pouring():
    """A leader-follower pouring model the runtime's default build holds, its task and the
    offline motion for it (the leader's motion is what the leader streams)."""
    model = birp.fit(birp.synthesize("pouring"), coordination="repr", left_frames="start,end",
                     right_frames="cup,relative", components=4)
    task = model.task
    return model, task, birp.generate(model, task, mode="leader-follower")


def run(controller, motion, task, cycles, period=0.001, leader=lambda t, i: None, mount="v2"):
    q = birp.ik(task["start"]["right"], arm="right", mount=mount)["q"]
    controller.start(right=q)
    outputs = []
    for i in range(cycles):
        now = i * period
        step = min(int(now / motion.time_step), len(motion.time) - 1)
        pose = leader(now, i)
        if pose is None:
            pose = {"position": motion.left[step, :3], "sequence": i, "stamp": now}
        out = controller.cycle(now, leader=pose, right=q)
        q = out["right"]["joint_targets"]  # a perfect simulated arm
        outputs.append(out)
    return outputs, q


@pytest.mark.parametrize("mount", ["v2", "v1"])
def test_the_follower_tracks_the_offline_motion_from_python(pouring, mount):
    model, task, motion = pouring
    # numpy arrays in the task dict are taken as the task file's lists.
    task = {**task, "end": {arm: np.array(p) for arm, p in task["end"].items()}}
    controller = birp.Controller(model, task, mount=mount)
    cycles = int(motion.time[-1] / 0.001) + 300
    outputs, q = run(controller, motion, task, cycles, mount=mount)
    assert controller.started
    statuses = {o["status"] for o in outputs}
    assert statuses <= {"tracking", "finished"}, statuses
    phases = [o["phase"] for o in outputs]
    assert phases[0] < 0.01 and phases[-1] == pytest.approx(1.0)
    assert np.all(np.diff(phases) >= 0)
    assert not outputs[0]["left"]["active"] and outputs[0]["right"]["active"]
    tool = birp.fk(q, arm="right", mount=mount)["position"]
    # Where the offline motion puts the bottle (the same model, the same leader).
    assert np.linalg.norm(tool - motion.right[-1, :3]) < 0.02
    assert all(o["compute_ns"] > 0 for o in outputs)


def test_the_controller_reacts_to_a_stale_and_a_non_finite_leader(pouring):
    model, task, motion = pouring
    controller = birp.Controller(model, task, stale_timeout=0.02)

    def leader(now, i):
        if i < 100:
            return None
        if i == 100:
            return {"position": [np.nan, 0.0, 1.0], "sequence": 100, "stamp": now}
        return {"position": motion.left[0, :3], "sequence": 99, "stamp": 0.099}  # no new sample

    outputs, _ = run(controller, motion, task, 200, leader=leader)
    assert outputs[100]["events"]["leader_non_finite_rejected"]
    assert outputs[-1]["status"] == "holding: leader stale", outputs[-1]["status"]


def test_models_and_settings_the_controller_cannot_take_are_refused(pouring):
    model, task, _ = pouring
    with pytest.raises(ValueError, match="3-D"):
        birp.Controller(birp.fit(birp.synthesize("bezier2d"), samples=50), task)
    big = birp.fit(birp.synthesize("pouring"), coordination="repr", right_frames="cup,relative",
                   components=10)
    with pytest.raises(birp.Error) as error:
        birp.Controller(big, task)
    assert error.value.status == birp.Status.CapacityExceeded
    with pytest.raises(ValueError, match="mode"):
        birp.Controller(model, task, mode="tracking")
    with pytest.raises(ValueError, match="mount: 'v3' is not one of v2, v1"):
        birp.Controller(model, task, mount="v3")
    with pytest.raises(ValueError, match="follower: 'middle'"):
        birp.Controller(model, task, follower="middle")
    with pytest.raises(birp.Error):
        birp.Controller(model, task, control_period=0.0)
    with pytest.raises(ValueError, match="coordination: 'telepathy'"):
        birp.Controller(model, task, coordination="telepathy")
    controller = birp.Controller(model, task)
    with pytest.raises(birp.Error):
        controller.start()  # the follower's joints are needed
    with pytest.raises(ValueError, match=r"right: expected shape \(7,\)"):
        controller.cycle(0.0, right=[0.0, 1.0])


def test_a_ctrl_follower_runs_coupled_to_the_leader_and_is_refused_without_its_cost(pouring):
    """A ctrl model's follower has no relative frame: as fitted, its relative-motion cost couples
    it to the leader (a leader moved sideways moves it); without the cost it would ignore the
    leader, so relative-frames is refused, and independent runs it alone."""
    _, task, motion = pouring
    ctrl = birp.fit(birp.synthesize("pouring"), coordination="ctrl", left_frames="start,end",
                    right_frames="cup", components=4)
    with pytest.raises(birp.Error, match="neither a relative frame nor") as error:
        birp.Controller(ctrl, task, coordination="relative-frames")
    assert error.value.status == birp.Status.InvalidArgument

    def follower_end(coordination, shift):
        def moved(now, i):
            step = min(int(now / motion.time_step), len(motion.time) - 1)
            return {"position": motion.left[step, :3] + shift, "sequence": i, "stamp": now}
        controller = birp.Controller(ctrl, task, coordination=coordination)
        _, q = run(controller, motion, task, 800, leader=moved)
        return birp.fk(q, arm="right")["position"]

    shift = np.array([0.0, 0.05, 0.0])
    coupled = follower_end("as-fitted", shift) - follower_end("as-fitted", 0 * shift)
    alone = follower_end("independent", shift) - follower_end("independent", 0 * shift)
    assert coupled @ shift / (shift @ shift) > 0.3, coupled  # 0.55 measured
    assert np.linalg.norm(alone) < 1e-9, alone
