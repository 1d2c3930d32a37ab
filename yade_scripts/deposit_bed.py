# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Deposit (or find in the cache) the sand bed of a case, before the coupled job.

Run by `scour run` as a plain YADE process, so the long gravity deposition of a
large bed neither holds an idle fluid rank nor trips the coupled job's stall
watchdog. The coupled run then loads the bed from the cache (a hit).

    SCOUR_CASE=run/case.json SCOUR_BED_CACHE=runs/beds python3 deposit_bed.py
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import sand_bed  # noqa: E402  (imports YADE via yadeimport)

CASE = json.load(open(os.environ["SCOUR_CASE"]))
grains, info = sand_bed.load_or_deposit(CASE, os.environ["SCOUR_BED_CACHE"])
print(f"[deposit] {info['cache']}: {info['grains']} grains in {info['path']} "
      f"(deposition {info['deposit_wall_s']:.1f} s)", flush=True)
