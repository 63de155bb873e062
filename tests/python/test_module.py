"""`import stenomap` against the CLI on the same input (python/stenomap_module.cpp).

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at build/python and
STENOMAP_BIN the CLI binary.
"""
import json
import os
import subprocess

import numpy as np
import pytest

import stenomap

BIN = os.environ["STENOMAP_BIN"]


def cli(*args):
    r = subprocess.run([BIN, "--quiet", *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r


@pytest.fixture(scope="module")
def phantom_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("phantom")
    cli("phantom", "three_stenoses", "-o", str(d), "--set", "length_mm=30", "--set", "background_hu=-100")
    return d


def test_phantom_equals_the_cli_files(phantom_dir):
    [d] = stenomap.phantom("three_stenoses", 1, length_mm=30, background_hu=-100)
    on_disk = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    assert np.array_equal(d["ct"].array, on_disk.array)
    assert d["ct"].spacing == on_disk.spacing and d["ct"].origin == on_disk.origin
    assert d["meta"]["name"] == json.load(open(phantom_dir / "three_stenoses.json"))["name"]


@pytest.mark.parametrize("measure", ["lumen_profile", "stenosis_map"])
def test_map_voxels_equal_stenomap_map(phantom_dir, tmp_path, measure):
    ct = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    cli("map", str(phantom_dir / "three_stenoses.mha"), "--measure", measure, "-o", str(tmp_path / "map.mha"))
    ours = stenomap.stenosis_map(ct, measure=measure)
    assert np.array_equal(ours.array, stenomap.read(str(tmp_path / "map.mha")).array)


def test_backend_gl_gives_the_cpu_map(phantom_dir):
    ct = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    cpu = stenomap.stenosis_map(ct, measure="stenosis_map", backend="cpu")
    gl = stenomap.stenosis_map(ct, measure="stenosis_map", backend="gl")
    assert np.abs(cpu.array - gl.array).max() < 1e-3
    assert np.array_equal(cpu.array > 0.3, gl.array > 0.3)
    lesions_cpu = stenomap.lesions(ct)["lesions"]
    lesions_gl = stenomap.lesions(ct, backend="gl")["lesions"]
    assert [round(l["degree_percent"], 2) for l in lesions_gl] == [round(l["degree_percent"], 2) for l in lesions_cpu]
    with pytest.raises(ValueError, match="expected cpu, gl or auto"):
        stenomap.measure("constriction", ct, backend="cuda")


def test_score_fields_equal_stenomap_score(phantom_dir, tmp_path):
    ct = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    truth = stenomap.read(str(phantom_dir / "three_stenoses.truth.mha"))
    m = stenomap.stenosis_map(ct)
    stenomap.write(m, str(tmp_path / "map.mha"))
    cli("score", str(tmp_path / "map.mha"), "--truth", str(phantom_dir / "three_stenoses.truth.mha"),
        "--threshold", "0.45", "--json", str(tmp_path / "score.json"))
    theirs = json.load(open(tmp_path / "score.json"))
    ours = stenomap.score(m, truth, threshold=0.45)
    for key in ("threshold", "E_FP", "E_FN", "detected_count", "truth_count", "truth_detected"):
        assert ours[key] == theirs[key], key


def test_lesions_equal_stenomap_lesions(phantom_dir, tmp_path):
    ct = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    cli("lesions", str(phantom_dir / "three_stenoses.mha"), "-o", str(tmp_path / "lesions.json"))
    theirs = json.load(open(tmp_path / "lesions.json"))
    ours = stenomap.lesions(ct)
    assert len(ours["lesions"]) == len(theirs["lesions"]) == 3
    for a, b in zip(ours["lesions"], theirs["lesions"]):
        assert a["degree_percent"] == pytest.approx(b["degree_percent"], abs=1e-9)
        assert a["centre_mm"] == pytest.approx(b["centre_mm"], abs=1e-9)
    assert ours["psf_sigma_mm"] == pytest.approx(theirs["psf_sigma_mm"])
    # The centrelines: the points of the .centrelines.csv beside lesions.json.
    import pandas
    csv = pandas.read_csv(tmp_path / "lesions.centrelines.csv")
    assert len(ours["centrelines"]) == csv["branch"].nunique() == 3
    for line in ours["centrelines"]:
        rows = csv[csv["branch"] == line["branch"]]
        assert np.allclose(np.array(line["points_mm"]), rows[["x", "y", "z"]].to_numpy())


def test_geometry_round_trips_and_arrays_are_shared(tmp_path):
    a = np.arange(4 * 5 * 6, dtype=np.float32).reshape(4, 5, 6)  # (z, y, x)
    direction = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], dtype=float)
    im = stenomap.Image(a, spacing=(0.5, 0.6, 0.7), origin=(1, 2, 3), direction=direction)
    assert im.shape == (4, 5, 6)
    a[0, 0, 0] = 99  # float32 C-contiguous: no copy
    assert im.array[0, 0, 0] == 99
    for ext in (".mha", ".nrrd", ".nii.gz"):
        stenomap.write(im, str(tmp_path / ("x" + ext)))
        back = stenomap.read(str(tmp_path / ("x" + ext)))
        assert np.array_equal(back.array, im.array)
        assert back.spacing == pytest.approx([0.5, 0.6, 0.7])
        assert back.origin == pytest.approx([1, 2, 3])
        assert np.allclose(back.direction, direction)
    # Lossless conversions: int16 and uint8 arrays, and non-contiguous ones (copied).
    assert np.array_equal(stenomap.Image(np.ones((2, 3, 4), np.int16)).array, np.ones((2, 3, 4)))
    assert np.array_equal(stenomap.Image(a[:, :, ::2]).array, a[:, :, ::2])
    assert np.asarray(im).shape == (4, 5, 6)


