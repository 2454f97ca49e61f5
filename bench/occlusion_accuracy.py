#!/usr/bin/env python3
"""Per-scene accuracy of the disk-tree occlusion against the Embree reference.

Runs `envlight occlusion` with the cpu backend and with the reference backend (16 cells
x 16 rays = 256 rays per vertex) on the paper's scenes and prints a Markdown table:
per-vertex AO mean absolute error and 95th percentile, per-direction visibility mean
absolute error, and environment-lit shading error (mean |difference| over the mean
reference shading, green channel), with the times of both. Every combination of
--kernels and --combines is measured against one reference run per scene; --gpu adds
the GPU backend's occlusion time (wall clock, shader compilation included: on llvmpipe
use bench/occlusion_bench.cpp's BM_Frame_ for the per-frame figure).

Usage: bench/occlusion_accuracy.py [--envlight build/cli/envlight] [--env envmaps/city.exr]
           [--kernels subcells,cap,adaptive] [--combines multiply,bunnell] [--gpu]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

SCENES = [
    ("torus", ["--scene", "torus"]),
    ("shapes", ["--scene", "shapes"]),
    ("room", ["--scene", "room"]),
    ("bunny", ["--mesh", "meshes/bunny.obj"]),
    ("sydney frame 0", ["--mesh", "meshes/sydney.md2", "--frame", "0"]),
    ("sydney frame 40", ["--mesh", "meshes/sydney.md2", "--frame", "40"]),
    ("sydney frame 120", ["--mesh", "meshes/sydney.md2", "--frame", "120"]),
    # Scans with thin, overlapping parts, from Debian's assimp-testmodels.
    ("spider", ["--mesh", "/usr/share/assimp/models/OBJ/spider.obj"]),
    ("wuson", ["--mesh", "/usr/share/assimp/models/PLY/Wuson.ply"]),
]
# Meshes of the same package that no setting was tuned on (docs/results.md, "Meshes it
# was not tuned on"), run only when --scenes names them: the engine alone takes 25 s.
# Teapots reaching into each other, the Collada duck, two characters, Suzanne, an engine
# of 84657 vertices whose parts fill each other's hemispheres, and a room of slabs that
# interpenetrate at its corners.
UNSEEN = [
    ("teapots", ["--mesh", "/usr/share/assimp/models/Collada/teapots.DAE"]),
    ("duck", ["--mesh", "/usr/share/assimp/models/Collada/duck.dae"]),
    ("faerie", ["--mesh", "/usr/share/assimp/models/MD2/faerie.md2"]),
    ("epileptic", ["--mesh", "/usr/share/assimp/models/X/BCN_Epileptic.X"]),
    ("suzanne", ["--mesh", "/usr/share/assimp/models/BLEND/Suzanne_248.blend"]),
    ("engine", ["--mesh", "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"]),
    ("boxes", ["--mesh", "/usr/share/assimp/models/3DS/test1.3ds"]),
]


def run(envlight, args, out):
    subprocess.run([envlight, "occlusion", *args, "-o", out], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envlight", default="build/cli/envlight")
    parser.add_argument("--env", default="envmaps/city.exr")
    parser.add_argument("--extra", default="", help="extra options for the cpu backend, e.g. '--lod 0.5'")
    parser.add_argument("--kernels", default="", help="comma-separated --kernel values (default: the CLI's)")
    parser.add_argument("--combines", default="", help="comma-separated --combine values (default: the CLI's)")
    parser.add_argument("--scenes", default="", help="comma-separated scene name prefixes (default: the bench's scenes, not UNSEEN)")
    parser.add_argument("--gpu", action="store_true", help="also time --backend gpu")
    opts = parser.parse_args()
    kernels = [k for k in opts.kernels.split(",") if k] or [None]
    combines = [c for c in opts.combines.split(",") if c] or [None]
    wanted = [s for s in opts.scenes.split(",") if s]
    print("| scene | vertices | kernel | combine | AO mean abs | AO p95 | visibility mean abs | "
          "shading mean abs / mean | cpu ms | gpu ms | Embree ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, args in SCENES + UNSEEN:
            chosen = any(name.startswith(w) for w in wanted) if wanted else (name, args) in SCENES
            if not chosen:
                continue
            # SH order 4 and up to four lights, as the bake chooses them at that order: the
            # lighting docs/results.md's tables were measured under (then with sphere lights
            # and no window: the shading figures read within 0.04 points of them).
            lit = args + ["--env", opts.env, "--order", "4", "--extract-lights", "4"]
            ref = run(opts.envlight, lit + ["--backend", "reference", "--rays", "16"], os.path.join(tmp, "ref.json"))
            mean_ref = sum(b[1] for b in ref["shading"]) / len(ref["shading"])
            for kernel in kernels:
                for combine in combines:
                    extra = opts.extra.split()
                    if kernel:
                        extra += ["--kernel", kernel]
                    if combine:
                        extra += ["--combine", combine]
                    cpu = run(opts.envlight, lit + extra, os.path.join(tmp, "cpu.json"))
                    gpu_ms = "-"
                    if opts.gpu:
                        gpu = run(opts.envlight, lit + extra + ["--backend", "gpu"], os.path.join(tmp, "gpu.json"))
                        gpu_ms = f"{gpu['timing_ms']['occlusion']:.0f}"
                    ao = sorted(abs(a - b) for a, b in zip(cpu["ao"], ref["ao"]))
                    vis = [abs(a - b) for va, vb in zip(cpu["visibility"], ref["visibility"]) for a, b in zip(va, vb)]
                    shade = [abs(a[1] - b[1]) for a, b in zip(cpu["shading"], ref["shading"])]
                    settings = cpu.get("settings", {})
                    print(f"| {name} | {cpu['vertices']} | {settings.get('kernel', '?')} | {settings.get('combine', '?')} | "
                          f"{sum(ao) / len(ao):.4f} | {ao[int(0.95 * len(ao))]:.4f} | "
                          f"{sum(vis) / len(vis):.4f} | {100 * sum(shade) / len(shade) / mean_ref:.2f} % | "
                          f"{cpu['timing_ms']['occlusion']:.0f} | {gpu_ms} | {ref['timing_ms']['occlusion']:.0f} |",
                          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
