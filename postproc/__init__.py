# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Post-processing of coupled runs: readers of the run directory's outputs."""
