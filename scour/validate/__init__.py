# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The validation layer: runs compared with experiments.

    settling.py    ten Cate et al. (2002) E1-E4
    rigid_pile.py  Roulund et al. (2005), pile on a rigid bed, mesh series
    bedload.py     threshold and bedload rate on a flat periodic bed
"""
