#!/usr/bin/env python3
"""Synthetic rooms lit through windows, for measuring the auto bake (docs/results.md).

Writes six 512x256 lat-long maps as PFM (envlight reads them through its OpenImageIO
module) into OUT: a dim room (walls, a brighter floor, a ceiling, a little texture) and
  office  two windows of four panes (mullions 2 degrees wide), the sun through one;
  hall    six clerestory windows in a row and a door;
  chapel  three tall, narrow windows of three colours;
  lamp    one window and a bright lamp near the ceiling;
  bay     three windows 35 to 60 degrees wide, the middle one in three panes;
  lab     twelve fluorescent tubes on its ceiling, in three rows of four (more sources
          than a bake's four lights).
Azimuth and elevation are in degrees; the azimuth runs across the map from -180 to 180.

Usage: bench/interior_maps.py OUT
then:  build/cli/envlight bake OUT/*.pfm --order auto --extract-lights auto --out BAKES
"""
import math
import os
import random
import struct
import sys

W, H = 512, 256


def room(seed, wall=(0.04, 0.035, 0.03), floor=(0.09, 0.07, 0.05), ceiling=(0.05, 0.05, 0.05)):
    rnd = random.Random(seed)
    img = []
    for y in range(H):
        el = 90 - (y + 0.5) * 180 / H
        base = ceiling if el > 40 else floor if el < -30 else wall
        row = []
        for x in range(W):
            k = 1 + 0.15 * math.sin(x * 0.07) * math.cos(y * 0.05) + 0.05 * rnd.random()
            row.append([c * k for c in base])
        img.append(row)
    return img


def window(img, az0, az1, el0, el1, radiance, mullions=((), ())):
    """Radiance 1 to 1.3x `radiance` from the window's foot to its top; mullions 2 degrees wide."""
    for y in range(H):
        el = 90 - (y + 0.5) * 180 / H
        if not el0 <= el <= el1:
            continue
        for x in range(W):
            az = -180 + (x + 0.5) * 360 / W
            if not az0 <= az <= az1:
                continue
            if any(abs(az - m) < 1 for m in mullions[0]) or any(abs(el - m) < 1 for m in mullions[1]):
                continue
            g = 1 + 0.3 * (el - el0) / max(1, el1 - el0)
            img[y][x] = [c * g for c in radiance]


def disc(img, az, el, radius, value):
    for y in range(H):
        e = 90 - (y + 0.5) * 180 / H
        for x in range(W):
            a = -180 + (x + 0.5) * 360 / W
            if math.hypot((a - az) * math.cos(math.radians(e)), e - el) < radius:
                img[y][x] = [value] * 3


def tubes(img, radiance, height=1.0, xs=(-1.5, -0.5, 0.5, 1.5), zs=(-1.6, 0.0, 1.6),
          length=1.2, width=0.1):
    """Tubes on a ceiling `height` above the probe: `length` along z, `width` along x."""
    for y in range(H):
        el = math.radians(90 - (y + 0.5) * 180 / H)
        if el <= 0:
            continue
        for x in range(W):
            az = math.radians(-180 + (x + 0.5) * 360 / W)
            dx, dy, dz = math.cos(el) * math.sin(az), math.sin(el), -math.cos(el) * math.cos(az)
            px, pz = dx * height / dy, dz * height / dy  # where the ray meets the ceiling
            if any(abs(px - tx) < width / 2 and abs(pz - tz) < length / 2 for tx in xs for tz in zs):
                img[y][x] = list(radiance)


def maps():
    sky = (1.2, 1.5, 2.0)
    office = room(1)
    window(office, 10, 40, -5, 35, sky, ((25,), (15,)))
    window(office, 50, 80, -5, 35, sky, ((65,), (15,)))
    disc(office, 30, 25, 1.0, 3000)
    hall = room(2)
    for i in range(6):
        window(hall, -150 + 25 * i, -135 + 25 * i, 45, 60, (2.0, 2.2, 2.5))
    window(hall, 100, 120, -30, 10, (0.8, 0.9, 1.0))
    chapel = room(3, wall=(0.02, 0.02, 0.025))
    window(chapel, -20, -12, 0, 50, (3.0, 0.6, 0.4))
    window(chapel, -4, 4, 0, 55, (0.6, 2.5, 0.8))
    window(chapel, 12, 20, 0, 50, (0.5, 0.8, 3.0))
    lamp = room(4)
    window(lamp, -60, -20, 0, 30, (1.0, 1.2, 1.6))
    disc(lamp, 90, 70, 3.0, 400)
    bay = room(5)
    window(bay, -70, -35, -10, 30, (1.5, 1.6, 1.8))
    window(bay, -30, 30, -10, 30, (1.7, 1.8, 2.0), ((-10, 10), ()))
    window(bay, 35, 70, -10, 30, (1.5, 1.6, 1.8))
    lab = room(6)
    tubes(lab, (40.0, 40.0, 38.0))
    return {"office": office, "hall": hall, "chapel": chapel, "lamp": lamp, "bay": bay, "lab": lab}


def write_pfm(path, img):
    with open(path, "wb") as f:
        f.write(b"PF\n%d %d\n-1.0\n" % (W, H))
        for row in reversed(img):  # PFM stores the bottom row first
            f.write(struct.pack("<%df" % (3 * W), *[c for p in row for c in p]))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 1
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, img in maps().items():
        write_pfm(os.path.join(sys.argv[1], name + ".pfm"), img)
    return 0


if __name__ == "__main__":
    sys.exit(main())
