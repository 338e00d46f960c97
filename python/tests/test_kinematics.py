import json

import numpy as np
import pytest

import birp

Q = [0.1, -0.3, 0.2, -2.0, 0.1, 1.8, 0.7]


@pytest.mark.parametrize("arm,frame", [("left", "base"), ("right", "link0")])
def test_fk_is_the_clis(cli, arm, frame):
    expected = json.loads(cli("fk", "--q", ",".join(map(repr, Q)), "--arm", arm, "--frame", frame,
                              "--json").stdout)
    pose = birp.fk(Q, arm=arm, frame=frame)
    np.testing.assert_array_equal(pose["position"], expected["position"])
    np.testing.assert_array_equal(pose["quaternion"], expected["quaternion"])
    np.testing.assert_array_equal(pose["rotation"], expected["rotation"])


def test_ik_is_the_clis_and_reaches_the_pose(cli):
    pose = birp.fk(Q, arm="right")
    target = ",".join(map(repr, [*pose["position"], *pose["quaternion"]]))
    expected = json.loads(cli("ik", "--pose", target, "--arm", "right", "--json").stdout)
    result = birp.ik(pose["position"], pose["quaternion"], arm="right")
    np.testing.assert_array_equal(result["q"], expected["q"])
    assert result["converged"] and result["iterations"] == expected["iterations"]
    reached = birp.fk(result["q"], arm="right")
    np.testing.assert_allclose(reached["position"], pose["position"], atol=1e-6)


def test_bad_joints_and_unreachable_poses_are_refused():
    with pytest.raises(ValueError, match=r"q: joint 4 at 0 rad is outside its range"):
        birp.fk([0, 0, 0, 0, 0, 1, 0])
    with pytest.raises(ValueError, match=r"q: expected shape \(7,\)"):
        birp.fk([0, 0, 0])
    with pytest.raises(ValueError, match="torso: 0.6 rad is outside torso_actuated_joint2's"):
        birp.fk("ready", torso=(0, 0.6, 0))
    with pytest.raises(ValueError, match="tool: 'spoon' is not one of flange, hand, tcp"):
        birp.fk("ready", tool="spoon")
    with pytest.raises(ValueError, match="quaternion: its norm is 2"):
        birp.ik([0.5, 0.3, 1.0], [0, 0, 0, 2])
    with pytest.raises(birp.Error, match="out of reach") as error:
        birp.ik([3.0, 0.0, 1.0])
    assert error.value.status == birp.Status.Unreachable
    closest = birp.ik([3.0, 0.0, 1.0], best_effort=True)
    assert not closest["converged"] and closest["position_error"] > 1.0
