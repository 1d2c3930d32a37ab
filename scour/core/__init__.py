# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The bottom layer: errors, atomic writes, paths, process lifeline, checkpoint names,
tables, reading the files a user names (files.py), a full disk (disk_full.py). Stdlib
only (YADE's Python imports it); imports nothing else of the project."""
