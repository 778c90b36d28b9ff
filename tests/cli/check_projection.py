#!/usr/bin/env python3
"""Checks `parallax projection --json` against closed forms computed here, independently of
the C++ code: for the monitor (a screen in the z = 0 plane facing +z) an eye at (ex, ey, ez)
has the frustum l = (x_ll - ex) n / ez, r = (x_lr - ex) n / ez, b = (y_ll - ey) n / ez,
t = (y_ul - ey) n / ez, a view matrix that is a translation by -eye, and projection * view
maps the screen corners to NDC (+-1, +-1). For the CAVE, a point on the front/left edge lands
on both walls' shared border."""
import json
import subprocess
import sys

parallax, displays = sys.argv[1], sys.argv[2]


def run(*args):
    out = subprocess.run([parallax, "projection", *args, "--json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def mat(values):
    return [values[r * 4:(r + 1) * 4] for r in range(4)]


def apply(m, p):
    v = [sum(m[r][c] * x for c, x in enumerate(p + [1.0])) for r in range(4)]
    return [v[0] / v[3], v[1] / v[3], v[2] / v[3]]


def mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def close(a, b, tol=1e-12):
    assert abs(a - b) <= tol * max(1.0, abs(b)), f"{a} != {b}"


ex, ey, ez, n, ipd = 0.1, 0.05, 0.6, 0.05, 0.064
data = run("--display", f"{displays}/monitor.json", "--head", f"{ex},{ey},{ez}")
eyes = data["screens"][0]["eyes"]
for name, dx in (("left", -ipd / 2), ("right", ipd / 2), ("centre", 0.0)):
    e = eyes[name]
    x = ex + dx
    fr = e["frustum"]
    close(fr["l"], (-0.265 - x) * n / ez)
    close(fr["r"], (0.265 - x) * n / ez)
    close(fr["b"], (-0.15 - ey) * n / ez)
    close(fr["t"], (0.15 - ey) * n / ez)
    view = mat(e["view"])
    close(view[0][3], -x)
    close(view[1][3], -ey)
    close(view[2][3], -ez)
    pv = mul(mat(e["projection"]), view)
    for corner, want in (([-0.265, -0.15, 0.0], (-1, -1)), ([0.265, 0.15, 0.0], (1, 1))):
        got = apply(pv, corner)
        close(got[0], want[0])
        close(got[1], want[1])

# CAVE: a room point on the ray from the left eye through the front/left edge at height 1.2.
data = run("--display", f"{displays}/cave4.json", "--head", "0.3,1.7,0.2", "--eye", "left")
walls = {s["name"]: s["eyes"]["left"] for s in data["screens"]}
eye = [0.3 - ipd / 2, 1.7, 0.2]
edge = [-1.5, 1.2, -1.5]
p = [eye[i] + 1.7 * (edge[i] - eye[i]) for i in range(3)]
front = apply(mul(mat(walls["front"]["projection"]), mat(walls["front"]["view"])), p)
left = apply(mul(mat(walls["left"]["projection"]), mat(walls["left"]["view"])), p)
close(front[0], -1.0)
close(left[0], 1.0)
close(front[1], left[1])
print("projection checks passed")
