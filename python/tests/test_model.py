import json

import numpy as np
import pytest

import birp


@pytest.mark.parametrize("kind,options", [
    ("bezier2d", {"coordination": "all", "samples": 50}),
    ("pouring", {"coordination": "repr", "right_frames": "cup,relative", "left_frames": "start,end",
                 "components": 4, "label": "pouring"}),
    ("box", {"coordination": "ctrl", "frames": "box,box@end", "relative_frames": "box",
             "sigma_ctrl": 50.0}),
])
def test_a_model_fitted_here_is_byte_identical_to_birp_fits(cli, tmp_path, kind, options):
    cli("synth", kind, "-o", "demos.csv")
    args = []
    for key, value in options.items():
        args += ["--" + key.replace("_", "-"), value]
    cli("fit", "demos.csv", "-o", "cli.birp", *args)
    model = birp.fit(tmp_path / "demos.csv", **options)
    model.save(tmp_path / "py.birp")
    assert (tmp_path / "py.birp").read_bytes() == (tmp_path / "cli.birp").read_bytes()
    assert model.blob == (tmp_path / "cli.birp").read_bytes()
    assert model.task == json.loads((tmp_path / "cli.task.json").read_text())
    model.save_task(tmp_path / "py.task.json")
    assert (tmp_path / "py.task.json").read_bytes() == (tmp_path / "cli.task.json").read_bytes()
    # The same from Demonstrations held in memory.
    assert birp.fit(birp.load_demonstrations(tmp_path / "demos.csv"), **options).blob == model.blob


def test_load_save_and_inspect_agree_with_the_cli(cli, tmp_path):
    cli("synth", "bezier3d", "-o", "b.csv")
    cli("fit", "b.csv", "-o", "b.birp", "--coordination", "all", "--samples", "50")
    model = birp.load(tmp_path / "b.birp")
    assert model.dimension == 3 and model.label == "birp fit all K=5"
    assert model.task is None and model.fit_report == {}
    with pytest.raises(ValueError, match="no task"):
        model.save_task(tmp_path / "t.json")
    for components in (False, True):
        args = ["inspect", "b.birp", "--json"] + (["--components"] if components else [])
        assert model.inspect(components=components) == json.loads(cli(*args).stdout)
    summary = model.inspect()
    assert summary["fits_runtime_capacity"] and summary["relative"]["components"] == 5
    model.save(tmp_path / "copy.birp")
    assert (tmp_path / "copy.birp").read_bytes() == (tmp_path / "b.birp").read_bytes()


def test_corrupt_blobs_raise_birp_error_with_the_status_and_where(tmp_path):
    blob = birp.fit(birp.synthesize("bezier2d"), samples=50).blob
    cases = {
        blob[:-1] + bytes([blob[-1] ^ 1]): birp.Status.BadChecksum,
        blob[:100]: birp.Status.SizeMismatch,
        b"NOTABLOB" + blob[8:]: birp.Status.BadMagic,
        blob[:20] + bytes([7]) + blob[21:]: birp.Status.DimensionMismatch,
    }
    for data, status in cases.items():
        with pytest.raises(birp.Error) as error:
            birp.Model.from_bytes(data)
        assert error.value.status == status, error.value
        assert "invalid model blob" in str(error.value) or status in (
            birp.Status.BadMagic, birp.Status.DimensionMismatch)
    path = tmp_path / "bad.birp"
    path.write_bytes(blob[:-1] + bytes([blob[-1] ^ 1]))
    with pytest.raises(birp.Error, match="bad.birp: invalid model blob") as error:
        birp.load(path)
    assert error.value.field == "checksum" and error.value.offset == len(blob) - 4


@pytest.mark.parametrize("setting,value,message", [
    ("components", 0, r"components must be in \[1, 16\]"),
    ("max_iterations", 0, "max_iterations must be >= 1"),
    ("sigma_repr", 0.0, r"sigma_repr must be in \(0, 1e6\]"),
    ("max_precision", 1e-3, "max_precision must be"),
    ("label", "x" * 40, "label must be shorter than 40"),
    ("label", "caf\u00e9", "label must be printable ASCII"),
    ("regularizer", float("nan"), "regularizer must be >= 0"),
])
def test_bad_settings_raise_value_error_naming_the_keyword(setting, value, message):
    with pytest.raises(ValueError, match=message):
        birp.fit(birp.synthesize("bezier2d"), **{setting: value})


def test_bad_frames_and_coordinations_are_refused():
    demos = birp.synthesize("bezier2d")
    with pytest.raises(ValueError, match="coordination"):
        birp.fit(demos, coordination="telepathy")
    with pytest.raises(ValueError, match="cup"):
        birp.fit(demos, frames="start,cup")
    with pytest.raises(TypeError):
        birp.fit(demos, "repr")  # settings are keywords


def test_progress_reports_every_em_iteration():
    calls = []
    model = birp.fit(birp.synthesize("bezier2d"), samples=50, coordination="ctrl",
                     progress=lambda model, iteration, ll: calls.append((model, iteration, ll)))
    report = model.fit_report
    assert {c[0] for c in calls} == {"left", "right", "relative"}
    assert sum(1 for c in calls if c[0] == "left") == report["left"]["iterations"]
    assert np.isfinite([c[2] for c in calls]).all()
