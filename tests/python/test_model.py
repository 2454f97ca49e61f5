"""envlight.sh.load / save / Model: the accurate model (residual SH + exact lights) of sh.json,
against `envlight sh eval`, which evaluates the same file in C++."""

import json

import numpy as np
import pytest

import envlight
from conftest import ENVMAPS, fibonacci_dirs, read_rgb_lines, run_cli, write_dirs


@pytest.fixture(scope="module")
def sun_bake(tmp_path_factory):
    """The sky with its sun extracted as a light: a model whose lights matter."""
    out = tmp_path_factory.mktemp("sun")
    run_cli("bake", ENVMAPS / "sky.exr", "--order", 2, "--extract-lights", 1, "--normals", 64,
            "--format", "latlong", "--size", 8, "-q", "-o", out)
    return out / "sh.json"


def test_loaded_model_evaluates_lights_exactly_as_sh_eval(sun_bake, tmp_path):
    model = envlight.sh.load(sun_bake)
    assert len(model.lights) == 1 and model.lights[0]["type"] == "sphere"
    dirs = fibonacci_dirs(60)
    write_dirs(tmp_path / "dirs.txt", dirs)
    cli = read_rgb_lines(run_cli("sh", "eval", sun_bake, "--irradiance", "--dirs", tmp_path / "dirs.txt").stdout)
    np.testing.assert_allclose(model.irradiance(dirs), cli, rtol=1e-6)
    np.testing.assert_allclose(envlight.sh.irradiance(model, dirs), cli, rtol=1e-6)
    # The lights are not band-limited: plain SH of everything differs from the exact model.
    plain = envlight.sh.irradiance(model.coefficients, dirs)
    assert np.abs(plain - cli).max() > 1e-3 * np.abs(cli).max()
    assert model.report["irradiance_error"]["normals"] == 64


def test_save_then_load_keeps_the_model(sun_bake, tmp_path):
    model = envlight.sh.load(sun_bake)
    model.save(tmp_path / "again.json")
    again = envlight.sh.load(tmp_path / "again.json")
    dirs = fibonacci_dirs(30)
    np.testing.assert_allclose(again.irradiance(dirs), model.irradiance(dirs), rtol=1e-12)
    np.testing.assert_allclose(again.coefficients, model.coefficients, rtol=1e-12)
    envlight.sh.save(again, tmp_path / "third.json")
    assert json.loads((tmp_path / "third.json").read_text())["format"] == "envlight-sh"


def test_model_from_coefficients_and_lights(tmp_path):
    # A directional light of irradiance E from +Y and no environment: E(n) = E max(0, n.y).
    model = envlight.sh.Model(np.zeros((9, 3)), lights=[{"type": "directional", "direction": [0, 1, 0],
                                                         "color": [1, 1, 1], "intensity": 2.0}])
    normals = np.array([[0, 1, 0], [1, 0, 0], [0, -1, 0], [0, 1, 1]], float)
    e = model.irradiance(normals)
    np.testing.assert_allclose(e[:, 0], [2.0, 0.0, 0.0, 2.0 / np.sqrt(2)], atol=1e-12)
    model.save(tmp_path / "light.json")
    dirs_file = tmp_path / "n.txt"
    write_dirs(dirs_file, normals)
    cli = read_rgb_lines(run_cli("sh", "eval", tmp_path / "light.json", "--irradiance", "--dirs", dirs_file).stdout)
    np.testing.assert_allclose(e, cli, rtol=1e-6, atol=1e-9)
