#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every bad plugin is listed with its path and reason; the good one still works."""
import json
import subprocess
import sys

exe, bad_dir, points = sys.argv[1:4]
run = subprocess.run([exe, "--plugin-path", bad_dir, "plugins", "--json"],
                     capture_output=True, text=True, timeout=60)
assert run.returncode == 0, (run.returncode, run.stderr)
records = {r["name"]: r for r in json.loads(run.stdout)["plugins"]}
expected = {
    "bad_throws": ("failed", "registration failed: deliberate failure while registering"),
    "bad_duplicate_a": ("loaded", ""),
    "bad_duplicate_b": ("failed", "another plugin already registered a filter named 'duplicate_filter'"),
    "bad_missing_symbol": ("failed", "px_symbol_nobody_defines"),
    "bad_missing_library": ("failed", "libpx_hidden_dependency.so"),
    "bad_old_api": ("failed", "built for plugin API version 0; this Parallax provides version 1"),
    "not_a_plugin": ("failed", "not a Qt plugin"),
    "bad_duplicate_pass": ("failed", "the plugin registers the render pass 'duplicate_pass' twice"),
    "example": ("loaded", ""),
}
failures = []
for name, (status, reason) in expected.items():
    r = records.get(name)
    if r is None:
        failures.append(f"{name}: not listed")
        continue
    if r["status"] != status or reason not in r["error"]:
        failures.append(f"{name}: got {r['status']!r} / {r['error']!r}, "
                        f"expected {status!r} / containing {reason!r}")
    if not r["path"].startswith("/"):
        failures.append(f"{name}: path {r['path']!r} is not absolute")
# The warnings on stderr name each failed plugin's file.
for name, (status, _) in expected.items():
    if status == "failed" and f"{name}.so" not in run.stderr:
        failures.append(f"{name}: no warning naming {name}.so on stderr")
# The thrown plugin's staged filter never reached the registry; the good plugins work.
filters = subprocess.run([exe, "--plugin-path", bad_dir, "filters", "--json"],
                         capture_output=True, text=True, timeout=60)
names = [f["name"] for f in json.loads(filters.stdout)]
if "never_registered" in names:
    failures.append("a filter of the plugin that threw was registered")
if names.count("duplicate_filter") != 1 or "example_wave" not in names:
    failures.append(f"unexpected filters: {names}")
info = subprocess.run([exe, "--plugin-path", bad_dir, "info", "--json", points],
                      capture_output=True, text=True, timeout=60)
if info.returncode != 0 or json.loads(info.stdout)["points"] != 4:
    failures.append(f"example reader broken next to bad plugins: {info.returncode} {info.stderr}")
# Nothing of the rejected render-pass plugin is kept; the example's pass works beside it.
passes = subprocess.run([exe, "--plugin-path", bad_dir, "passes", "--json"],
                        capture_output=True, text=True, timeout=60)
pass_names = [p["name"] for p in json.loads(passes.stdout)]
if "duplicate_pass" in pass_names or "example_posterize" not in pass_names:
    failures.append(f"unexpected render passes: {pass_names}")
trackers = subprocess.run([exe, "--plugin-path", bad_dir, "tracker", "list", "--json"],
                          capture_output=True, text=True, timeout=60)
if "duplicate_pass_tracker" in [t["name"] for t in json.loads(trackers.stdout)]:
    failures.append("the rejected plugin's tracker driver was registered")
if failures:
    print("\n".join(failures))
    sys.exit(1)
print("all bad plugins reported; good plugins work")
