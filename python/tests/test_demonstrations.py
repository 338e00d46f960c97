import numpy as np
import pytest

import birp


def two_hands(n=20, dimension=3):
    t = np.linspace(0.0, 1.0, n)
    left = np.stack([t, 1 + t, np.full(n, 0.5)][:dimension], axis=1)
    right = left - np.r_[0.0, 0.4, 0.0][:dimension]
    return {"time": t, "left": left, "right": right}


def test_arrays_round_trip_through_both_canonical_formats(tmp_path):
    demo = two_hands()
    demos = birp.Demonstrations([demo, two_hands(30)])
    assert len(demos) == 2 and demos.dimension == 3 and not demos.has_orientation
    for name in ("d.csv", "d.npy"):
        demos.save(tmp_path / name)
        back = birp.load_demonstrations(tmp_path / name)
        assert len(back) == 2
        for key in ("time", "left", "right"):
            np.testing.assert_allclose(back[0][key], demo[key], rtol=0, atol=1e-15)
    assert demos[-1]["left"].shape == (30, 3)
    with pytest.raises(IndexError):
        demos[2]


def test_fortran_ordered_non_contiguous_and_integer_arrays_give_the_same_demonstrations():
    demo = two_hands()
    reference = birp.Demonstrations([demo])[0]
    wide = np.zeros((20, 6))
    wide[:, ::2] = demo["left"]
    odd = {"time": demo["time"], "left": wide[:, ::2], "right": np.asfortranarray(demo["right"])}
    assert not odd["left"].flags.c_contiguous and odd["right"].flags.f_contiguous
    again = birp.Demonstrations([odd])[0]
    for key in ("left", "right"):
        np.testing.assert_array_equal(again[key], reference[key])
    ints = {"time": np.arange(5), "left": np.ones((5, 2), dtype=np.int32),
            "right": np.zeros((5, 2), dtype=np.int64)}
    assert birp.Demonstrations([ints], dimension=2)[0]["left"].dtype == np.float64


def test_bad_arrays_are_refused_naming_the_argument():
    demo = two_hands()
    with pytest.raises(ValueError, match=r"demonstration 0 left: expected shape \(n, 3\)"):
        birp.Demonstrations([{**demo, "left": demo["left"][:, :2]}])
    with pytest.raises(ValueError, match="19 samples, time has 20"):
        birp.Demonstrations([{**demo, "right": demo["right"][1:]}])
    with pytest.raises(TypeError, match="expected real numbers"):
        birp.Demonstrations([{**demo, "left": demo["left"].astype(complex)}])
    with pytest.raises(TypeError, match="expected real numbers"):
        birp.Demonstrations([{**demo, "time": np.array(["a"] * 20)}])
    with pytest.raises(ValueError, match="time"):  # the library's own validation
        birp.Demonstrations([{**demo, "time": demo["time"][::-1].copy()}])
    nan = demo["left"].copy()
    nan[3, 1] = np.nan
    with pytest.raises(ValueError, match="finite"):
        birp.Demonstrations([{**demo, "left": nan}])
    with pytest.raises(ValueError, match="no object 'cup'"):
        birp.Demonstrations([{**demo, "objects": {"box": demo["left"]}}], object_names=["cup"])


def test_orientations_and_objects_are_kept():
    demo = two_hands()
    q = np.tile([0.0, 0.0, np.sin(0.2), np.cos(0.2)], (20, 1))
    full = {**demo, "left_orientation": q, "right_orientation": q,
            "objects": {"cup": demo["left"] + 0.1}, "object_orientations": {"cup": q}}
    demos = birp.Demonstrations([full], object_names=["cup"])
    assert demos.has_orientation and demos.object_names == ["cup"]
    np.testing.assert_allclose(demos[0]["object_orientations"]["cup"], q, atol=1e-15)
    with pytest.raises(ValueError, match="quaternion"):
        birp.Demonstrations([{**full, "left_orientation": q * 2}], object_names=["cup"])


def test_the_real_motive_take_imports_as_the_cli_imports_it(cli, tmp_path, motive_take):
    cli("import", "motive", motive_take, "--left", "Left", "--right", "Right", "--object", "Box",
        "-o", "cli.csv")
    take = birp.import_motive(motive_take, "Left", "Right", objects=["Box"])
    take.save(tmp_path / "py.csv")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    assert len(take[0]["time"]) == 906 and take.object_names == ["box"]
    listed = cli("import", "motive", motive_take, "--left", "Left", "--right", "Right",
                 "--segments", "auto", "--rest-speed", "0.1", "--list-segments").stdout
    split = birp.import_motive(motive_take, "Left", "Right", segments="auto", rest_speed=0.1)
    assert len(split) == listed.count("segment ") >= 2
    with pytest.raises(ValueError, match="max_gap must be a finite number"):
        birp.import_motive(motive_take, "Left", "Right", max_gap=float("nan"))


def test_a_broken_take_is_refused(tmp_path, motive_take):
    with pytest.raises(ValueError, match="no rigid body 'Cup'"):
        birp.import_motive(motive_take, "Left", "Right", objects=["Cup"])
    short = tmp_path / "short.csv"
    short.write_bytes(b"".join(motive_take.read_bytes().splitlines(keepends=True)[:300]))
    with pytest.raises(ValueError, match="truncated"):
        birp.import_motive(short, "Left", "Right")
    with pytest.raises(RuntimeError, match="missing.csv"):
        birp.load_demonstrations(tmp_path / "missing.csv")


def test_synthetic_sets_are_the_clis(cli, tmp_path):
    cli("synth", "pouring", "--demos", "4", "--seed", "3", "-o", "cli.npy")
    birp.synthesize("pouring", demos=4, seed=3).save(tmp_path / "py.npy")
    assert (tmp_path / "py.npy").read_bytes() == (tmp_path / "cli.npy").read_bytes()
    with pytest.raises(ValueError, match="unknown kind"):
        birp.synthesize("juggling")
    with pytest.raises(ValueError, match="demos and seed are for pouring and box"):
        birp.synthesize("bezier2d", seed=4)


def test_structured_arrays_are_the_npy_files_records(tmp_path):
    demos = birp.synthesize("box", demos=2)
    demos.save(tmp_path / "box.npy")
    records = np.load(tmp_path / "box.npy")
    mine = demos.to_records()
    assert mine.dtype == records.dtype and np.array_equal(mine, records)
    back = birp.Demonstrations.from_records(records)
    back.save(tmp_path / "again.npy")
    assert (tmp_path / "again.npy").read_bytes() == (tmp_path / "box.npy").read_bytes()
    with pytest.raises(TypeError, match="structured array"):
        birp.Demonstrations.from_records(np.zeros(3))
    with pytest.raises(ValueError, match="demo"):
        birp.Demonstrations.from_records(records[["time", "left_x"]])
