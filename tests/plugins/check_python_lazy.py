#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Python filters with a metadata block are listed without running their scripts, and a
script's errors (while it loads on first use, inside RequestData) name the script and line."""
import json
import os
import subprocess
import sys
import tempfile

exe, lazy_dir, points = sys.argv[1:4]
failures = []


def run(*args):
    return subprocess.run([exe, "--plugin-path", lazy_dir, *args],
                          capture_output=True, text=True, timeout=120)


# Listing: the blocks alone. A script that ran would say "this script ran".
plugins = run("plugins", "--json")
if plugins.returncode != 0:
    failures.append(f"plugins: exit {plugins.returncode}: {plugins.stderr}")
else:
    records = {r["name"]: r for r in json.loads(plugins.stdout)["plugins"]}
    python = records.get("python_filters")
    if python is None or python["status"] != "loaded":
        failures.append(f"python_filters not loaded: {python}")
    else:
        warnings = python["warnings"]
        if len(warnings) != 1 or "lazy_bad_block.py:2: metadata block: " not in warnings[0]:
            failures.append(f"expected one warning for lazy_bad_block.py:2, got {warnings}")
        if sorted(python["filters"]) != ["python_fails_in_request_data",
                                         "python_never_imported"]:
            failures.append(f"filters of python_filters: {python['filters']}")
for listing in (plugins, run("filters", "--json")):
    if "this script ran" in listing.stdout + listing.stderr:
        failures.append("a script with a metadata block ran while listing")
filters = run("filters", "--json")
by_name = {f["name"]: f for f in json.loads(filters.stdout)}
never = by_name.get("python_never_imported")
if never is None:
    failures.append("python_never_imported is not listed")
else:
    props = {p["name"]: p for p in never.get("properties", [])}
    if "level" not in props or props["level"].get("type") != "integer":
        failures.append(f"the block's property schema was not read: {never}")
if "python_bad_block" in by_name:
    failures.append("the filter of the invalid metadata block was registered")

with tempfile.TemporaryDirectory() as out:
    # An exception inside RequestData: the script's path and line, not VTK's text.
    applied = run("apply", points, "--filter", "python_fails_in_request_data",
                  "-o", os.path.join(out, "never.vtp"))
    expected = os.path.join(os.path.realpath(lazy_dir), "lazy_request_data_fails.py") + \
        ":9: ZeroDivisionError: division by zero (in RequestData)"
    if applied.returncode != 2 or expected not in applied.stderr:
        failures.append(f"RequestData error: exit {applied.returncode}, stderr {applied.stderr!r}"
                        f", expected {expected!r}")
    if "Failure when calling method" in applied.stderr:
        failures.append(f"VTK's generic error leaked: {applied.stderr!r}")
    # The script runs (and fails) only when its filter is used.
    used = run("apply", points, "--filter", "python_never_imported",
               "-o", os.path.join(out, "never2.vtp"))
    expected = "lazy_import_fails.py:10: RuntimeError: this script ran"
    if used.returncode != 2 or expected not in used.stderr:
        failures.append(f"script error on first use: exit {used.returncode}, "
                        f"stderr {used.stderr!r}, expected {expected!r}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("metadata blocks listed without Python; script errors name file and line")
