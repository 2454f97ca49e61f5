#!/usr/bin/env python3
"""Irradiance error against SH order for environment maps (docs/python.md).

For each map and order L = 0..8: the mean relative irradiance error over 1024 normals of
(a) plain SH of the map and (b) SH of the map with its brightest source extracted as an
analytic light (envlight.bake, extract_lights=1), both against the brute-force integral of
the map itself. Usage: sh_order_error.py OUT.png MAP.exr...
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import envlight

LUMINANCE = np.array([0.2126, 0.7152, 0.0722])  # Rec.709, as the bake report


def mean_relative_error(e, reference):
    return float(np.mean(np.abs((e - reference) @ LUMINANCE) / (reference @ LUMINANCE)))


def main(out, maps):
    normals = envlight.sh.fibonacci_sphere(1024)
    orders = range(0, 9)
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    for path in maps:
        image = envlight.load_environment(path)
        reference = envlight.sh.brute_force_irradiance(image, normals)
        coeffs = envlight.sh.project(image, max(orders))
        plain = [mean_relative_error(envlight.sh.irradiance(coeffs[:(l + 1) ** 2], normals), reference)
                 for l in orders]
        lit = [mean_relative_error(envlight.bake(image, order=l, extract_lights=1, normals=64).irradiance(normals),
                                   reference) for l in orders]
        name = path.rsplit("/", 1)[-1].removesuffix(".exr")
        line, = ax.semilogy(orders, plain, "o-", label=f"{name}: SH")
        ax.semilogy(orders, lit, "s--", color=line.get_color(), label=f"{name}: SH + 1 extracted light")
        print(name, "SH:", " ".join(f"{100 * v:.3g}%" for v in plain))
        print(name, "SH + light:", " ".join(f"{100 * v:.3g}%" for v in lit))
    ax.axhline(0.01, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("SH order L ((L + 1)^2 coefficients)")
    ax.set_ylabel("mean relative irradiance error")
    ax.set_title("Irradiance error against SH order (1024 normals)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