def test_bad_input_raises_the_cli_message():
    ct = stenomap.Image(np.full((8, 8, 8), -100, np.float32))
    with pytest.raises(ValueError, match="expected a 3-D array"):
        stenomap.Image(np.zeros((4, 4), np.float32))
    with pytest.raises(TypeError, match="dtype complex64"):
        stenomap.Image(np.zeros((2, 2, 2), np.complex64))
    with pytest.raises(TypeError, match="cannot hold exactly"):
        stenomap.Image(np.full((2, 2, 2), 2**25 + 1, np.int64))
    with pytest.raises(ValueError, match="spacing"):
        stenomap.Image(np.zeros((2, 2, 2), np.float32), spacing=(1, 0, 1))
    with pytest.raises(ValueError, match=r"T_blob: value -1 is out of range"):
        stenomap.measure("stenosis_map", ct, T_blob=-1)
    with pytest.raises(ValueError, match="unknown parameter"):
        stenomap.measure("stenosis_map", ct, T_blb=0.3)
    with pytest.raises(ValueError, match=r"stenosis_mapp: unknown measure plugin \(did you mean 'stenosis_map'\?\)"):
        stenomap.measure("stenosis_mapp", ct)
    with pytest.raises(RuntimeError, match="no such file"):
        stenomap.read("/nonexistent/ct.mha")
    nan = np.zeros((4, 4, 4), np.float32)
    nan[1, 1, 1] = np.nan
    with pytest.raises(RuntimeError, match="NaN"):
        stenomap.stenosis_map(stenomap.Image(nan))
    # A volume with no vessel: an empty lesion list and a note, not an error.
    out = stenomap.lesions(ct)
    assert out["lesions"] == [] and out["notes"]


def test_measures_list_the_declared_parameters():
    by_name = {m["name"]: m for m in stenomap.measures()}
    lp = {p["name"]: p for p in by_name["lumen_profile"]["params"]}
    assert lp["T_constrict"]["default"] == 0.45
    assert lp["T_constrict"]["min"] == 0 and lp["T_constrict"]["max"] == 1
    assert "psf_sigma_mm" in lp and lp["psf_sigma_mm"]["unit"] == "mm"


