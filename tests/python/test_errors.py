"""Bad input raises envlight's exceptions, with the CLI's messages, and never crashes."""

import numpy as np
import pytest

import envlight
from conftest import ENVMAPS, cli_error


def test_the_exceptions_are_one_family():
    assert issubclass(envlight.UsageError, envlight.Error) and issubclass(envlight.UsageError, ValueError)
    assert issubclass(envlight.InputError, envlight.Error)


@pytest.mark.parametrize("image, needle", [
    (np.zeros((8, 16), np.float32), "expected an H x W x 3 image"),
    (np.zeros((8, 16, 4), np.float32), "expected an H x W x 3 image"),
    (np.zeros((0, 16, 3), np.float32), "expected an H x W x 3 image"),
])
def test_project_refuses_bad_shapes(image, needle):
    with pytest.raises(envlight.UsageError, match=needle):
        envlight.sh.project(image, 2)


def test_project_refuses_nan_and_bad_orders():
    image = np.ones((8, 16, 3), np.float32)
    image[3, 5, 1] = np.nan
    with pytest.raises(envlight.UsageError, match=r"image: pixel \(row 3, column 5\) is not finite"):
        envlight.sh.project(image, 2)
    with pytest.raises(envlight.UsageError, match="order: 33 is out of range 0..32"):
        envlight.sh.project(np.ones((8, 16, 3), np.float32), 33)
    with pytest.raises(envlight.UsageError):
        envlight.sh.project(np.ones((8, 16, 3), np.float32), -1)


def test_coefficient_and_direction_arrays_are_checked():
    with pytest.raises(envlight.UsageError, match="5 coefficients is not"):
        envlight.sh.irradiance(np.zeros((5, 3)), np.array([[0, 1, 0]]))
    with pytest.raises(envlight.UsageError, match="not a finite, non-zero direction"):
        envlight.sh.irradiance(np.zeros((9, 3)), np.array([[0, 0, 0]]))
    with pytest.raises(envlight.UsageError, match="expected a 3 x 3 matrix"):
        envlight.sh.rotate(np.zeros((9, 3)), np.eye(4))
    with pytest.raises(envlight.UsageError, match="rotation"):
        envlight.sh.rotate(np.zeros((9, 3)), np.diag([1.0, 1.0, -1.0]))  # a reflection


def test_messages_are_the_clis(tmp_path):
    # window: the library's parser, with the CLI's option name
    with pytest.raises(envlight.UsageError) as e:
        envlight.sh.window(np.zeros((9, 3)), "bogus")
    assert str(e.value) == cli_error("bake", ENVMAPS / "furnace.exr", "--window", "bogus", "-o", tmp_path / "w")
    # bake options, checked before the map is read
    with pytest.raises(envlight.UsageError) as e:
        envlight.bake(tmp_path / "missing.exr", order="x")
    assert str(e.value) == cli_error("bake", tmp_path / "missing.exr", "--order", "x", "-o", tmp_path / "o")
    # a missing map
    with pytest.raises(envlight.InputError) as e:
        envlight.bake(tmp_path / "missing.exr")
    assert str(e.value) == cli_error("bake", tmp_path / "missing.exr", "-o", tmp_path / "o")
    assert e.value.kind == "input" and e.value.subject == str(tmp_path / "missing.exr")
    # a map too small for the order
    with pytest.raises(envlight.InputError) as e:
        envlight.bake(ENVMAPS / "furnace.exr", order=32, extract_lights=0)
    assert str(e.value) == cli_error("bake", ENVMAPS / "furnace.exr", "--order", 32, "-o", tmp_path / "o")
    # sh.json: missing and malformed
    (tmp_path / "d.txt").write_text("0 1 0\n")
    for text in (None, "{ not json", '{"format": "envlight-sh", "order": 1, "coefficients": [[1, 2]]}'):
        path = tmp_path / "bad.json"
        if text is None:
            path.unlink(missing_ok=True)
        else:
            path.write_text(text)
        with pytest.raises(envlight.InputError) as e:
            envlight.sh.load(path)
        assert str(e.value) == cli_error("sh", "eval", path, "--dirs", tmp_path / "d.txt")
    # occlusion options
    with pytest.raises(envlight.UsageError) as e:
        envlight.occlusion(np.zeros((3, 3), np.float32), np.array([[0, 1, 2]]), dirs=5)
    assert str(e.value) == cli_error("occlusion", "--scene", "torus", "--dirs", 5, "-o", tmp_path / "x.json")
    with pytest.raises(envlight.UsageError) as e:
        envlight.occlusion(np.zeros((3, 3), np.float32), np.array([[0, 1, 2]]), lod=9)
    assert str(e.value) == cli_error("occlusion", "--scene", "torus", "--lod", 9, "-o", tmp_path / "x.json")


def test_bad_meshes_raise():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 0, -1]], np.float32)
    with pytest.raises(envlight.UsageError, match="index 3, outside 0..2"):
        envlight.occlusion(p, np.array([[0, 1, 3]]))
    with pytest.raises(envlight.UsageError, match="index -1"):
        envlight.occlusion(p, np.array([[0, 1, -1]]))
    with pytest.raises(envlight.UsageError, match="integer indices"):
        envlight.occlusion(p, np.array([[0.0, 1.0, 2.0]]))
    with pytest.raises(envlight.UsageError, match=r"\(N, 3\)"):
        envlight.occlusion(p[:, :2], np.array([[0, 1, 2]]))
    bad = p.copy()
    bad[1, 0] = np.inf
    with pytest.raises(envlight.UsageError, match="non-finite"):
        envlight.occlusion(bad, np.array([[0, 1, 2]]))
    with pytest.raises(envlight.InputError):
        envlight.occlusion(p, np.zeros((0, 3), np.int32))  # no triangles (validateMesh)
    with pytest.raises(envlight.UsageError, match="unknown backend"):
        envlight.occlusion(p, np.array([[0, 1, 2]]), backend="gpu")


def test_bad_sources_for_bake():
    with pytest.raises(envlight.UsageError, match="expected a file path or an H x W x 3 array"):
        envlight.bake(42)
    image = np.ones((16, 32, 3), np.float32)
    image[0, 0, 0] = np.nan
    with pytest.raises(envlight.InputError, match="image"):
        envlight.bake(image, order=1, extract_lights=0)
    with pytest.raises(envlight.UsageError, match="--normals"):
        envlight.bake(np.ones((16, 32, 3), np.float32), normals=3)


def test_warnings_as_errors_raise_cleanly():
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="clamped"):
            envlight.load_environment(ENVMAPS / "park.exr")
