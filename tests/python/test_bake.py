"""envlight.bake against `envlight bake` (sh.json) for the same options."""

import json

import numpy as np

import envlight
from conftest import ENVMAPS, run_cli


def cli_bake(tmp_path, *options):
    run_cli("bake", ENVMAPS / "park.exr", *options, "--normals", 64, "--format", "latlong", "--size", 8, "-q",
            "-o", tmp_path)
    return json.loads((tmp_path / "sh.json").read_text())


def test_auto_bake_equals_the_cli(tmp_path):
    cli = cli_bake(tmp_path, "--order", "auto", "--extract-lights", "auto", "--tolerance", "0.02")
    model = envlight.bake(ENVMAPS / "park.exr", order="auto", extract_lights="auto", tolerance=0.02, normals=64)
    assert model.order == cli["order"]
    assert len(model.lights) == len(cli["lights"])
    np.testing.assert_allclose(model.coefficients, np.array(cli["coefficients"]), rtol=0, atol=1e-6)
    for key in ("mean_relative", "max_over_mean_irradiance"):
        np.testing.assert_allclose(model.report["irradiance_error"][key], cli["report"]["irradiance_error"][key],
                                   rtol=1e-9)
    assert model.report["order_choice"].startswith("auto:")
    assert any("clamped" in note for note in model.report["notes"])  # park.exr has negative pixels


def test_bake_of_an_array_equals_the_bake_of_its_file():
    image = envlight.load_environment(ENVMAPS / "park.exr")
    a = envlight.bake(image, order=3, extract_lights=1, normals=64)
    b = envlight.bake(str(ENVMAPS / "park.exr"), order=3, extract_lights=1, normals=64)
    np.testing.assert_allclose(a.coefficients, b.coefficients, rtol=0, atol=1e-12)
    assert a.report["order_choice"] == "given"
    np.testing.assert_allclose(a.report["irradiance_error"]["mean_relative"],
                               b.report["irradiance_error"]["mean_relative"], rtol=1e-12)


def test_a_saved_bake_names_its_map_by_an_absolute_path(tmp_path, monkeypatch):
    # sh.json's source.file is how the viewer finds the map again, from any directory.
    monkeypatch.chdir(ENVMAPS.parent)
    model = envlight.bake("envmaps/park.exr", order=1, extract_lights=0, normals=64)
    model.save(tmp_path / "sh.json")
    recorded = json.loads((tmp_path / "sh.json").read_text())["source"]["file"]
    assert recorded == str((ENVMAPS / "park.exr").resolve())
