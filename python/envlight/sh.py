"""Spherical harmonics of envlight (basis: sh/include/envlight/sh/basis.h; sh.json:
sh/include/envlight/sh/sh_json.h). Coefficient arrays are (n, 3) float64, n = (L + 1)^2,
index l (l + 1) + m."""

from ._envlight import sh as _native

Model = _native.Model
project = _native.project
brute_force_irradiance = _native.brute_force_irradiance
max_supported_order = _native.max_supported_order
fibonacci_sphere = _native.fibonacci_sphere
irradiance = _native.irradiance
radiance = _native.radiance
rotate = _native.rotate
window = _native.window
load = _native.load
save = _native.save

__all__ = ["Model", "project", "brute_force_irradiance", "max_supported_order", "fibonacci_sphere", "irradiance", "radiance", "rotate", "window", "load", "save"]
