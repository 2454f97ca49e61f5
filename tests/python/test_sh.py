"""envlight.sh against closed forms, the C++ library (sh_projection_dump) and the CLI."""

import os
import subprocess

import numpy as np
import pytest

import envlight
from conftest import ENVMAPS, fibonacci_dirs, read_rgb_lines, run_cli, write_dirs


def cpp_projection(image, order, tmp_path):
    raw = tmp_path / "image.raw"
    np.ascontiguousarray(image, dtype=np.float32).tofile(raw)
    h, w, _ = image.shape
    out = subprocess.run([os.environ["ENVLIGHT_PROJECTION_DUMP"], raw, str(w), str(h), str(order)],
                         capture_output=True, text=True, check=True).stdout
    return read_rgb_lines(out)


def test_constant_map_projects_to_its_dc_term():
    radiance = np.array([0.5, 1.0, 2.0], dtype=np.float32)
    image = np.broadcast_to(radiance, (32, 64, 3))
    c = envlight.sh.project(image, 3)
    assert c.shape == (16, 3) and c.dtype == np.float64
    np.testing.assert_allclose(c[0], np.sqrt(4 * np.pi) * radiance.astype(np.float64), rtol=1e-12)
    np.testing.assert_allclose(c[1:], 0.0, atol=1e-12)
    # and its irradiance is pi L on every normal
    e = envlight.sh.irradiance(c, fibonacci_dirs(50))
    np.testing.assert_allclose(e, np.broadcast_to(np.pi * radiance.astype(np.float64), (50, 3)), rtol=1e-12)


def test_projection_equals_the_cpp_library(tmp_path):
    rng = np.random.default_rng(7)
    image = rng.uniform(0.0, 4.0, size=(24, 48, 3)).astype(np.float32)
    expected = cpp_projection(image, 6, tmp_path)
    np.testing.assert_allclose(envlight.sh.project(image, 6), expected, rtol=0, atol=1e-6)
    # A strided view (rows flipped, channels reversed) is read as the image it shows.
    view = image[::-1, :, ::-1]
    np.testing.assert_allclose(envlight.sh.project(view, 6), cpp_projection(view.copy(), 6, tmp_path),
                               rtol=0, atol=1e-6)
    # float64 input is converted, not refused
    np.testing.assert_allclose(envlight.sh.project(image.astype(np.float64), 6), expected, rtol=0, atol=1e-6)


def test_projection_equals_the_cli_sh_json(baked):
    _, sh_json = baked
    image = envlight.load_environment(ENVMAPS / "sky.exr")  # clamps negatives as bake does
    assert image.shape == (256, 512, 3) and image.dtype == np.float32
    c = envlight.sh.project(image, 4)
    np.testing.assert_allclose(c, np.array(sh_json["coefficients"]), rtol=0, atol=1e-6)


def test_irradiance_equals_sh_eval(baked, tmp_path):
    out, sh_json = baked
    dirs = fibonacci_dirs(40)
    write_dirs(tmp_path / "dirs.txt", dirs)
    cli = read_rgb_lines(run_cli("sh", "eval", out / "sh.json", "--irradiance", "--dirs", tmp_path / "dirs.txt").stdout)
    e = envlight.sh.irradiance(np.array(sh_json["coefficients"]), dirs)
    assert e.shape == (40, 3)
    np.testing.assert_allclose(e, cli, rtol=1e-6, atol=0)
    # radiance too
    cli_l = read_rgb_lines(run_cli("sh", "eval", out / "sh.json", "--dirs", tmp_path / "dirs.txt").stdout)
    np.testing.assert_allclose(envlight.sh.radiance(np.array(sh_json["coefficients"]), dirs), cli_l, rtol=1e-6,
                               atol=1e-9)


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def test_rotate_moves_the_function_with_the_matrix():
    rng = np.random.default_rng(3)
    c = rng.normal(size=(25, 3))
    r = rotation([0.3, 1.0, -0.4], 1.1)
    g = envlight.sh.rotate(c, r)
    dirs = fibonacci_dirs(30)
    # g(R d) = f(d): the rotated lobe points along R d (rotation.h's convention)
    np.testing.assert_allclose(envlight.sh.radiance(g, dirs @ r.T), envlight.sh.radiance(c, dirs), atol=1e-10)
    np.testing.assert_allclose(envlight.sh.irradiance(g, dirs @ r.T), envlight.sh.irradiance(c, dirs), atol=1e-10)


def test_window_scales_each_band_by_the_hann_factor():
    c = np.ones((16, 3))
    w = envlight.sh.window(c, "hann", 1.0)
    order = 3
    for l in range(order + 1):
        factor = (1 + np.cos(np.pi * l / (order + 1))) / 2  # window.h: x = strength l / (L + 1)
        np.testing.assert_allclose(w[l * l:(l + 1) * (l + 1)], factor, rtol=1e-12)
    np.testing.assert_array_equal(envlight.sh.window(c, "none", 0.0), c)


def test_auto_window_removes_ringing():
    # A narrow bright cap at order 6 rings negative; the auto window is non-negative.
    image = np.full((64, 128, 3), 0.05, dtype=np.float32)
    image[:3, :, :] = 500.0
    c = envlight.sh.project(image, 6)
    dirs = fibonacci_dirs(4000)
    assert envlight.sh.radiance(c, dirs).min() < 0
    w = envlight.sh.window(c, "auto")
    assert envlight.sh.radiance(w, dirs).min() > -1e-9 * w[0].max()
    np.testing.assert_allclose(w[0], c[0])  # every window keeps the mean


def test_brute_force_irradiance_equals_sh_eval_exact(tmp_path):
    dirs = fibonacci_dirs(12)
    write_dirs(tmp_path / "dirs.txt", dirs)
    cli = read_rgb_lines(run_cli("sh", "eval", "--exact", "--irradiance", "--env", ENVMAPS / "city.exr",
                                 "--dirs", tmp_path / "dirs.txt").stdout)
    e = envlight.sh.brute_force_irradiance(envlight.load_environment(ENVMAPS / "city.exr"), dirs)
    np.testing.assert_allclose(e, cli, rtol=1e-6)


def test_fibonacci_sphere_is_unit_and_balanced():
    d = envlight.sh.fibonacci_sphere(500)
    assert d.shape == (500, 3)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0, rtol=1e-12)
    # the lattice's centroid tends to 0 (each coordinate's sum is O(1), not O(n))
    assert np.abs(d.sum(axis=0)).max() < 2.0
    # the bake's normals: the upper half, then its first n // 2 negated
    a = envlight.sh.fibonacci_sphere(501, antipodal=True)
    assert a.shape == (501, 3)
    np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1.0, rtol=1e-12)
    np.testing.assert_array_equal(a[251:], -a[:250])


def test_long_work_releases_the_gil():
    # While a brute-force integral runs in another thread, this thread keeps running Python.
    # Had the call held the GIL, this thread would stand still for all of it: its longest
    # pause would be the call's whole duration, not a fraction.
    import threading
    import time
    image = np.ones((64, 128, 3), np.float32)
    normals = envlight.sh.fibonacci_sphere(200)
    worker = threading.Thread(target=envlight.sh.brute_force_irradiance, args=(image, normals))
    start = time.perf_counter()
    stamps = [start]
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    elapsed = time.perf_counter() - start
    assert elapsed > 0.05, elapsed  # long enough to tell
    assert np.diff(stamps).max() < 0.5 * elapsed, (np.diff(stamps).max(), elapsed)