def test_render_equals_stenomap_render(phantom_dir, tmp_path):
    import matplotlib.image

    ct = stenomap.read(str(phantom_dir / "three_stenoses.mha"))
    m = stenomap.stenosis_map(ct)
    stenomap.write(m, str(tmp_path / "map.mha"))
    preset = os.path.join(os.path.dirname(__file__), "..", "..", "experiments", "tf", "ccta_coronary.json")
    cli("render", str(phantom_dir / "three_stenoses.mha"), "--tf", preset, "--map", str(tmp_path / "map.mha"),
        "--strategy", "stenosis", "--size", "160x120", "--backend", "cpu", "--set", "t_constrict=0.45",
        "-o", str(tmp_path / "r.png"))
    theirs = np.round(matplotlib.image.imread(str(tmp_path / "r.png"))[..., :3] * 255).astype(np.uint8)
    ours = stenomap.render(ct, preset, map=m, strategy="stenosis", size=(160, 120), t_constrict=0.45)
    assert ours.shape == (120, 160, 4) and ours.dtype == np.uint8
    assert np.array_equal(ours[..., :3], theirs)
    assert (ours[..., 3] == 255).all()
    assert (ours[..., 2] > 200).sum() > 0  # the constriction colour (blue) shows
    with pytest.raises(ValueError, match="size"):
        stenomap.render(ct, preset, size=(4, 4))
    with pytest.raises(RuntimeError, match="no such file"):
        stenomap.render(ct, "/nonexistent.json")


EXPERIMENT = {
    "name": "python_sweep",
    "datasets": [{"phantom": "three_stenoses"}],
    "pipeline": {"measure": "stenosis_map"},
    "scoring": {"scorer": "regions"},
    "sweep": {"axes": [{"param": "T_blob", "values": [0.3, 0.4]}, {"param": "scoring.threshold", "values": [0.2, 0.3]}]},
    "outputs": {"table": {"column": "T_blob", "rows": ["E_FP", "E_FN"]}},
}


def test_sweep_returns_the_results_of_stenomap_sweep(tmp_path):
    import pandas

    (tmp_path / "exp.yaml").write_text(json.dumps(EXPERIMENT))  # JSON is YAML
    cli("sweep", str(tmp_path / "exp.yaml"), "-o", str(tmp_path / "cli"))
    ours = stenomap.sweep(EXPERIMENT, str(tmp_path / "py"))
    assert isinstance(ours, pandas.DataFrame) and len(ours) == 4
    theirs = pandas.read_csv(tmp_path / "cli" / "results.csv")
    pandas.testing.assert_frame_equal(ours, theirs)
    from_path = stenomap.sweep(str(tmp_path / "exp.yaml"), str(tmp_path / "py2"))
    pandas.testing.assert_frame_equal(from_path, theirs)
    bad = dict(EXPERIMENT, pipline={})
    with pytest.raises(ValueError, match="unknown key 'pipline'"):
        stenomap.sweep(bad, str(tmp_path / "bad"))


def test_texture_equals_the_ibsi_reference():
    data = os.path.join(os.path.dirname(__file__), "..", "data", "ibsi_phantom")
    image, mask = stenomap.read(os.path.join(data, "Phantom.nrrd")), stenomap.read(os.path.join(data, "Phantom-label.nrrd"))
    averaged = stenomap.texture(image, mask)
    merged = stenomap.texture(image, mask, aggregation="merged")
    # IBSI reference values, 3D averaged (ITBB) and merged (IAZD) (tests/data/ibsi_phantom/README.md)
    for f, a, m in (("energy", 0.303, 0.291), ("contrast", 5.32, 5.12), ("correlation", 0.157, 0.183),
                    ("homogeneity", 0.677, 0.688), ("idm", 0.618, 0.631), ("entropy", 2.40, 2.57)):
        assert averaged[f] == pytest.approx(a, abs=0.006), f
        assert merged[f] == pytest.approx(m, abs=0.006), f
    with pytest.raises(ValueError, match="aggregation|averaged"):
        stenomap.texture(image, mask, aggregation="mean")


def test_sweep_reports_progress_to_a_callback(tmp_path):
    calls = []
    stenomap.sweep(EXPERIMENT, str(tmp_path / "p"), jobs=2, progress=lambda label, done, total: calls.append((label, done, total)))
    assert calls, "no progress reported"
    label, done, total = calls[-1]
    assert label.startswith("sweep") and done == total == 4
    assert all(0 <= d <= t for _, d, t in calls)
    with pytest.raises(TypeError, match="progress"):
        stenomap.sweep(EXPERIMENT, str(tmp_path / "q"), progress=3)
