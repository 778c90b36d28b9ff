# SPDX-License-Identifier: GPL-3.0-or-later
# parallax-filter: {"name": "python_bad_block",
#   "properties": [{"name": "x", "type": "number",}]}
# The metadata block (line 2) is not valid JSON (a trailing comma): reported as
# lazy_bad_block.py:2 without starting Python; no filter is registered.
raise RuntimeError("this script ran")
